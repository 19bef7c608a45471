#!/usr/bin/env bash
# Switching activity (issue 10 item 6), end to end on the ci design: `mppi regress --saif` over the
# first transaction by default (ap_start to ap_done) and over an explicit --trace-from/--trace-to
# window; the SAIF 2.0 header, DURATION = the window's cycles x the clock period, ap_clk's TC = 2 x
# the window's cycles and T0 = T1 = half the duration; every error a one-line message with a
# non-zero exit and no file left behind.  Usage: saif_check.sh MPPI VECTORS_CI WORK_DIR
set -euo pipefail
mppi=$1 vectors=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
fail() { echo "saif_check: FAIL: $*" >&2; exit 1; }

period=$(awk '/kClockMhz/ { for (i = 1; i <= NF; ++i) if ($i ~ /^[0-9.]+;?$/) { gsub(";", "", $i); print int(1e6 / $i + 0.5); exit } }' \
         "$(dirname "$mppi")/../rtl/accel_ci/mppi_accel_ci_info.h")
[ -n "$period" ] || fail "no clock in the ci design's info header"

# The T0 T1 TX TC of a net of INSTANCE mppi_accel (not TOP's copy of the port).
net() {  # net SAIF NAME -> "T0 T1 TX TC"
  awk -v name="$2" '
    $1 == "(INSTANCE" { inst[++d] = $2 }
    /^ *\)$/ { if (in_net) in_net = 0; else d-- }
    $1 == "(NET" { in_net = 1 }
    in_net && $1 == "(" name && inst[d] == "mppi_accel" {
      gsub(/[()]/, " "); print $3, $5, $7, $9; exit
    }' "$1"
}
check_saif() {  # check_saif FILE CYCLES
  local f=$1 cycles=$2
  [ -s "$f" ] || fail "$f not written"
  for want in '(SAIFILE' '(SAIFVERSION "2.0")' '(DIRECTION "backward")' '(DESIGN "mppi_accel")' '(DIVIDER / )' \
              '(TIMESCALE 1 ps)' '(VENDOR "mppi-rtl")' '(PROGRAM_NAME "mppi regress")' '(INSTANCE TOP' '(INSTANCE mppi_accel'; do
    grep -qF -- "$want" "$f" || fail "$f: no $want"
  done
  grep -q '^(DATE "' "$f" && grep -q '^(VERSION "' "$f" || fail "$f: no DATE or VERSION"
  local duration
  duration=$(awk '$1 == "(DURATION" { gsub(")", "", $2); print $2 }' "$f")
  [ "$duration" = $((cycles * period)) ] || fail "$f: DURATION $duration, expected $cycles cycles x $period ps"
  read -r t0 t1 tx tc <<< "$(net "$f" ap_clk)"
  [ "$tc" = $((2 * cycles)) ] || fail "$f: ap_clk TC $tc, expected 2 x $cycles"
  [ "$t0" = $((cycles * period / 2)) ] && [ "$t1" = $((cycles * period / 2)) ] && [ "$tx" = 0 ] ||
    fail "$f: ap_clk T0 $t0 T1 $t1 TX $tx, expected half of $duration each"
  # Vectors are bit-blasted and escaped; every bit of u_out_d0 (19 bits) is there.
  [ "$(grep -c '(u_out_d0\\\[[0-9]*\\\] ' "$f")" -ge 19 ] || fail "$f: u_out_d0 not bit-blasted"
  grep -q 'INSTANCE l0_rollout' "$f" || fail "$f: no instance l0_rollout"
  echo "saif_check: $f: DURATION $duration = $cycles x $period ps, ap_clk TC $tc, $(grep -c ' (T0 ' "$f") nets"
}

# Default window: the first transaction, ap_start to ap_done (its latency in cycles).
"$mppi" regress --vectors "$vectors" --tests 1 --transactions 2 --out "$work/run" -q --saif "$work/a.saif" > "$work/out.txt"
grep -q "switching activity (SAIF 2.0" "$work/out.txt" || fail "no SAIF line: $(cat "$work/out.txt")"
csv="$work/run/transactions.csv"
start0=$(awk -F, 'NR == 2 { print $5 }' "$csv") done0=$(awk -F, 'NR == 2 { print $7 }' "$csv")
[ -n "$start0" ] && [ -n "$done0" ] || fail "no start/done cycles in $csv"
check_saif "$work/a.saif" $((done0 - start0))
ls "$work"/*.tmp.* 2>/dev/null && fail "a temporary VCD was left behind"

# An explicit window.
"$mppi" regress --vectors "$vectors" --tests 1 --transactions 2 --out "$work/run2" -q --saif "$work/b.saif" \
  --trace-from 100 --trace-to 299 > /dev/null
check_saif "$work/b.saif" 200

# Errors: one line on stderr, non-zero exit, no SAIF.
expect_error() {  # expect_error STATUS PATTERN FILE ARGS...
  local want=$1 pattern=$2 file=$3; shift 3
  set +e
  "$mppi" regress --vectors "$vectors" --tests 1 --transactions 1 --out "$work/err" -q --saif "$file" "$@" \
    >/dev/null 2>"$work/err.txt"
  local rc=$?
  set -e
  [ "$rc" -eq "$want" ] || fail "exit $rc (want $want) for --saif $file $*: $(cat "$work/err.txt")"
  [ "$(wc -l < "$work/err.txt")" -eq 1 ] || fail "not one line for $*: $(cat "$work/err.txt")"
  grep -q -- "$pattern" "$work/err.txt" || fail "'$pattern' not in: $(cat "$work/err.txt")"
  [ ! -e "$file" ] || fail "--saif $file $*: a file was left"
  echo "saif_check: --saif $file $* -> exit $rc: $(cat "$work/err.txt")"
}
expect_error 1 "cannot write" "$work/no/such/dir/a.saif"
expect_error 2 "window is empty" "$work/e.saif" --trace-from 50 --trace-to 10
expect_error 1 "past the end" "$work/late.saif" --trace-from 100000000 --trace-to 100000010
expect_error 2 "VCD" "$work/f.saif" --trace "$work/t.fst"
ls "$work"/*.tmp.* 2>/dev/null && fail "a temporary file was left behind"
echo "saif_check: PASS"
