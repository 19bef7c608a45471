#!/usr/bin/env python3
"""Exhaustive proof over a cut, for a datapath mutant whose changed wire is a function of one
narrow wire (formal/README.md).

    formal/cut_sweep.py --mppi build/apps/mppi --rtl build/rtl/accel_paper --out build/formal/cut_sweep

formal/cut_sweeps.tsv names, per signature glob, the cut: a wire of at most 24 bits of the same
module (e.g. the steering angle u + w of the rollout, before its clamp). A mutant changes one
wire's driver, W; when W is identical to the original's for every value the cut can take, the
mutant is the original. Two checks decide it:

1. Structure (yosys), on the original and on the mutant with the cut's driver replaced by an
   input: W's cone reaches no input but the cut (and the clock), and it does reach the cut; it is
   feed-forward with the same number of registers D on every path from the cut (so W in cycle
   t + D is a function of the cut's value in cycle t alone).
2. Simulation (Verilator, formal/cut_sweep.cpp): all 2^n values of the n-bit cut, one per cycle,
   through both; W compared D cycles later.

Every value of the cut's width is tried, reachable or not, so "identical for all" proves the
mutant equivalent with no assumption. W differing for some value refutes nothing by itself (that
value may be unreachable): the verdict is then `unproven`, with the first such values.
Writes OUT/results.tsv; exit 1 when a check could not run, 2 on a usage error.
"""
import argparse
import fnmatch
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import equiv  # noqa: E402
import fv  # noqa: E402

ROOT = os.path.dirname(fv.HERE)
TABLE = os.path.join(fv.HERE, 'cut_sweeps.tsv')
MAX_BITS = 24
DECL_RE = r'^(\s*)wire\s+(signed\s+)?(?:\[(\d+):0\]\s+)?%s\s*=\s*(.*);(.*)$'


def read_table(path=TABLE):
    """(signature glob, cut wire, why) per line; # comments and blank lines skipped."""
    rows = []
    for f in equiv.read_tsv_pairs(path):
        if len(f) < 2:
            raise RuntimeError('%s: "%s": needs a signature glob and a cut wire' % (path, f[0]))
        rows.append((f[0], f[1], f[2] if len(f) > 2 else ''))
    return rows


def cut_of(sig, table):
    """The cut wire the table gives for a signature, or None."""
    return next((cut for glob, cut, _ in table if fnmatch.fnmatchcase(sig, glob)), None)


def declaration(lines, wire):
    """(line index, width) of `wire`'s declaration with its driver; RuntimeError when absent."""
    pat = re.compile(DECL_RE % re.escape(wire))
    for i, line in enumerate(lines):
        m = pat.match(line)
        if m:
            return i, int(m.group(3)) + 1 if m.group(3) else 1
    raise RuntimeError('no wire %s with a driver' % wire)


def cut_text(mod, lines, name, cut, observed):
    """The module renamed `name`: the cut's driver replaced by an input `sweep_cut`, and the
    observed wire as an output `sweep_w`."""
    lines = list(lines)
    i, width = declaration(lines, cut)
    m = re.match(DECL_RE % re.escape(cut), lines[i])
    lines[i] = '%swire %s%s%s = sweep_cut;' % (m.group(1), m.group(2) or '', '[%d:0] ' % (width - 1) if width > 1 else '',
                                                cut)
    _, w_width = declaration(lines, observed)
    lines[mod.header_start] = re.sub(r'\bmodule\s+\w+', 'module ' + name, lines[mod.header_start])
    end = max(j for j, l in enumerate(lines) if l.strip().startswith('endmodule'))
    lines[end:end] = ['  assign sweep_w = %s;' % observed]
    lines[mod.header_start + 1:mod.header_start + 1] = [
        '  input wire [%d:0] sweep_cut,' % (width - 1), '  output wire [%d:0] sweep_w,' % (w_width - 1)]
    return '\n'.join(lines) + '\n', width, w_width


def structure(work, names, timeout):
    """yosys on the cut modules `names`: W's support is the cut (and clk), and reaches it; the
    registers from the cut to W, (fewest, most). Returns (delay, None) or (None, why)."""
    delays = []
    for name in names:
        sel = '%s/o:sweep_w %%ci*' % name
        script = ['read_verilog -sv %s.v' % name, 'prep -top %s' % name,
                  'select -assert-none %s %s/i:* %%i %s/i:sweep_cut %s/i:clk %%u %%d' % (sel, name, name, name),
                  'select -assert-any %s %s/i:sweep_cut %%i' % (sel, name),
                  # Only W's cone: the other outputs go, and with them the logic only they read.
                  'delete -port %s/o:* %s/o:sweep_w %%d' % (name, name), 'opt_clean -purge',
                  'dffunmap', 'pmuxtree', 'simplemap t:$dff t:$mux', 'opt_clean', 'write_json %s.json' % name]
        open(os.path.join(work, '%s.ys' % name), 'w').write('\n'.join(script) + '\n')
        run = fv.run_yosys('%s.ys' % name, os.path.join(work, '%s.log' % name), timeout, cwd=work)
        if run.rc != 0 or run.timed_out:
            err = [l for l in run.log.splitlines() if 'ERROR' in l or 'Assertion' in l]
            return None, '%s: yosys: %s' % (name, (err or ['time limit' if run.timed_out else 'see %s.log' % name])[0])
        depths, _, cycle = fv.register_depths(os.path.join(work, '%s.json' % name), name)
        if cycle is not None:
            return None, '%s: a loop through %s' % (name, cycle)
        lo, hi = depths.get('sweep_w', (None, None))
        if lo != hi:
            return None, '%s: %s to %s registers from the cut to the observed wire' % (name, lo, hi)
        delays.append(lo)
    if len(set(delays)) != 1:
        return None, 'the original and the mutant have %s registers from the cut' % delays
    return delays[0], None


def top_text(orig, mut, width, w_width):
    return '\n'.join([
        'module sweep_top (input wire clk, input wire [%d:0] sweep_cut, output wire diff);' % (width - 1),
        '  wire [%d:0] w_o, w_m;' % (w_width - 1),
        '  %s u_o (.clk(clk), .rst(1\'b0), .in_valid(1\'b1), .sweep_cut(sweep_cut), .sweep_w(w_o));' % orig,
        '  %s u_m (.clk(clk), .rst(1\'b0), .in_valid(1\'b1), .sweep_cut(sweep_cut), .sweep_w(w_m));' % mut,
        '  assign diff = w_o != w_m;', 'endmodule', ''])


def sweep_one(mod, row, cut, work, timeout):
    """One mutant: dict(result, note, seconds)."""
    t0 = time.time()
    os.makedirs(work, exist_ok=True)
    w = fv.changed_wire(row)
    orig, mut = '%s_orig' % mod.name, '%s_mut' % mod.name
    text_o, width, w_width = cut_text(mod, mod.lines, orig, cut, w)
    text_m, _, _ = cut_text(mod, equiv.mutant_lines(mod, row), mut, cut, w)
    if width > MAX_BITS:
        return dict(result='unproven (the cut %s has %d bits, more than %d)' % (cut, width, MAX_BITS), note='',
                    seconds=time.time() - t0)
    open(os.path.join(work, orig + '.v'), 'w').write(text_o)
    open(os.path.join(work, mut + '.v'), 'w').write(text_m)
    delay, why = structure(work, [orig, mut], timeout)
    if why:
        return dict(result='unproven (structure: %s)' % why, note='', seconds=time.time() - t0)
    open(os.path.join(work, 'sweep_top.v'), 'w').write(top_text(orig, mut, width, w_width))
    exe = fv.build_verilated(work, 'sweep_top', ['sweep_top.v', orig + '.v', mut + '.v', os.path.join(fv.HERE, 'cut_sweep.cpp')],
                             '-O2 -DCUT_BITS=%d -DDELAY=%d' % (width, delay), 'cut_sweep')
    p = subprocess.run([exe], capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError('the sweep failed (exit %d): %s' % (p.returncode, p.stderr.strip()))
    out = dict(l.split('\t', 1) for l in p.stdout.splitlines() if l.startswith(('values', 'differing')))
    firsts = [l.split('\t')[1] for l in p.stdout.splitlines() if l.startswith('differ\t')]
    n, k = int(out['values']), int(out['differing'])
    how = 'exhaustive over the cut %s: %s identical for all 2^%d values, %d registers after it' % (cut, w, width, delay)
    if k == 0:
        return dict(result='proven', note=how, seconds=time.time() - t0)
    return dict(result='unproven (%s differs for %d of %d values of the cut %s, first %s; their reachability is not '
                       'decided)' % (w, k, n, cut, ', '.join(firsts[:4])), note='', seconds=time.time() - t0)


def sweep(design, rows, table, out, timeout):
    """{signature: dict(result, method, depth, seconds, note)} for the manifest rows the table
    gives a cut."""
    results = {}
    for sig, row in sorted(rows.items()):
        cut = cut_of(sig, table)
        modname = os.path.splitext(row['file'])[0]
        if cut is None or modname not in design.datapaths:
            continue
        try:
            r = sweep_one(design.datapaths[modname], row, cut, os.path.join(out, equiv.slug(sig)), timeout)
        except RuntimeError as e:
            r = dict(result='unproven (cut_sweep: %s)' % e, note='', seconds=0)
        results[sig] = dict(result=r['result'], method='exhaustive (cut)', depth='all' if r['result'] == 'proven' else '',
                            seconds=r['seconds'], note=r['note'])
        print('cut_sweep: %-55s %s (%.0f s)' % (sig, r['result'], r['seconds']), flush=True)
    return results


def usage(msg):
    print('cut_sweep: error: ' + msg, file=sys.stderr)
    return 2


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--mppi', default=os.path.join(ROOT, 'build/apps/mppi'))
    ap.add_argument('--rtl', default=os.path.join(ROOT, 'build/rtl/accel_paper'))
    ap.add_argument('--out', default=os.path.join(ROOT, 'build/formal/cut_sweep'))
    ap.add_argument('--only', default='*', help='glob over signatures (within formal/cut_sweeps.tsv)')
    ap.add_argument('--timeout', type=int, default=300, help='seconds per yosys run')
    a = ap.parse_args()
    if not os.path.isfile(a.mppi):
        return usage('--mppi %s: no such file' % a.mppi)
    try:
        design = fv.Design(a.rtl)
        table = read_table()
    except RuntimeError as e:
        return usage(str(e))
    sigs = sorted(s['signature'] for s in equiv.list_sites(a.mppi, a.rtl)
                  if fnmatch.fnmatchcase(s['signature'], a.only) and cut_of(s['signature'], table))
    if not sigs:
        return usage('--only %s matches no site of formal/cut_sweeps.tsv' % a.only)
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    try:
        results = sweep(design, equiv.manifest_rows(a.mppi, a.rtl, sigs, out), table, out, a.timeout)
    except RuntimeError as e:
        print('cut_sweep: %s' % e, file=sys.stderr)
        return 1
    with open(os.path.join(out, 'results.tsv'), 'w') as f:
        f.write('signature\tresult\tnote\tseconds\n')
        for sig, r in sorted(results.items()):
            f.write('%s\t%s\t%s\t%.0f\n' % (sig, r['result'], r['note'], r['seconds']))
    print('cut_sweep: %d proven of %d; %s' % (sum(r['result'] == 'proven' for r in results.values()), len(results),
                                             os.path.join(out, 'results.tsv')))
    return 0


if __name__ == '__main__':
    sys.exit(main())
