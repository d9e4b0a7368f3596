#!/usr/bin/env bash
# Fails when clang-format (the repository's .clang-format) would change a tracked .cpp/.hpp file.
# Fix with: clang-format -i FILE. Run by tools/test.sh (CI).
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if ! clang-format --dry-run -Werror "${files[@]}"; then
  echo "check_format: the files above are not formatted (clang-format -i FILE)" >&2
  exit 1
fi
echo "check_format: ${#files[@]} files formatted"
