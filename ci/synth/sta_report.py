#!/usr/bin/env python3
"""sta_report.py sta.log sta.json period_ps name synth_seconds row.tsv : summarise a Yosys `sta` run.
 - the worst path printed by `sta` (arrival ps, end cell.pin, start register, cells on the
   path, LUT levels / MUXF / CARRY4 / DSP counts), with the generator's net names;
 - an endpoint table computed from the (* sta_arrival *) attributes that `sta` leaves on
   the nets (arrival + setup, setup taken from the $setup() lines of cells_sim.v), so that
   every register is checked, not only the worst: count of endpoints over the period and
   the worst endpoints grouped by register name (bit index dropped);
 - row.tsv: one line for ci/synth.sh's table (name, worst endpoint arrival incl. setup in ps,
   start register, end register, LUT / MUXF / CARRY4 / DSP cells on the worst path, seconds).
Register names are the generator's (<module>_<kernel scope>_n<IR node>_d<stage>), so a path
traces back to the kernel; the wrapper's prefix u_dut. is dropped."""
import json, re, sys, collections
CELLS_SIM = '/usr/share/yosys/xilinx/cells_sim.v'
log = open(sys.argv[1]).read()
period = int(sys.argv[3])
name, synth_seconds, row_file = sys.argv[4], sys.argv[5], sys.argv[6]
sec = log.rsplit('Executing STA pass', 1)[1]
m = re.search(r"Latest arrival time in '(\S+)' is (\d+):\n(.*?)\n\n", sec, re.S)
if not m:
    print('no sta result'); sys.exit(1)
top, worst, body = m.group(1), int(m.group(2)), m.group(3).splitlines()
cell_re = re.compile(r'\s+(\d+) (\S+) \((\S+)\.(\S+)->(\S+)\)$')
pin_re = re.compile(r'\s+(\d+)\s+(.+) \(<primary input>\)$')
end = re.match(r'\s+(\d+) (\S+) \((\w+)\.(\S+)\)$', body[0])
path, net = [], None
for line in body[1:]:
    c = cell_re.match(line)
    if c:
        path.append((int(c.group(1)), c.group(2), c.group(3), c.group(4), c.group(5), net)); continue
    p = pin_re.match(line)
    if p:
        path.append((int(p.group(1)), p.group(2), 'PORT', '', '', p.group(2).strip())); continue
    net = line.strip()
path.reverse()

# ---- netlist with arrivals
mod = json.load(open(sys.argv[2]))['modules'][top]
bit2n, arr = {}, {}
for n, d in sorted(mod['netnames'].items(), key=lambda x: x[0].startswith('$')):
    a = d['attributes'].get('sta_arrival')
    a = [int(x) for x in a.split()] if a else None
    for i, b in enumerate(d['bits']):
        if not isinstance(b, int): continue
        bit2n.setdefault(b, '%s[%d]' % (n, i) if len(d['bits']) > 1 else n)
        if a is not None and a[i] >= 0: arr[b] = max(arr.get(b, -1), a[i])
# setup times from cells_sim.v
setup = collections.defaultdict(dict)
for mm in re.finditer(r'^module\s+(\w+)(.*?)^endmodule', open(CELLS_SIM).read(), re.S | re.M):
    for s in re.finditer(r'\$setup\(\s*(\w+)\s*(?:\[(\d+)\])?\s*,[^,]*,\s*(?:/\*.*?\*/)?\s*(\d+)\s*\)', mm.group(2)):
        k = (s.group(1), int(s.group(2)) if s.group(2) else None)
        setup[mm.group(1)][k] = max(setup[mm.group(1)].get(k, 0), int(s.group(3)))
def pint(v):
    return int(v, 2) if isinstance(v, str) and set(v) <= set('01') else (v if isinstance(v, int) else 0)
def dsp_req(p, pin):  # DSP48E1 \X.required functions of cells_sim.v (USE_DPORT FALSE, no pattern detect)
    g = lambda k: pint(p.get(k, 0))
    mult = str(p.get('USE_MULT', 'MULTIPLY')).strip('"') != 'NONE'
    if pin == 'A': return 254 if g('AREG') else (1416 if g('MREG') and mult else (2739 if mult else 1441) if g('PREG') else None)
    if pin == 'B': return 324 if g('BREG') else (1285 if g('MREG') else (2608 if mult else 1428) if g('PREG') else None)
    if pin == 'C': return 168 if g('CREG') else (1244 if g('PREG') else None)
    if pin == 'PCIN': return 1025 if g('PREG') else None
    return None
FF_Q = {'FDRE': 'Q', 'FDSE': 'Q', 'FDCE': 'Q', 'FDPE': 'Q'}
ends = []   # (arrival+setup, register name, pin, cell type)
for cn, c in mod['cells'].items():
    t = c['type']
    for pn, bits in c['connections'].items():
        if c.get('port_directions', {}).get(pn) != 'input': continue  # a black box's inputs: cut
        for i, b in enumerate(bits):
            if b not in arr: continue
            if t == 'DSP48E1': r = dsp_req(c['parameters'], pn)
            else: r = setup.get(t, {}).get((pn, i if len(bits) > 1 else None), setup.get(t, {}).get((pn, None)))
            if r is None: continue
            if t in FF_Q: who = bit2n.get(c['connections']['Q'][0], cn)
            else:
                outs = [bit2n[b] for q in ('P', 'PCOUT', 'Q', 'DOADO', 'DOBDO', 'SPO', 'DPO', 'O')
                        for b in c['connections'].get(q, []) if b in bit2n and not bit2n[b].startswith('$')]
                who = '%s->%s' % (t, outs[0] if outs else cn[-50:])
            ends.append((arr[b] + r, who, pn, t))
for n, p in mod['ports'].items():
    if p['direction'] == 'output':
        for i, b in enumerate(p['bits']):
            if b in arr: ends.append((arr[b], 'output ' + n, '', 'PORT'))
ends.sort(reverse=True)
kinds = [x[2] for x in path]
clocked = [x for x in path if x[3] in ('C', 'CLK', 'WCLK', 'CLKARDCLK', 'CLKBWRCLK')]
start = clocked[0] if clocked else path[0]
endreg = '?'
if end:
    c = mod['cells'].get(end.group(2))
    endreg = bit2n.get(c['connections']['Q'][0], '?') if c and c['type'] in FF_Q else end.group(2)[-80:]
print('module %s  sta_worst_ps %d  endpoint_worst_ps %d  endpoints %d  over_%dps %d' % (
    top, worst, ends[0][0] if ends else -1, len(ends), period, sum(e[0] > period for e in ends)))
print('end      %s.%s  reg=%s' % (end.group(3), end.group(4), endreg) if end else 'end      ' + body[0].strip())
print('start    %s.%s  reg=%s' % (start[2], start[3], start[5]))
print('levels   LUT=%d MUXF7/8=%d CARRY4=%d DSP=%d SRL=%d (cells on path %d)' % (
    sum(k.startswith('LUT') for k in kinds), sum(k in ('MUXF7', 'MUXF8') for k in kinds),
    kinds.count('CARRY4'), sum(k.startswith('DSP') for k in kinds), sum(k.startswith('SRL') for k in kinds), len(path)))
print('path:')
for a, c, t, i, o, n in path:
    print('  %6d %-8s %-6s->%-6s %s' % (a, t, i, o, n))
print('worst endpoints by register (max over bits):')
seen = collections.OrderedDict()
for a, who, pn, t in ends:
    k = (re.sub(r'\[\d+\]$', '', who), pn)
    if k not in seen: seen[k] = (a, t)
for (who, pn), (a, t) in list(seen.items())[:15]:
    print('  %6d %-6s %-4s %s' % (a, t, pn, who))

def clean(n):
    return re.sub(r'^\\?u_dut\.', '', n.lstrip('\\')).replace(' ', '')
worst_end = ends[0][0] if ends else worst
with open(row_file, 'w') as f:
    f.write('\t'.join([name, str(worst_end), clean(start[5] or '?'), clean(endreg), str(sum(k.startswith('LUT') for k in kinds)),
                       str(sum(k in ('MUXF7', 'MUXF8') for k in kinds)), str(kinds.count('CARRY4')),
                       str(sum(k.startswith('DSP') for k in kinds)), synth_seconds]) + '\n')
