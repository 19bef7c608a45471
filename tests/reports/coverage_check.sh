#!/usr/bin/env bash
# Coverage (issue 11 item 3) on the ci design: RTL code coverage per shard (mppi regress
# --coverage), merged by ci/coverage.sh into lcov info, a genhtml report and per-module line /
# branch / toggle percentages; functional coverage of two shards merged by mppi coverage-merge,
# with --fail-under.  Usage: coverage_check.sh MPPI SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
mppi=$1 src=$2 build=$3 work=$4
vectors=$src/vectors/transactions_ci
rm -rf "$work"; mkdir -p "$work"
fail() { echo "coverage_check: FAIL: $*" >&2; exit 1; }
for s in 0 1; do
  "$mppi" regress --vectors "$vectors" --shard "$s/2" --transactions 4 --coverage --out "$work/shard$s" -q >/dev/null
  [ -s "$work/shard$s/coverage_rtl.dat" ] || fail "shard $s wrote no coverage_rtl.dat"
done
OUT="$work/rtl" BUILD_DIR="$build" "$src/ci/coverage.sh" "$work/shard0/coverage_rtl.dat" "$work/shard1/coverage_rtl.dat" \
  > "$work/coverage.txt"
cat "$work/coverage.txt"
[ -s "$work/rtl/coverage.info" ] && [ -s "$work/rtl/html/index.html" ] || fail "no lcov info or HTML report"
for m in mppi_accel noise rollout weight seed tail tail_word; do
  grep -q "^| $m | [0-9.]*% " "$work/rtl/coverage.md" || fail "no line coverage for module $m"
done
grep -q "^| \*\*all\*\* | [0-9.]*% ([0-9]*/[0-9]*) | [0-9.]*% .* | [0-9.]*% " "$work/rtl/coverage.md" ||
  fail "no line / branch / toggle totals"
# Functional coverage: the two shards add up to the whole.
"$mppi" coverage-merge "$work/shard0/coverage.json" "$work/shard1/coverage.json" --out "$work/merged" > "$work/merge.txt"
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
a, b, m = (json.load(open(f"{w}/{p}/coverage.json")) for p in ("shard0", "shard1", "merged"))
assert m["samples"] == a["samples"] + b["samples"] == 20, (a["samples"], b["samples"], m["samples"])
for i, p in enumerate(m["coverpoints"]):
    for j, bin_ in enumerate(p["bins"]):
        assert bin_["hits"] == a["coverpoints"][i]["bins"][j]["hits"] + b["coverpoints"][i]["bins"][j]["hits"]
        assert bin_["hi"] is None or bin_["hi"] < 10**12, bin_   # unbounded bins are null, not 2^63-1
print("coverage_check: merged functional coverage: %d samples, %.1f%%" % (m["samples"], m["coverage"]))
PY
grep -q '+inf)' "$work/merged/coverage.txt" || fail "unbounded bins not shown as +inf"
! grep -q 9223372036854775807 "$work/merged/coverage.txt" "$work/merged/coverage.json" || fail "2^63-1 printed as a bound"
set +e
"$mppi" coverage-merge "$work/shard0/coverage.json" "$work/shard1/coverage.json" --fail-under 100 >/dev/null 2>"$work/err.txt"
rc=$?
set -e
[ "$rc" -eq 1 ] && grep -q "below --fail-under" "$work/err.txt" || fail "--fail-under 100 exited $rc: $(cat "$work/err.txt")"
"$mppi" coverage-merge "$work/shard0/coverage.json" "$work/shard1/coverage.json" --fail-under 1 >/dev/null ||
  fail "--fail-under 1 failed"
echo "coverage_check: PASS"
