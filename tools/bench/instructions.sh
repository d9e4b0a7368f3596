#!/bin/bash
# Instructions per particle-step on the reference pack, by callgrind (deterministic: the load of the machine
# does not enter). Two runs of different length; the difference removes set-up, input parsing and exit.
#
# Usage: tools/bench/instructions.sh chanfrac BENCH_DEM [CASE] [CONTACT]   CASE unbonded|bonded, CONTACT linear|hertz
#        tools/bench/instructions.sh lammps [INPUT]                        INPUT lammps-frict.in (default) or
#                                                                          tools/bench/lammps-hertz.in
# chanfrac: bench_dem --steps 60 minus --steps 20 (one thread); LAMMPS: nsteps 40 minus nsteps 0 (one process).
# Prints "ENGINE CASE instructions_per_particle_step". Needs valgrind (and lmp for LAMMPS). Minutes, not a test.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
peers=$(cd "$root/../shared/bench" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
total() { callgrind_annotate "$1" | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}'; }
n=20000
case ${1:-} in
chanfrac)
  bench=$2 case_=${3:-unbonded} contact=${4:-linear}
  for s in 20 60; do
    valgrind --tool=callgrind --callgrind-out-file="$work/cg.$s" "$bench" --steps $s --runs 1 --threads 1 \
      --case "$case_" --contact "$contact" >/dev/null 2>&1
  done
  echo "chanfrac $case_-$contact $(awk -v a="$(total "$work/cg.60")" -v b="$(total "$work/cg.20")" -v n=$n \
    'BEGIN {printf "%.1f", (a - b) / (40 * n)}')"
  ;;
lammps)
  input=${2:-$peers/lammps-frict.in}
  cp "$input" "$work/in.lmp"
  (cd "$work" && python3 "$peers/xyzr_to_lammps.py" "$peers/pack.xyzr.gz" >/dev/null)
  for s in 0 40; do
    (cd "$work" && valgrind --tool=callgrind --callgrind-out-file="$work/cg.$s" lmp -in in.lmp -var nsteps $s \
      -log none -nocite >/dev/null 2>&1)
  done
  echo "lammps $(basename "$input") $(awk -v a="$(total "$work/cg.40")" -v b="$(total "$work/cg.0")" -v n=$n \
    'BEGIN {printf "%.1f", (a - b) / (40 * n)}')"
  ;;
*)
  sed -n '2,9p' "$0" >&2
  exit 2
  ;;
esac
