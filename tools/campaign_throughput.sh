#!/usr/bin/env bash
# Campaign throughput on this machine: points per hour with 1 and 2 workers (README, docs/campaign.md).
# Runs data/plans/throughput.toml (four 20/40 points of the default plan at the production resolution)
# RUNS times with --jobs 1 and --jobs 2, interleaved so both see the same machine noise, and prints each
# run, the medians and the setup. Needs a quiet machine: it refuses to start while the 1-minute load
# average is above 0.5 (stop a campaign first), unless FORCE=1.
#
#   tools/campaign_throughput.sh [RUNS=3] [CHANFRAC=build/release/src/cli/chanfrac]
#
# Run from the repository root. Writes only /tmp/chanfrac-tp (the plan's store and table) and
# /tmp/chanfrac-tp.log (the last run's log).
set -euo pipefail
export LC_ALL=C
runs=${1:-3}
bin=${2:-build/release/src/cli/chanfrac}
plan=data/plans/throughput.toml
[[ -x "$bin" ]] || { echo "campaign_throughput: no executable $bin (tools/setup.sh release)" >&2; exit 2; }
[[ -f "$plan" ]] || { echo "campaign_throughput: run from the repository root ($plan not found)" >&2; exit 2; }
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "campaign_throughput: RUNS must be a positive integer, got '$runs'" >&2; exit 2; }
points=$("$bin" campaign list "$plan" 2>/tmp/chanfrac-tp.log | wc -l) ||
  { echo "campaign_throughput: '$bin campaign list $plan' failed, see /tmp/chanfrac-tp.log" >&2; exit 2; }
load1=$(cut -d' ' -f1 /proc/loadavg)
if [[ "${FORCE:-0}" != 1 ]] && awk -v l="$load1" 'BEGIN {exit !(l > 0.5)}'; then
  echo "campaign_throughput: load average $load1 > 0.5: the machine is busy (FORCE=1 to measure anyway)" >&2
  exit 2
fi

echo "setup: $(hostname), $(nproc) cores, $("$bin" --version), $(date -u +%FT%TZ), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "plan: $plan ($points points), $runs run(s) per worker count"
declare -A times
for ((r = 1; r <= runs; ++r)); do
  order="1 2"
  ((r % 2 == 0)) && order="2 1"  # alternate, so neither count always runs on a warmer machine
  for jobs in $order; do
    rm -rf /tmp/chanfrac-tp
    t0=$(date +%s.%N)
    "$bin" campaign run "$plan" --jobs "$jobs" >/dev/null 2>/tmp/chanfrac-tp.log ||
      { echo "campaign_throughput: run failed, see /tmp/chanfrac-tp.log" >&2; exit 1; }
    t1=$(date +%s.%N)
    t=$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')
    times[$jobs]+="$t "
    printf 'run %d, %d worker(s): %6.1f s = %4.0f points/hour\n' "$r" "$jobs" "$t" "$(awk -v n="$points" -v t="$t" 'BEGIN {print n * 3600 / t}')"
  done
done
for jobs in 1 2; do
  med=$(tr ' ' '\n' <<<"${times[$jobs]}" | grep . | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}')
  printf 'median, %d worker(s): %6.1f s = %4.0f points/hour\n' "$jobs" "$med" "$(awk -v n="$points" -v t="$med" 'BEGIN {print n * 3600 / t}')"
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
