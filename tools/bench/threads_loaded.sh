#!/bin/bash
# Two threads against one, on the machine as it is and with one core held by a busy loop that this script
# starts and ends (issue 15: 2 threads must never be slower than 1 on a loaded machine). Interleaved
# rounds; per round the two thread counts swap order. Prints every run, the 2/1 ratio per round and the
# medians, with the load average at the start of each round.
#
# Usage: tools/bench/threads_loaded.sh [BENCH_DEM] [STEPS] [ROUNDS] [CASE] [BLOCKS]
#   BENCH_DEM  bench_dem binary (default build/release/tools/bench_dem)
#   STEPS      steps per run (default 2000);  ROUNDS  rounds (default 5)
#   CASE       unbonded | bonded (default unbonded);  BLOCKS  --blocks (default: the engine's)
# The busy loop runs at the script's own nice level, so it competes with the benchmark as an equal.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
bench=${1:-$root/build/release/tools/bench_dem}
steps=${2:-2000}
rounds=${3:-5}
case_=${4:-unbonded}
blocks=${5:-0}
[ -x "$bench" ] || { echo "threads_loaded.sh: bench_dem not found: $bench" >&2; exit 2; }
busy=""
out=$(mktemp)
cleanup() {
  if [ -n "$busy" ]; then kill "$busy" 2>/dev/null || true; fi
  rm -f "$out"
}
trap cleanup EXIT
rate() {  # threads -> particle-steps/s (wall)
  local extra=()
  [ "$blocks" != 0 ] && extra=(--blocks "$blocks")
  "$bench" --steps "$steps" --runs 1 --threads "$1" --case "$case_" "${extra[@]}" |
    awk -v t="$1" '$1 == "chanfrac" && $3 == t {print $4}'
}
echo "# $(nproc --all) cores; bench_dem $case_, $steps steps, blocks ${blocks/#0/default}"
echo "# round load busy rate1 rate2 ratio"
for r in $(seq "$rounds"); do
  for mode in quiet busy; do
    if [ "$mode" = busy ]; then
      (while :; do :; done) &
      busy=$!
      sleep 1
    fi
    load=$(cut -d' ' -f1 /proc/loadavg)
    if [ $((r % 2)) = 1 ]; then
      r1=$(rate 1)
      r2=$(rate 2)
    else
      r2=$(rate 2)
      r1=$(rate 1)
    fi
    if [ -n "$busy" ]; then
      kill "$busy"
      wait "$busy" 2>/dev/null || true
      busy=""
    fi
    echo "$r $load $mode $r1 $r2 $(awk -v a="$r1" -v b="$r2" 'BEGIN {printf "%.3f", b / a}')" | tee -a "$out"
  done
done
for mode in quiet busy; do
  awk -v m=$mode '$3 == m {print $6}' "$out" | sort -g |
    awk -v m=$mode '{a[NR] = $1} END {print "# median 2/1 ratio, " m ": " a[int((NR + 1) / 2)] " (" NR " rounds)"}'
done
