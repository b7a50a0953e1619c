#!/usr/bin/env bash
# Fails (exit 1) when a C++ source of the repository is not formatted as .clang-format says,
# naming each such file; `tools/check_format.sh --fix` formats them in place.
# Usage: tools/check_format.sh [--fix]   (needs clang-format, launch_scripts/install_deps.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
fix=0
[ "${1:-}" = "--fix" ] && fix=1
command -v clang-format >/dev/null || { echo "check_format: clang-format is not installed" >&2; exit 2; }
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cc' '*.h' | grep -v '^test/fuzz/corpus/')
else
  mapfile -t files < <(find . -path ./build -prune -o -path './build-*' -prune -o -path ./test/fuzz/corpus -prune \
    -o \( -name '*.cc' -o -name '*.h' \) -print | sed 's|^\./||')
fi
if [ "$fix" = 1 ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
# One clang-format for every file; its diagnostics name the files ("path:line:col: error: ...").
if ! out=$(clang-format --dry-run --Werror "${files[@]}" 2>&1); then
  mapfile -t bad < <(printf '%s\n' "$out" | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error:.*/\1/p' | sort -u)
  echo "check_format: ${#bad[@]} of ${#files[@]} files are not formatted (tools/check_format.sh --fix):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check_format: ${#files[@]} files formatted"
