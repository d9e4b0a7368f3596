#!/usr/bin/env bash
# The README's test command: install dependencies, build with -Werror (preset ci), run every test.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here"/tools/setup.sh ci
cd "$here"
tools/check_format.sh            # clang-format --dry-run -Werror over the tracked C++ files
tools/check_tidy.sh --changed    # clang-tidy (.clang-tidy) on the sources the last commit changed
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --preset ci -j 2
