#!/bin/bash
# Bitwise identity of two campaign point files (src/campaign/store.hpp format): every line but the run's
# bookkeeping (plan name, host, finish time, build, wall seconds, and the end checksum that covers them).
# The stage records are written with round-trip precision, so equal lines are equal doubles.
#
# Usage: tools/bench/point_identity.sh A.point B.point      exit 0 and "identical" or exit 1 and the diff
set -eu
strip() { grep -Ev '^(plan|host|finished_utc|build|wall_seconds|end) ' "$1"; }
if diff <(strip "$1") <(strip "$2"); then
  echo "identical: $(grep -c . "$1") lines, spec_hash $(awk '/^spec_hash/ {print $2}' "$1")"
else
  exit 1
fi
