#!/usr/bin/env python3
"""Exhaustive proof or kill for the noise module's mutants of -2 ln U1 and R (formal/README.md).

    formal/u1_sweep.py --mppi build/apps/mppi --rtl build/rtl/accel_paper --out build/formal/u1_sweep

The sites (SITES): the compares of neg2_ln (`noise.v:corner:noise_neg2_ln_*`: a normalising or
iteration compare with its boundary moved), the saturations of neg2_ln's iterations
(`noise.v:saturation:noise_neg2_ln_*`: x + x 2^-i saturated to below 2, taken only when at most
1) and those of sqrt_digit (`noise.v:saturation:noise_sqrt_digit_*`). A mutant in a function changes the module only through
that function's output, its probe (-2 ln U1 or R = sqrt(-2 ln U1)), and both are functions of m1
alone (U1 = m1 / 2^24, m1 in [1, 2^24]). So two checks decide it:

1. Structure (yosys): a mutant changes one wire's driver, so that wire's fan-out is the
   original's; with the probe's driver cut to a free input, that fan-out reaches no output;
   uncut, it does (the check is not vacuous).
2. Simulation (Verilator, formal/u1_sweep.cpp): all 2^24 m1 values through the original and every
   mutant at once; the original's probes are checked against hls::neg2_ln and hls::sqrt_digit for
   each. Every m1 where a mutant's probe differs is then run with all 256 low bytes of the first
   word (every state with that m1) and the outputs compared.

Verdict per mutant: `proven (exhaustive)` when no state gives different outputs (the probe equal
for every m1, or different only where no output shows it), else `refuted` with the first state
whose outputs differ. Over every site (the default --only), the directed corners' table
ln_iteration_boundaries() (apps/testbench/noise_corners.cpp) must list exactly the m1 values where
some compare mutant's -2 ln U1 differs, each with the mask of the first words' low bytes whose
outputs differ: the directed generator places those in the best trajectory, where an output shows
them, and the directed vectors kill every refuted compare mutant.
Writes OUT/results.tsv and OUT/table.md; exit 1 when a check fails or the table is stale (a
refuted mutant alone is a result, not a failure: equiv.py fails when a listed equivalent is
refuted), 2 on a usage error.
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
# The mutants this method decides (equiv.py sends them here): the compares and saturations of
# -2 ln U1 and the saturations of the square root R = sqrt(-2 ln U1), all functions of m1 alone.
SITES = ('noise.v:corner:noise_neg2_ln_*', 'noise.v:saturation:noise_neg2_ln_*', 'noise.v:saturation:noise_sqrt_digit_*')
# The function each probe is the output of: -2 ln U1 (neg2_ln) and R (sqrt_digit), as the
# generator names their nodes.
FUNCTIONS = ('neg2_ln', 'sqrt_digit')
QUANTITY = {'neg2_ln': '-2 ln U1', 'sqrt_digit': 'R'}


def in_sites(sig):
    return any(fnmatch.fnmatchcase(sig, g) for g in SITES)


class Probe:
    """A function's output in the module: the last wire of its nodes (the generator writes nodes
    in order), its line, width and stage."""

    def __init__(self, mod, function):
        pat = re.compile(r'^\s*wire\s+\[(\d+):0\]\s+(noise_%s_\w+)\s*=\s*(.*?);\s*//\s*stage\s+(\d+)' % function)
        hits = [(i, pat.match(l)) for i, l in enumerate(mod.lines)]
        hits = [(i, m) for i, m in hits if m]
        if not hits:
            raise RuntimeError('%s: no %s wire' % (mod.path, function))
        i, m = hits[-1]
        self.function, self.line, self.wire = function, i, m.group(2)
        self.width, self.stage = int(m.group(1)) + 1, int(m.group(4))


def function_of(sig):
    """The probed function a site lies in (its node name says it)."""
    return next(f for f in FUNCTIONS if ':noise_%s_' % f in sig)


def probed_text(mod, lines, name, outputs=(), cut=None):
    """The module renamed `name`, with an output port per (port, Probe) of `outputs`, or with cut
    (a Probe) that probe's driver replaced by an input `probe_cut`."""
    lines = list(lines)
    lines[mod.header_start] = re.sub(r'\bmodule\s+\w+', 'module ' + name, lines[mod.header_start])
    ports = ['  output wire [%d:0] %s,' % (p.width - 1, port) for port, p in outputs]
    assigns = ['  assign %s = %s;' % (port, p.wire) for port, p in outputs]
    if cut:
        lines[cut.line] = '  wire [%d:0] %s = probe_cut;' % (cut.width - 1, cut.wire)
        ports.append('  input wire [%d:0] probe_cut,' % (cut.width - 1))
    end = max(j for j, l in enumerate(lines) if l.strip().startswith('endmodule'))
    lines[end:end] = assigns
    lines[mod.header_start + 1:mod.header_start + 1] = ports
    return '\n'.join(lines) + '\n'


def top_text(mod, probes, mutant_probes):
    """sweep_top: the original (noise_orig, with a port per probe) and each mutant (noise_m<k>,
    with its own function's probe) on one state input; the original's probes, and per mutant a
    probe and an output difference bit."""
    outs = mod.data_outputs()
    count = len(mutant_probes)
    t = ['module sweep_top (', '  input wire clk,', '  input wire [31:0] state,']
    t += ['  output wire [%d:0] ref_%s,' % (p.width - 1, p.function) for p in probes]
    t += ['  output wire [63:0] probe_diff,', '  output wire [63:0] out_diff', ');']
    if count < 64:
        t += ['  assign probe_diff[63:%d] = 0;' % count, '  assign out_diff[63:%d] = 0;' % count]
    insts = [('o', 'noise_orig', [('ref_%s' % p.function, p) for p in probes])]
    insts += [(str(j), 'noise_m%d' % j, [('p_%d' % j, mp)]) for j, mp in enumerate(mutant_probes)]
    for k, name, ports in insts:
        for port, p in ports:
            if k != 'o':
                t.append('  wire [%d:0] %s;' % (p.width - 1, port))
        t += ['  %s_%s;' % (p.decl(), k) for p in outs]
        conns = ['.clk(clk)', ".rst(1'b0)", ".in_valid(1'b1)", '.state(state)', '.out_valid()']
        conns += ['.%s(%s)' % (port, port) for port, _ in ports] + ['.%s(%s_%s)' % (p.name, p.name, k) for p in outs]
        t.append('  %s u_%s (%s);' % (name, k, ', '.join(conns)))
        if k != 'o':
            t.append('  assign probe_diff[%s] = p_%s != ref_%s;' % (k, k, ports[0][1].function))
            t.append('  assign out_diff[%s] = %s;' % (k, ' || '.join('%s_%s != %s_o' % (p.name, k, p.name) for p in outs)))
    t += ['endmodule', '']
    return '\n'.join(t)


def structure_check(mod, rows, mutant_probes, work, timeout):
    """yosys: a mutant changes one line, the declaration of one wire (its driver), so the wire's
    fan-out is the original's. With the mutant's probe cut to a free input, that fan-out must
    reach no output; uncut, it must (the check is not vacuous). On the original module, cut once
    per probe. Returns None, or the failure."""
    try:
        wires = [fv.changed_wire(row) for row in rows]
    except RuntimeError as e:
        return str(e)
    script = []
    probes = {p.function: p for p in mutant_probes}
    for name, cut in [('uncut', None)] + [('cut_' + f, p) for f, p in sorted(probes.items())]:
        path = os.path.join(work, 'noise_%s.v' % name)
        open(path, 'w').write(probed_text(mod, mod.lines, 'noise_' + name, cut=cut))
        script.append('read_verilog -sv %s' % path)
    # opt_clean merges the frontend's aliases and removes logic that drives nothing; %a adds a
    # wire's aliases so %co follows the net whichever name it kept.
    script += ['proc'] + ['select -assert-count 1 noise_uncut/w:%s' % w for w in sorted(set(wires))] + ['opt_clean']
    for wire, probe in zip(wires, mutant_probes):
        if wire != probe.wire:  # a mutant of the probe's own driver changes the module only through it
            script.append('select -assert-none noise_cut_%s/w:%s %%a %%co* noise_cut_%s/o:* %%i' % (
                probe.function, wire, probe.function))
        script.append('select -assert-any noise_uncut/w:%s %%a %%co* noise_uncut/o:* %%i' % wire)
    path = os.path.join(work, 'structure.ys')
    open(path, 'w').write('\n'.join(script) + '\n')
    run = fv.run_yosys(path, os.path.join(work, 'structure.log'), timeout)
    if run.rc != 0 or run.timed_out:
        err = [l for l in run.log.splitlines() if 'ERROR' in l or 'Assertion' in l]
        return 'yosys structure check failed: %s' % ((err or ['time limit' if run.timed_out else 'see structure.log'])[0])
    return None


def build_sweep(mod, rows, probes, mutant_probes, work, build_dir):
    open(os.path.join(work, 'noise_orig.v'), 'w').write(
        probed_text(mod, mod.lines, 'noise_orig', [('ref_%s' % p.function, p) for p in probes]))
    files = ['noise_orig.v']
    for k, (row, probe) in enumerate(zip(rows, mutant_probes)):
        f = 'noise_m%d.v' % k
        open(os.path.join(work, f), 'w').write(
            probed_text(mod, equiv.mutant_lines(mod, row), 'noise_m%d' % k, [('p_%d' % k, probe)]))
        files.append(f)
    open(os.path.join(work, 'sweep_top.v'), 'w').write(top_text(mod, probes, mutant_probes))
    hls = os.path.join(os.path.abspath(build_dir), 'hls', 'libmppi_hls.a')
    if not os.path.isfile(hls):
        raise RuntimeError('%s: not built' % hls)
    stages = ','.join(str(p.stage) for p in mutant_probes)
    flags = '-O2 -std=c++20 -I%s -DMUTANTS=%d -DLN_STAGE=%d -DR_STAGE=%d -DMUTANT_STAGES=%s -DLATENCY=%d' % (
        ROOT, len(rows), probes[0].stage, probes[1].stage, stages, mod.latency)
    return fv.build_verilated(work, 'sweep_top', ['sweep_top.v'] + files + [os.path.join(fv.HERE, 'u1_sweep.cpp')], flags,
                              'u1_sweep', '%s -fopenmp' % hls)


def usage(msg):
    print('u1_sweep: error: ' + msg, file=sys.stderr)
    return 2


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--mppi', default=os.path.join(ROOT, 'build/apps/mppi'))
    ap.add_argument('--rtl', default=os.path.join(ROOT, 'build/rtl/accel_paper'))
    ap.add_argument('--build', default=os.path.join(ROOT, 'build'), help='build tree with hls/libmppi_hls.a')
    ap.add_argument('--out', default=os.path.join(ROOT, 'build/formal/u1_sweep'))
    ap.add_argument('--only', default='*', help='glob over signatures (within %s)' % ', '.join(SITES))
    ap.add_argument('--timeout', type=int, default=300, help='seconds for the yosys structure check')
    a = ap.parse_args()
    if not os.path.isfile(a.mppi):
        return usage('--mppi %s: no such file' % a.mppi)
    try:
        design = fv.Design(a.rtl)
    except RuntimeError as e:
        return usage(str(e))
    if 'noise' not in design.modules:
        return usage('%s: no noise module' % a.rtl)
    mod = design.modules['noise']
    sigs = sorted(s['signature'] for s in equiv.list_sites(a.mppi, a.rtl)
                  if fnmatch.fnmatchcase(s['signature'], a.only) and in_sites(s['signature']))
    if not sigs:
        return usage('--only %s matches no site' % a.only)
    if len(sigs) > 64:
        return usage('--only %s matches %d sites; at most 64 per run' % (a.only, len(sigs)))
    t0 = time.time()
    try:
        results = sweep(a.mppi, a.rtl, mod, sigs, os.path.abspath(a.out), a.build, a.timeout)
    except RuntimeError as e:
        print('u1_sweep: %s' % e, file=sys.stderr)
        return 1
    return report(results, os.path.abspath(a.out), time.time() - t0, check_table=a.only == '*')


def sweep(mppi, rtl, mod, sigs, work, build_dir, timeout):
    """The structure check and the sweep of the noise module `mod`'s mutants `sigs`: a list of
    dicts (signature, probe_m1, out_states, first_state, first_m1, killing_words, verdict);
    RuntimeError when a check fails or the original disagrees with hls."""
    os.makedirs(work, exist_ok=True)
    t0 = time.time()
    manifest = equiv.manifest_rows(mppi, rtl, sigs, work)
    rows = [manifest[s] for s in sigs]
    probes = [Probe(mod, f) for f in FUNCTIONS]
    mutant_probes = [probes[FUNCTIONS.index(function_of(s))] for s in sigs]
    print('u1_sweep: %d mutants; probes %s (%s)' % (len(rows), ', '.join(
        '%s u%d at stage %d' % (p.wire, p.width, p.stage) for p in probes), 'latency %d' % mod.latency), flush=True)
    failure = structure_check(mod, rows, mutant_probes, work, timeout)
    if failure:
        raise RuntimeError(failure)
    print('u1_sweep: structure: every mutated wire reaches the outputs only through the probe (%.0f s)' % (time.time() - t0),
          flush=True)
    exe = build_sweep(mod, rows, probes, mutant_probes, work, build_dir)
    print('u1_sweep: built in %.0f s; sweeping 2^24 m1 values' % (time.time() - t0), flush=True)
    p = subprocess.run([exe], capture_output=True, text=True)
    sys.stderr.write(p.stderr)
    if p.returncode != 0:
        raise RuntimeError('the sweep failed (exit %d)' % p.returncode)
    results = []
    for line in p.stdout.strip('\n').splitlines():
        f = line.split('\t') + ['', '']
        r = dict(signature=sigs[int(f[0])], probe_m1=int(f[1]), out_states=int(f[2]), first_state=f[3], first_m1=f[4],
                 killing_words=f[5])
        checked = len([x for x in r['first_m1'].split(',') if x])
        if r['out_states']:
            m1, mask = sorted(killing_masks(r).items())[0]
            r['verdict'] = 'refuted: state %s (first word a: 0x%08X)' % (r['first_state'], first_word(m1, mask))
        elif r['probe_m1'] > checked:
            r['verdict'] = ('unproven (%s differs for %d m1 values; the first %d show no output difference in any state)'
                            % (QUANTITY[function_of(r['signature'])], r['probe_m1'], checked))
        elif r['probe_m1']:
            r['verdict'] = ('proven (exhaustive: %s differs for %d m1 values, no output for any of their states)'
                            % (QUANTITY[function_of(r['signature'])], r['probe_m1']))
        else:
            r['verdict'] = 'proven (exhaustive: %s equal for all 2^24 values of U1)' % QUANTITY[function_of(r['signature'])]
        results.append(r)
    return results


TABLE = os.path.join(ROOT, 'apps', 'testbench', 'noise_corners.cpp')
TABLE_RE = re.compile(r'^\s*\{(\d+)u,\s*(\d+),\s*\{' + r',\s*'.join([r'0x([0-9A-Fa-f]+)u'] * 4) + r'\}\},')


def killing_masks(r):
    """{m1: mask} of a sweep result: bit `low` set when the first word (m1 - 1) 2^8 + low shows
    an output difference."""
    return {int(m1): int(mask, 16) for m1, mask in (w.split(':') for w in r['killing_words'].split(',') if w)}


def first_word(m1, mask):
    return ((m1 - 1) << 8) | ((mask & -mask).bit_length() - 1)


def table_problems(results):
    """Over the -2 ln U1 compares (the corner sites): the directed corners' table
    (ln_iteration_boundaries() in TABLE) must list exactly the m1 values where some mutant's
    -2 ln U1 differs, each with its iteration and the mask of the first words' low bytes that
    show an output difference (zero when none does). Returns the differences, one line each."""
    results = [r for r in results if ':corner:' in r['signature']]
    le = sorted((r for r in results if '_le_n' in r['signature']),
                key=lambda r: int(re.search(r'_le_n(\d+)', r['signature']).group(1)))
    iteration = {r['signature']: i + 1 for i, r in enumerate(le)}
    want = {}  # m1 -> [iteration or None, mask]
    for r in results:
        masks = killing_masks(r)
        for m1 in (int(x) for x in r['first_m1'].split(',') if x):
            w = want.setdefault(m1, [iteration.get(r['signature']), 0])
            w[1] |= masks.get(m1, 0)
    have = {}
    for n, line in enumerate(open(TABLE), 1):
        m = TABLE_RE.match(line)
        if m:
            mask = sum(int(m.group(3 + i), 16) << (64 * i) for i in range(4))
            have[int(m.group(1))] = (int(m.group(2)), mask, n)
    rel = os.path.relpath(TABLE, ROOT)
    problems = ['%s: m1 = %d (iteration %s, mask %s) is missing from ln_iteration_boundaries()' % (
        rel, m1, it, table_mask(mask)) for m1, (it, mask) in sorted(want.items()) if m1 not in have]
    for m1, (it, mask, n) in sorted(have.items()):
        if m1 not in want:
            problems.append('%s:%d: m1 = %d: no mutant\'s -2 ln U1 differs there' % (rel, n, m1))
        elif want[m1][0] is not None and want[m1][0] != it:
            problems.append('%s:%d: m1 = %d is iteration %d, not %d' % (rel, n, m1, want[m1][0], it))
        elif mask != want[m1][1]:
            problems.append('%s:%d: m1 = %d: the sweep\'s mask is %s' % (rel, n, m1, table_mask(want[m1][1])))
    return problems


def table_mask(mask):
    """A mask as the table writes it: {0x...u, 0x...u, 0x...u, 0x...u}, low bytes 0-63 first."""
    return '{%s}' % ', '.join('0x%Xu' % ((mask >> (64 * i)) & ((1 << 64) - 1)) for i in range(4))


def report(results, work, seconds, check_table=True):
    cols = ['signature', 'probe_m1', 'out_states', 'first_state', 'first_m1', 'killing_words', 'verdict']
    tsv = ['\t'.join(cols)] + ['\t'.join(str(r[c]) for c in cols) for r in results]
    md = ['| mutant | m1 values where -2 ln U1 differs | states where an output differs | verdict |', '|---|---|---|---|']
    for r in results:
        m1s = ' (%s...)' % r['first_m1'] if r['first_m1'] else ''
        md.append('| `%s` | %d%s | %d | %s |' % (r['signature'], r['probe_m1'], m1s, r['out_states'], r['verdict']))
        print('u1_sweep: %-48s %s' % (r['signature'], r['verdict']))
    open(os.path.join(work, 'results.tsv'), 'w').write('\n'.join(tsv) + '\n')
    problems = table_problems(results) if check_table else []
    for p in problems:
        print('u1_sweep: ' + p, file=sys.stderr)
    md += [''] + ['The directed table: ' + p for p in problems] if problems else [
        '', 'The directed table (ln_iteration_boundaries()) lists every U1 above, with a word that shows each difference.']
    open(os.path.join(work, 'table.md'), 'w').write('\n'.join(md) + '\n\nWall %.0f s.\n' % seconds)
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
