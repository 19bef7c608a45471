#!/usr/bin/env bash
# Formal.VldWithDone: the quick control property of formal/control.py (every *_ap_vld high only
# with ap_done) on the ci design, by k-induction (an unbounded proof, seconds), and the same check
# on a mutant that raises j_min_ap_vld every cycle, which it must refute: a check that could not
# fail would pass both.
#   quick_property.sh MPPI RTL_CI_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
[ $# -eq 4 ] || { echo "usage: $0 MPPI RTL_CI_DIR SOURCE_DIR WORK_DIR" >&2; exit 2; }
mppi=$1 rtl=$2 src=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
check() {  # check RTL NAME: control.py's verdict line for vld_with_done, induction only
  nice -n 10 python3 "$src/formal/control.py" --rtl "$1" --out "$work/$2" --props vld_with_done --induction 2 \
    --no-bmc --timeout 120 >"$work/$2.txt" 2>&1 || true
  cut -f2 "$work/$2/results.tsv" | sed -n 2p
}
original=$(check "$rtl" original)
[ "$original" = proven ] || { echo "FAIL: vld_with_done on the ci design: '$original' (want proven; $work/original.txt)"; exit 1; }
"$mppi" mutate --rtl "$rtl" --out "$work/mutants" --no-lint --select "mppi_accel.v:valid:j_min_ap_vld=1'b1" >/dev/null
mutant=$(check "$work/mutants/m000" mutant)
[ "$mutant" = FAILED ] || { echo "FAIL: vld_with_done on j_min_ap_vld=1'b1: '$mutant' (want FAILED; $work/mutant.txt)"; exit 1; }
echo "vld_with_done: proven on the ci design, refuted on the mutant j_min_ap_vld=1'b1"
