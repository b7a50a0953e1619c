#!/usr/bin/env bash
# Runs Node tests of test/node (node --test) with the exact packages of its package-lock.json,
# installed by `npm ci` into MODULES_DIR once per lock file (a stamp holds the lock's hash).
# Usage: run_node_test.sh MODULES_DIR TEST_FILE...
# Exits 77 (the CTest entry's SKIP_RETURN_CODE) when node is not installed, and only then.
set -euo pipefail
if ! command -v node > /dev/null; then
  echo "run_node_test: node is not installed; skipped"
  exit 77
fi
dir=$1
shift
src=$(cd "$(dirname "$0")/../../test/node" && pwd)
want=$(sha256sum "$src/package-lock.json" | cut -d' ' -f1)
stamp="$dir/lock.sha256"
if [ ! -d "$dir/node_modules" ] || [ "$(cat "$stamp" 2> /dev/null)" != "$want" ]; then
  command -v npm > /dev/null || { echo "run_node_test: node is installed but npm is not (apt-get install npm)" >&2; exit 1; }
  mkdir -p "$dir"
  cp "$src/package.json" "$src/package-lock.json" "$dir/"
  (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$want" > "$stamp"
fi
[ -n "${DSIM_TEST_TMP:-}" ] && mkdir -p "$DSIM_TEST_TMP"
DSIM_NODE_MODULES="$dir/node_modules" exec node --test "$@"
