#!/bin/bash
# Runs identification plans one after another (docs/model-identification.md §3), one point at a time:
#   nohup tools/identification/run_set.sh "c d a b" "conc tau modulus mesh bond50 bond70 bond80" > /tmp/ident-set.log 2>&1 &
# $1: reading tags (a, b, c, d, a-sieve, ...), $2: series. The stores resume: a killed run loses only the
# point in flight. CHANFRAC overrides the binary (default build/release, else build/ci).
cd "$(dirname "$0")/../.."
B=${CHANFRAC:-build/release/src/cli/chanfrac}
[ -x "$B" ] || B=build/ci/src/cli/chanfrac
for tag in $1; do
  for series in $2; do
    plan=data/plans/ident/$tag-$series.toml
    echo "=== $(date -u +%H:%M:%S) $plan"
    "$B" campaign run "$plan" --jobs 1 || echo "!!! $plan exited $?"
  done
done
echo "=== $(date -u +%H:%M:%S) done"
