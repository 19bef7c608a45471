#!/usr/bin/env bash
# Installs the Debian packages the build needs (only when one is missing), then configures and
# builds in build/ (Release). Idempotent: a second run is an incremental build.
set -euo pipefail
cd "$(dirname "$0")/.."

# gtkwave: vcd2fst/fst2vcd read traces back in ctest; libxml2-utils: xmllint validates the JUnit
# files; lcov: lcov info and genhtml for RTL code coverage (ci/coverage.sh); chromium renders
# the regression's index.html in ctest (headless); python3 runs the report checks.
packages=(cmake g++ make ccache verilator iverilog yosys libeigen3-dev libgtest-dev libcli11-dev nlohmann-json3-dev
          gtkwave libxml2-utils lcov chromium python3)
ci/install_packages.sh setup "${packages[@]}"

BUILD_DIR=${BUILD_DIR:-build}
# ccache with paths relative to the checkout: a second checkout (a git worktree, a CI cache)
# reuses the objects of files it shares; OBJCACHE does the same for the Verilated models.
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=$PWD OBJCACHE=${OBJCACHE:-ccache}
fi
# A configure that failed half-way leaves a cache without the generated build files.
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ] || [ ! -f "$BUILD_DIR/cmake_install.cmake" ]; then
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" ${CMAKE_ARGS:-}
fi
cmake --build "$BUILD_DIR" -j "$(nproc)"
