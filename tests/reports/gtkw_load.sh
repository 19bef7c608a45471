#!/usr/bin/env bash
# Loads a trace with its .gtkw view in GTKWave itself (under a virtual X display: xvfb-run) and
# prints what GTKWave shows: the number of displayed signals and the first few names. Exit 1
# when GTKWave shows none.  Usage: gtkw_load.sh TRACE.vcd|.fst VIEW.gtkw
set -euo pipefail
trace=$1 view=$2
command -v xvfb-run >/dev/null || { echo "gtkw_load: xvfb-run missing (apt-get install xvfb xauth)" >&2; exit 1; }
tcl=$(mktemp --suffix=.tcl)
trap 'rm -f "$tcl"' EXIT
cat > "$tcl" <<'TCL'
set shown [gtkwave::getDisplayedSignals]
puts "gtkw_load: gtkwave shows [llength $shown] signals, from [gtkwave::getMinTime] to [gtkwave::getMaxTime]"
puts "gtkw_load: [join [lrange $shown 0 7] {, }] ..."
gtkwave::/File/Quit
TCL
out=$(timeout 120 xvfb-run -a gtkwave -S "$tcl" "$trace" "$view" 2>/dev/null | grep '^gtkw_load:' || true)
echo "$out"
echo "$out" | grep -q 'shows [1-9][0-9]* signals'
