#!/usr/bin/env bash
# RTL code coverage (Verilator --coverage: line, branch, toggle) of the accelerator, per module.
#   ci/coverage.sh                      the ci design on its recorded vectors (build/coverage)
#   DESIGN=paper ci/coverage.sh         the paper design on every recorded transaction; its
#                                       coverage plugin is built here when the build has none
#   ci/coverage.sh A.dat B.dat ...      just merge these (e.g. one coverage_rtl.dat per shard
#                                       from mppi regress --coverage --shard I/N)
# Merges the counters with verilator_coverage, writes lcov info (coverage.info), a genhtml
# report (html/index.html) and prints line / branch / toggle percentages per module
# (coverage.md). Knobs: OUT (build/coverage), BUILD_DIR (build), JOBS, FAIL_UNDER (a line
# coverage percentage of the whole design below which the script fails).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-$BUILD_DIR/coverage}
DESIGN=${DESIGN:-ci}
JOBS=${JOBS:-$(nproc)}
ci/install_packages.sh coverage lcov verilator
mkdir -p "$OUT"
mppi="$BUILD_DIR/apps/mppi"
dats=("$@")
if [ ${#dats[@]} -eq 0 ]; then
  plugins="$BUILD_DIR/verilator/plugins"
  so="$plugins/libmppi_accel_${DESIGN}_cov.so"
  if [ ! -f "$so" ]; then
    echo "coverage: building $so"
    t0=$(date +%s)
    verilator/build_accel_plugin.sh --rtl "$BUILD_DIR/rtl/accel_$DESIGN" --out "$so" --design "$DESIGN" --coverage \
      --work "$plugins/${DESIGN}_cov.work" --jobs "$JOBS" --quiet
    echo "coverage: plugin built in $(( $(date +%s) - t0 )) s"
  fi
  vectors=vectors/transactions
  [ "$DESIGN" = ci ] && vectors=vectors/transactions_ci
  t0=$(date +%s)
  "$mppi" regress --design "$DESIGN" --vectors "$vectors" --coverage --jobs "$JOBS" --out "$OUT/regress" -q \
    | tail -n 6
  echo "coverage: regression with coverage in $(( $(date +%s) - t0 )) s"
  dats=("$OUT/regress/coverage_rtl.dat")
fi
verilator_coverage --write "$OUT/merged.dat" "${dats[@]}" >/dev/null
verilator_coverage --write-info "$OUT/coverage.info" "$OUT/merged.dat" >/dev/null
genhtml --quiet --branch-coverage --output-directory "$OUT/html" --title "mppi_accel RTL coverage" \
  "$OUT/coverage.info" >"$OUT/genhtml.log" 2>&1 || { cat "$OUT/genhtml.log"; exit 1; }
# Per module and kind, from the merged counters: a point is covered when its count is > 0.
python3 - "$OUT/merged.dat" "$OUT/coverage.md" "${FAIL_UNDER:-0}" <<'PY'
import collections, sys
dat, md, fail_under = sys.argv[1], sys.argv[2], float(sys.argv[3])
points = collections.defaultdict(lambda: [0, 0])  # (module, kind) -> [covered, total]
for line in open(dat, encoding="latin-1"):
    if not line.startswith("C '"):
        continue
    key, count = line[3:].rsplit("' ", 1)
    fields = dict(kv.split("\x02", 1) for kv in key.split("\x01") if "\x02" in kv)
    page = fields.get("page", "")            # e.g. v_line/mppi_accel, v_branch/noise, v_toggle/rollout
    kind, _, module = page.partition("/")
    kind = kind[2:] if kind.startswith("v_") else kind
    if kind in ("line", "expr", "user"):
        kind = "line" if kind != "user" else "user"
    p = points[(module or "?", kind)]
    p[0] += int(count) > 0
    p[1] += 1
kinds = ["line", "branch", "toggle"]
modules = sorted({m for m, _ in points})
def pct(c):
    return "-" if c[1] == 0 else "%.1f%% (%d/%d)" % (100.0 * c[0] / c[1], c[0], c[1])
rows = ["| module | " + " | ".join(kinds) + " |", "|---|" + "---|" * len(kinds)]
total = {k: [0, 0] for k in kinds}
for m in modules:
    rows.append("| %s | %s |" % (m, " | ".join(pct(points.get((m, k), [0, 0])) for k in kinds)))
    for k in kinds:
        c = points.get((m, k), [0, 0])
        total[k][0] += c[0]
        total[k][1] += c[1]
rows.append("| **all** | %s |" % " | ".join(pct(total[k]) for k in kinds))
text = "\n".join(rows) + "\n"
open(md, "w").write(text)
print(text, end="")
line = 100.0 * total["line"][0] / total["line"][1] if total["line"][1] else 0.0
if line < fail_under:
    sys.exit("coverage: line coverage %.1f%% is below FAIL_UNDER=%.1f%%" % (line, fail_under))
PY
echo "coverage: $OUT/coverage.md, lcov $OUT/coverage.info, HTML $OUT/html/index.html"
