#!/usr/bin/env bash
# A generated module meets its clock by open static timing: ci/synth/sta.sh (Yosys synth_xilinx
# xc7 + sta) on the module as generated, inputs registered as in the accelerator; fails when the
# worst register-to-register path (with the end register's setup) exceeds the period, printing
# the path's start and end registers by generated name.
# Usage: meets_period.sh SOURCE_DIR MODULE.v PERIOD_NS OUT_DIR
set -euo pipefail
src=$1 file=$2 period=$3 out=$4
top=$(basename "$file" .v)
period_ps=$(awk -v p="$period" 'BEGIN { printf "%d", p * 1000 + 0.5 }')
WRAP=1 PERIOD_PS=$period_ps "$src/ci/synth/sta.sh" "$out" "$top" "$file"
IFS=$'\t' read -r _ ps start end luts muxf carry dsps secs < "$out/row.tsv"
msg="$top: worst path $ps ps (period $period_ps ps): $start -> $end, $luts LUT + $muxf MUXF + $carry CARRY4 + $dsps DSP (synthesis $secs s)"
if [ "$ps" -gt "$period_ps" ]; then
  echo "meets_period: FAIL: $msg" >&2
  sed -n '1,40p' "$out/summary.txt" >&2
  exit 1
fi
echo "meets_period: PASS: $msg"
