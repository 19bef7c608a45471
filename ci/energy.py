#!/usr/bin/env python3
"""Energy per control step of the generated accelerator: an ESTIMATE, not a measurement.

    ci/energy.py --saif FILE --synth DIR --rtl DIR [--json OUT] [--markdown OUT]

  --saif   switching activity of one transaction (mppi regress --saif, SAIF 2.0)
  --synth  a Yosys map: <module>.stat per datapath module and mppi_accel.own.stat for the top
           level's own logic (ci/synth.sh --parts), with the RTL they came from in DIR/rtl/
  --rtl    the RTL of the design the SAIF was simulated on (build/rtl/accel_<design>)

What it computes (the model, its coefficients and their sources: ci/ENERGY.md):

  E = sum over classes c of  N_c x a_c x cycles x e_c     dynamic, per resource class
    + N_FF x cycles x e_clock                              the clock tree, every FF every cycle
    + P_static x cycles / f                                the device's static power over the latency

  N_c      resource counts from the synthesis map (Yosys synth_xilinx -family xcup): LUT (LUT1-6,
           SRL, LUTRAM by its LUT footprint), FF (FD*), DSP (DSP48E2), BRAM (RAMB36E2, RAMB18E2 as 1/2).
           The map's modules are added up per instance of the simulated design; a module whose RTL
           differs from the one synthesized (the paper's tail and top level, when the map is the ci
           design's) is scaled by the ratio of its declared register bits (FF, LUT), memory bits
           (LUTRAM, BRAM) and multipliers (DSP): an estimate of an estimate, reported as such.
  a_c      toggle rates from the SAIF (transitions per bit per cycle, TC / cycles): FF over the RTL's
           register bits, LUT over its other nets (wires, ports, not the clock, not constants), DSP
           over the outputs of its multipliers; BRAM: enable rate, from the ap_memory ports' ce0
           (T1 / DURATION) for the interface memories (one RAMB18 each), 1 for the map's own BRAMs.
  e_c      energy per toggle (per cycle at 100% toggle for DSP, per enabled cycle for BRAM, per FF
           per cycle for the clock): low, nominal and high sets derived in ci/ENERGY.md.
  cycles   the SAIF's window in cycles: ap_clk's TC / 2 (DURATION / cycles: the period).
"""
import argparse
import json
import math
import os
import re
import sys

# ---- Coefficients (16 nm UltraScale+ xczu9eg, VCCINT 0.85 V): derivations and sources in ci/ENERGY.md.
COEFFICIENTS = {
    #                   low      nominal  high
    "lut_pj":         (0.12,    0.24,    0.46),   # per LUT output toggle, cell + routing
    "ff_pj":          (0.06,    0.17,    0.36),   # per FF output toggle, cell + its net
    "clock_pj":       (0.035,   0.049,   0.097),  # per FF per clock cycle (clock tree share)
    "dsp_pj":         (48.0,    67.0,    96.0),   # per DSP48E2 per cycle at a 100% toggle rate
    "bram_pj":        (16.0,    22.0,    64.0),   # per RAMB36 per enabled cycle
    "static_w":       (0.694,   0.772,   1.544),  # device static power, xczu9eg
}
SETS = ("low", "nominal", "high")
PAPER_MJ = 14.90   # the paper's FPGA row (ZCU102, 200 MHz): energy per control step
PAPER_MS = 2.33    # and time per control step

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "synth"))
from cells import classes_of  # noqa: E402  (the resource classes, defined once for ci/synth.sh too)


def fail(msg):
    print("energy: error: " + msg, file=sys.stderr)
    sys.exit(1)


# ---------------------------------------------------------------------------------------------
# RTL: per module, its ports, registers, multipliers, constants, memories and instances.

LITERAL = r"(?:\d+\s*'\s*[sS]?[dDhHbBoO]\s*[0-9a-fA-FxXzZ_]+|\d+)"


def width_of(rng):
    if not rng:
        return 1
    m = re.match(r"\[\s*(\d+)\s*:\s*(\d+)\s*\]", rng)
    return abs(int(m.group(1)) - int(m.group(2))) + 1 if m else 1


def entries_of(dims):
    n = 1
    for a, b in re.findall(r"\[\s*(\d+)\s*:\s*(\d+)\s*\]", dims or ""):
        n *= abs(int(a) - int(b)) + 1
    return n


def is_multiplier(expr):
    """A product of two signals (not a shift by a literal factor)."""
    for m in re.finditer(r"(?<!\*)\*(?!\*)", expr):
        left, right = expr[:m.start()].rstrip(), expr[m.end():].lstrip()
        if re.match(LITERAL + r"(?![\w'(])", right) or re.search(r"(?<![\w'])" + LITERAL + r"$", left):
            continue
        return True
    return False


class Module:
    def __init__(self, name):
        self.name = name
        self.ports = set()
        self.regs = {}        # name -> (width, entries)
        self.muls = set()
        self.consts = set()
        self.instances = {}   # instance -> module

    def reg_bits(self, memories):
        return sum(w * n for w, n in self.regs.values() if (n > 32) == memories)


def scan_rtl(directory):
    files = sorted(f for f in os.listdir(directory) if f.endswith(".v") or f.endswith(".sv"))
    if not files:
        fail(directory + ": no Verilog files")
    texts = {}
    for f in files:
        with open(os.path.join(directory, f)) as fh:
            texts[f] = re.sub(r"//[^\n]*", "", fh.read())
    modules = {}
    for text in texts.values():
        for m in re.finditer(r"\bmodule\s+(\w+)(.*?)\bendmodule\b", text, re.S):
            modules[m.group(1)] = (m.group(2), Module(m.group(1)))
    for body, mod in modules.values():
        header, _, rest = body.partition(");")
        for p in re.finditer(r"\b(input|output|inout)\s+(?:wire\s+|reg\s+)?(?:signed\s+)?(\[[^\]]*\]\s*)?(\w+)", header):
            mod.ports.add(p.group(3))
            if re.search(r"\boutput\s+reg\b", header[max(0, p.start() - 1):p.end()]):
                mod.regs[p.group(3)] = (width_of(p.group(2)), 1)
        for d in re.finditer(r"^\s*(output\s+)?reg\s+(?:signed\s+)?(\[[^\]]*\])?\s*([^;]+);", body, re.M):
            w = width_of(d.group(2))
            for item in d.group(3).split(","):
                im = re.match(r"\s*(\w+)\s*((?:\[[^\]]*\]\s*)*)", item)
                if im:
                    mod.regs[im.group(1)] = (w, entries_of(im.group(2)))
        for lp in re.finditer(r"\blocalparam\b([^;]*);", body):
            for name in re.findall(r"(\w+)\s*=", lp.group(1)):
                mod.consts.add(name)
        for a in re.finditer(r"^\s*(?:wire\s+(?:signed\s+)?(?:\[[^\]]*\]\s*)?|assign\s+)(\w+)\s*=\s*([^;]+);", body, re.M):
            name, expr = a.group(1), a.group(2).strip()
            if re.fullmatch(r"-?\s*" + LITERAL, expr):
                mod.consts.add(name)
            elif is_multiplier(expr):
                mod.muls.add(name)
    names = set(modules)
    for body, mod in modules.values():
        for i in re.finditer(r"^\s*(\w+)\s+(?:#\s*\([^;]*?\)\s*)?(\w+)\s*\(", body, re.M):
            if i.group(1) in names:
                mod.instances[i.group(2)] = i.group(1)
    return {n: m for n, (_, m) in modules.items()}, texts


# ---------------------------------------------------------------------------------------------
# SAIF: the instance tree with per-net T0/T1/TX/TC.

class SaifInstance:
    def __init__(self, name):
        self.name = name
        self.nets = {}      # name -> dict(T0, T1, TX, TC)
        self.children = []


def unescape(s):
    return re.sub(r"\\(.)", r"\1", s)


def read_saif(path):
    header = {}
    tops, stack, in_net = [], [], False
    kv = re.compile(r"\((T0|T1|TX|TZ|TC|IG|TB)\s+(\d+)\)")
    with open(path) as fh:
        for line in fh:
            s = line.strip()
            if not s:
                continue
            if s.startswith("(INSTANCE"):
                inst = SaifInstance(unescape(s.split(None, 1)[1].split()[0]))
                (stack[-1].children if stack else tops).append(inst)
                stack.append(inst)
                in_net = False
            elif s.startswith("(NET"):
                in_net = True
            elif s == ")":
                if in_net:
                    in_net = False
                elif stack:
                    stack.pop()
            elif in_net and s.startswith("("):
                m = re.match(r"\((\S+)", s)
                vals = dict((k, int(v)) for k, v in kv.findall(s))
                if m and stack:
                    stack[-1].nets[unescape(m.group(1))] = vals
            else:
                m = re.match(r"\((DESIGN|DURATION|TIMESCALE|SAIFVERSION)\s+(.*)\)$", s)
                if m:
                    header[m.group(1)] = m.group(2).strip().strip('"')
    if "DURATION" not in header or not tops:
        fail(path + ": not a SAIF file (no DURATION or no INSTANCE)")
    return header, tops


def find_instance(tops, name, depth=3):
    level = list(tops)
    for _ in range(depth):
        for inst in level:
            if inst.name == name:
                return inst
        level = [c for inst in level for c in inst.children]
    return None


def timescale_seconds(ts):
    m = re.match(r"(\d+)\s*(s|ms|us|ns|ps|fs)$", ts.strip())
    if not m:
        fail("unsupported TIMESCALE " + ts)
    return int(m.group(1)) * {"s": 1, "ms": 1e-3, "us": 1e-6, "ns": 1e-9, "ps": 1e-12, "fs": 1e-15}[m.group(2)]


# ---------------------------------------------------------------------------------------------
# Activity per class.

def activity(root, top_module, modules, clock):
    acc = {c: {"bits": 0, "tc": 0} for c in ("ff", "lut", "dsp")}
    ce = {}
    skipped = []

    def walk(inst, mod, is_root):
        for net, v in inst.nets.items():
            base = net.split("[", 1)[0]
            if base == clock or base in mod.consts:
                continue
            if not is_root and base in mod.ports:
                continue  # the parent's net, counted there
            if is_root and re.fullmatch(r"\w+_ce\d", base):
                ce[base] = v
            cls = "ff" if base in mod.regs else "dsp" if base in mod.muls else "lut"
            acc[cls]["bits"] += 1
            acc[cls]["tc"] += v.get("TC", 0)
        for child in inst.children:
            sub = mod.instances.get(child.name)
            if sub is None:
                skipped.append(child.name)  # Verilator's unnamed blocks (loop variables): no hardware
                continue
            walk(child, modules[sub], False)

    walk(root, modules[top_module], True)
    return acc, ce, skipped


# ---------------------------------------------------------------------------------------------
# Resource counts from the map.

def read_stat(path, module):
    cells, current, blocks = {}, None, {}
    with open(path) as fh:
        for line in fh:
            m = re.match(r"\s*===\s*(\S+)\s*===", line)
            if m:
                current = blocks.setdefault(m.group(1), {})
                continue
            m = re.match(r"\s+([A-Za-z_$][\w$]*)\s+(\d+)\s*$", line)
            if m and current is not None:
                current[m.group(1)] = current.get(m.group(1), 0) + int(m.group(2))
    if module in blocks:
        cells = blocks[module]
    elif len(blocks) == 1:
        cells = next(iter(blocks.values()))
    else:
        fail(path + ": no statistics of module " + module)
    return cells


def resources(synth_dir, top, modules, rtl_texts):
    synth_modules, synth_texts = scan_rtl(os.path.join(synth_dir, "rtl"))
    notes, total = [], {k: 0.0 for k in ("lut", "lutram", "ff", "dsp", "bram", "carry")}

    def module_text(texts, name):
        for t in texts.values():
            m = re.search(r"\bmodule\s+" + name + r"\b.*?\bendmodule\b", t, re.S)
            if m:
                return m.group(0)
        return None

    def add(name, count):
        stat = os.path.join(synth_dir, (name + ".own.stat") if name == top else (name + ".stat"))
        if not os.path.exists(stat):
            fail(stat + " missing (ci/synth.sh --parts writes it)")
        c = classes_of(read_stat(stat, name))
        same = module_text(rtl_texts, name) == module_text(synth_texts, name)
        if not same:
            m, s = modules[name], synth_modules.get(name)
            if s is None:
                fail(name + ": not in " + synth_dir + "/rtl")

            def ratio(a, b):
                return a / b if b else (1.0 if a == 0 else float("nan"))
            r_reg = ratio(m.reg_bits(False), s.reg_bits(False))
            r_mem = ratio(m.reg_bits(True), s.reg_bits(True))
            r_mul = ratio(len(m.muls), len(s.muls))
            # Memories the map built from FFs (FFs beyond the register bits) scale with the memory
            # bits, the rest with the register bits; the LUTs in the same proportion (their read
            # multiplexers).
            ff_mem = min(s.reg_bits(True), max(0.0, c["ff"] - s.reg_bits(False)))
            w = ff_mem / c["ff"] if c["ff"] else 0.0
            r_ff = (1 - w) * r_reg + w * (r_mem if w else 0.0)
            for k, r in (("lut", r_ff), ("ff", r_ff), ("carry", r_ff), ("lutram", r_mem), ("bram", r_mem), ("dsp", r_mul)):
                if c[k]:
                    if math.isnan(r):
                        fail(name + ": cannot scale its " + k + " count (none in the synthesized RTL)")
                    c[k] *= r
            notes.append("%s: RTL differs from the synthesized one, counts scaled: FF and LUT x%.2f (register bits "
                         "x%.2f, memory bits x%.2f, %.0f%% of the map's FFs hold memory), LUTRAM/BRAM x%.2f, DSP "
                         "x%.2f" % (name, r_ff, r_reg, r_mem, 100 * w, r_mem, r_mul))
        for k in total:
            total[k] += c[k] * count

    counts = {}

    def walk(name, mult):
        counts[name] = counts.get(name, 0) + mult
        for sub in modules[name].instances.values():
            walk(sub, mult)

    walk(top, 1)
    for name, n in counts.items():
        add(name, n)
    return total, counts, notes


# ---------------------------------------------------------------------------------------------

def estimate(saif, synth, rtl, clock="ap_clk"):
    header, tops = read_saif(saif)
    design = header.get("DESIGN", "mppi_accel")
    root = find_instance(tops, design)
    if root is None:
        fail(saif + ": no INSTANCE " + design)
    modules, texts = scan_rtl(rtl)
    if design not in modules:
        fail(rtl + ": no module " + design)
    clk = root.nets.get(clock)
    if not clk or clk.get("TC", 0) < 2:
        fail(saif + ": no toggling clock net " + clock + " in " + design)
    cycles = clk["TC"] // 2
    duration = int(header["DURATION"]) * timescale_seconds(header.get("TIMESCALE", "1 ps"))
    period = duration / cycles
    acc, ce, skipped = activity(root, design, modules, clock)
    rate = {c: (a["tc"] / (a["bits"] * cycles) if a["bits"] else 0.0) for c, a in acc.items()}
    n, instances, notes = resources(synth, design, modules, texts)
    iface_enable = sum(v.get("T1", 0) for v in ce.values()) / int(header["DURATION"])  # memory-cycles per cycle
    out = {"label": "ESTIMATE (not a measurement): energy per control step from simulated switching activity "
                    "and public per-resource coefficients",
           "saif": saif, "design": design, "rtl": rtl, "synth": synth, "cycles": cycles, "period_ns": period * 1e9, "latency_us": duration * 1e6,
           "toggle_rate": rate, "rtl_bits": {c: a["bits"] for c, a in acc.items()},
           "resources": n, "instances": instances, "notes": notes,
           "interface_memories": sorted(ce), "interface_enable_per_cycle": iface_enable, "sets": {}}
    for i, s in enumerate(SETS):
        k = {name: v[i] for name, v in COEFFICIENTS.items()}
        e = {
            "lut": (n["lut"] + n["lutram"]) * rate["lut"] * cycles * k["lut_pj"] * 1e-12,
            "ff": n["ff"] * rate["ff"] * cycles * k["ff_pj"] * 1e-12,
            "clock": n["ff"] * cycles * k["clock_pj"] * 1e-12,
            "dsp": n["dsp"] * rate["dsp"] * cycles * k["dsp_pj"] * 1e-12,
            "bram": (n["bram"] * cycles + 0.5 * iface_enable * cycles) * k["bram_pj"] * 1e-12,
        }
        dynamic = sum(e.values())
        static = k["static_w"] * duration
        out["sets"][s] = {"coefficients": k, "energy_j": e, "dynamic_j": dynamic, "static_j": static,
                          "total_j": dynamic + static, "power_w": (dynamic + static) / duration}
    return out


def markdown(r):
    lines = []
    n, rate = r["resources"], r["toggle_rate"]
    lines.append("Energy per control step: ESTIMATE for %s (top %s), one transaction of %d cycles at %.3f ns "
                 "(%.3f us), from %s" % (r["rtl"], r["design"], r["cycles"], r["period_ns"], r["latency_us"], r["saif"]))
    lines.append("")
    lines.append("| class (estimate) | count (map) | toggle rate (SAIF) | low (uJ) | nominal (uJ) | high (uJ) |")
    lines.append("|---|---|---|---|---|---|")
    rows = [("LUT (incl. LUTRAM)", n["lut"] + n["lutram"], "%.3f" % rate["lut"], "lut"),
            ("FF", n["ff"], "%.3f" % rate["ff"], "ff"),
            ("clock tree (per FF)", n["ff"], "1 cycle/cycle", "clock"),
            ("DSP48E2", n["dsp"], "%.3f" % rate["dsp"], "dsp"),
            ("BRAM36 (+ interface RAMB18)", n["bram"], "enable %.3f" % r["interface_enable_per_cycle"], "bram")]
    for label, count, tr, key in rows:
        vals = " | ".join("%.3f" % (r["sets"][s]["energy_j"][key] * 1e6) for s in SETS)
        lines.append("| %s | %.0f | %s | %s |" % (label, count, tr, vals))
    for label, key in (("dynamic", "dynamic_j"), ("static (device)", "static_j"), ("**total**", "total_j")):
        vals = " | ".join("%.3f" % (r["sets"][s][key] * 1e6) for s in SETS)
        lines.append("| %s | | | %s |" % (label, vals))
    lines.append("")
    t = {s: r["sets"][s]["total_j"] * 1e3 for s in SETS}
    p = {s: r["sets"][s]["power_w"] for s in SETS}
    lines.append("| per control step | time | energy (mJ) | average power (W) |")
    lines.append("|---|---|---|---|")
    lines.append("| paper, FPGA (ZCU102, 200 MHz), measured | %.2f ms | %.2f | %.2f |" % (PAPER_MS, PAPER_MJ, PAPER_MJ / PAPER_MS))
    lines.append("| this design, **estimate** (low..high) | %.3f us | %.4f (%.4f..%.4f) | %.2f (%.2f..%.2f) |" %
                 (r["latency_us"], t["nominal"], t["low"], t["high"], p["nominal"], p["low"], p["high"]))
    lines.append("")
    for note in r["notes"]:
        lines.append("note: " + note)
    lines.append("note: estimate only; the coefficients (ci/ENERGY.md) are derived from public figures, not calibrated "
                 "against a power tool or a board")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--saif", required=True)
    ap.add_argument("--synth", required=True, help="the map: <module>.stat, mppi_accel.own.stat and rtl/")
    ap.add_argument("--rtl", required=True, help="the RTL the SAIF was simulated on")
    ap.add_argument("--clock", default="ap_clk")
    ap.add_argument("--json")
    ap.add_argument("--markdown")
    a = ap.parse_args()
    for path, what in ((a.saif, "SAIF"), (a.synth, "map directory"), (a.rtl, "RTL directory")):
        if not os.path.exists(path):
            fail("%s: no such %s" % (path, what))
    r = estimate(a.saif, a.synth, a.rtl, a.clock)
    text = markdown(r)
    sys.stdout.write(text)
    for path, content in ((a.json, json.dumps(r, indent=1) + "\n"), (a.markdown, text)):
        if path:
            tmp = path + ".tmp.%d" % os.getpid()
            with open(tmp, "w") as fh:
                fh.write(content)
            os.replace(tmp, path)


if __name__ == "__main__":
    main()
