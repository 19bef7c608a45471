#!/usr/bin/env python3
"""fit_chaining.py SCHEDULE_TXT STA_DIR MODULE... : the chaining factors of rtl_gen's delay model
(DelayModel::Chaining, rtl_gen/README.md "The fit") fitted to Yosys sta arrivals at the _d1 stage
registers. SCHEDULE_TXT is the generator's schedule dump of the modules as timed (scheduled with
all factors 1), STA_DIR/<module>/ holds ci/synth/sta.sh's sta.json and summary.txt. Env UNDER
(default 8) weights under-prediction against over-prediction, so the fit errs on the slow side.
The fit also has a term for a comparison chained after a select (cmp_after_sel): it came out
0.14 ns and is not in the model, because compare_by_difference removes that pattern. Recomputes each node's finish in its stage with the model's own
start rule (start = max(same-stage operand finish, register-ready of earlier operands)),
where register-ready is taken from the schedule (start - same-stage max)."""
import json, re, sys, math, statistics
sched = sys.argv[1]; stadir = sys.argv[2]; mods = sys.argv[3:]
line_re = re.compile(r'\s*(\d+)\s+(\w+)\s+(.*?)\s{2,}([us]\d+\.-?\d+)\s+(\S+)\s+stage (\d+)(?: delay ([\d.]+) ns)?\s+finish ([\d.]+) ns')
def load(mod):
    nodes, cur = {}, None
    for line in open(sched):
        if line.startswith('#### '): cur = line.split()[1]; continue
        if cur != mod: continue
        m = line_re.match(line)
        if not m: continue
        nid, op, args = int(m.group(1)), m.group(2), m.group(3)
        nodes[nid] = dict(op=op, args=args, st=int(m.group(6)), d=float(m.group(7) or 0), fin=float(m.group(8)),
                          ops=[int(x) for x in re.findall(r'%(\d+)', args)])
    for nid, n in nodes.items():
        same = [nodes[o]['fin'] for o in n['ops'] if o in nodes and nodes[o]['st'] == n['st'] and nodes[o]['op'] != 'const']
        start = n['fin'] - n['d']
        n['same'] = [o for o in n['ops'] if o in nodes and nodes[o]['st'] == n['st'] and nodes[o]['op'] not in ('const',)]
        n['reg_ready'] = start if start > max(same + [0]) + 1e-6 else 0.0
    staj = json.load(open('%s/%s/sta.json' % (stadir, mod)))['modules']
    md = staj['sta_wrap']
    arr = {}
    for nm, dd in md['netnames'].items():
        a = dd['attributes'].get('sta_arrival')
        if a:
            for b, x in zip(dd['bits'], map(int, a.split())):
                if isinstance(b, int) and x >= 0: arr[b] = max(arr.get(b, -1), x)
    q2d = {c['connections']['Q'][0]: c['connections']['D'][0] for c in md['cells'].values() if c['type'] in ('FDRE', 'FDSE')}
    ends = []
    for nm, dd in md['netnames'].items():
        mm = re.search(r'_n(\d+)_d1$', nm)
        if not mm or nm.startswith('$') or int(mm.group(1)) not in nodes: continue
        a = max((arr.get(q2d.get(b), -1) for b in dd['bits']), default=-1)
        if a > 0: ends.append((int(mm.group(1)), a / 1000 - 0.303))
    return nodes, ends
def cls(n):
    op = n['op']
    if op in ('add', 'sub', 'neg'): return 'add'
    if op in ('lt', 'le'): return 'cmp'
    if op in ('min', 'max'): return 'cmp'
    if op in ('select', 'xor'): return 'lut'
    if op == 'mul': return 'mul'
    if op == 'resize': return 'resize'
    return 'other'
def through_wiring(nodes, o, st):
    # the first non-wiring node behind o in stage st
    while o in nodes and nodes[o]['st'] == st and nodes[o]['d'] == 0 and nodes[o]['ops'] and nodes[o]['op'] in ('scale_pow2', 'resize', 'shl', 'shr'):
        o = nodes[o]['ops'][0]
    return o
def after_select(nodes, n):
    if n['op'] not in ('le', 'lt'): return False
    for o in n['same']:
        b = through_wiring(nodes, o, n['st'])
        if b in nodes and nodes[b]['st'] == n['st'] and nodes[b]['op'] == 'select': return True
    return False
def predict(nodes, f):
    t = {}
    for nid in sorted(nodes):
        n = nodes[nid]
        s = max([t[o] for o in n['same'] if o in t] + [n['reg_ready'] * f.get('reg', 1)])
        t[nid] = s + n['d'] * f.get(cls(n), 1) + (f.get('cmp_after_sel', 0) if after_select(nodes, n) else 0)
    return t
data = {m: load(m) for m in mods}
import os
UNDER = float(os.environ.get('UNDER', '8'))
def report(f, tag):
    print(tag, ' '.join('%s=%.2f' % kv for kv in sorted(f.items())))
    for m, (nodes, ends) in data.items():
        t = predict(nodes, f)
        r = [a / t[i] for i, a in ends if t[i] > 0.3]
        under = sum(1 for i, a in ends if t[i] > 0.3 and a > t[i] * 1.0)
        mw = max(t.values()); sw = int(open('%s/%s/summary.txt' % (stadir, m)).read().split('endpoint_worst_ps ')[1].split()[0]) / 1000 - .707
        print('  %-8s under %3d regs %3d  sta/model median %.2f p10 %.2f p90 %.2f  module: model %.3f sta %.3f (%+.0f%%)' % (
            m, under, len(r), statistics.median(r), sorted(r)[len(r)//10], sorted(r)[9*len(r)//10], mw + .707, sw + .707,
            100 * (mw - sw) / (sw + .707)))
def err(f):
    e = 0
    for m, (nodes, ends) in data.items():
        t = predict(nodes, f)
        for i, a in ends:
            if t[i] > 0.3 and a > 0.1:
                r = math.log(a / t[i]); e += (UNDER if r > 0 else 1.0) * r * r
    return e
report({}, 'as scheduled')
keys = ['add', 'cmp', 'lut', 'mul', 'resize', 'reg', 'cmp_after_sel']
f = {k: 1.0 for k in keys}
f['cmp_after_sel'] = 0.0
step = 0.2
best = err(f)
while step > 0.005:
    improved = False
    for k in keys:
        for s in (step, -step):
            g = dict(f); g[k] = max(0.0 if k == 'cmp_after_sel' else 0.1, g[k] + s)
            e = err(g)
            if e < best: best, f, improved = e, g, True
    if not improved: step /= 2
report(f, 'fitted')
print('registers with model finish > 3 ns under the fitted set: worst sta - model (ns)')
for m, (nodes, ends) in data.items():
    t = predict(nodes, f)
    big = sorted(((a - t[i], i, a, t[i]) for i, a in ends if t[i] > 3.0), reverse=True)[:3]
    print('  %-8s' % m, ' '.join('n%d sta %.2f model %.2f (%+.2f)' % (i, a, tt, d) for d, i, a, tt in big))
