#!/bin/bash
# Runs chanfrac's bench_dem and the two peer engines (LAMMPS, LIGGGHTS; inputs from ../shared/bench/) on
# the same 20,000-sphere reference pack, interleaved round by round so that all engines see the same
# machine load, and prints every run and then the median per engine/case/threads.
#
# Usage: tools/bench/side_by_side.sh [BENCH_DEM] [STEPS] [ROUNDS] [PEER_DIR]
#        CONTACT=hertz tools/bench/side_by_side.sh ...   (Hertz–Mindlin: bench_dem --contact hertz against
#        LAMMPS gran/hertz/history, tools/bench/lammps-hertz.in; unbonded only, no LIGGGHTS)
#   BENCH_DEM  path of the bench_dem binary (default build/engine-rel/tools/bench_dem; build it with
#              cmake --preset release -B build/engine-rel && cmake --build build/engine-rel --target bench_dem)
#   STEPS      time steps per run (default 5000, as in the issue)
#   ROUNDS     rounds; the medians are over these (default 3)
#   PEER_DIR   directory with lammps-frict.in, liggghts-frict.in, xyzr_to_lammps.py, pack.xyzr.gz
#              (default ../shared/bench relative to the repository root)
# Rates are particle-steps per second of wall time in the timed loop (peers: "Loop time of"); cpu% is
# the CPU share the run got (ours: process CPU time / wall time / threads; peers: LAMMPS's "% CPU use").
# Needs: apt-get install -y lammps liggghts openmpi-bin.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
bench=${1:-$root/build/engine-rel/tools/bench_dem}
steps=${2:-5000}
rounds=${3:-3}
peers=${4:-$(cd "$root/../shared/bench" && pwd)}
[ -x "$bench" ] || { echo "side_by_side.sh: bench_dem not found or not executable: $bench" >&2; exit 2; }
for f in lammps-frict.in liggghts-frict.in xyzr_to_lammps.py pack.xyzr.gz; do
  [ -f "$peers/$f" ] || { echo "side_by_side.sh: missing $peers/$f" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$peers"/lammps-frict.in "$peers"/liggghts-frict.in "$root"/tools/bench/lammps-hertz.in "$work"/
contact=${CONTACT:-linear}
[ "$contact" = linear ] || [ "$contact" = hertz ] || { echo "side_by_side.sh: CONTACT=$contact: use linear or hertz" >&2; exit 2; }
(cd "$work" && python3 "$peers"/xyzr_to_lammps.py "$peers"/pack.xyzr.gz >/dev/null)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
n=20000
peer() {  # executable input np -> "rate cpu%"
  local exe=$1 input=$2 np=$3 out
  if [ "$np" = 1 ]; then
    out=$(cd "$work" && $exe -in "$input" -var nsteps "$steps" -log none -nocite)
  else
    out=$(cd "$work" && mpirun -np "$np" $exe -in "$input" -var nsteps "$steps" -log none -nocite)
  fi
  echo "$out" | awk -v n=$n -v s="$steps" '/^Loop time of/ {r = n*s/$4} /% CPU use with/ {c = $1} END {printf "%.4g %s\n", r, c}'
}
ours() {  # case threads -> "rate cpu%"
  "$bench" --steps "$steps" --runs 1 --threads "$2" --case "$1" --contact "$contact" |
    awk -v t="$2" '$1 == "chanfrac" && $3 == t {gsub(/;/, "", $7); printf "%.4g %.1f%%\n", $4, 100*$4/$7/t}'
}
echo "# machine: $(nproc --all) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'); load before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# $("$bench" --steps 1 --runs 1 --threads 1 --case unbonded | head -1)"
echo "# round engine case threads rate[particle-steps/s] cpu%"
for r in $(seq "$rounds"); do
  for t in 1 2; do
    if [ "$contact" = hertz ]; then
      echo "$r chanfrac hertz $t $(ours unbonded $t)"
      echo "$r lammps hertz $t $(peer lmp lammps-hertz.in $t)"
      continue
    fi
    echo "$r chanfrac unbonded $t $(ours unbonded $t)"
    echo "$r chanfrac bonded $t $(ours bonded $t)"
    echo "$r lammps unbonded $t $(peer lmp lammps-frict.in $t)"
    echo "$r liggghts unbonded $t $(peer liggghts liggghts-frict.in $t)"
  done
done | tee "$work/runs.txt"
echo "# load after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# median over $rounds rounds: engine case threads rate"
sort -k2,2 -k3,3 -k4,4n -k5,5g "$work/runs.txt" |
  awk '{k = $2" "$3" "$4; v[k] = v[k] " " $5; c[k]++} END {for (k in v) {split(substr(v[k], 2), a, " "); print k, a[int((c[k] + 1) / 2)]}}' |
  sort
