#!/usr/bin/env bash
# Fuzzes the transaction-file and track parsers with libFuzzer (clang, ASan + UBSan) for a bounded
# time per target, each on a copy of its seed corpus (tests/fuzz/corpus/<target>, kept unchanged).
# Prints per target the seconds, the executions and the crashes; exits non-zero on any crash,
# sanitizer report, timeout or out-of-memory. Findings are left in build-fuzz/fuzz-run/<target>/.
#   FUZZ_SECONDS=60 (per target)   BUILD_DIR=build-fuzz
set -euo pipefail
cd "$(dirname "$0")/.."

# Debian 12: clang 14, its runtimes (libFuzzer, sanitizers) and OpenMP (the project needs it).
packages=(clang libclang-rt-14-dev libomp-14-dev cmake make libeigen3-dev libgtest-dev libcli11-dev
          nlohmann-json3-dev)
ci/install_packages.sh fuzz "${packages[@]}"

FUZZ_SECONDS=${FUZZ_SECONDS:-60}
BUILD_DIR=${BUILD_DIR:-build-fuzz}
CLANGXX=$(command -v clang++ || command -v clang++-14)
# A configure that failed half-way leaves a cache but no build system: start again.
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ] || [ ! -f "$BUILD_DIR/cmake_install.cmake" ]; then
  rm -f "$BUILD_DIR/CMakeCache.txt"
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$CLANGXX" \
        -DMPPI_FUZZ=ON >/dev/null
fi
targets=(transaction_file track)
cmake --build "$BUILD_DIR" -j "$(nproc)" --target "${targets[@]/#/fuzz_}"

# The longest seed is about 4 KB; room to grow, small enough for many executions per second.
declare -A max_len=([transaction_file]=8192 [track]=4096)
status=0
summary=()
for t in "${targets[@]}"; do
  run="$BUILD_DIR/fuzz-run/$t"
  rm -rf "$run"
  mkdir -p "$run/corpus"
  cp tests/fuzz/corpus/"$t"/* "$run/corpus/"
  echo "fuzz: $t for ${FUZZ_SECONDS} s"
  start=$(date +%s)
  set +e
  "$BUILD_DIR/tests/fuzz/fuzz_$t" "$run/corpus" -max_total_time="$FUZZ_SECONDS" -max_len="${max_len[$t]}" \
      -dict="tests/fuzz/$t.dict" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$run/" >"$run/log" 2>&1
  rc=$?
  set -e
  seconds=$(( $(date +%s) - start ))
  execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$run/log" | tail -1)
  # libFuzzer stops at the first finding and saves it as crash-/leak-/timeout-/oom-<sha1>.
  crashes=$(find "$run" -maxdepth 1 \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) |
            wc -l)
  reports=$(grep -c -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|fuzz check failed' "$run/log" ||
            true)
  corpus=$(find "$run/corpus" -type f | wc -l)
  line=$(printf '%-17s %5d s  %12s executions  %d crashes  (exit %d, corpus %d inputs)' "$t" "$seconds" \
         "${execs:-?}" "$crashes" "$rc" "$corpus")
  summary+=("$line")
  if [ "$rc" -ne 0 ] || [ "$crashes" -ne 0 ] || [ "$reports" -ne 0 ] || [ -z "$execs" ]; then
    status=1
    echo "fuzz: $t FAILED; the log's end ($run/log):"
    tail -40 "$run/log"
  fi
done
echo
echo "fuzz summary (FUZZ_SECONDS=$FUZZ_SECONDS per target):"
printf '  %s\n' "${summary[@]}"
[ "$status" -eq 0 ] && echo "fuzz: PASS" || echo "fuzz: FAIL (inputs in $BUILD_DIR/fuzz-run/<target>/)"
exit "$status"
