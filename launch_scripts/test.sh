#!/usr/bin/env bash
# Installs the dependencies, configures, builds and runs every test (CTest); then builds the
# libFuzzer targets with clang (build tree $DSIM_BUILD_DIR-fuzz) and runs each for a few
# seconds from its corpus (ctest -L fuzz). DSIM_FUZZ_CHECK=0 skips the fuzz step.
# Usage: launch_scripts/test.sh [ctest arguments, e.g. -L unit or -R World]
set -euo pipefail
source "$(dirname "$0")/common.sh"
dsim_install_deps
dsim_build
cd "$DSIM_BUILD_DIR"
ctest --output-on-failure -j "$DSIM_JOBS" --timeout 900 "$@"
if [ "${DSIM_FUZZ_CHECK:-1}" != "0" ] && [ $# -eq 0 ]; then
  fuzz_dir=${DSIM_BUILD_DIR}-fuzz
  if [ ! -f "$fuzz_dir/CMakeCache.txt" ]; then
    CC=clang CXX=clang++ cmake -S "$DSIM_ROOT" -B "$fuzz_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DDSIM_FUZZ=ON -DDSIM_BUILD_TESTS=OFF -DDSIM_BUILD_BENCHMARKS=OFF
  fi
  cmake --build "$fuzz_dir" -j "$DSIM_JOBS" --target dsim_fuzzers
  cd "$fuzz_dir"
  ctest --output-on-failure -L fuzz
fi
