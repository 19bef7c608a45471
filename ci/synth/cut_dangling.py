#!/usr/bin/env python3
"""cut_dangling.py in.json out.json TOP : replace every cell-output bit that nothing reads
(no cell input, no module output) by the constant x. Yosys `sta` reports the latest arrival
over ALL nets, so a dangling high bit of a DSP48E1 P or CARRY4 CO would otherwise be
reported as the "critical path" ("Critical-path does not terminate in a recognised endpoint")."""
import json, sys
d = json.load(open(sys.argv[1])); top = sys.argv[3]
m = d['modules'][top]
read = set()
for p in m['ports'].values():
    if p['direction'] in ('output', 'inout'):
        read.update(b for b in p['bits'] if isinstance(b, int))
for c in m['cells'].values():
    for pn, bits in c['connections'].items():
        if c.get('port_directions', {}).get(pn, 'input') != 'output':
            read.update(b for b in bits if isinstance(b, int))
cut = 0
for c in m['cells'].values():
    for pn, bits in c['connections'].items():
        if c.get('port_directions', {}).get(pn) == 'output':
            nb = [b if (not isinstance(b, int) or b in read) else 'x' for b in bits]
            cut += sum(1 for a, b in zip(bits, nb) if a != b)
            c['connections'][pn] = nb
d['modules'] = {top: m}
json.dump(d, open(sys.argv[2], 'w'))
print('cut %d dangling output bits' % cut, file=sys.stderr)
