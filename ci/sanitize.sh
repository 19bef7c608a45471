#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (-DMPPI_SANITIZE=ON, where
# UB aborts: -fno-sanitize-recover=undefined), in its own build directory. Prints PASS or FAIL and
# exits non-zero on any failing test. Extra arguments go to ctest (e.g. -R Vectors).
#   BUILD_DIR=build-asan
#   SANITIZE_EXCLUDE=<ctest -E regex>: by default the tests that simulate the large Verilated
#   models (RtlDatapaths*, RtlAccel.*, Regress.*, ClosedLoop.RtlInTheLoop, Mutation.Smoke): minutes
#   each under ASan, and most of their C++ is the generated model's. The tiny uvm_lite DUT, the
#   lint tests and everything else run. SANITIZE_EXCLUDE='^$' runs everything.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build-asan}
EXCLUDE=${SANITIZE_EXCLUDE:-'^(RtlDatapaths|RtlAccel\.|Regress\.|ClosedLoop\.RtlInTheLoop$|Mutation\.Smoke$)'}
# A configure that failed half-way leaves a cache but no build system; setup.sh would skip it.
if [ -f "$BUILD_DIR/CMakeCache.txt" ] && [ ! -f "$BUILD_DIR/cmake_install.cmake" ]; then
  rm -f "$BUILD_DIR/CMakeCache.txt"
fi
# setup.sh: the packages, then configure (first time) and build the given directory.
BUILD_DIR="$BUILD_DIR" CMAKE_ARGS="-DMPPI_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo ${CMAKE_ARGS:-}" ci/setup.sh

# Leaks fail too; halt on the first report of either sanitizer, with a stack.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
set +e
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" -E "$EXCLUDE" --output-junit test-results.xml "$@"
rc=$?
set -e
ran=$(ctest --test-dir "$BUILD_DIR" -N -E "$EXCLUDE" "$@" | awk '/^Total Tests:/ {print $3}')
echo "sanitize: $ran tests (ctest -E '$EXCLUDE') in $BUILD_DIR under ASan + UBSan: $([ $rc -eq 0 ] && echo PASS || echo FAIL)"
exit $rc
