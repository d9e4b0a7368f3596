#!/usr/bin/env bash
# clang-tidy with the repository's .clang-tidy over the library and CLI sources (not tests), using the
# compile database of the ci preset (build/ci/compile_commands.json; tools/setup.sh ci makes it).
# Fails on any finding (WarningsAsErrors). Run by tools/test.sh (CI).
#   tools/check_tidy.sh              every source file (all cores; ~10 min of CPU, docs/formats.md)
#   tools/check_tidy.sh --changed    the sources the last commit changed (HEAD~1..HEAD: in CI's clone
#                                    of main, what the submission changed); tools/test.sh runs this
#   tools/check_tidy.sh FILE...      only these files (e.g. yours: $(git diff --name-only main -- '*.cpp'))
set -euo pipefail
cd "$(dirname "$0")/.."
db=build/ci
[ -f "$db/compile_commands.json" ] || { echo "check_tidy: no $db/compile_commands.json (tools/setup.sh ci)" >&2; exit 1; }
sources=('dem_engine/*.cpp' 'surrogate/*.cpp' 'src/*.cpp')
if [ "${1:-}" = "--changed" ]; then
  if ! git rev-parse -q --verify HEAD~1 >/dev/null; then
    echo "check_tidy: no previous commit to compare with; skipped (run tools/check_tidy.sh)"
    exit 0
  fi
  mapfile -t files < <(git diff --name-only --diff-filter=d HEAD~1 HEAD -- "${sources[@]}")
  if ((${#files[@]} == 0)); then
    echo "check_tidy: the last commit changed no source file"
    exit 0
  fi
elif (($#)); then
  files=("$@")
else
  mapfile -t files < <(git ls-files "${sources[@]}")
fi
# GCC-only warning options in the database and GCC-only attributes (gnu::optimize in step.cpp) are
# unknown to clang: not findings.
start=$(date +%s)
printf '%s\n' "${files[@]}" |
  xargs -P "$(nproc)" -n 1 clang-tidy -p "$db" --quiet --extra-arg=-Wno-unknown-warning-option \
    --extra-arg=-Wno-unknown-attributes 2>/dev/null
echo "check_tidy: ${#files[@]} files clean ($(($(date +%s) - start)) s)"
