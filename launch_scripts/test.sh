#!/usr/bin/env bash
# Installs the dependencies, configures, builds and runs every test (CTest).
# Usage: launch_scripts/test.sh [ctest arguments, e.g. -L unit or -R World]
set -euo pipefail
source "$(dirname "$0")/common.sh"
dsim_install_deps
dsim_build
cd "$DSIM_BUILD_DIR"
ctest --output-on-failure -j "$DSIM_JOBS" --timeout 900 "$@"
