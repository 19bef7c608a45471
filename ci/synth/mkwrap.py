#!/usr/bin/env python3
"""mkwrap.py M.v TOP > wrap.v : wrapper `sta_wrap` that registers every input of TOP
(except clk) once, so that port->reg paths of TOP become reg->reg paths starting at a
FDRE clock-to-Q, like the upstream register in the real design. Outputs pass through
(the generated modules register their outputs)."""
import re, sys
src, top = open(sys.argv[1]).read(), sys.argv[2]
m = re.search(r'module\s+%s\s*(#\s*\(.*?\))?\s*\((.*?)\);' % re.escape(top), src, re.S)
ports = []
for line in m.group(2).split(','):
    line = re.sub(r'//.*', '', line).strip()
    pm = re.match(r'(input|output)\s+(?:wire|reg)?\s*(?:signed)?\s*(\[[^\]]+\])?\s*(\w+)$', line)
    if pm: ports.append(pm.groups())
out = ['module sta_wrap (']
out.append(',\n'.join('  %s wire %s %s' % (d, r or '', n) for d, r, n in ports))
out.append(');')
for d, r, n in ports:
    if d == 'input' and n != 'clk':
        out.append('  reg %s in_reg_%s; always @(posedge clk) in_reg_%s <= %s;' % (r or '', n, n, n))
conns = ', '.join('.%s(%s)' % (n, n if (d == 'output' or n == 'clk') else 'in_reg_' + n) for d, r, n in ports)
out.append('  %s u_dut (%s);' % (top, conns))
out.append('endmodule')
print('\n'.join(out))
