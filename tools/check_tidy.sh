#!/usr/bin/env bash
# clang-tidy with the repository's .clang-tidy over the library and CLI sources (not tests), using the
# compile database of the ci preset (build/ci/compile_commands.json; tools/setup.sh ci makes it).
# Fails on any finding (WarningsAsErrors). Run by tools/test.sh (CI).
#   tools/check_tidy.sh              every source file (all cores)
#   tools/check_tidy.sh FILE...      only these files (e.g. the ones you changed:
#                                    tools/check_tidy.sh $(git diff --name-only main -- '*.cpp'))
set -euo pipefail
cd "$(dirname "$0")/.."
db=build/ci
[ -f "$db/compile_commands.json" ] || { echo "check_tidy: no $db/compile_commands.json (tools/setup.sh ci)" >&2; exit 1; }
if (($#)); then
  files=("$@")
else
  mapfile -t files < <(git ls-files 'dem_engine/*.cpp' 'surrogate/*.cpp' 'src/*.cpp')
fi
# GCC-only warning options in the database are unknown to clang: not a finding.
start=$(date +%s)
printf '%s\n' "${files[@]}" |
  xargs -P "$(nproc)" -n 1 clang-tidy -p "$db" --quiet --extra-arg=-Wno-unknown-warning-option 2>/dev/null
echo "check_tidy: ${#files[@]} files clean ($(($(date +%s) - start)) s)"
