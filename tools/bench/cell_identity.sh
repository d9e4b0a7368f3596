#!/bin/bash
# Bitwise identity of two chanfrac builds on channel cells (docs/performance.md "Bitwise identity"): runs
# `chanfrac dem cell CASE --threads T` with both binaries for every CASE and T, and compares stages.csv
# without its wall_seconds column, profile.csv, and cell.json without the commit and timing lines.
#
# Usage: tools/bench/cell_identity.sh OLD_CHANFRAC NEW_CHANFRAC "1 2" data/dem/cell-ci.toml data/dem/cell-half-space.toml
# Prints one line per case and thread count; exit 1 if any differs. Minutes, not a test.
set -eu
old=$1 new=$2 threads=$3
shift 3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
strip_stages() { awk -F, 'NR == 1 {for (i = 1; i <= NF; ++i) if ($i == "wall_seconds") w = i}
  {s = ""; for (i = 1; i <= NF; ++i) if (i != w) s = s $i ","; print s}' "$1"; }
strip_json() { grep -Ev '"(chanfrac_commit|setup_seconds|wall_seconds)"' "$1"; }
for c in "$@"; do
  for t in $threads; do
    for b in old new; do
      bin=$old
      [ $b = new ] && bin=$new
      "$bin" dem cell "$c" --threads "$t" --out "$work/$b" >/dev/null 2>&1
    done
    if diff <(strip_stages "$work/old/stages.csv") <(strip_stages "$work/new/stages.csv") >/dev/null &&
      cmp -s "$work/old/profile.csv" "$work/new/profile.csv" &&
      diff <(strip_json "$work/old/cell.json") <(strip_json "$work/new/cell.json") >/dev/null; then
      echo "identical: $c, $t thread(s), $(($(wc -l <"$work/new/stages.csv") - 1)) stages"
    else
      echo "DIFFERENT: $c, $t thread(s)"
      status=1
    fi
    rm -rf "$work/old" "$work/new"
  done
done
exit $status
