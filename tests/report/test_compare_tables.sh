#!/bin/bash
# tools/compare_tables.sh (issue 17's old-vs-new comparison): a table against itself gives identical old
# and new rows for every Shengli well, each row's numbers are design's JSON, bad arguments exit 2.
# Usage: test_compare_tables.sh CHANFRAC SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
tab=$src/data/tables/default.h5
wells=$src/data/wells/shengli-a11.csv
out=$(CHANFRAC=$bin REPLICATES=10 "$src/tools/compare_tables.sh" "$tab" "$tab" "$wells")
fail() { echo "FAIL: $*" >&2; echo "$out" >&2; exit 1; }
n_wells=$(grep -vc '^\(#\|id,\)' "$wells" || true)
old=$(grep '| old |' <<< "$out" | sed 's/| old |/| T |/')
new=$(grep '| new |' <<< "$out" | sed 's/| new |/| T |/')
[ "$(wc -l <<< "$old")" -eq "$n_wells" ] || fail "expected $n_wells old rows"
[ "$old" = "$new" ] || fail "a table against itself must give identical rows"
# One well's K* and production ratio are design's own numbers (rounded as the tool prints them).
json=$("$bin" design "$wells" --table "$tab" --format json --replicates 10 2> /dev/null || true)
K=$(jq -r '.wells[] | select(.id == "A11-X2") | .K_star_um2_cm | round' <<< "$json")
R=$(jq -r '.wells[] | select(.id == "A11-X2") | .production_ratio_channel_over_conventional * 1000 | round / 1000' <<< "$json")
row=$(grep '| A11-X2 | channel | old |' <<< "$out") || fail "no A11-X2 row"
grep -q "| $K \[" <<< "$row" || fail "K* $K not in: $row"
grep -q "| $R | " <<< "$row" || fail "production ratio $R not in: $row"
# Bad arguments.
rc=0; CHANFRAC=$bin "$src/tools/compare_tables.sh" "$tab" > /dev/null 2>&1 || rc=$?
[ "$rc" -eq 2 ] || fail "one argument: exit $rc, expected 2"
rc=0; CHANFRAC=$bin "$src/tools/compare_tables.sh" "$tab" /nonexistent.h5 > /dev/null 2>&1 || rc=$?
[ "$rc" -eq 2 ] || fail "missing table: exit $rc, expected 2"
echo "ok: $n_wells wells, identical rows"
