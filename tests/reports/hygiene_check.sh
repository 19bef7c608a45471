#!/usr/bin/env bash
# Hygiene (issue 11 item 6): the licence is there, the docs cite only what exists, and the
# README's subcommand table names every subcommand of the program and its exit codes.
# Usage: hygiene_check.sh MPPI SOURCE_DIR
set -euo pipefail
mppi=$1 src=$2
fail() { echo "hygiene_check: FAIL: $*" >&2; exit 1; }
grep -q "Apache License" "$src/LICENSE" && grep -q "Version 2.0, January 2004" "$src/LICENSE" || fail "no Apache-2.0 LICENSE"
! grep -q "regress --profile" "$src/vectors/FORMAT.md" || fail "FORMAT.md shows mppi regress --profile, which does not exist"
"$mppi" regress --help | grep -q -- "--profile" && fail "regress has --profile now: fix the check"
for doc in $(grep -oh '[A-Z_]*\.md' "$src/CMakeLists.txt" | sort -u); do
  [ -e "$src/$doc" ] || fail "CMakeLists.txt cites $doc, which is not in the tree"
done
! grep -qi "benchmark" "$src/CMakeLists.txt" || fail "CMakeLists.txt still refers to Google Benchmark"
subs=$("$mppi" --help | awk '/^Subcommands:/ { on = 1; next } on && /^  [a-z]/ { print $1 } on && /^[^ ]/ { on = 0 }')
[ -n "$subs" ] || fail "no subcommands in mppi --help"
for s in $subs; do
  grep -q "^| \`$s" "$src/README.md" || fail "README's table does not describe mppi $s"
done
grep -q "2 a usage error" "$src/README.md" || fail "README does not document the exit codes"
echo "hygiene_check: PASS ($(echo $subs | wc -w) subcommands documented)"
