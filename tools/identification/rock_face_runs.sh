#!/bin/bash
# The rock-face studies of issue 14 (docs/rock-face.md, "Issue-14 must-shows"): one `dem cell` at a
# time, configs derived from the committed cells by key substitution, outputs under $OUT/<case>/
# (stages.csv, profile.csv, cell.json) and one line per run in $OUT/times.txt (user CPU, wall, rc).
#   tools/identification/rock_face_runs.sh backing   # bonded production cell, platen/pressure x E 16/40 x seed 1-3
#   tools/identification/rock_face_runs.sh backing-fine  # pressure backing in 0.25 MPa stages to 5 MPa
#   tools/identification/rock_face_runs.sh backing-thick # pressure backing on 17-layer plates to 50 MPa, seeds 1-3 x E 16/40
#   tools/identification/rock_face_runs.sh radius    # bonded production cell, rock R 1 ... 0.2 mm (fitted), seed 1
#   tools/identification/rock_face_runs.sh face      # reading d, v2 settings: face_update_interval, face_relaxation
#   tools/identification/rock_face_runs.sh settings  # reading d, v2 settings: threshold, damping, density scaling, stages, travel
# CHANFRAC overrides the binary (default build/ci), OUT the output root (default /tmp/rockface).
# A finished case (stages.csv present) is skipped, so a killed study resumes.
cd "$(dirname "$0")/../.."
B=${CHANFRAC:-build/ci/src/cli/chanfrac}
OUT=${OUT:-/tmp/rockface}
mkdir -p "$OUT"
MAT="$PWD/data/materials"

# run CASE CONFIG-FILE: one cell, timed
run() {
  local name=$1 cfg=$2
  [ -f "$OUT/$name/stages.csv" ] && { echo "skip $name"; return; }
  echo "=== $(date -u +%H:%M:%S) $name"
  /usr/bin/time -f "$name user %U wall %e" -a -o "$OUT/times.txt" \
    "$B" dem cell "$cfg" --out "$OUT/$name" > "$OUT/$name.log" 2>&1 || echo "!!! $name exited $?"
}

# bonded production cell with substitutions: seed, E, backing, rock radius
bonded() {  # name seed E backing radius [stress list] [plate layers]
  local cfg=$OUT/$1.toml
  local stages=${6:-"{ start = 2.5, step = 2.5, max = 60 }"}
  sed -e "s/^seed = 1/seed = $2/" -e "s/^modulus_GPa = 32/modulus_GPa = $3/" \
      -e "s/^stress_MPa = .*/stress_MPa = $stages/" -e "s/^plate_layers = 3/plate_layers = ${7:-3}/" \
      -e "s/^radius_mm = 0.5 /radius_mm = $5 /" -e "s/^radius_mm = 0.5$/radius_mm = $5/" \
      -e "s#\"../materials/#\"$MAT/#" data/dem/cell-production.toml > "$cfg"
  [ "$4" = pressure ] && sed -i -e 's/^\[rock\]$/[rock]\nbacking = "pressure"/' "$cfg"
  run "$1" "$cfg"
}

# reading d at the v2 plan's resolution on the base case (data/dem/ident/cell-d-v2.toml) with one key changed
faced() {  # name E key value
  local cfg=$OUT/$1.toml
  sed -e "s#\"../../materials/#\"$MAT/#" -e "s/^modulus_GPa = 32/modulus_GPa = $2/" \
    data/dem/ident/cell-d-v2.toml > "$cfg"
  [ -n "$3" ] && sed -i -e "s/^$3 = .*/$3 = $4/" "$cfg"
  run "$1" "$cfg"
}

case $1 in
  backing)
    for s in 1 2 3; do for e in 16 40; do for b in platen pressure; do
      bonded "bk-$b-E$e-s$s" $s $e $b 0.5
    done; done; done ;;
  backing-fine)  # pressure backing in 0.25 MPa stages up to 5 MPa (the 3-layer plate breaks at 2.75)
    for s in 1 2 3; do for e in 16 40; do
      bonded "bkf-pressure-E$e-s$s" $s $e pressure 0.5 "{ start = 0.25, step = 0.25, max = 5 }"
    done; done ;;
  backing-thick)  # pressure backing on 17-layer plates (10.0 mm; the 3-layer plate's failure load x (t/2.1 mm)^2 > 50 MPa), to 50 MPa
    for s in 1 2 3; do for e in 16 40; do
      bonded "bkt-pressure-E$e-s$s" $s $e pressure 0.5 "{ start = 2.5, step = 2.5, max = 50 }" 17
    done; done ;;
  radius)  # the half-space run of the same case (reading a, docs/rock-face.md) first, then the radii
    sed -e "s#\"../materials/#\"$MAT/#" data/dem/cell-half-space.toml > "$OUT/hs-a.toml"
    run hs-a "$OUT/hs-a.toml"
    for r in 1 0.75 0.5 0.3333333333 0.25 0.2; do bonded "R$r" 1 32 platen $r; done ;;
  face)  # E 32 (the base case) and E 10 (the plan's softest rock: the tightest relaxation bound)
    for e in 32 10; do
      faced "d-v2-E$e-base" $e
      for n in 1 50; do faced "d-v2-E$e-n$n" $e face_update_interval $n; done
      for w in 0.02 0.1; do faced "d-v2-E$e-w$w" $e face_relaxation $w; done
    done ;;
  settings)  # the other settings of DESIGN §5 on the same cell (E 32): threshold, damping, density scaling, stage size, platen travel
    faced d-v2-E32-unb0.001 32 unbalanced_threshold 1e-3
    faced d-v2-E32-damp0.2 32 damping 0.2
    faced d-v2-E32-nods 32 density_scaling false
    faced d-v2-E32-travelhalf 32 platen_max_travel_per_step 1.85e-4
    faced d-v2-E32-stages2.5 32 stress_MPa "{ start = 2.5, step = 2.5, max = 60 }" ;;
  *) echo "usage: $0 backing|backing-fine|backing-thick|radius|face|settings" >&2; exit 2 ;;
esac
echo "=== $(date -u +%H:%M:%S) done"
