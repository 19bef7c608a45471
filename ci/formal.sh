#!/usr/bin/env bash
# The formal checks (formal/README.md), nightly: the control properties of the ci design to depth
# kCycles + 2 (formal/control.py: items 5 of issue 13) and the proofs of every mutant that
# mutation/equivalent.tsv calls equivalent (formal/equiv.py, on the paper design that
# ci/mutation.sh mutates). Writes $OUT/control/table.md, $OUT/equiv/table.md (the proof column)
# and $OUT/summary.md. Exit 0 when every property holds to its depth and no listed mutant is
# refuted or stale; 1 otherwise; 2 on a usage error.
#
#   ci/formal.sh [--only control|equiv] [--timeout S]
#
# FORMAL_CONTROL_RTL (build/rtl/accel_ci), FORMAL_EQUIV_RTL (build/rtl/accel_paper), OUT
# (build/formal). One solver process at a time; each has its own time limit (--timeout S for
# both parts; by default 2700 s per control run, 600 s per equivalence run: worst case about
# 1.5 h + 2.5 h).
set -euo pipefail
cd "$(dirname "$0")/.."
only=all timeout=''  # default: 2700 s per control run (the depth needs it), 600 s per equivalence run
while [ $# -gt 0 ]; do
  case $1 in
    --only) [ $# -ge 2 ] && [[ $2 =~ ^(control|equiv)$ ]] || { echo "formal: error: --only takes control or equiv" >&2; exit 2; }
            only=$2; shift 2 ;;
    --timeout) [ $# -ge 2 ] && [[ $2 =~ ^[1-9][0-9]*$ ]] || { echo "formal: error: --timeout takes a positive number of seconds" >&2; exit 2; }
               timeout=$2; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "formal: error: unknown argument $1 (ci/formal.sh [--only control|equiv] [--timeout S])" >&2; exit 2 ;;
  esac
done
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-$BUILD_DIR/formal}
control_rtl=${FORMAL_CONTROL_RTL:-$BUILD_DIR/rtl/accel_ci}
equiv_rtl=${FORMAL_EQUIV_RTL:-$BUILD_DIR/rtl/accel_paper}
for d in "$control_rtl" "$equiv_rtl"; do
  [ -f "$d/mppi_accel.v" ] || { echo "formal: error: $d: no mppi_accel.v (build first: ci/setup.sh)" >&2; exit 2; }
done
[ -x "$BUILD_DIR/apps/mppi" ] || { echo "formal: error: $BUILD_DIR/apps/mppi: not built (ci/setup.sh)" >&2; exit 2; }
command -v yosys >/dev/null && command -v yosys-abc >/dev/null || { echo "formal: error: yosys and yosys-abc needed (apt-get install yosys)" >&2; exit 2; }
mkdir -p "$OUT"
status=0
if [ "$only" != equiv ]; then
  nice -n 10 python3 formal/control.py --rtl "$control_rtl" --out "$OUT/control" --timeout "${timeout:-2700}" || status=1
fi
if [ "$only" != control ]; then
  nice -n 10 python3 formal/equiv.py --mppi "$BUILD_DIR/apps/mppi" --rtl "$equiv_rtl" --out "$OUT/equiv" \
    --timeout "${timeout:-600}" || status=1
fi
{
  echo "# Formal checks ($(date -u +%Y-%m-%d), $(git rev-parse --short HEAD))"
  for part in control equiv; do
    if [ "$only" != all ] && [ "$only" != "$part" ]; then continue; fi
    echo
    echo "## $part ($OUT/$part/table.md)"
    echo
    cat "$OUT/$part/table.md" 2>/dev/null || echo "no table: see the log"
  done
} >"$OUT/summary.md"
echo "formal: summary in $OUT/summary.md"
exit "$status"
