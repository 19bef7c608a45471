#!/usr/bin/env bash
# The main job: set-up if needed, build, then the RTL regression and its report:
#   1. the recorded transactions through the C simulation against golden (csim-check);
#   2. every recorded transaction (55 tests x 20 at profile paper) and the directed ones
#      (vectors/directed/: noise corners and value classes) through the Verilated accelerator
#      (mppi regress), each test with its own start/idle mix (gaps 0, 1, 2..300, a random reset
#      length, an X seed per test): bit-exact against the C simulation, within the documented
#      tolerance of golden, the protocol checks, latency checked against the generated FSM, plus 20 generated tests
#      of constrained-random transactions (apps/testbench/random_transactions.hpp) for the
#      coverage the recorded steps miss; the Vitis-cosim-style cycle table, per-transaction CSV,
#      JUnit XML and functional coverage in $OUT.
# Extra arguments go to mppi regress (e.g. --shard 0/4, --tests track2, --trace-on-fail, --seed 7).
set -euo pipefail
cd "$(dirname "$0")/.."
ci/setup.sh
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-$BUILD_DIR/regress}
JOBS=${JOBS:-$(nproc)}
mkdir -p "$OUT"
start=$(date +%s)
"$BUILD_DIR/apps/mppi" csim-check --profile "${PROFILE:-paper}" | tee "$OUT/csim_check.txt"
"$BUILD_DIR/apps/mppi" regress --jobs "$JOBS" --random "${RANDOM_TESTS:-20}" --out "$OUT" --trace-on-fail "$@" | tee "$OUT/regress.txt"
echo "regress: wall time $(( $(date +%s) - start )) s; reports in $OUT (regress.txt, cosim.txt, transactions.csv, junit.xml, coverage.txt/json)"
