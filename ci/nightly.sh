#!/usr/bin/env bash
# The long tier: what does not fit in CI's 20 minutes (ci/test.sh). Set-up, build, then
#   - the full RTL regression (all 55 x 20 recorded transactions), and again under five X seeds
#     (random initial values: the cycle-by-cycle results must be identical to the unseeded run),
#   - the closed-loop experiment over all 55 tests with golden, csim and the RTL in the loop
#     side by side (cycles per step, latency at the design's clock; about 25 minutes for the rtl row),
#   - RTL code coverage of the paper design on every recorded transaction (ci/coverage.sh),
#   - open static timing of every generated module and the whole design (ci/synth.sh --parts --timing --check),
#   - the formal checks (ci/formal.sh), the mutation run (ci/mutation.sh), the sanitizer build (ci/sanitize.sh), fuzzing
#     (ci/fuzz.sh), the precision sweep and the benchmarks.
# Writes a Markdown summary with the tables and links into $OUT (default build/nightly).
# SKIP="mutation fuzz precision coverage timing formal" leaves parts out.
set -euo pipefail
cd "$(dirname "$0")/.."
ci/setup.sh
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-$BUILD_DIR/nightly}
MPPI="$BUILD_DIR/apps/mppi"
SKIP=${SKIP:-}
mkdir -p "$OUT"
start=$(date +%s)
declare -A wall
skip() { [[ " $SKIP " == *" $1 "* ]]; }
timed() {  # timed NAME command...: runs it, records its wall time, keeps going on failure
  local name=$1; shift
  local t0; t0=$(date +%s)
  if "$@"; then status[$name]=pass; else status[$name]=FAIL; fi
  wall[$name]=$(( $(date +%s) - t0 ))
}
declare -A status

timed regress "$MPPI" regress --jobs 2 --out "$OUT/regress" --trace-on-fail -q > "$OUT/regress.txt" 2>&1
for seed in 1 7 42 1234 987654321; do
  timed "x_seed_$seed" "$MPPI" regress --jobs 2 --seed "$seed" --out "$OUT/regress_seed$seed" -q > "$OUT/regress_seed$seed.txt" 2>&1
  if ! cmp -s "$OUT/regress/transactions.csv" "$OUT/regress_seed$seed/transactions.csv"; then
    status["x_seed_$seed"]="FAIL (results differ from the unseeded run)"
  fi
done
# RTL code coverage of the paper design on every recorded transaction (its coverage plugin is
# built here): per-module line / branch / toggle percentages, lcov info, genhtml HTML.
skip coverage || timed coverage env DESIGN=paper OUT="$OUT/coverage" ci/coverage.sh > "$OUT/coverage.txt" 2>&1
timed experiment "$MPPI" experiment --profile paper --controller golden,csim,rtl --min-success 0.95 \
  --out "$OUT/experiment" > "$OUT/experiment.txt" 2> "$OUT/experiment.log"
skip mutation || timed mutation env MUTATION_OUT="$OUT/mutation" ci/mutation.sh > "$OUT/mutation.txt" 2>&1
# Open static timing (Yosys sta, 7-series cells) of every module, of the top level's own logic
# and of the whole design (its hierarchical netlist flattened: paths across module ports): each
# must meet the 5 ns period it was scheduled for. With the area of each (--parts).
skip timing || timed timing env OUT="$OUT/synth" MPPI="$MPPI" ci/synth.sh --parts --timing --check > "$OUT/timing.txt" 2>&1
# The formal checks (ci/formal.sh): the control properties of the ci design to its latency + 2,
# and the proofs of the mutants mutation/equivalent.tsv calls equivalent.
skip formal || timed formal env OUT="$OUT/formal" ci/formal.sh > "$OUT/formal.txt" 2>&1
skip sanitize || timed sanitize ci/sanitize.sh > "$OUT/sanitize.txt" 2>&1
skip fuzz || timed fuzz ci/fuzz.sh > "$OUT/fuzz.txt" 2>&1
skip precision || timed precision "$MPPI" precision --profile paper --tests "${PRECISION_TESTS:-55}" --out "$OUT/precision" > "$OUT/precision.txt" 2>&1
timed bench "$MPPI" bench --json "$OUT/bench.json" > "$OUT/bench.txt" 2>&1
timed rtl_bench "$MPPI" rtl-bench --repeat 5 > "$OUT/rtl_bench.txt" 2>&1

{
  echo "# mppi-rtl nightly, $(date -u +%Y-%m-%d) ($(git rev-parse --short HEAD))"
  echo
  echo "| part | status | wall (s) |"; echo "|---|---|---|"
  for k in "${!wall[@]}"; do echo "| $k | ${status[$k]} | ${wall[$k]} |"; done | sort
  echo
  echo "## RTL regression ([summary](regress/index.html), [junit](regress/junit.xml), [csv](regress/transactions.csv), [coverage](regress/coverage.txt))"
  echo '```'; grep -v '^\[' "$OUT/regress.txt" || true; echo '```'
  echo "## Closed loop: golden, csim, rtl ([plots](experiment/))"; grep '^|' "$OUT/experiment.txt" || true; echo
  if [[ -f "$OUT/mutation/summary.md" ]]; then echo "## Mutation ([table](mutation/summary.md))"; grep -i 'kill\|surviv' "$OUT/mutation/summary.md" | head -20 || true; echo; fi
  echo "## RTL code coverage, paper design ([HTML](coverage/html/index.html))"; cat "$OUT/coverage/coverage.md" 2>/dev/null || echo skipped; echo
  echo "## Open static timing ([tables](synth/synth.md))"; cat "$OUT/synth/synth.md" 2>/dev/null || echo skipped; echo
  echo "## Formal ([tables](formal/summary.md))"; grep '^|' "$OUT/formal/summary.md" 2>/dev/null || echo skipped; echo
  echo "## Sanitizers"; echo '```'; tail -n 5 "$OUT/sanitize.txt" 2>/dev/null || echo skipped; echo '```'
  echo "## Fuzzing"; echo '```'; tail -n 8 "$OUT/fuzz.txt" 2>/dev/null || echo skipped; echo '```'
  echo "## Simulation speed"; echo '```'; tail -n 1 "$OUT/rtl_bench.txt"; echo '```'
  echo "## Precision sweep ([plot](precision/precision.svg))"; echo '```'; grep -v '^  \[' "$OUT/precision.txt" 2>/dev/null | tail -n 20 || echo skipped; echo '```'
  echo "## Golden benchmark"; echo '```'; cat "$OUT/bench.txt"; echo '```'
  echo
  echo "Wall time: $(( $(date +%s) - start )) s."
} > "$OUT/summary.md.tmp"
mv "$OUT/summary.md.tmp" "$OUT/summary.md"
echo "nightly: summary in $OUT/summary.md"
for k in "${!status[@]}"; do [[ ${status[$k]} == pass ]] || { echo "nightly: $k: ${status[$k]}"; exit 1; }; done
