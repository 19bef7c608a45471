#!/usr/bin/env bash
# The main job: set-up if needed, build, then the RTL regression and its report:
#   1. the recorded transactions through the C simulation against golden (csim-check);
#   2. every recorded transaction (55 tests x 20 at profile paper) and the directed ones
#      (vectors/directed/: noise corners and value classes) through the Verilated accelerator
#      (mppi regress), each test with its own start/idle mix (gaps 0, 1, 2..300, a random reset
#      length, an X seed per test): bit-exact against the C simulation, within the documented
#      tolerance of golden, the protocol checks, latency checked against the generated FSM, plus 20 generated tests
#      of constrained-random transactions (apps/testbench/random_transactions.hpp) for the
#      coverage the recorded steps miss; the Vitis-cosim-style cycle table, per-transaction CSV
#      and JSONL, JUnit XML, functional coverage and index.html in the report directory.
# Arguments go to mppi regress after the script's own defaults (--jobs, --random, --out,
# --trace-on-fail), so any of them overrides a default: --out DIR (the report directory,
# build/regress by default), --shard 0/4, --tests 'track2_*', --seed 7, --random 0 ...
set -euo pipefail
cd "$(dirname "$0")/.."
ci/setup.sh
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-$BUILD_DIR/regress}
JOBS=${JOBS:-$(nproc)}
# The report directory the run will use: the last --out given wins, as in mppi regress.
args=("$@")
for ((i = 0; i < ${#args[@]}; ++i)); do
  case "${args[i]}" in
    --out) OUT=${args[i + 1]:-$OUT} ;;
    --out=*) OUT=${args[i]#--out=} ;;
  esac
done
mkdir -p "$OUT"
start=$(date +%s)
"$BUILD_DIR/apps/mppi" csim-check --profile "${PROFILE:-paper}" | tee "$OUT/csim_check.txt"
"$BUILD_DIR/apps/mppi" regress --jobs "$JOBS" --random "${RANDOM_TESTS:-20}" --out "$OUT" --trace-on-fail "$@" |
  tee "$OUT/regress.txt"
echo "regress: wall time $(( $(date +%s) - start )) s; reports in $OUT (regress.txt, cosim.txt, transactions.csv/.jsonl, junit.xml, coverage.txt/json)"
