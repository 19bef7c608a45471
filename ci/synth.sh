#!/usr/bin/env bash
# Hardware figures of the generated design from open tools:
#   area    Yosys synth_xilinx -family xcup (UltraScale+ cells) of each datapath module and of the
#           whole accelerator, against the ZCU102's xczu9eg (274,080 LUT, 548,160 FF,
#           2,520 DSP48E2, 912 BRAM36); LUT counts include SRLs and LUTRAM (a LUTRAM cell as
#           the LUTs it occupies, ci/synth/cells.py);
#   timing  (--timing) Yosys `sta` after synth_xilinx -family xc7 (ci/synth/sta.sh): the worst
#           register-to-register path with the setup of its end register, its start and end
#           registers by generated name, its logic levels, and f_max = 1 / that path. Yosys ships
#           7-series cell delays only (+/xilinx/cells_sim.v) and `sta` knows no placement or
#           routing: an open estimate of the logic delay, not Vivado sign-off.
# Usage: ci/synth.sh [--lanes P] [--profile NAME] [--period NS] [--timing] [--modules LIST]
#                    [--no-top] [--check] [--parts]
#   --modules seed,weight   only these modules (default: all, ALL_MODULES below)
#   --no-top                skip the whole accelerator (its flattened synthesis is the slow part)
#   --check                 exit 1 when a timed module's worst path exceeds the period
#   --parts                 instead of the flattened whole design, the top level's own logic with
#                           the datapath modules as black boxes (mppi_accel.own.stat; with
#                           --timing its paths, cut at the modules' ports), and the
#                           whole design as that plus each module's map times its instances in
#                           mppi_accel.v (hierarchical synthesis: no optimisation across modules);
#                           the parts ci/energy.sh adds up per instance. With --timing the whole
#                           design is timed too: synthesized with its hierarchy, the netlist
#                           then flattened, so paths across module ports count (sta.sh HIER=1)
# A module whose generated Verilog is byte for byte the one last synthesized into $OUT (its hash
# is kept beside its map) is not synthesized again: its row says "reused".
# Tables in $OUT/synth.md (OUT default build/synth).
set -euo pipefail
cd "$(dirname "$0")/.."
ALL_MODULES="seed noise rollout weight tail tail_word"  # every generated datapath module
LANES=4 PROFILE=paper PERIOD=5 TIMING=0 TOP=1 CHECK=0 PARTS=0 MODULES=$ALL_MODULES
usage() { echo "synth.sh: $1 (usage: ci/synth.sh [--lanes P] [--profile NAME] [--period NS] [--timing] [--modules LIST] [--no-top] [--check] [--parts])" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --lanes) [ $# -ge 2 ] || usage "--lanes needs a value"; LANES=$2; shift 2 ;;
    --profile) [ $# -ge 2 ] || usage "--profile needs a value"; PROFILE=$2; shift 2 ;;
    --period) [ $# -ge 2 ] || usage "--period needs a value"; PERIOD=$2; shift 2 ;;
    --modules) [ $# -ge 2 ] || usage "--modules needs a value"; MODULES=${2//,/ }; shift 2 ;;
    --timing) TIMING=1; shift ;;
    --no-top) TOP=0; shift ;;
    --check) CHECK=1; shift ;;
    --parts) PARTS=1; shift ;;
    *) usage "unknown option $1" ;;
  esac
done
[ "$PARTS" = 1 ] && MODULES=$ALL_MODULES  # the whole design needs them all
for m in $MODULES; do
  case " $ALL_MODULES " in *" $m "*) ;; *) usage "--modules: unknown module '$m' ($ALL_MODULES)" ;; esac
done
[ -n "${MPPI:-}" ] || { ci/setup.sh >/dev/null; MPPI=${BUILD_DIR:-build}/apps/mppi; }
OUT=${OUT:-${BUILD_DIR:-build}/synth}
mkdir -p "$OUT"
run_start=$(date +%s)
"$MPPI" rtl-gen --profile "$PROFILE" --lanes "$LANES" --period "$PERIOD" --out "$OUT/rtl" > "$OUT/rtl_gen.txt"
period_ps=$(awk -v p="$PERIOD" 'BEGIN { printf "%d", p * 1000 + 0.5 }')

last_stat() {  # the last statistics block of a Yosys log (logs of the whole design reach ~100 MB)
  sed -n "$(grep -n 'Printing statistics' "$1" | tail -1 | cut -d: -f1),\$p" "$1"
}
cells() {  # cells STAT: "LUT FF DSP BRAM36 BRAM18" of a map (ci/synth/cells.py: LUTRAM by its LUTs)
  python3 ci/synth/cells.py "$1"
}
area() {  # area NAME TOP FILES...: "LUT FF DSP BRAM36 BRAM18 seconds" (seconds "reused": an unchanged module)
  local name=$1 top=$2; shift 2
  local reads="" f start hash
  hash=$(cat "$@" | sha256sum | cut -d' ' -f1)
  if [ -s "$OUT/$name.stat" ] && [ "$(cat "$OUT/$name.hash" 2>/dev/null)" = "$hash" ]; then
    echo "$(cells "$OUT/$name.stat") reused"
    return
  fi
  rm -f "$OUT/$name.hash"
  for f in "$@"; do reads+="read_verilog -sv $f; "; done
  start=$(date +%s)
  (ulimit -v "${MEMLIMIT_KB:-16000000}"; yosys -q -l "$OUT/$name.log" -p "$reads synth_xilinx -family xcup -flatten -top $top; stat" >/dev/null) ||
    { echo "synth.sh: $name: synthesis failed (see $OUT/$name.log)" >&2; exit 1; }
  last_stat "$OUT/$name.log" > "$OUT/$name.stat"
  echo "$hash" > "$OUT/$name.hash"
  echo "$(cells "$OUT/$name.stat") $(( $(date +%s) - start ))"
}
shares() {  # shares LUT FF DSP BRAM36 BRAM18: one line, the xczu9eg's capacity
  awk -v l="$1" -v f="$2" -v d="$3" -v b="$4" -v h="$5" 'BEGIN {
    printf "LUT %.1f%%, FF %.1f%%, DSP %.1f%%, BRAM %.1f%% (BRAM36 + BRAM18 / 2 of 912)\n",
           100 * l / 274080, 100 * f / 548160, 100 * d / 2520, 100 * (b + h / 2) / 912 }'
}
timing() {  # timing NAME TOP FILES...: the row of ci/synth/sta.sh (tab-separated); the top level unwrapped
  local name=$1; shift
  WRAP=$([ "$1" = mppi_accel ] && echo 0 || echo 1) PERIOD_PS=$period_ps LIBS="${STA_LIBS:-}" HIER="${STA_HIER:-0}" \
    MEMLIMIT_KB="${STA_MEMLIMIT_KB:-8000000}" ci/synth/sta.sh "$OUT/sta_$name" "$@" >&2
  cat "$OUT/sta_$name/row.tsv"
}
model_ns() {  # the generator's predicted register-to-register arrival of a datapath (schedule.json)
  python3 -c "import json, sys; d = json.load(open(sys.argv[1]))['datapaths']; print(d[sys.argv[2]]['predicted_arrival_ns'] if sys.argv[2] in d else 0)" \
    "$OUT/rtl/schedule.json" "$1"
}
row() {  # row NAME AREA... [TIMING...]: one table line
  local name=$1 lut=$2 ff=$3 dsp=$4 b36=$5 b18=$6 secs=$7
  if [ "$TIMING" = 1 ] && [ -n "${8:-}" ]; then
    IFS=$'\t' read -r _ ps start end luts muxf carry dsps tsecs <<< "$8"
    awk -v n="$name" -v l="$lut" -v f="$ff" -v d="$dsp" -v b="$b36" -v h="$b18" -v ps="$ps" -v s="$start" -v e="$end" \
        -v lv="$luts LUT + $muxf MUXF + $carry CARRY4 + $dsps DSP" -v model="$(model_ns "$name")" 'BEGIN {
      m = model > 0 ? sprintf("%.3f (%+.0f%%)", model, 100 * (model - ps / 1000) / (ps / 1000)) : "-"
      printf "| %-10s | %7d | %7d | %4d | %3d+%-3d | %6.3f | %6.1f | %-14s | %-32s | %s -> %s |\n", n, l, f, d, b, h, ps / 1000, 1e6 / ps, m, lv, s, e }'
  else
    printf "| %-10s | %7d | %7d | %4d | %3d+%-3d | %7s |\n" "$name" "$lut" "$ff" "$dsp" "$b36" "$b18" "$secs"
  fi
}
header() {
  if [ "$TIMING" = 1 ]; then
    echo "| module     |     LUT |      FF |  DSP | BRAM36+18 | STA path ns | f_max MHz | model ns (vs STA) | worst path: cells | start -> end register |"
    echo "|------------|---------|---------|------|-----------|-------------|-----------|-------------------|-------------------|-----------------------|"
  else
    echo "| module     |     LUT |      FF |  DSP | BRAM36+18 | seconds |"
    echo "|------------|---------|---------|------|-----------|---------|"
  fi
}

{
  echo "Profile $PROFILE, P = $LANES, scheduled for $PERIOD ns (area: Yosys synth_xilinx xcup;" \
       "timing: Yosys sta on xc7 cell delays, no routing, an estimate)"
  echo
  header
} > "$OUT/synth.md"
over=""
for m in $MODULES; do
  a=$(area "$m" "$m" "$OUT/rtl/$m.v")
  t=""; [ "$TIMING" = 1 ] && t=$(timing "$m" "$m" "$OUT/rtl/$m.v")
  row "$m" $a "$t" >> "$OUT/synth.md"
  if [ -n "$t" ] && [ "$(cut -f2 <<< "$t")" -gt "$period_ps" ]; then over+=" $m"; fi
  echo "synth: $m done" >&2
done
if [ "$PARTS" = 1 ]; then
  # The top level alone: the modules read as black boxes (-lib), the hierarchy kept.
  libs=""
  for m in $ALL_MODULES; do libs+=" $OUT/rtl/$m.v"; done
  start=$(date +%s)
  (ulimit -v "${MEMLIMIT_KB:-16000000}"; yosys -q -l "$OUT/mppi_accel.own.log" -p "read_verilog -sv -lib $libs; read_verilog -sv $OUT/rtl/mppi_accel.v; synth_xilinx -family xcup -top mppi_accel; stat" >/dev/null) ||
    { echo "synth.sh: mppi_accel (top level only): synthesis failed (see $OUT/mppi_accel.own.log)" >&2; exit 1; }
  last_stat "$OUT/mppi_accel.own.log" > "$OUT/mppi_accel.own.stat"
  read -r total <<< "$(cells "$OUT/mppi_accel.own.stat")"
  # Its timing: the paths inside the top level (module ports cut; the modules have their rows).
  t=""; [ "$TIMING" = 1 ] && t=$(STA_LIBS=$libs timing mppi_accel mppi_accel "$OUT/rtl/mppi_accel.v")
  row "top only" $total "$(( $(date +%s) - start ))" "$t" >> "$OUT/synth.md"
  if [ -n "$t" ] && [ "$(cut -f2 <<< "$t")" -gt "$period_ps" ]; then over+=" mppi_accel"; fi
  # The whole design: the top level's own cells plus each module's times its instances.
  instances=""
  for m in $ALL_MODULES; do
    [ -s "$OUT/$m.stat" ] || { echo "synth.sh: --parts needs every module's map; $m was not synthesized" >&2; exit 1; }
    n=$(grep -cE "^\s+$m [A-Za-z_][A-Za-z0-9_]* \(" "$OUT/rtl/mppi_accel.v" || true)
    instances+=" $m x $n,"
    read -r -a add <<< "$(cells "$OUT/$m.stat")"
    read -r -a sum <<< "$total"
    total="$(( sum[0] + n * add[0] )) $(( sum[1] + n * add[1] )) $(( sum[2] + n * add[2] )) $(( sum[3] + n * add[3] )) $(( sum[4] + n * add[4] ))"
  done
  # The whole design's timing: each module synthesized once, the mapped netlist flattened, so
  # every path is timed, across module ports too (ci/synth/sta.sh HIER=1).
  t=""
  if [ "$TIMING" = 1 ]; then
    files=$(ls "$OUT"/rtl/*.v | tr '\n' ' ')
    # shellcheck disable=SC2086
    t=$(STA_HIER=1 STA_MEMLIMIT_KB=16000000 timing whole mppi_accel $files)
    if [ "$(cut -f2 <<< "$t")" -gt "$period_ps" ]; then over+=" whole"; fi
  fi
  row "whole" $total "$(( $(date +%s) - run_start ))" "$t" >> "$OUT/synth.md"
  { echo; echo "mppi_accel on the xczu9eg (hierarchical: top level +${instances%,}; seconds: the whole run): $(shares $total)"; } >> "$OUT/synth.md"
  TOP=0
fi
if [ "$TOP" = 1 ]; then
  files=$(ls "$OUT"/rtl/*.v | tr '\n' ' ')
  a=$(area mppi_accel mppi_accel $files)
  t=""; [ "$TIMING" = 1 ] && t=$(timing mppi_accel mppi_accel $files)
  row mppi_accel $a "$t" >> "$OUT/synth.md"
  if [ -n "$t" ] && [ "$(cut -f2 <<< "$t")" -gt "$period_ps" ]; then over+=" mppi_accel"; fi
  read -r lut ff dsp b36 b18 _ <<< "$a"
  { echo; echo "mppi_accel on the xczu9eg: $(shares "$lut" "$ff" "$dsp" "$b36" "$b18")"; } >> "$OUT/synth.md"
fi
cat "$OUT/synth.md"
if [ "$CHECK" = 1 ] && [ -n "$over" ]; then
  echo "synth.sh: worst path over the ${PERIOD} ns period in:$over" >&2
  exit 1
fi
