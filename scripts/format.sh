#!/usr/bin/env bash
# Formats replan's C++ sources with .clang-format (clang-format 14, Debian 12's), or with
# --check lists the files that differ and fails. Usage: format.sh [--check]
set -euo pipefail
cd "$(dirname "$0")/.."
tool=""
for t in clang-format-14 clang-format; do
  if command -v "$t" >/dev/null 2>&1 && "$t" --version | grep -q "version 14\."; then tool=$t; break; fi
done
if [ -z "$tool" ]; then
  echo "format.sh: clang-format 14 not found (Debian 12: apt-get install clang-format)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp' | grep -v '^viewer/')
if [ "${1:-}" = "--check" ]; then
  bad=0
  for f in "${files[@]}"; do
    if ! "$tool" --dry-run --Werror "$f" >/dev/null 2>&1; then echo "not formatted: $f"; bad=1; fi
  done
  if [ $bad -ne 0 ]; then echo "format.sh: run 'make format' (scripts/format.sh)" >&2; exit 1; fi
  echo "format.sh: ${#files[@]} files formatted"
else
  "$tool" -i "${files[@]}"
fi
