#!/usr/bin/env python3
"""The energy estimate's arithmetic (ci/energy.py) on a hand-made fixture with known answers:
toggle rates per class from a hand-written SAIF over a two-module RTL (registers, a product of two
signals, constants left out, a child's ports counted once, Verilator's unnamed blocks skipped),
resource counts from hand-written Yosys stats added up per instance (LUTRAM by its LUTs, RAMB18 as
half a RAMB36), a module scaled when its RTL differs from the synthesized one, the energy of each
class and the total for each coefficient set, and the errors.
Usage: energy_check.py ENERGY_PY FIXTURE_DIR WORK_DIR"""
import json
import math
import os
import shutil
import subprocess
import sys

energy, fixture, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)


def fail(msg):
    print("energy_check: FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def near(a, b, what, rel=1e-9):
    if not math.isclose(a, b, rel_tol=rel, abs_tol=1e-18):
        fail("%s = %r, expected %r" % (what, a, b))


def run(rtl, out, expect_rc=0, saif=None, synth=None):
    p = subprocess.run([sys.executable, energy, "--saif", saif or os.path.join(fixture, "activity.saif"),
                        "--synth", synth or os.path.join(fixture, "synth"), "--rtl", rtl, "--json", out],
                       capture_output=True, text=True)
    if p.returncode != expect_rc:
        fail("exit %d (want %d): %s%s" % (p.returncode, expect_rc, p.stdout, p.stderr))
    return p


p = run(os.path.join(fixture, "rtl"), os.path.join(work, "a.json"))
if "ESTIMATE" not in p.stdout or "14.90" not in p.stdout:
    fail("the table does not say estimate or lacks the paper's 14.90 mJ:\n" + p.stdout)
r = json.load(open(os.path.join(work, "a.json")))
if r["cycles"] != 10:
    fail("cycles %r, expected 10 (ap_clk TC 20 / 2)" % r["cycles"])
near(r["period_ns"], 10.0, "period")
# FF: q[1:0] (TC 3 + 5) and the leaf's r (6) over 3 bits; DSP: p[3:0], 4 toggles over 4 bits;
# LUT: a (2 + 4), s (2 + 4), o2 (6), mem_ce0 (4) over 6 bits; not K (a constant), not ap_clk, not the
# leaf's ports, not unnamedblk1.
near(r["toggle_rate"]["ff"], 14 / 30, "FF toggle rate")
near(r["toggle_rate"]["dsp"], 4 / 40, "DSP toggle rate")
near(r["toggle_rate"]["lut"], 22 / 60, "LUT toggle rate")
near(r["interface_enable_per_cycle"], 0.4, "interface enable (mem_ce0 high 40 of 100)")
n = r["resources"]
for k, want in (("lut", 4), ("lutram", 8), ("ff", 3), ("dsp", 1), ("bram", 1)):
    near(n[k], want, "count " + k)
coef = {"low": (0.12, 0.06, 0.035, 48, 16, 0.694), "nominal": (0.24, 0.17, 0.049, 67, 22, 0.772),
        "high": (0.46, 0.36, 0.097, 96, 64, 1.544)}
for s, (lut, ff, clk, dsp, bram, static) in coef.items():
    e = r["sets"][s]["energy_j"]
    near(e["lut"], 12 * (22 / 60) * 10 * lut * 1e-12, s + " LUT energy")
    near(e["ff"], 3 * (14 / 30) * 10 * ff * 1e-12, s + " FF energy")
    near(e["clock"], 3 * 10 * clk * 1e-12, s + " clock energy")
    near(e["dsp"], 1 * 0.1 * 10 * dsp * 1e-12, s + " DSP energy")
    near(e["bram"], (1 * 10 + 0.5 * 0.4 * 10) * bram * 1e-12, s + " BRAM energy")
    near(r["sets"][s]["static_j"], static * 100e-9, s + " static energy")
    near(r["sets"][s]["total_j"], sum(e.values()) + static * 100e-9, s + " total")
if not (r["sets"]["low"]["total_j"] < r["sets"]["nominal"]["total_j"] < r["sets"]["high"]["total_j"]):
    fail("the sets are not ordered low < nominal < high")

# A top level whose RTL differs from the synthesized one (q twice as wide): its FF and LUT counts
# scale by the register bits (4 / 2), the leaf's stay.
wide = os.path.join(work, "rtl_wide")
shutil.copytree(os.path.join(fixture, "rtl"), wide)
top = open(os.path.join(wide, "top.v")).read().replace("output reg [1:0] q", "output reg [3:0] q")
open(os.path.join(wide, "top.v"), "w").write(top)
p = run(wide, os.path.join(work, "b.json"))
b = json.load(open(os.path.join(work, "b.json")))
near(b["resources"]["ff"], 2 * 2 + 1, "scaled FF count")
near(b["resources"]["lut"], 3 * 2 + 1, "scaled LUT count")
if not any("top: RTL differs" in x for x in b["notes"]) or "note: top: RTL differs" not in p.stdout:
    fail("no note of the scaled module: %r" % b["notes"])

# Errors: one line, exit 1.
p = run(os.path.join(fixture, "rtl"), os.path.join(work, "c.json"), 1, synth=os.path.join(work, "nosuch"))
p = run(os.path.join(fixture, "rtl"), os.path.join(work, "d.json"), 1, saif=os.path.join(fixture, "rtl", "top.v"))
if len(p.stderr.strip().splitlines()) != 1 or "not a SAIF" not in p.stderr:
    fail("not a one-line error: " + p.stderr)
if os.path.exists(os.path.join(work, "d.json")):
    fail("a failed estimate left its JSON")
print("energy_check: PASS (rates FF %.3f LUT %.3f DSP %.3f; nominal %.4g J)" %
      (r["toggle_rate"]["ff"], r["toggle_rate"]["lut"], r["toggle_rate"]["dsp"], r["sets"]["nominal"]["total_j"]))
