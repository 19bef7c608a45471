#!/usr/bin/env bash
# Energy per control step of the generated accelerator: an ESTIMATE (no board, no Vivado; the
# model, its coefficients and their sources: ci/ENERGY.md). The switching activity of one
# simulated transaction (mppi regress --saif), the resource counts of the ci design's Yosys map
# (ci/synth.sh --parts: per module, and the top level's own logic; never the paper design), and
# per-resource energy coefficients in low/nominal/high sets, beside the paper's 14.90 mJ.
# Usage: ci/energy.sh [--design paper|ci] [--test NAME] [--resynth]
#   writes $OUT/<design>.saif, <design>.md, <design>.json (OUT=build/energy)
set -euo pipefail
cd "$(dirname "$0")/.."
DESIGN=paper
TEST=1
RESYNTH=0
while [ $# -gt 0 ]; do
  case "$1" in
    --design) DESIGN=$2; shift 2 ;;
    --test) TEST=$2; shift 2 ;;
    --resynth) RESYNTH=1; shift ;;
    *) echo "energy.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
case "$DESIGN" in
  paper) VECTORS=vectors/transactions ;;
  ci) VECTORS=vectors/transactions_ci ;;
  *) echo "energy.sh: --design paper or ci" >&2; exit 2 ;;
esac
BUILD_DIR=${BUILD_DIR:-build}
SYNTH=${SYNTH:-$BUILD_DIR/synth_ci}
OUT=${OUT:-$BUILD_DIR/energy}
mppi=$BUILD_DIR/apps/mppi
[ -x "$mppi" ] || ci/setup.sh >/dev/null
mkdir -p "$OUT"

# 1. The map: the ci design's modules and top level, one small Yosys run at a time.
if [ "$RESYNTH" = 1 ] || [ ! -s "$SYNTH/mppi_accel.own.stat" ]; then
  echo "energy: Yosys map of the ci design's parts into $SYNTH (ci/synth.sh --parts)" >&2
  (ulimit -v 8000000; OUT=$SYNTH nice -n 10 ci/synth.sh --profile ci --lanes 2 --parts >/dev/null)
fi

# 2. The switching activity of the first transaction (ap_start to ap_done), reproducibly: no
#    start/idle mix, no X randomisation.
start=$(date +%s)
"$mppi" regress --design "$DESIGN" --vectors "$VECTORS" --tests "$TEST" --transactions 1 --no-mix -q \
  --out "$OUT/regress_$DESIGN" --saif "$OUT/$DESIGN.saif" | grep "switching activity" >&2
echo "energy: SAIF in $(( $(date +%s) - start )) s" >&2

# 3. The estimate.
python3 ci/energy.py --saif "$OUT/$DESIGN.saif" --synth "$SYNTH" --rtl "$BUILD_DIR/rtl/accel_$DESIGN" \
  --json "$OUT/$DESIGN.json" --markdown "$OUT/$DESIGN.md"
