#!/bin/bash
# Per-phase instructions per loading step of the campaign's production cell (tools/bench/v2-point.toml, one
# point of table v2), by callgrind: the point's plan with the stages 2.5 and 5 MPa of STEPS steps each,
# minus the same with one step per stage (set-up, packing and the per-stage measurements cancel), divided
# by 2 (STEPS - 1). Deterministic (the load of the machine does not enter). Minutes, not a test.
#
# Usage: tools/bench/cell_profile.sh CHANFRAC [STEPS]      (default 2000; run from anywhere)
# Prints the total and the inclusive cost of each phase's functions per step, then the largest
# self costs (callgrind_annotate names). KEEP=DIR keeps both callgrind outputs there (DIR/cg.run, DIR/cg.setup),
# e.g. for a line-level profile of a -g build of the same flags: callgrind_annotate --auto=yes DIR/cg.run
# (the phase table wants a build without -g: with debug info callgrind splits a function's cost by source file).
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
chanfrac=$(realpath "$1")
steps=${2:-2000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
keep=${KEEP:-}
for v in run:$steps setup:1; do
  n=${v%%:*} s=${v##*:}
  sed -e 's/^stress_MPa = .*/stress_MPa = [2.5, 5]/' \
    -e "s/^loading.max_steps_per_stage = .*/loading.max_steps_per_stage = $s/" \
    -e "s#^store = .*#store = \"$work/$n\"#" -e "s#^output = .*#output = \"$work/$n.h5\"#" \
    -e "s#^materials = .*#materials = \"$root/data/materials/identified.mat\"#" -e "s/^name = .*/name = \"$n\"/" \
    "$root/tools/bench/v2-point.toml" >"$work/$n.toml"
  valgrind --tool=callgrind --callgrind-out-file="$work/cg.$n" "$chanfrac" campaign run "$work/$n.toml" \
    --jobs 1 >"$work/$n.log" 2>&1
done
if [ -n "$keep" ]; then mkdir -p "$keep" && cp "$work/cg.run" "$work/cg.setup" "$keep/"; fi
python3 - "$work/cg.run" "$work/cg.setup" $((2 * (steps - 1))) <<'PY'
import re, subprocess, sys
def load(f, incl):
    out = subprocess.run(["callgrind_annotate", "--auto=no", "--threshold=100", f"--inclusive={'yes' if incl else 'no'}", f],
                         capture_output=True, text=True, check=True).stdout
    d = {}
    for line in out.splitlines():
        m = re.match(r"\s*([\d,]+)\s+\([^)]*\)\s+(.*)$", line)
        if m:
            name = re.sub(r" \[[^\]]*\]$", "", m.group(2))
            d[name] = d.get(name, 0) + int(m.group(1).replace(",", ""))
    return d
run, setup, n = sys.argv[1], sys.argv[2], float(sys.argv[3])
inc = {k: v for k, v in load(run, True).items()}
inc0 = load(setup, True)
per = lambda d0, d1, k: (d0.get(k, 0) - d1.get(k, 0)) / n / 1e3
def find(d, pat):
    return [k for k in d if re.search(pat, k)]
total = per(inc, inc0, "PROGRAM TOTALS")
print(f"loading steps {n:.0f}; instructions per step (thousands), inclusive")
phases = [("total", r"^PROGRAM TOTALS$"),
          ("pair kernels, bonded blocks (block_forces<true, *>)", r"block_forces<true"),
          ("pair kernels, unbonded blocks (block_forces<false, *>)", r"block_forces<false"),
          ("face update (FractureFaces::apply, incl. RockFace, HalfSpace, FFTW)", r"FractureFaces::apply\("),
          ("  of it RockFace::update (HalfSpace, FFTW)", r"RockFace::update\(\)"),
          ("  of it fftw_execute", r"^\?\?\?:fftw_execute$"),
          ("step_once parallel region (all of the step's OpenMP work)", r"step_once\(\) \[clone \._omp_fn\.0\]"),
          ("wall contacts (wall_forces)", r"World::Impl::wall_forces\(\)"),
          ("neighbour build (rebuild)", r"World::Impl::rebuild\(\)"),
          ("unbalanced-force checks", r"unbalanced_force_ratio\(\)")]
for label, pat in phases:
    ks = find(inc, pat) or find(inc0, pat)
    print(f"{sum(per(inc, inc0, k) for k in ks):9.1f} k  {label}")
sf, sf0 = load(run, False), load(setup, False)
print("largest self costs per step (thousands):")
rows = sorted(((per(sf, sf0, k), k) for k in set(sf) | set(sf0) if k != "PROGRAM TOTALS"), reverse=True)
for v, k in rows[:12]:
    print(f"{v:9.1f} k  {k[:150]}")
PY
