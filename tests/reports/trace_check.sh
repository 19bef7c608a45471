#!/usr/bin/env bash
# Waveforms (issue 11 item 1), end to end on the ci design: a trace window in VCD and in FST,
# each read back with GTKWave's own readers (vcd2fst, fst2vcd), its time axis in real time at
# the design's clock (ap_done of transaction 1 rises at done_cycle x period), its .gtkw view
# naming signals that exist in the trace; and every trace error a one-line error with a
# non-zero exit.  Usage: trace_check.sh MPPI VECTORS_CI WORK_DIR
set -euo pipefail
mppi=$1 vectors=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
fail() { echo "trace_check: FAIL: $*" >&2; exit 1; }
command -v vcd2fst >/dev/null && command -v fst2vcd >/dev/null || fail "vcd2fst/fst2vcd missing (apt-get install gtkwave)"

# ap_done's rising edges of a VCD (text): the times at which its value becomes 1.
rises() {  # rises VCD NAME
  awk -v name="$2" '
    $1 == "$scope" { depth++; scope[depth] = $3 }
    $1 == "$upscope" { depth-- }
    $1 == "$var" && $5 == name && scope[depth] == "mppi_accel" { id = $4 }
    /^#/ { t = substr($0, 2) }
    id != "" && ($0 == "1" id) { print t }
  ' "$1"
}

"$mppi" regress --vectors "$vectors" --tests 1 --transactions 2 --out "$work/run" -q >/dev/null
csv="$work/run/transactions.csv"
done1=$(awk -F, 'NR == 3 { print $7 }' "$csv")   # transaction 1's done_cycle (columns: format_version first)
start1=$(awk -F, 'NR == 3 { print $5 }' "$csv")
[ -n "$done1" ] || fail "no done_cycle in $csv"
from=$((start1 - 5)) to=$((done1 + 5))
for fmt in vcd fst; do
  t="$work/t.$fmt"
  "$mppi" regress --vectors "$vectors" --tests 1 --transactions 2 --out "$work/run_$fmt" -q \
    --trace "$t" --trace-from "$from" --trace-to "$to" >/dev/null
  [ -s "$t" ] || fail "$t not written"
  [ -s "$work/t.gtkw" ] || fail "no view $work/t.gtkw beside $t"
  if [ "$fmt" = vcd ]; then
    vcd2fst "$t" "$work/rt.fst" >/dev/null 2>&1 || fail "vcd2fst cannot read $t"
    fst2vcd "$work/rt.fst" > "$work/rt.vcd" 2>/dev/null || fail "fst2vcd cannot read the converted trace"
  else
    fst2vcd "$t" > "$work/rt.vcd" 2>/dev/null || fail "fst2vcd cannot read $t"
  fi
  grep -q '\$timescale' "$work/rt.vcd" || fail "no timescale"
  timescale=$(tr -d '\n' < "$work/rt.vcd" | grep -o '\$timescale[^$]*\$end' | head -1 | tr -d ' \t' )
  case "$timescale" in *1ps*) ;; *) fail "timescale $timescale, expected 1ps" ;; esac
  # 200 MHz (the design's clock, mppi_accel_ci_info.h): 5000 ps a cycle.
  period=$(awk '/kClockMhz/ { for (i = 1; i <= NF; ++i) if ($i ~ /^[0-9.]+;?$/) { gsub(";", "", $i); print int(1e6 / $i + 0.5); exit } }' \
           "$(dirname "$mppi")/../rtl/accel_ci/mppi_accel_ci_info.h")
  [ -n "$period" ] || period=5000
  want=$((done1 * period))
  got=$(rises "$work/rt.vcd" ap_done | tail -1)  # transaction 0 ends inside the window too
  [ "$got" = "$want" ] || fail "$fmt: ap_done rises at $got, expected $want (cycle $done1 x $period ps)"
  # The view: every signal it names is in the trace.
  names=$(grep -v '^[@\[*-]' "$work/t.gtkw")
  [ "$(echo "$names" | wc -l)" -ge 20 ] || fail "view names only $(echo "$names" | wc -l) signals"
  for g in ap_ctrl_hs "FSM phase" "MPPI stages" "memory u_out" "lanes (valid)" "scalar outputs"; do
    grep -q -- "^-$g\$" "$work/t.gtkw" || fail "view has no group $g"
  done
  grep -q '^@820$' "$work/t.gtkw" || fail "phase_name not shown as ASCII"
  while read -r n; do
    base=${n##*.}; base=${base%%[*}
    grep -q " $base " "$work/rt.vcd" || fail "view names $n, not in the trace"
  done <<< "$names"
  echo "trace_check: $fmt: ap_done of transaction 1 at #$got = cycle $done1 x $period ps; view $(echo "$names" | wc -l) signals"
  rm -f "$work/rt.fst" "$work/rt.vcd"
done

# Errors: one line on stderr, non-zero exit, no trace.
expect_error() {  # expect_error STATUS PATTERN ARGS...
  local want=$1 pattern=$2; shift 2
  set +e
  "$mppi" regress --vectors "$vectors" --tests 1 --transactions 1 --out "$work/err" -q "$@" >/dev/null 2>"$work/err.txt"
  local rc=$?
  set -e
  [ "$rc" -eq "$want" ] || fail "exit $rc (want $want) for $*: $(cat "$work/err.txt")"
  [ "$(wc -l < "$work/err.txt")" -eq 1 ] || fail "not one line for $*: $(cat "$work/err.txt")"
  grep -q -- "$pattern" "$work/err.txt" || fail "'$pattern' not in: $(cat "$work/err.txt")"
  echo "trace_check: $* -> exit $rc: $(cat "$work/err.txt")"
}
expect_error 1 "cannot write" --trace "$work/no/such/dir/t.vcd"
expect_error 2 "unknown trace format" --trace "$work/t.txt"
expect_error 2 "window is empty" --trace "$work/e.vcd" --trace-from 50 --trace-to 10
expect_error 1 "past the end" --trace "$work/late.vcd" --trace-from 100000000 --trace-to 100000010
[ ! -e "$work/late.vcd" ] || fail "a window past the end left a file"
echo "trace_check: PASS"
