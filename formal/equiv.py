#!/usr/bin/env python3
"""Equivalence by proof (formal/README.md): every mutant that mutation/equivalent.tsv calls
equivalent gets a formal check with Yosys.

    formal/equiv.py --mppi build/apps/mppi --rtl build/rtl/accel_paper --out build/formal/equiv

Every site of `mppi mutate --list` that an entry's glob matches is a mutant (its changed line
from `mppi mutate --select`'s manifest). Methods:

- a datapath module (noise, rollout, weight, tail: feed-forward pipelines, data registers without
  reset or enable): "collapsed". (1) Register depths of the original and the mutant (yosys
  netlist, fv.register_depths): feed-forward, out_valid exactly LAT registers after in_valid, and
  every output exactly LAT registers from the data inputs (environment free), or at most LAT
  (environment held: the inputs are held from in_valid to out_valid, formal/assumptions/
  held_inputs.sv). Then the value at out_valid is the combinational function of the inputs of
  in_valid's cycle, the same function as the module with every register replaced by a wire.
  (2) That collapsed original and mutant give equal outputs for every input that satisfies the
  entry's assumptions (formal/assumptions.tsv): a combinational miter, yosys sat. Many mutants
  that only rename an operand (the tail's :early/:dropped) go through one miter with a selector.
- noise.v's -2 ln U1 compares (formal/u1_sweep.py): "exhaustive", every value of U1 through the
  original and the mutants, after a structural check that the mutation reaches the outputs only
  through -2 ln U1.
- a datapath mutant that formal/cut_sweeps.tsv gives a cut (formal/cut_sweep.py): "exhaustive
  (cut)", every value of a wire of at most 24 bits of which the mutated wire is a function (yosys
  checks that claim), the mutated wire compared with the original's.
- mppi_accel.v: two copies of the top level, the datapath modules cut to stubs (valid pipeline
  kept, data outputs free but shared by the copies), equal outputs asserted; bounded model check
  from reset (ABC bmc3) to the design's latency + 2 or the time limit: bounded to depth D.

Writes OUT/results.tsv (per mutant), OUT/entries.tsv and OUT/table.md (per entry of the
equivalents file: the proof column); exit 1 when a mutant is refuted or an entry matches no site.
"""
import argparse
import collections
import csv
import fnmatch
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'mutation'))
import equivalents  # noqa: E402
import fv  # noqa: E402

ROOT = os.path.dirname(fv.HERE)
csv.field_size_limit(1 << 24)


def read_tsv_pairs(path):
    """Lines `key<TAB>value...`, # comments and blank lines skipped."""
    rows = []
    for line in open(path):
        if not line.strip() or line.startswith('#'):
            continue
        f = line.rstrip('\n').split('\t')
        rows.append(f)
    return rows


def read_assumptions(path):
    """formal/assumptions.tsv: signature glob, assumption names (comma-separated files in
    formal/assumptions/, without .sv), and a note. Every matching row applies."""
    r = []
    for f in read_tsv_pairs(path):
        names = [n.strip() for n in f[1].split(',') if n.strip()] if len(f) > 1 else []
        r.append((f[0], names))
    return r


def list_sites(mppi, rtl):
    out = subprocess.run([mppi, 'mutate', '--rtl', rtl, '--list'], check=True, capture_output=True, text=True).stdout
    sites = []
    for line in out.splitlines():
        f = line.split('\t')
        if len(f) >= 5:
            sites.append(dict(signature=f[0], kind=f[1], stage=f[2], site=f[3], description=f[4]))
    return sites


def expand_foreach(text, ports):
    """`//@foreach REGEX` before a line: that line once per port whose whole name matches REGEX,
    with $P replaced by the port's name (the generated modules have numbered ports: acc_0...)."""
    out, lines, i = [], text.split('\n'), 0
    while i < len(lines):
        m = re.match(r'^(\s*)//@foreach\s+(\S+)\s*$', lines[i])
        if m and i + 1 < len(lines):
            names = [p.name for p in ports if re.fullmatch(m.group(2), p.name)]
            if not names:
                raise RuntimeError('//@foreach %s: no such port' % m.group(2))
            out += [lines[i + 1].replace('$P', n) for n in names]
            i += 2
            continue
        out.append(lines[i])
        i += 1
    return '\n'.join(out)


def assumption_text(names, ports):
    parts = []
    for n in names:
        p = os.path.join(fv.HERE, 'assumptions', n + '.sv')
        if not os.path.exists(p):
            raise RuntimeError('assumption %s: no file %s' % (n, p))
        parts.append('  // ---- assumption %s (formal/assumptions/%s.sv)\n%s' % (n, n, expand_foreach(open(p).read(), ports)))
    return '\n'.join(parts)


def design_localparams(design, mod=None):
    # The configuration (K, N, P, G, Cycles from the info header) and every format of the header's
    # Formats line (FMT_<NAME>_W, _F, _S: width, fraction bits, signed), for the assumption files.
    lines = ['  localparam integer %s = %d;' % (k, v) for k, v in sorted(design.params.items())]
    for name, (signed, w, f) in sorted(design.formats.items()):
        n = name.upper()
        lines.append('  localparam integer FMT_%s_W = %d, FMT_%s_F = %d, FMT_%s_S = %d;' % (n, w, n, f, n, int(signed)))
    if mod is not None:
        lines.append('  localparam integer LAT = %d;' % mod.latency)
        ins = mod.data_inputs()
        w = sum(p.width for p in ins)
        lines.append('  wire [%d:0] DIN = {%s};  // every data input' % (w - 1, ', '.join(p.name for p in ins)))
        lines.append('  localparam integer DIN_W = %d;' % w)
    return '\n'.join(lines)


def environment(names):
    """'held' when an assumption file says `//@environment held` (the inputs are held from in_valid
    to out_valid, built into the miter), else 'free'."""
    for n in names:
        if re.search(r'^\s*//@environment\s+held\b', open(os.path.join(fv.HERE, 'assumptions', n + '.sv')).read(), re.M):
            return 'held'
    return 'free'


def qualifier(port, names):
    """The output's validity condition in the ap_ctrl_hs / ap_memory interface, or None (always)."""
    n = port.name
    if n + '_ap_vld' in names:
        return n + '_ap_vld'
    m = re.match(r'^(\w+)_(address|d)(\d+)$', n)
    if m:
        en = '%s_%s%s' % (m.group(1), 'ce' if m.group(2) == 'address' else 'we', m.group(3))
        if en in names:
            return en
    return None


def top_miter(design, assumptions):
    top = design.top
    clk = 'ap_clk'
    ins = [p for p in top.inputs() if p.name != clk]
    outs = top.outputs()
    names = {p.name for p in outs}
    L = ['// Miter of mppi_accel: original (gold) and mutant (gate), datapaths cut to shared free values.',
         'module miter (', '  input wire %s,' % clk]
    L.append(',\n'.join('  input %s' % p.decl('wire') for p in ins))
    L.append(');')
    L.append(design_localparams(design))
    for p in outs:
        for s in ('g', 'm'):
            L.append('  %s;' % fv.Port('', '%s_%s' % (p.name, s), p.width, p.signed).decl('wire'))
    for inst, mname in (('g', 'mppi_accel__gold'), ('m', 'mppi_accel__gate')):
        conns = ['.%s(%s)' % (clk, clk)] + ['.%s(%s)' % (p.name, p.name) for p in ins] + \
                ['.%s(%s_%s)' % (p.name, p.name, inst) for p in outs]
        L.append('  %s %s (%s);' % (mname, inst, ', '.join(conns)))
    L.append('  reg init = 1\'b1;')
    L.append('  always @(posedge %s) init <= 1\'b0;' % clk)
    L.append('  always @* if (init) assume(ap_rst);')
    # The stubs' probes, connected after flattening (formal/equiv.py: connect -set).
    probes = []
    for mod, inst in design.instances():
        w = sum(p.width for p in design.datapaths[mod].data_inputs()) + 1
        for s in ('g', 'm'):
            L.append('  (* keep *) wire [%d:0] probe_%s_%s;' % (w - 1, s, inst))
        probes.append(inst)
    L.append(assumption_text(assumptions, ins))
    L.append('  always @* if (!init) begin')
    for p in outs:
        q = qualifier(p, names)
        cond = '' if q is None else 'if (%s_g) ' % q
        L.append('    %sassert(%s_g == %s_m);' % (cond, p.name, p.name))
    for inst in probes:
        L.append('    assert(probe_g_%s == probe_m_%s);  // the same inputs into %s' % (inst, inst, inst))
    L.append('  end')
    L.append('endmodule')
    connects = []
    for mod, inst in design.instances():
        for p in design.datapaths[mod].data_outputs():
            connects.append('connect -set m.%s.__free_%s g.%s.__free_%s' % (inst, p.name, inst, p.name))
        for s in ('g', 'm'):
            connects.append('connect -set probe_%s_%s %s.%s.__probe' % (s, inst, s, inst))
    return '\n'.join(L) + '\n', connects


def prove_top(design, mutant_dir, names, work, timeout, depth):
    os.makedirs(work, exist_ok=True)
    text, connects = top_miter(design, names)
    open(os.path.join(work, 'miter.sv'), 'w').write(text)
    stubs = []
    for n, m in sorted(design.datapaths.items()):
        p = os.path.join(work, 'stub_%s.v' % n)
        open(p, 'w').write(fv.stub_text(m, 'shared'))
        stubs.append(p)
    script = ['# formal/equiv.py: mppi_accel, mutant %s' % mutant_dir]
    script += ['read_verilog -sv %s' % s for s in stubs]
    script += ['read_verilog -sv %s' % os.path.join(design.dir, 'mppi_accel.v'),
               'rename mppi_accel mppi_accel__gold',
               'read_verilog -sv %s' % os.path.join(mutant_dir, 'mppi_accel.v'),
               'rename mppi_accel mppi_accel__gate',
               'read_verilog -formal -sv miter.sv',
               'prep -top miter',
               'flatten'] + connects + [
               # The two copies' common logic is one (the same initial state for the registers
               # both have): only the mutated cone is doubled.
               'opt_merge',
               'opt_clean'] + fv.AIGER_TAIL
    return run_proof(work, script, depth, timeout, 'reset')


def run_proof(work, script, frames, timeout, env):
    """yosys (the script, ending in write_aiger), then bmc3 for `frames` frames. Returns (verdict,
    depth, detail, cpu seconds, wall seconds)."""
    open(os.path.join(work, 'proof.ys'), 'w').write('\n'.join(script) + '\n')
    y = fv.run_yosys('proof.ys', os.path.join(work, 'yosys.log'), timeout, cwd=work)
    if y.rc != 0 or not os.path.exists(os.path.join(work, 'design.aig')):
        m = re.search(r'ERROR: (.*)', y.log)
        return 'error', 0, 'yosys: %s' % (m.group(1) if m else 'timeout' if y.timed_out else 'failed'), y.cpu, y.seconds
    r = fv.abc_bmc(work, frames, max(10, int(timeout - y.seconds)))
    return r.verdict, r.frames, env, y.cpu + r.cpu, y.seconds + r.seconds


TOKEN_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_$]*|\d*'[sS]?[bBoOdDhH][0-9a-fA-FxXzZ_]+|\d+|\S")
IDENT_RE = re.compile(r'[A-Za-z_][A-Za-z0-9_$]*')


def substitution(orig, mutated):
    """The mutated line as identifier substitutions of the original [(start, end, new)], or None
    when it differs otherwise (an operator, a constant: not batchable)."""
    a = [(m.start(), m.end(), m.group()) for m in TOKEN_RE.finditer(orig)]
    b = [m.group() for m in TOKEN_RE.finditer(mutated)]
    if len(a) != len(b):
        return None
    subs = []
    for (s0, e0, t0), t1 in zip(a, b):
        if t0 != t1:
            if not (IDENT_RE.fullmatch(t0) and IDENT_RE.fullmatch(t1)):
                return None
            subs.append((s0, e0, t1))
    return subs or None


def collapsed_miter(design, mod, assumptions, width):
    """Combinational miter of the collapsed gold and meta-gate (environment 'held')."""
    ins = [p for p in mod.inputs() if p.name != 'clk']
    outs = mod.outputs()
    L = ['// Collapsed miter of %s (formal/equiv.py): registers replaced by wires, inputs held.' % mod.name,
         'module miter (', '  input wire clk,', '  input wire [%d:0] __sel,' % (width - 1)]
    L.append(',\n'.join('  input %s' % p.decl('wire') for p in ins))
    L.append(');')
    L.append(design_localparams(design, mod))
    for p in outs:
        for s in ('g', 'm'):
            L.append('  %s;' % fv.Port('', '%s_%s' % (p.name, s), p.width, p.signed).decl('wire'))
    for inst, mname, extra in (('g', mod.name + '__gold', []), ('m', mod.name + '__gate', ['.__sel(__sel)'])):
        conns = ['.clk(clk)'] + extra + ['.%s(%s)' % (p.name, p.name) for p in ins] + \
                ['.%s(%s_%s)' % (p.name, p.name, inst) for p in outs]
        L.append('  %s %s (%s);' % (mname, inst, ', '.join(conns)))
    L.append(assumption_text(assumptions, mod.inputs()))
    L.append('  always @* begin')
    L.append('    assert(out_valid_g == out_valid_m);')
    L.append('    if (out_valid_g) begin')
    for p in mod.data_outputs():
        L.append('      assert(%s_g == %s_m);' % (p.name, p.name))
    L.append('    end')
    L.append('  end')
    L.append('endmodule')
    return '\n'.join(L) + '\n'




def manifest_rows(mppi, rtl, sigs, work, batch=150):
    """{signature: manifest row (file, line, original, mutated)} from `mppi mutate --select` in
    batches; the mutant directories are removed at once (each is a whole design: the changed line
    is all a proof needs)."""
    rows = {}
    for i in range(0, len(sigs), batch):
        dest = os.path.join(work, 'mutate')
        shutil.rmtree(dest, ignore_errors=True)
        cmd = [mppi, 'mutate', '--rtl', rtl, '--out', dest, '--no-lint', '--count', str(len(sigs[i:i + batch])),
               '--select'] + sigs[i:i + batch]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError('mppi mutate failed: %s' % (p.stderr.strip().splitlines() or ['?'])[-1])
        for r in csv.DictReader(open(os.path.join(dest, 'mutants.tsv')), delimiter='\t', quoting=csv.QUOTE_NONE):
            rows[r['signature']] = r
        shutil.rmtree(dest, ignore_errors=True)
    return rows


def mutant_lines(mod, row):
    """The module's lines with the manifest row's change; RuntimeError when the row's original
    line is not the design's (a manifest of another design)."""
    i = int(row['line']) - 1
    if mod.lines[i].strip() != row['original'].strip():  # the manifest has the lines trimmed
        raise RuntimeError('%s line %s is not the manifest\'s original' % (row['file'], row['line']))
    lines = list(mod.lines)
    lines[i] = mod.lines[i][:len(mod.lines[i]) - len(mod.lines[i].lstrip())] + row['mutated'].strip()
    return lines


def gate_text(mod, rows):
    """The mutated module renamed <name>__gate with an input __sel: mutant i (1..) when __sel == i,
    the original when 0. Several mutants only when each renames identifiers on its line
    (substitution()); otherwise one. Returns (text, {i: signature}, width)."""
    if len(rows) == 1:
        lines = mutant_lines(mod, rows[0])
        per_line, index = {}, {1: rows[0]['signature']}
    else:
        lines, per_line, index = list(mod.lines), {}, {}
        for r in rows:
            i = int(r['line']) - 1
            subs = substitution(lines[i], mutant_lines(mod, r)[i])
            if not subs:
                raise RuntimeError('%s: not an identifier substitution' % r['signature'])
            index[len(index) + 1] = r['signature']
            per_line.setdefault(i, []).append((len(index), subs))
    width = max(1, len(index).bit_length())
    for ln, muts in per_line.items():
        orig, at = lines[ln], {}
        for i, subs in muts:
            for s0, e0, new in subs:
                at.setdefault((s0, e0), []).append((i, new))
        out, pos = [], 0
        for (s0, e0) in sorted(at):
            expr = orig[s0:e0]
            for i, new in at[(s0, e0)]:
                expr = "(__sel == %d'd%d ? %s : %s)" % (width, i, new, expr)
            out += [orig[pos:s0], expr]
            pos = e0
        lines[ln] = ''.join(out + [orig[pos:]])
    lines[mod.header_start] = re.sub(r'\bmodule\s+' + mod.name + r'\b', 'module %s__gate' % mod.name,
                                     lines[mod.header_start])
    lines.insert(mod.header_start + 1, '  input wire [%d:0] __sel,  // formal/equiv.py: which mutant (0: none)' % (
        width - 1))
    return '\n'.join(lines) + '\n', index, width


def depth_verdict(path, top, work, tag, latency, env, timeout):
    """None when the module in `path` is feed-forward, out_valid exactly `latency` registers after
    in_valid and every data output exactly (environment free) or at most (held) `latency`
    registers from the data inputs; else why not."""
    script = ['read_verilog -sv %s' % path, 'prep -top %s' % top, 'dffunmap', 'pmuxtree',
              'simplemap t:$dff t:$mux', 'opt_clean', 'write_json %s.json' % tag]
    open(os.path.join(work, '%s.ys' % tag), 'w').write('\n'.join(script) + '\n')
    run = fv.run_yosys('%s.ys' % tag, os.path.join(work, '%s.log' % tag), timeout, cwd=work)
    if run.rc != 0:
        return 'register depths: yosys failed (%s.log)' % tag
    depths, valid, cycle = fv.register_depths(os.path.join(work, '%s.json' % tag), top)
    if cycle is not None:
        return 'a loop through %s: not a feed-forward pipeline' % cycle
    if valid != (latency, latency):
        return 'out_valid %s-%s registers after in_valid, not %d' % (valid[0], valid[1], latency)
    for name, (lo, hi) in sorted(depths.items()):
        if hi > latency or (env == 'free' and lo != latency and lo != float('inf')):
            return '%s %s-%s registers from the inputs (%s %d)' % (name, lo, hi, 'needs exactly' if env == 'free'
                                                                   else 'needs at most', latency)
    return None


def prove_collapsed(design, mod, rows, names, work, timeout):
    """Method 'collapsed' for the mutants `rows` of one datapath module and assumption set.
    Returns {signature: (result, note)}."""
    os.makedirs(work, exist_ok=True)
    env = environment(names)
    why = depth_verdict(mod.path, mod.name, work, 'gold_depth', mod.latency, env, timeout)
    if why:
        return {r['signature']: ('unproven (the original: %s)' % why, '') for r in rows}
    text, index, width = gate_text(mod, rows)
    open(os.path.join(work, 'gate.v'), 'w').write(text)
    why = depth_verdict('gate.v', mod.name + '__gate', work, 'gate_depth', mod.latency, env, timeout)
    if why:
        if len(rows) > 1:  # which ones: each alone
            res = {}
            for r in rows:
                res.update(prove_collapsed(design, mod, [r], names, os.path.join(work, slug(r['signature'])[-60:]),
                                           timeout))
            return res
        return {rows[0]['signature']: ('unproven (%s)' % why, 'the collapsed argument needs these register depths')}
    open(os.path.join(work, 'miter.sv'), 'w').write(collapsed_miter(design, mod, names, width))
    script = ['read_verilog -sv %s' % mod.path,
              'rename %s %s__gold' % (mod.name, mod.name),
              'read_verilog -sv gate.v',
              'read_verilog -formal -sv miter.sv',
              'prep -top miter',
              'dffunmap',
              'techmap -map %s' % os.path.join(fv.HERE, 'collapse.v'),
              'flatten',
              # the copies' common logic once: the solver sees the mutated cone twice, not the module
              'opt_clean', 'opt_merge', 'opt_expr', 'opt_merge', 'opt_clean',
              'sat -prove-asserts -set-assumes -show __sel -timeout %d' % timeout]
    open(os.path.join(work, 'collapsed.ys'), 'w').write('\n'.join(script) + '\n')
    run = fv.run_yosys('collapsed.ys', os.path.join(work, 'collapsed.log'), timeout + 120, cwd=work)
    how = 'register depths %s %d, collapsed miter (%d mutant%s in one)' % (
        '=' if env == 'free' else '<=', mod.latency, len(index), '' if len(index) == 1 else 's')
    if 'SAT proof finished - no model found: SUCCESS' in run.log:
        return {s: ('proven', how) for s in index.values()}
    if 'model found: FAIL' in run.log:
        m = re.search(r'\\__sel\s+\S+\s+\S+\s+(\d+)', run.log)
        bad = index.get(int(m.group(1))) if m and len(index) > 1 else index[1] if len(index) == 1 else None
        if bad is None:
            return {s: ('unproven (a difference found, mutant not identified: %s/collapsed.log)' % work, '')
                    for s in index.values()}
        res = {bad: ('refuted', 'collapsed outputs differ for an input meeting the assumptions (%s/collapsed.log)' %
                     os.path.basename(work))}
        rest = [r for r in rows if r['signature'] != bad]
        if rest:
            res.update(prove_collapsed(design, mod, rest, names, work + '_r', timeout))
        return res
    why = 'solver time limit %d s' % timeout if run.timed_out or 'TIMEOUT' in run.log else \
        'collapsed miter: no result (%s/collapsed.log)' % os.path.basename(work)
    return {s: ('unproven (%s)' % why, how) for s in index.values()}


def slug(sig):
    return re.sub(r'[^A-Za-z0-9_.-]+', '_', sig)[:120]


def usage(msg):
    print('equiv: error: %s' % msg, file=sys.stderr)
    return 2


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--mppi', default=os.path.join(ROOT, 'build/apps/mppi'))
    ap.add_argument('--rtl', default=os.path.join(ROOT, 'build/rtl/accel_paper'))
    ap.add_argument('--equivalent', default=os.path.join(ROOT, 'mutation/equivalent.tsv'))
    ap.add_argument('--assumptions', default=os.path.join(fv.HERE, 'assumptions.tsv'))
    ap.add_argument('--out', default=os.path.join(ROOT, 'build/formal/equiv'))
    ap.add_argument('--timeout', type=int, default=900, help='seconds per solver run')
    ap.add_argument('--top-depth', type=int, default=0, help='BMC depth of top-level miters (default latency + 2)')
    ap.add_argument('--only', default='*', help='glob over signatures: prove only these')
    a = ap.parse_args()
    a.out = os.path.abspath(a.out)  # yosys runs in each proof's directory
    if a.timeout <= 0 or a.top_depth < 0:
        return usage('--timeout must be positive and --top-depth not negative')
    for f, what in ((a.equivalent, '--equivalent'), (a.assumptions, '--assumptions'), (a.mppi, '--mppi')):
        if not os.path.isfile(f):
            return usage('%s %s: no such file' % (what, f))
    try:
        design = fv.Design(a.rtl)
    except RuntimeError as e:
        return usage(str(e))
    entries = [(e['pattern'], e['reason']) for e in equivalents.read(a.equivalent)]
    assumptions = read_assumptions(a.assumptions)
    os.makedirs(a.out, exist_ok=True)
    plan, matched_count = make_plan(list_sites(a.mppi, a.rtl), entries, assumptions, a.only)
    t0 = time.time()
    rows = manifest_rows(a.mppi, a.rtl, sorted({p[1] for p in plan}), a.out)
    print('equiv: %d mutants of %d entries (%s), changed lines in %.0f s' % (
        len(plan), len(entries), os.path.basename(design.dir), time.time() - t0), flush=True)

    results, table_stale = prove_by_sweep(design, plan, a)
    results.update(prove_by_cut(design, [p for p in plan if p[1] not in results], rows, a))
    results.update(prove_datapaths(design, [p for p in plan if p[1] not in results], rows, a.out, a.timeout))
    prove_top_level(design, plan, rows, results, a)
    summary = write_reports(design, entries, plan, matched_count, results, a.out)
    for g, t, _, _ in summary:
        print('equiv: %-55s %s' % (g, t))
    bad = [s for s in summary if s[1].startswith('refuted') or s[1].startswith('stale')]
    return 1 if bad or table_stale else 0


def make_plan(sites, entries, assumptions, only):
    """The mutants to prove, (entry glob, signature, module, assumption names), and how many
    sites each entry matches."""
    plan, matched_count = [], {}
    for glob, _ in entries:
        matched = [s['signature'] for s in sites if fnmatch.fnmatchcase(s['signature'], glob)]
        matched_count[glob] = len(matched)
        for sig in matched:
            if fnmatch.fnmatchcase(sig, only):
                names = sorted({n for g, ns in assumptions if fnmatch.fnmatchcase(sig, g) for n in ns})
                plan.append((glob, sig, os.path.splitext(sig.split(':', 1)[0])[0], names))
    return plan, matched_count


def prove_datapaths(design, plan, rows, out, timeout):
    """signature -> dict(result, method, depth, seconds, note) for the datapath modules' mutants
    (and the ones with no mutant written)."""
    results = {}
    # Datapath modules: one collapsed proof per module and assumption set for the identifier
    # substitutions, one per mutant for the rest.
    groups = {}
    for glob, sig, modname, names in plan:
        if sig not in rows:
            results[sig] = dict(result='unproven (mppi mutate wrote no mutant)', method='-', depth='', seconds=0, note='')
        elif modname == 'mppi_accel':
            continue
        elif modname not in design.datapaths:
            results[sig] = dict(result='unproven (%s is not a datapath module)' % modname, method='-', depth='',
                                seconds=0, note='')
        else:
            r = rows[sig]
            batchable = substitution(r['original'], r['mutated']) is not None
            key = (modname, tuple(names), 'batch' if batchable else sig)
            groups.setdefault(key, []).append(r)
    for (modname, names, kind), grp in sorted(groups.items()):
        mod = design.datapaths[modname]
        work = os.path.join(out, 'proofs', slug('%s_%s_%s' % (modname, '_'.join(names) or 'free',
                                                                 'batch' if kind == 'batch' else kind)))
        t1 = time.time()
        try:
            res = prove_collapsed(design, mod, grp, list(names), work, timeout)
        except RuntimeError as e:
            res = {r['signature']: ('unproven (%s)' % e, '') for r in grp}
        secs = (time.time() - t1) / len(grp)
        for sig, (result, note) in res.items():
            results[sig] = dict(result=result, method='collapsed', depth='all' if result == 'proven' else '',
                                seconds=secs, note=note)
        print('equiv: %-58s %4d mutant(s): %s (%.0f s)' % (
            '%s %s' % (modname, kind if kind != 'batch' else 'renames, ' + (','.join(names) or 'free inputs')),
            len(grp), ', '.join('%d %s' % (n, r) for r, n in sorted(
                collections.Counter(x[0] for x in res.values()).items())), time.time() - t1), flush=True)
    return results


def prove_by_sweep(design, plan, a):
    """noise.v's mutants of -2 ln U1 and R (u1_sweep.SITES), which the collapsed miter does not
    decide within its limit: all together by formal/u1_sweep.py (exhaustive over U1). Returns
    (results by signature, whether the directed table it checks is stale)."""
    import u1_sweep  # noqa: E402 (it imports this module)
    sigs = sorted({sig for _, sig, _, _ in plan if u1_sweep.in_sites(sig)})
    if not sigs:
        return {}, False
    # Without --only, every site of the method in one run, so the directed table is checked too.
    every = sorted(s['signature'] for s in list_sites(a.mppi, a.rtl) if u1_sweep.in_sites(s['signature'])) \
        if a.only == '*' else sigs
    t0 = time.time()
    build = os.path.dirname(os.path.dirname(os.path.abspath(a.mppi)))  # BUILD/apps/mppi
    work = os.path.join(a.out, 'u1_sweep')
    try:
        found = u1_sweep.sweep(a.mppi, a.rtl, design.datapaths['noise'], every, work, build, a.timeout)
    except RuntimeError as e:
        return {sig: dict(result='unproven (u1_sweep: %s)' % e, method='exhaustive', depth='', seconds=0, note='')
                for sig in sigs}, False
    stale = u1_sweep.report(found, work, time.time() - t0, check_table=a.only == '*') != 0
    secs = (time.time() - t0) / len(every)
    def result(r):
        return 'refuted' if r['out_states'] else 'proven' if r['verdict'].startswith('proven') else r['verdict']
    return {r['signature']: dict(result=result(r), method='exhaustive', depth='all', seconds=secs, note=r['verdict'])
            for r in found if r['signature'] in sigs}, stale


def prove_by_cut(design, plan, rows, a):
    """The datapath mutants formal/cut_sweeps.tsv gives a cut: exhaustive over every value of it
    (formal/cut_sweep.py), where the collapsed miter runs out of time (a CORDIC, an exp)."""
    import cut_sweep  # noqa: E402 (it imports this module)
    table = cut_sweep.read_table()
    mine = {sig: rows[sig] for _, sig, _, _ in plan if sig in rows and cut_sweep.cut_of(sig, table)}
    return cut_sweep.sweep(design, mine, table, os.path.join(a.out, 'cut_sweep'), a.timeout) if mine else {}


def prove_top_level(design, plan, rows, results, a):
    """Adds the top level's mutants to `results`: a bounded miter per mutant."""
    for glob, sig, modname, names in plan:
        if modname != 'mppi_accel' or sig in results:
            continue
        work = os.path.join(a.out, 'proofs', slug(sig))
        mdir = os.path.join(work, 'mutant')
        os.makedirs(mdir, exist_ok=True)
        open(os.path.join(mdir, 'mppi_accel.v'), 'w').write('\n'.join(mutant_lines(design.top, rows[sig])))
        frames = a.top_depth or design.params['Cycles'] + 2
        verdict, d, env, cpu, wall = prove_top(design, mdir, names, work, a.timeout, frames)
        res = dict(method='miter bmc', seconds=round(wall, 1), depth=d, note='')
        if verdict == 'pass':
            res.update(result='bounded to depth %d' % frames, depth=frames,
                       note='no output difference within %d cycles of reset (datapaths cut, shared)' % frames)
        elif verdict == 'cex':
            res.update(result='refuted', depth=d + 1, note='outputs differ in cycle %d after reset (%s/cex.aiw)' % (
                d, os.path.relpath(work, a.out)))
        elif verdict == 'timeout' and d:
            res.update(result='bounded to depth %d' % d, note='time limit %d s after %d of %d cycles' % (
                a.timeout, d, frames))
        else:
            res.update(result='unproven (%s)' % ('time limit %d s' % a.timeout if verdict == 'timeout' else env))
        results[sig] = res
        print('equiv: %-58s %s (%.0f s)' % (sig, res['result'], wall), flush=True)


def write_reports(design, entries, plan, matched_count, results, out):
    """results.tsv (per mutant), entries.tsv and table.md (per entry: proven when every mutant
    is, else the weakest result and how many); returns the per-entry rows."""
    cols = ['entry', 'signature', 'module', 'assumptions', 'method', 'result', 'depth', 'seconds', 'note']
    with open(os.path.join(out, 'results.tsv'), 'w') as f:
        f.write('\t'.join(cols) + '\n')
        for glob, sig, modname, names in plan:
            r = dict(results[sig], entry=glob, signature=sig, module=modname, assumptions=','.join(names) or 'none')
            r['seconds'] = round(float(r['seconds']), 2)
            f.write('\t'.join(str(r.get(c, '')).replace('\t', ' ') for c in cols) + '\n')
    summary = []
    for glob, _ in entries:
        mine = [results[sig] for g, sig, _, _ in plan if g == glob]
        if not matched_count[glob]:
            summary.append((glob, 'stale (matches no site of %s)' % os.path.basename(design.dir), '', 0))
            continue
        if not mine:
            continue  # left out by --only
        kinds = sorted({m['result'] for m in mine}, key=lambda r: (r != 'refuted', r.startswith('bounded'),
                                                                    r == 'proven', r))
        worst = kinds[0]
        text = worst if len(mine) == 1 else '%s (%d of %d mutants%s)' % (
            worst, sum(1 for m in mine if m['result'] == worst), len(mine),
            '' if len(kinds) == 1 else '; ' + ', '.join('%d %s' % (sum(1 for m in mine if m['result'] == k), k)
                                                      for k in kinds[1:]))
        summary.append((glob, text, ','.join(sorted({m['method'] for m in mine})),
                        round(sum(float(m['seconds']) for m in mine), 1)))
    with open(os.path.join(out, 'entries.tsv'), 'w') as f:
        f.write('entry\tproof\tmethod\tseconds\n')
        for s in summary:
            f.write('\t'.join(map(str, s)) + '\n')
    md = ['Design `%s`; mutants of mutation/equivalent.tsv.' % os.path.basename(design.dir), '',
          '| entry | proof | method | s |', '|---|---|---|---|']
    md += ['| `%s` | %s | %s | %s |' % (g, t.replace('|', '\\|'), m, s) for g, t, m, s in summary]
    open(os.path.join(out, 'table.md'), 'w').write('\n'.join(md) + '\n')
    return summary


if __name__ == '__main__':
    sys.exit(main())
