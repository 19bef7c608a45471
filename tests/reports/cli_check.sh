#!/usr/bin/env bash
# The command line (issue 11 item 4): usage errors exit 2 with one line and a suggestion; a
# failed lap and an experiment below --min-success exit 1; regress --list, glob selection,
# --rerun-failed, -x, a file as --vectors; record writes into the build tree; ci/regress.sh
# lets the user's --out win.  Usage: cli_check.sh MPPI SOURCE_DIR WORK_DIR
set -euo pipefail
mppi=$1 src=$2 work=$3
vectors=$src/vectors/transactions_ci
rm -rf "$work"; mkdir -p "$work"
fail() { echo "cli_check: FAIL: $*" >&2; exit 1; }
run() {  # run WANT_STATUS PATTERN ARGS...: exit status, and PATTERN in stdout+stderr
  local want=$1 pattern=$2; shift 2
  set +e
  "$mppi" "$@" >"$work/out.txt" 2>"$work/err.txt"
  local rc=$?
  set -e
  [ "$rc" -eq "$want" ] || fail "mppi $* exited $rc, want $want: $(tail -n 3 "$work/err.txt")"
  cat "$work/out.txt" "$work/err.txt" | grep -q -- "$pattern" || fail "mppi $*: '$pattern' not in: $(cat "$work/err.txt")"
  if [ "$want" -eq 2 ]; then
    [ "$(wc -l < "$work/err.txt")" -eq 1 ] || fail "mppi $*: not one line: $(cat "$work/err.txt")"
  fi
  echo "cli_check: mppi $* -> $rc"
}
run 2 "did you mean '--trace'" regress --trce x.vcd
run 2 "did you mean 'regress'" regres
run 2 "did you mean 'paper'" regress --design pape
run 2 "built: " regress --design nosuch
run 2 "did you mean 'track1_start00'" regress --vectors "$vectors" --tests track1_start0
run 2 "" regress --jobs many
run 1 "lap failed" closed-loop --profile ci --set steer_max=0.001 --track "$src/vectors/tracks/track1.csv"
run 1 "below the required" experiment --profile ci --set steer_max=0.001 --shard 0/55 --out "$work/exp"
run 0 "track2_start00" regress --vectors "$vectors" --list --tests 'track[23]_*'
[ "$(wc -l < "$work/out.txt")" -eq 2 ] || fail "--list --tests 'track[23]_*': $(cat "$work/out.txt")"
run 0 "1 test(s)" regress --vectors "$vectors/track4_start00.txt" --transactions 1 --out "$work/file" -q
run 0 "track1_start00" regress --vectors "$vectors" --shard 0/3 --list
[ "$(wc -l < "$work/out.txt")" -eq 2 ] || fail "--shard 0/3 --list: $(cat "$work/out.txt")"
# A failing run (the watchdog), then only its failed tests again, then -x.
run 1 "transactions failed" regress --vectors "$vectors" --tests 'track[12]_*' --transactions 1 --watchdog 100 --out "$work/rr" -q
run 1 "rerunning the failed tests of the last run: track1_start00,track2_start00" regress --vectors "$vectors" --rerun-failed --watchdog 100 --out "$work/rr" -q
run 0 "nothing to rerun" regress --vectors "$vectors" --tests 1 --transactions 1 --out "$work/rr2" -q --rerun-failed --out "$work/file"
run 1 "not run" regress --vectors "$vectors" --transactions 1 --watchdog 100 -x --out "$work/x" -q
grep -q '<skipped' "$work/x/junit.xml" || fail "-x: no skipped test in junit.xml"
# A later --out wins (ci/regress.sh passes the user's arguments after its own).
run 0 "reports in $work/late" regress --vectors "$vectors" --tests 1 --transactions 1 --out "$work/early" --out "$work/late" -q
[ ! -e "$work/early" ] || fail "the first --out was used"
# record: the build tree by default (checked from --help), a directory named by --out.
"$mppi" record --help | grep -q "$(dirname "$(dirname "$mppi")")/recorded" || fail "record's default is not in the build tree"
run 0 "recorded 55 tests x 1" record --profile ci --steps 1 --out "$work/rec"
[ "$(ls "$work/rec" | wc -l)" -eq 55 ] || fail "record --out: $(ls "$work/rec" | wc -l) files"
echo "cli_check: PASS"
