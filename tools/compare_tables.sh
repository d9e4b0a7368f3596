#!/bin/bash
# Two response tables side by side on the well files (issue 17: "a short comparison old vs new on the
# Shengli wells"): per well and table, τ* and the band with their bootstrap intervals, K*, the
# conductivity ratio channel / conventional at the production's reference τ, the production ratio
# J/J0 channel / conventional, and where the conventional pack came from. Markdown on standard output;
# every number is `chanfrac design --format json` of that table (no second computation).
#
# Usage: tools/compare_tables.sh OLD.h5 NEW.h5 [WELLS.csv ...]     (default: data/wells/*.csv)
#   CHANFRAC=path/to/chanfrac (default: build/ci/src/cli/chanfrac of this tree, else chanfrac on PATH)
#   REPLICATES=N (default 100: design's own default)
# Exit 0 when both tables were read (a well one table rejects is a row saying why), 2 on bad arguments.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [ $# -lt 2 ]; then
  sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
old=$1 new=$2
shift 2
for t in "$old" "$new"; do
  [ -f "$t" ] || { echo "compare_tables.sh: table '$t': no such file" >&2; exit 2; }
done
if [ $# -gt 0 ]; then wells=("$@"); else wells=("$root"/data/wells/*.csv); fi
bin=${CHANFRAC:-$root/build/ci/src/cli/chanfrac}
[ -x "$bin" ] || bin=$(command -v chanfrac) || { echo "compare_tables.sh: no chanfrac binary (set CHANFRAC)" >&2; exit 2; }
command -v jq > /dev/null || { echo "compare_tables.sh: needs jq (tools/setup.sh installs it)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# design FILE TABLE OUT: the design JSON; exit 1 (rejections), 4 (clamped) and 2 with a JSON answer (every
# well rejected) are answers, anything else fails.
design() {
  local rc=0
  "$bin" design "$1" --table "$2" --format json --replicates "${REPLICATES:-100}" > "$3" 2> "$3.err" || rc=$?
  if [ "$rc" -eq 2 ] && jq -e '.wells and .rejected' "$3" > /dev/null 2>&1; then rc=0; fi
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 1 ] && [ "$rc" -ne 4 ]; then
    echo "compare_tables.sh: chanfrac design $1 --table $2 failed (exit $rc):" >&2
    cat "$3.err" >&2
    exit 3
  fi
}

# One markdown row per well of a design JSON, prefixed by the table's label.
rows() {
  jq -r --arg tab "$2" '
    def f($x; $d): if $x == null then "–" else ($x * pow(10; $d) | round / pow(10; $d) | tostring) end;
    def iv($v; $i; $d): f($v; $d) + (if $i == null then "" else " [" + f($i[0]; $d) + ", " + f($i[1]; $d) + "]" end);
    def g($x): if $x == null then "–" else ($x | if . >= 100 then (round | tostring) else (. * 1000 | round / 1000 | tostring) end) end;
    (.wells[] |
      (.production // {}) as $p |
      ([$p.channel[]? | select(.tau == $p.reference_tau)] | first // ($p.channel // [] | first)) as $ch |
      "| \(.id) | \(.type) | \($tab) | \(iv(.tau_star; .tau_star_interval; 3)) | \(iv(.band_lo; .band_lo_interval; 3)) – \(iv(.band_hi; .band_hi_interval; 3)) | \(iv(.K_star_um2_cm; .K_star_interval_um2_cm; 0)) | " +
      (if $ch != null and $p.conventional.K_um2_cm != null and $p.conventional.K_um2_cm > 0
         then g($ch.K_um2_cm / $p.conventional.K_um2_cm) + " (τ " + f($p.reference_tau; 3) + ")" else "–" end) +
      " | \(g(.production_ratio_channel_over_conventional)) | \($p.conventional_source // "–") |"),
    (.rejected[]? | "| \(.id // "?") | – | \($tab) | rejected: \(.message // "?" | sub("^[^ ]*: well [^:]*: "; "") | gsub("\\|"; "/")) | | | | | |")
  ' "$1"
}

echo "# Response tables compared on the well files"
echo
for t in "$old" "$new"; do
  echo "- \`$t\`: $("$bin" table info "$t" | awk -F'  +' '/generator|rock model/ {printf "%s; ", $3}')"
done
echo
echo "Intervals: the design's bootstrap over each table's seed spread (${REPLICATES:-100} replicates, 90 %)."
echo "K_ch/K_conv: channel conductivity over the conventional pack's (same proppant mass) at the production's"
echo "reference τ; J ratio: folds of increase channel / conventional (docs/design.md)."
for w in "${wells[@]}"; do
  echo
  echo "## $(basename "$w")"
  echo
  echo "| well | type | table | τ* [interval] | band lo – hi [intervals] | K* µm²·cm [interval] | K_ch/K_conv | J ratio | conventional pack |"
  echo "|---|---|---|---|---|---|---|---|---|"
  design "$w" "$old" "$tmp/old.json"
  design "$w" "$new" "$tmp/new.json"
  rows "$tmp/old.json" old > "$tmp/old.md"
  rows "$tmp/new.json" new > "$tmp/new.md"
  # Interleave by well id: old row, then new row.
  for id in $(cut -d'|' -f2 "$tmp/old.md" "$tmp/new.md" | awk '!seen[$0]++'); do
    grep -F "| $id |" "$tmp/old.md" || true
    grep -F "| $id |" "$tmp/new.md" || true
  done
done
