#!/usr/bin/env bash
# Open static timing of one generated module: Yosys synth_xilinx for the 7-series (the family
# whose cell delays Yosys ships, +/xilinx/cells_sim.v), then Yosys `sta` on the netlist.
# The numbers are cell delays only (no placement, no routing): an open estimate, not sign-off.
# Usage: ci/synth/sta.sh OUT TOP FILE...
#   env WRAP=1      register every input of TOP first (mkwrap.py), so that input paths start at
#                   a flip-flop's clock-to-Q as they do inside the accelerator
#   env PERIOD_PS   the clock period the endpoints are checked against (default 5000)
#   env LIBS        files of modules kept as black boxes (read -lib): paths into and out of
#                   them are cut at their ports, so only TOP's own logic is timed
#   env HIER=1      synthesize each module once with the hierarchy kept (as ci/synth.sh --parts
#                   counts area), then flatten the mapped netlist: `sta` then times every path of
#                   the whole design, across module ports too, without a flattened synthesis
#                   (29 minutes and 10 GB at paper P = 4; this way about 5 minutes and 1 GB)
#   env MEMLIMIT_KB virtual memory limit of Yosys (default 8000000; a runaway synthesis fails
#                   instead of swapping)
# Writes OUT/summary.txt (sta_report.py) and OUT/row.tsv: top, worst arrival ps, start, end,
# LUT levels, MUXF levels, CARRY4 cells, DSPs on the worst path, synthesis seconds.
set -euo pipefail
out=$1 top=$2; shift 2
here=$(dirname "$(readlink -f "$0")")
mkdir -p "$out"
read_files=""
for f in ${LIBS:-}; do read_files+="read_verilog -sv -lib $f; "; done
for f in "$@"; do read_files+="read_verilog -sv $f; "; done
synth_top=$top
if [ "${WRAP:-0}" = 1 ]; then
  python3 "$here/mkwrap.py" "$1" "$top" > "$out/wrap.v"
  read_files+="read_verilog -sv $out/wrap.v; "
  synth_top=sta_wrap
fi
# Synthesis, then timing on the written netlist with the cell library's timing arcs (read
# after synthesis: synth_xilinx's own cell models carry no specify blocks).
if [ "${HIER:-0}" = 1 ]; then
  synth="$read_files synth_xilinx -family xc7 -noiopad -noclkbuf -top $synth_top; flatten; write_json $out/synth.json"
else
  synth="$read_files synth_xilinx -family xc7 -flatten -noiopad -noclkbuf -top $synth_top; write_json $out/synth.json"
fi
timing="read_verilog -lib -specify +/xilinx/cells_sim.v; read_json $out/cut.json; sta; proc; write_json $out/sta.json"
ulimit -v "${MEMLIMIT_KB:-8000000}"
start=$(date +%s)
if ! yosys -q -l "$out/synth.log" -p "$synth" >/dev/null 2>&1; then
  echo "sta.sh: $top: synthesis failed (see $out/synth.log)" >&2; exit 1
fi
secs=$(( $(date +%s) - start ))
python3 "$here/cut_dangling.py" "$out/synth.json" "$out/cut.json" "$synth_top" 2> "$out/cut.txt"
if ! yosys -q -l "$out/sta.log" -p "$timing" >/dev/null 2>&1; then
  echo "sta.sh: $top: sta failed (see $out/sta.log)" >&2; exit 1
fi
python3 "$here/sta_report.py" "$out/sta.log" "$out/sta.json" "${PERIOD_PS:-5000}" "$top" "$secs" \
  "$out/row.tsv" > "$out/summary.txt"
rm -f "$out/synth.json" "$out/cut.json"  # large; sta.json keeps the netlist with arrivals
