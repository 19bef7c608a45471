#!/usr/bin/env bash
# Builds one AccelModel plugin (accel_model.hpp) from a directory of Verilog whose top module is
# mppi_accel: Verilator --cc --build into a work directory, then accel_plugin.cpp and the model
# linked into a shared object. Used by the CMake build (the generated designs, -DMPPI_RTL_DIR)
# and by ci/mutation.sh (mutants), so every model is built the same way.
#
#   build_accel_plugin.sh --rtl DIR --out FILE.so [--design NAME] [--work DIR] [--fst] [--coverage]
#                         [--threads N] [--trace-depth N] [--opt FLAGS] [--jobs N] [--quiet]
#
# --fst: the plugin traces FST (else VCD); --coverage: Verilator --coverage (line with branch
# points, toggle, user), counters written by AccelModel::write_coverage (mppi regress --coverage);
# --coverage-max-width N: toggle coverage only of signals up to N bits wide (default 8: control,
# FSM, addresses and counters; every bit of the pipelined datapaths' words multiplies the
# generated C++ by ten and its compile time with it).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rtl="" out="" design="" work="" fst=0 coverage=0 cov_width=8 threads=1 depth=99 opt="-O1" jobs=2 quiet=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rtl) rtl=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --design) design=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --fst) fst=1; shift ;;
    --coverage) coverage=1; shift ;;
    --coverage-max-width) cov_width=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --trace-depth) depth=$2; shift 2 ;;
    --opt) opt=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --quiet) quiet=1; shift ;;
    *) echo "build_accel_plugin.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[[ -n "$rtl" && -n "$out" ]] || { echo "build_accel_plugin.sh: --rtl DIR and --out FILE.so are required" >&2; exit 2; }
[[ -d "$rtl" ]] || { echo "build_accel_plugin.sh: $rtl: no such directory" >&2; exit 2; }
rtl=$(cd "$rtl" && pwd)
shopt -s nullglob
sources=("$rtl"/*.v "$rtl"/*.sv)
[[ ${#sources[@]} -gt 0 ]] || { echo "build_accel_plugin.sh: $rtl: no .v or .sv files" >&2; exit 2; }
design=${design:-$rtl}
work=${work:-$out.work}
mkdir -p "$work" "$(dirname "$out")"
out_abs=$(cd "$(dirname "$out")" && pwd)/$(basename "$out")

trace=--trace
[[ $fst == 1 ]] && trace=--trace-fst
vthreads=()
[[ $threads -gt 1 ]] && vthreads=(--threads "$threads")
vcoverage=()
[[ $coverage == 1 ]] && vcoverage=(--coverage --coverage-max-width "$cov_width")
log="$work/build.log"
# -Wno-fatal: lint is its own test (tests/CMakeLists.txt); a mutant or foreign Verilog that
# warns must still build. X values random per +verilator+seed+ (x_random_args). --assert: the
# design's own assertions run (the generated top's idle checks); the runtime is built with
# VL_USER_STOP so a failure reaches accel_plugin.cpp instead of aborting.
if ! verilator --cc --build -j "$jobs" --Mdir "$work/obj" --prefix Vmppi_accel --top-module mppi_accel \
      "$trace" --trace-depth "$depth" --assert --x-assign unique --x-initial unique -Wno-fatal "${vthreads[@]}" "${vcoverage[@]}" \
      -CFLAGS "-fPIC $opt" -O3 "${sources[@]}" >"$log" 2>&1; then
  echo "build_accel_plugin.sh: Verilator failed on $rtl (log: $log):" >&2
  grep -m 5 '%Error' "$log" >&2 || tail -n 5 "$log" >&2
  exit 1
fi

info=("$rtl"/mppi_accel*_info.h)
defs=(-DMPPI_TRACE_FST=$fst -DVM_COVERAGE=$coverage -DMPPI_TRACE_DEPTH=$depth -DMPPI_ACCEL_THREADS=$threads "-DMPPI_ACCEL_DESIGN=\"$design\"")
if [[ ${#info[@]} -eq 1 ]]; then
  struct=$(sed -n 's/^struct \(mppi_accel[A-Za-z0-9_]*_info\).*/\1/p' "${info[0]}" | head -n 1)
  defs+=("-DMPPI_ACCEL_INFO_HEADER=\"${info[0]}\"" "-DMPPI_ACCEL_INFO=$struct")
fi
vroot=$(verilator --getenv VERILATOR_ROOT)
# The runtime (verilated.o, the trace writer, threads): without --exe, --build makes only the
# model's archive; the generated makefile knows the rest (VM_GLOBAL_FAST/SLOW).
globals=$(sed -n '/^VM_GLOBAL_\(FAST\|SLOW\) += /,/^$/p' "$work/obj/Vmppi_accel_classes.mk" | grep -v 'VM_GLOBAL' | tr -d '\\\t ' | sed '/^$/d;s/$/.o/')
if ! make -C "$work/obj" -f Vmppi_accel.mk -j "$jobs" OPT_FAST="-fPIC $opt" OPT_SLOW="-fPIC $opt" \
      OPT_GLOBAL="-Os -DVL_USER_STOP" $globals >>"$log" 2>&1; then
  echo "build_accel_plugin.sh: building the Verilator runtime failed (log: $log)" >&2
  tail -n 5 "$log" >&2
  exit 1
fi
runtime=()
for g in $globals; do runtime+=("$work/obj/$g"); done
if ! ${CXX:-g++} -std=c++20 -shared -fPIC -O2 -w "${defs[@]}" -I"$here/.." -I"$work/obj" -isystem "$vroot/include" \
      -isystem "$vroot/include/vltstd" "$here/accel_plugin.cpp" "$work/obj/Vmppi_accel__ALL.a" "${runtime[@]}" \
      -pthread -lz -o "$out_abs.tmp" >>"$log" 2>&1; then
  echo "build_accel_plugin.sh: linking the plugin failed (log: $log)" >&2
  tail -n 5 "$log" >&2
  exit 1
fi
mv "$out_abs.tmp" "$out_abs"
[[ $quiet == 1 ]] || echo "build_accel_plugin.sh: $out_abs ($design)"
