"""Shared helpers of the formal flow (formal/README.md): reading a generated design directory,
datapath stubs, running Yosys with a time limit and reading its proof result.

Nothing here knows the current design beyond the generator's conventions that the files state
themselves: one module per file, ports declared one per line in the module header, each datapath
module with clk/rst/in_valid/out_valid ports and out_valid = valid_d[L] (its latency), data
outputs driven by `assign`; the configuration (K, N, P, cycles) from mppi_accel*_info.h.
"""
import os
import re
import resource
import subprocess
import time

HERE = os.path.dirname(os.path.abspath(__file__))

PORT_RE = re.compile(r'^\s*(input|output)\s+(?:wire\s+|reg\s+|logic\s+)?(signed\s+)?(?:\[\s*(\d+)\s*:\s*(\d+)\s*\]\s*)?'
                     r'([A-Za-z_]\w*)\s*,?\s*(?://.*)?$')
MODULE_RE = re.compile(r'^\s*module\s+([A-Za-z_]\w*)\s*(#\s*\(.*)?\(?\s*$')


class Port:
    def __init__(self, direction, name, width, signed):
        self.direction, self.name, self.width, self.signed = direction, name, width, signed

    def decl(self, kind='wire'):
        rng = '[%d:0] ' % (self.width - 1) if self.width > 1 else ''
        return '%s %s%s%s' % (kind, 'signed ' if self.signed else '', rng, self.name)


class Module:
    """One module of a generated file: name, ports (header order), the header's text, latency."""

    def __init__(self, path):
        self.path = path
        self.lines = open(path).read().split('\n')
        self.name, self.ports, self.header_end, self.header_start = None, [], None, None
        for i, line in enumerate(self.lines):
            if self.name is None:
                m = MODULE_RE.match(line)
                if m:
                    self.name, self.header_start = m.group(1), i
                continue
            if line.strip().startswith(');'):
                self.header_end = i
                break
            m = PORT_RE.match(line)
            if m:
                hi, lo = m.group(3), m.group(4)
                width = abs(int(hi) - int(lo)) + 1 if hi is not None else 1
                self.ports.append(Port(m.group(1), m.group(5), width, bool(m.group(2))))
        if self.name is None or self.header_end is None:
            raise RuntimeError('%s: no module header found' % path)
        self.latency = None
        for line in self.lines:
            m = re.match(r'^\s*assign\s+out_valid\s*=\s*valid_d\s*\[\s*(\d+)\s*\]\s*;', line)
            if m:
                self.latency = int(m.group(1))

    def port(self, name):
        return next((p for p in self.ports if p.name == name), None)

    def inputs(self):
        return [p for p in self.ports if p.direction == 'input']

    def outputs(self):
        return [p for p in self.ports if p.direction == 'output']

    def data_inputs(self):
        return [p for p in self.inputs() if p.name not in ('clk', 'rst', 'in_valid')]

    def data_outputs(self):
        return [p for p in self.outputs() if p.name != 'out_valid']

    def is_datapath(self):
        return all(self.port(n) for n in ('clk', 'rst', 'in_valid', 'out_valid')) and self.latency is not None

    def header_text(self, new_name=None):
        h = self.lines[self.header_start:self.header_end + 1]
        if new_name:
            h[0] = re.sub(r'\bmodule\s+' + self.name + r'\b', 'module ' + new_name, h[0])
        return '\n'.join(h)

    def body_text(self):
        end = max(i for i, l in enumerate(self.lines) if l.strip().startswith('endmodule'))
        return '\n'.join(self.lines[self.header_end + 1:end])


class Design:
    """A generated design directory: mppi_accel.v, its datapath modules, the info header."""

    def __init__(self, rtl_dir):
        self.dir = os.path.abspath(rtl_dir)
        top = os.path.join(self.dir, 'mppi_accel.v')
        if not os.path.isfile(top):
            raise RuntimeError('%s: no mppi_accel.v (not a generated design directory)' % rtl_dir)
        self.files = sorted(f for f in os.listdir(self.dir) if f.endswith('.v'))
        self.modules = {}
        for f in self.files:
            m = Module(os.path.join(self.dir, f))
            self.modules[m.name] = m
        self.top = self.modules['mppi_accel']
        self.datapaths = {n: m for n, m in self.modules.items() if n != 'mppi_accel' and m.is_datapath()}
        self.params = {}
        for f in sorted(os.listdir(self.dir)):
            if f.startswith('mppi_accel') and f.endswith('_info.h'):
                text = open(os.path.join(self.dir, f)).read()
                for k, v in re.findall(r'\bk(\w+)\s*=\s*(\d+)', text):
                    self.params[k] = int(v)
        # The formats line of mppi_accel.v's header: "Formats: pos s18.8, yaw s10.10 (turns), ...".
        self.formats = {}
        for line in self.top.lines[:self.top.header_start]:
            if 'Formats:' in line:
                for name, su, w, f in re.findall(r'(\w+) ([su])(\d+)\.(\d+)', line.split('Formats:', 1)[1]):
                    self.formats[name] = (su == 's', int(w), int(f))
        if 'Cycles' not in self.params:
            raise RuntimeError('%s: no mppi_accel*_info.h with kCycles' % rtl_dir)

    def instances(self):
        """(module, instance name) of every datapath instance in mppi_accel.v, in text order."""
        r = []
        pat = re.compile(r'^\s*(%s)\s+([A-Za-z_]\w*)\s*\(' % '|'.join(map(re.escape, self.datapaths)))
        for line in self.top.lines:
            m = pat.match(line)
            if m:
                r.append((m.group(1), m.group(2)))
        return r


def stub_text(mod, mode):
    """The module with its data outputs cut: the real valid pipeline stays, every data output is a
    free value. mode 'anyseq': a fresh $anyseq each cycle (the single-copy control proofs).
    mode 'shared' (the two-copy miter, formal/equiv.py): while out_valid, the output is the undriven
    wire __free_<out>, which the miter connects to the other copy's, so both copies get the same
    datapath result; while !out_valid, a value of this copy's own (__own_<out>, free), so a top
    level that used an invalid output would show a difference. (* keep *) __probe = in_valid and,
    while in_valid, every data input: the miter asserts both copies' probes equal, so the shared
    results stand for any datapath (whose results follow in_valid and its inputs by the latency)."""
    outs = {p.name: p for p in mod.data_outputs()}

    def driver(n):
        return '__free_%s' % n if mode == 'anyseq' else 'out_valid ? __free_%s : __own_%s' % (n, n)
    body, driven = [], set()
    for line in mod.body_text().split('\n'):
        m = re.match(r'^\s*assign\s+([A-Za-z_]\w*)\s*=', line)
        if m and m.group(1) in outs:
            driven.add(m.group(1))
            body.append('  assign %s = %s;' % (m.group(1), driver(m.group(1))))
        else:
            body.append(line)
    if driven != set(outs):
        # Not the expected shape: a synthesised stub with a valid pipeline of the module's latency.
        L = mod.latency
        body = ['  reg [%d:1] valid_d;' % L,
                '  always @(posedge clk) valid_d <= rst ? %d\'d0 : {valid_d, in_valid};' % L if L > 1 else
                '  always @(posedge clk) valid_d <= rst ? 1\'b0 : in_valid;',
                '  assign out_valid = valid_d[%d];' % L]
        body += ['  assign %s = %s;' % (n, driver(n)) for n in outs]
    decls = []
    for p in outs.values():
        attr = '(* anyseq *) ' if mode == 'anyseq' else ''
        decls.append('  %s%s;' % (attr, Port('', '__free_' + p.name, p.width, p.signed).decl('wire')))
    if mode == 'shared':
        for p in outs.values():
            decls.append('  %s;' % Port('', '__own_' + p.name, p.width, p.signed).decl('wire'))
        ins = mod.data_inputs()
        w = sum(p.width for p in ins)
        decls.append("  (* keep *) wire [%d:0] __probe = {in_valid, in_valid ? {%s} : %d'd0};" % (
            w, ', '.join(p.name for p in ins), w))
    if mode == 'anyseq':
        decls += held_check(mod)
    return '\n'.join(['// formal stub of %s (formal/fv.py): valid pipeline kept, data outputs free' % mod.name,
                      '/* verilator lint_off UNUSEDSIGNAL */',
                      mod.header_text()] + decls + body + ['endmodule', ''])


def held_check(mod):
    """Property PROP_<module>_held (formal/control.py): from an in_valid until its result leaves
    (out_valid) no new in_valid and every data input unchanged: the environment that the proofs
    of the tail's pipeline mutants assume (formal/README.md). Inside the stub, where the module's
    inputs and its real valid pipeline are visible."""
    ins = mod.data_inputs()
    w = sum(p.width for p in ins)
    return ['`ifdef PROP_%s_held' % mod.name,
            '  wire [%d:0] __din = {%s};' % (w - 1, ', '.join(p.name for p in ins)),
            '  reg __busy = 1\'b0;',
            '  reg [%d:0] __held;' % (w - 1),
            '  always @(posedge clk) begin',
            '    if (rst) __busy <= 1\'b0;',
            '    else if (in_valid) __busy <= 1\'b1;',
            '    else if (out_valid) __busy <= 1\'b0;',
            '    if (in_valid) __held <= __din;',
            '  end',
            '  // busy: after the in_valid, up to and including the out_valid cycle.',
            '  always @* if (__busy && !rst) assert(!in_valid && __din == __held);',
            '`endif']


def changed_wire(row):
    """The wire whose declaration the manifest row changes."""
    names = []
    for text in (row['original'], row['mutated']):
        m = re.match(r'^\s*wire\s+(?:signed\s+)?(?:\[\d+:0\]\s+)?(\w+)\s*=', text)
        names.append(m.group(1) if m else None)
    if not names[0] or names[0] != names[1]:
        raise RuntimeError('%s: the changed line is not one wire\'s declaration' % row['signature'])
    return names[0]


def build_verilated(work, top, files, cflags, exe, ldflags=''):
    """Verilator --cc --exe --build of `files` (in `work`) with top `top` into work/obj_dir/exe,
    the log in work/build.log (the sweeps' simulators); RuntimeError when it does not build."""
    cmd = ['verilator', '--cc', '--exe', '--build', '-j', '2', '-Wno-fatal', '-Wno-lint', '-Wno-style', '--top-module',
           top, '-CFLAGS', cflags] + (['-LDFLAGS', ldflags] if ldflags else []) + ['-o', exe] + files
    with open(os.path.join(work, 'build.log'), 'w') as log:
        if subprocess.run(cmd, cwd=work, stdout=log, stderr=subprocess.STDOUT).returncode != 0:
            raise RuntimeError('the sweep did not build: %s' % os.path.join(work, 'build.log'))
    return os.path.join(work, 'obj_dir', exe)


def yosys_escape(s):
    return s.replace('\\', '\\\\').replace('"', '\\"')


class Run:
    def __init__(self, rc, log, seconds, cpu, timed_out):
        self.rc, self.log, self.seconds, self.cpu, self.timed_out = rc, log, seconds, cpu, timed_out


def run_yosys(script_path, log_path, timeout, cwd=None):
    """yosys -q -l LOG -s SCRIPT with a wall-clock limit; returns Run (wall and CPU seconds of the
    yosys process tree)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.time()
    timed_out = False
    with open(log_path + '.out', 'w') as out:
        p = subprocess.Popen(['yosys', '-q', '-l', log_path, '-s', script_path], stdout=out, stderr=subprocess.STDOUT,
                             cwd=cwd, start_new_session=True)
        try:
            rc = p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            timed_out = True
            os.killpg(p.pid, 9)
            rc = p.wait()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    log = open(log_path).read() if os.path.exists(log_path) else ''
    return Run(rc, log, time.time() - t0, cpu, timed_out)


def sat_result(log):
    """Reads a `sat -tempinduct` log: (verdict, depth, detail). verdict: 'proven' (induction closed
    at length depth), 'failed' (base case counterexample of depth steps), 'bounded' (base case held
    for depth steps, induction did not close), 'timeout'/'error' (depth = last base case proven)."""
    base = 0
    for m in re.finditer(r'Base case for induction length (\d+) proven', log):
        base = int(m.group(1))
    if re.search(r'Induction step proven: SUCCESS', log):
        m = list(re.finditer(r'Trying induction with length (\d+)', log))
        return 'proven', int(m[-1].group(1)) if m else 0, ''
    if 'model found for base case: FAIL' in log or re.search(r'SAT proof finished - model found: FAIL', log):
        return 'failed', base + 1, ''
    if re.search(r'TIMEOUT|timed out', log):
        return 'timeout', base, ''
    if re.search(r'Reached maximum number of time steps', log):
        return 'bounded', base, ''
    m = re.search(r'ERROR: (.*)', log)
    return 'error', base, m.group(1) if m else 'no result in the log'


# The common tail of every script that hands a flattened design to ABC: clocked logic only,
# memories as registers, gates as an AIG. dffunmap before techmap and no `opt` after it: opt_dff
# would fold enables and resets back into flip-flop cells that write_aiger cannot write.
# write_aiger -zinit: a register without an initial value gets an extra input for its first
# value (free), so the initial state of the design's unreset registers stays arbitrary.
AIGER_TAIL = ['setundef -undriven -anyseq',
              'async2sync',
              'memory_map',
              'opt_clean',
              'dffunmap',
              'techmap',
              'opt_expr',
              'opt_clean',
              'abc -g AND -fast',
              'opt_clean',
              'stat',
              'write_aiger -zinit -map design.aim design.aig']


class AbcResult:
    def __init__(self, verdict, frames, seconds, cpu, text):
        self.verdict, self.frames, self.seconds, self.cpu, self.text = verdict, frames, seconds, cpu, text


def abc_bmc(work, frames, timeout):
    """ABC's bmc3 on work/design.aig (constraints folded in) for `frames` frames (0 .. frames-1):
    verdict 'cex' (frame of the failure in .frames, witness in cex.aiw), 'pass' (no failure in any
    frame) or 'timeout' (frames = the frames completed)."""
    cmd = 'read_aiger design.aig; fold; strash; print_stats; bmc3 -F %d -T %d; print_status; write_cex -a cex.aiw' % (
        frames, timeout)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.time()
    with open(os.path.join(work, 'abc.log'), 'w') as out:
        p = subprocess.Popen(['yosys-abc', '-c', cmd], stdout=out, stderr=subprocess.STDOUT, cwd=work,
                             start_new_session=True)
        try:
            p.wait(timeout=timeout + 120)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, 9)
            p.wait()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    text = open(os.path.join(work, 'abc.log')).read()
    m = re.search(r'was asserted in frame (\d+)', text)
    if m:
        return AbcResult('cex', int(m.group(1)), time.time() - t0, cpu, text)
    m = re.search(r'No output asserted in (\d+) frames', text)
    done = int(m.group(1)) if m else 0
    if m and done >= frames and not re.search(r'[Tt]imeout', text):
        return AbcResult('pass', done, time.time() - t0, cpu, text)
    m2 = re.search(r'Frames = (\d+)', text)
    return AbcResult('timeout', max(done, int(m2.group(1)) if m2 else 0), time.time() - t0, cpu, text)


def register_depths(json_path, top):
    """Register depths of a netlist (yosys write_json after `dffunmap; simplemap t:$dff t:$mux`:
    registers one bit each, other word-level cells single nodes, which only adds paths: the depth
    ranges below can only be wider than the true ones, never narrower). Returns (depths, valid,
    cycle): depths[output port] = (fewest, most) registers on a path from a data input (any input
    but clk, rst, in_valid) to a bit of that output, (inf, -inf) when none; valid = (fewest, most)
    registers from in_valid to out_valid; cycle = a cell on a loop, or None (feed-forward)."""
    import json
    mod = json.load(open(json_path))['modules'][top]
    ff_types = ('$_DFF_P_', '$_DFF_N_', '$_FF_')
    cells, ports = mod['cells'], mod['ports']
    driver = {}  # bit -> cell name
    for name, c in cells.items():
        dirs = c.get('port_directions', {})
        for port, bits in c['connections'].items():
            if dirs.get(port) == 'output':
                for b in bits:
                    if isinstance(b, int):
                        driver[b] = name
    POS, NEG = float('inf'), float('-inf')
    source = {}  # input bit -> 'v' (in_valid) or 'd' (a data input)
    for pname, p in ports.items():
        if p['direction'] == 'input' and pname not in ('clk', 'rst'):
            for b in p['bits']:
                if isinstance(b, int):
                    source[b] = 'v' if pname == 'in_valid' else 'd'
    memo = {}  # cell -> (dmin, dmax, vmin, vmax)

    def bit_value(b):
        if isinstance(b, int) and b in driver:
            return memo[driver[b]]
        kind = source.get(b) if isinstance(b, int) else None
        return (0, 0, POS, NEG) if kind == 'd' else (POS, NEG, 0, 0) if kind == 'v' else (POS, NEG, POS, NEG)

    def cell_inputs(c):
        dirs = c.get('port_directions', {})
        for port, bits in c['connections'].items():
            if dirs.get(port) != 'output':
                yield from bits

    def children(name):
        for b in cell_inputs(cells[name]):
            if isinstance(b, int) and b in driver:
                yield driver[b]

    def finish(name):
        w = 1 if cells[name]['type'] in ff_types else 0
        v = [POS, NEG, POS, NEG]
        for b in cell_inputs(cells[name]):
            x = bit_value(b)
            v = [min(v[0], x[0]), max(v[1], x[1]), min(v[2], x[2]), max(v[3], x[3])]
        memo[name] = tuple(t + w for t in v)

    state = {}
    for start in cells:  # iterative depth-first search; a grey cell met again is on a loop
        if start in memo:
            continue
        state[start] = 1
        stack = [(start, children(start))]
        while stack:
            name, it = stack[-1]
            nxt = next(it, None)
            if nxt is None:
                stack.pop()
                finish(name)
                state[name] = 2
            elif state.get(nxt) == 1:
                return None, None, nxt
            elif state.get(nxt) != 2:
                state[nxt] = 1
                stack.append((nxt, children(nxt)))
    depths, valid = {}, (POS, NEG)
    for pname, p in ports.items():
        if p['direction'] != 'output':
            continue
        vals = [bit_value(b) for b in p['bits']]
        if pname == 'out_valid':
            valid = (min(v[2] for v in vals), max(v[3] for v in vals))
        else:
            depths[pname] = (min(v[0] for v in vals), max(v[1] for v in vals))
    return depths, valid, None
