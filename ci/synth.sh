#!/usr/bin/env bash
# Hardware cost of the generated design: Yosys synth_xilinx -family xcup (UltraScale+ cells, no
# timing) on each datapath module, then on the whole accelerator, against the ZCU102's xczu9eg
# (274,080 LUT, 548,160 FF, 2,520 DSP48E2, 912 BRAM36). LUT counts include SRLs and LUTRAM.
# Usage: ci/synth.sh [--lanes P] [--profile NAME] [--parts]   (default P = 4, profile paper)
# --parts: instead of the flattened whole design, the top level's own logic with the datapath
# modules as black boxes (mppi_accel.own.stat): with the modules' stats, the parts of the map
# ci/energy.sh adds up per instance, each synthesis small (ci/energy.sh uses the ci design's).
set -euo pipefail
cd "$(dirname "$0")/.."
LANES=4
PROFILE=paper
PARTS=0
while [ $# -gt 0 ]; do
  case "$1" in
    --lanes) LANES=$2; shift 2 ;;
    --profile) PROFILE=$2; shift 2 ;;
    --parts) PARTS=1; shift ;;
    *) echo "synth.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
ci/setup.sh >/dev/null
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-$BUILD_DIR/synth}
mkdir -p "$OUT"
"$BUILD_DIR/apps/mppi" rtl-gen --profile "$PROFILE" --lanes "$LANES" --out "$OUT/rtl" > "$OUT/rtl_gen.txt"

last_stat() {  # the last statistics block of a Yosys log (logs of the whole design reach ~100 MB)
  sed -n "$(grep -n 'Printing statistics' "$1" | tail -1 | cut -d: -f1),\$p" "$1"
}
count() {  # count CELLTYPE-regex LOG: sum of the matching cells in Yosys' final stat
  awk -v re="$1" '/Number of cells/ {seen=1} seen && $1 ~ re {s += $2} END {print s+0}' "$2"
}
printf "| %-8s | %8s | %8s | %6s | %6s | %7s |\n" module LUT FF DSP BRAM36 seconds > "$OUT/synth.md"
printf "|----------|----------|----------|--------|--------|---------|\n" >> "$OUT/synth.md"
declare -A LUT FF DSP BRAM
for m in seed noise rollout weight tail; do
  start=$(date +%s)
  yosys -q -l "$OUT/$m.log" -p "read_verilog -sv $OUT/rtl/$m.v; synth_xilinx -family xcup -top $m; stat" >/dev/null
  secs=$(( $(date +%s) - start ))
  last_stat "$OUT/$m.log" > "$OUT/$m.stat"
  LUT[$m]=$(count '^(LUT[1-6]|SRL16E|SRLC32E)$' "$OUT/$m.stat")  # shift registers are LUTs too
  FF[$m]=$(count '^FD[A-Z]*$' "$OUT/$m.stat")
  DSP[$m]=$(count '^DSP48E2$' "$OUT/$m.stat")
  BRAM[$m]=$(count '^RAMB36E2$' "$OUT/$m.stat")
  printf "| %-8s | %8d | %8d | %6d | %6d | %7d |\n" "$m" "${LUT[$m]}" "${FF[$m]}" "${DSP[$m]}" "${BRAM[$m]}" "$secs" >> "$OUT/synth.md"
  echo "synth: $m done (${secs} s)" >&2
done
if [ "$PARTS" = 1 ]; then
  # The top level alone: the modules read as black boxes (-lib), the hierarchy kept.
  start=$(date +%s)
  libs=""
  for m in seed noise rollout weight tail; do libs="$libs $OUT/rtl/$m.v"; done
  yosys -q -l "$OUT/mppi_accel.own.log" -p "read_verilog -sv -lib $libs; read_verilog -sv $OUT/rtl/mppi_accel.v; synth_xilinx -family xcup -top mppi_accel; stat" >/dev/null
  secs=$(( $(date +%s) - start ))
  last_stat "$OUT/mppi_accel.own.log" > "$OUT/mppi_accel.own.stat"
  printf "| %-8s | %8d | %8d | %6d | %6d | %7d |\n" "top only" \
    "$(count '^(LUT[1-6]|SRL16E|SRLC32E|RAM[0-9]+[A-Z0-9]*)$' "$OUT/mppi_accel.own.stat")" \
    "$(count '^FD[A-Z]*$' "$OUT/mppi_accel.own.stat")" "$(count '^DSP48E2$' "$OUT/mppi_accel.own.stat")" \
    "$(count '^RAMB36E2$' "$OUT/mppi_accel.own.stat")" "$secs" >> "$OUT/synth.md"
  echo "synth: mppi_accel (top level only) done (${secs} s)" >&2
  cat "$OUT/synth.md"
  exit 0
fi
# The whole generated accelerator (mppi_accel and every module it instantiates), flattened.
start=$(date +%s)
yosys -q -l "$OUT/mppi_accel.log" -p "read_verilog -sv $(ls "$OUT"/rtl/*.v | tr '\n' ' '); synth_xilinx -family xcup -flatten -top mppi_accel; stat" >/dev/null
secs=$(( $(date +%s) - start ))
last_stat "$OUT/mppi_accel.log" > "$OUT/mppi_accel.stat"
lut=$(count '^(LUT[1-6]|SRL16E|SRLC32E|RAM[0-9]+[A-Z0-9]*)$' "$OUT/mppi_accel.stat")
ff=$(count '^FD[A-Z]*$' "$OUT/mppi_accel.stat")
dsp=$(count '^DSP48E2$' "$OUT/mppi_accel.stat")
bram=$(count '^RAMB36E2$' "$OUT/mppi_accel.stat")
bram18=$(count '^RAMB18E2$' "$OUT/mppi_accel.stat")
{
  echo
  echo "Whole accelerator mppi_accel, profile $PROFILE, P = $LANES (synthesis ${secs} s):"
  printf "| %-8s | %8s | %8s | %6s | %13s |\n" "" LUT FF DSP "BRAM36 (+18)"
  printf "|----------|----------|----------|--------|---------------|\n"
  printf "| %-8s | %8d | %8d | %6d | %6d (+%d) |\n" "used" "$lut" "$ff" "$dsp" "$bram" "$bram18"
  printf "| %-8s | %8d | %8d | %6d | %13d |\n" "xczu9eg" 274080 548160 2520 912
  awk -v l="$lut" -v f="$ff" -v d="$dsp" -v b="$bram" -v h="$bram18" \
    'BEGIN { printf "| %-8s | %7.1f%% | %7.1f%% | %5.1f%% | %12.1f%% |\n", "share", 100 * l / 274080, 100 * f / 548160, 100 * d / 2520, 100 * (b + h / 2) / 912 }'
} >> "$OUT/synth.md"
cat "$OUT/synth.md"
