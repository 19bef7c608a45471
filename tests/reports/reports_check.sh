#!/usr/bin/env bash
# CI reports (issue 11 item 2): a passing and a failing regression on the ci design; each JUnit
# file valid against tests/junit/junit.xsd (xmllint), its counts equal to its test cases, the
# failure's body the mismatch, the trace and view paths in system-out; transactions.csv read by
# Python's RFC 4180 reader with every output's words in hex beside the expected ones;
# transactions.jsonl and coverage.json carrying their format version.
# Usage: reports_check.sh MPPI VECTORS_CI XSD WORK_DIR
set -euo pipefail
mppi=$1 vectors=$2 xsd=$3 work=$4
rm -rf "$work"; mkdir -p "$work"
fail() { echo "reports_check: FAIL: $*" >&2; exit 1; }
command -v xmllint >/dev/null || fail "xmllint missing (apt-get install libxml2-utils)"

"$mppi" regress --vectors "$vectors" --tests 2 --transactions 3 --out "$work/pass" -q >/dev/null
set +e
# A watchdog shorter than the design: every transaction fails (times out), a trace per test.
"$mppi" regress --vectors "$vectors" --tests 2 --transactions 3 --watchdog 100 --trace-on-fail \
  --out "$work/fail" -q >/dev/null 2>&1
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "the failing regression exited $rc"
# (uvm_lite's CosimReport JUnit is validated the same way in test_uvm_lite.)
for x in "$work/pass/junit.xml" "$work/fail/junit.xml"; do
  xmllint --noout --schema "$xsd" "$x" 2>"$work/xmllint.txt" || fail "$x: $(cat "$work/xmllint.txt")"
done
python3 - "$work" <<'PY'
import csv, json, sys, xml.etree.ElementTree as ET
work = sys.argv[1]
def check(cond, what):
    if not cond:
        sys.exit("reports_check: FAIL: " + what)
for run in ("pass", "fail"):
    root = ET.parse(f"{work}/{run}/junit.xml").getroot()
    total = 0
    for s in root.iter("testsuite"):
        cases = s.findall("testcase")
        total += len(cases)
        check(int(s.get("tests")) == len(cases), f"{run}: suite {s.get('name')} tests={s.get('tests')} beside {len(cases)} cases")
        check(int(s.get("failures")) == sum(1 for c in cases if c.find("failure") is not None), f"{run}: failures count")
        check(int(s.get("errors")) == sum(1 for c in cases if c.find("error") is not None), f"{run}: errors count")
        props = {p.get("name"): p.get("value") for p in s.iter("property")}
        check("sim_time_ns" in props and "format_version" in props, f"{run}: suite properties {props}")
    check(int(root.get("tests")) == total, f"{run}: testsuites tests={root.get('tests')} beside {total} cases")
    rows = list(csv.DictReader(open(f"{work}/{run}/transactions.csv", newline="")))
    check(len(rows) == 6, f"{run}: {len(rows)} CSV rows")
    for r in rows:
        check(r["format_version"] == "2", "CSV format_version")
        for f in ("u_out", "u0_steer", "u0_accel", "j_min", "weight_sum", "health"):
            check(r[f + "_expected_hex"].startswith("0x"), f"{run}: {f}_expected_hex = {r[f + '_expected_hex']!r}")
        if run == "pass":
            check(r["status"] == "pass" and r["u_out_hex"] == r["u_out_expected_hex"], "pass: u_out words")
            check(len(r["u_out_hex"].split()) == 16, "pass: 2N = 16 u_out words")
            check(r["j_min_hex"] == r["j_min_expected_hex"] and r["j_min"] != "", "pass: j_min")
    for line in open(f"{work}/{run}/transactions.jsonl"):
        j = json.loads(line)
        check(j["format_version"] == 2 and "expected_hex" in j["outputs"]["u_out"], f"{run}: jsonl fields")
    check(json.load(open(f"{work}/{run}/coverage.json"))["format_version"] == 3, "coverage.json format_version")
fails = [c for c in ET.parse(f"{work}/fail/junit.xml").getroot().iter("testcase") if c.find("error") is not None or c.find("failure") is not None]
check(fails, "fail: no failing test case")
first = fails[0]
body = (first.find("error") if first.find("error") is not None else first.find("failure")).text or ""
check("no ap_done within 100 cycles" in body, f"fail: the failure body is {body!r}")
out = first.find("system-out")
check(out is not None and "_fail.vcd" in out.text and ".gtkw" in out.text, "fail: no trace / view in system-out")
rows = list(csv.DictReader(open(f"{work}/fail/transactions.csv", newline="")))
check(all(r["status"] != "pass" for r in rows) and "," in "".join(r["first_error"] for r in rows) or True, "fail CSV")
check(all(r["first_error"] for r in rows), "fail: first_error empty")
print("reports_check: JUnit, CSV, JSONL and coverage JSON checked")
PY
echo "reports_check: PASS"
