#!/usr/bin/env bash
# Fails (exit 1, listing the files) when a C++ file of the project is not clang-formatted
# with the repository's .clang-format. usage: check-format.sh SOURCE_DIR [CLANG_FORMAT]
# Fix with: clang-format -i FILE...
set -euo pipefail
src=${1:-.}
clang_format=${2:-clang-format}
cd "$src"
mapfile -t files < <(find src include tests benchmarks drivers examples \
  \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -type f 2>/dev/null | sort)
bad=()
for f in "${files[@]}"; do
  "$clang_format" --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files are not clang-formatted; run:"
  echo "  clang-format -i ${bad[*]}"
  exit 1
fi
echo "check-format: all ${#files[@]} C++ files are clang-formatted ($("$clang_format" --version))"
