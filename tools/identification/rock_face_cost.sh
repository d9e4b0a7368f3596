#!/bin/bash
# Cost per point at the v2 settings (issue 14, docs/rock-face.md §5): the half-space production cell
# (data/dem/ident/cell-d-v2.toml, reading d) against the same case with bonded plates
# (data/dem/cell-production.toml with identified.mat, v2's servo relaxation, platen travel and stages),
# each also with max_steps_per_stage = 1 (setup and measurements only); three interleaved rounds, user
# CPU per run appended to $OUT/cost-times.txt. One run at a time.
#   tools/identification/rock_face_cost.sh
cd "$(dirname "$0")/../.."
B=${CHANFRAC:-build/ci/src/cli/chanfrac}
OUT=${OUT:-/tmp/rockface}
mkdir -p "$OUT"
MAT="$PWD/data/materials"
sed -e "s#\"../../materials/#\"$MAT/#" data/dem/ident/cell-d-v2.toml > "$OUT/cost-hs-d.toml"
sed -e "s#\"../materials/paper.mat\"#\"$MAT/identified.mat\"#" \
    -e 's/^platen_max_speed_m_s = 0.5/platen_max_travel_per_step = 3.7e-4/' \
    -e 's/^servo_relaxation = 0.2/servo_relaxation = 0.1/' \
    -e 's/^stress_MPa = .*/stress_MPa = [2.5, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50, 55, 60]/' \
    data/dem/cell-production.toml > "$OUT/cost-bonded-d.toml"
for c in cost-hs-d cost-bonded-d; do
  sed -e 's/^max_steps_per_stage = 20000/max_steps_per_stage = 1/' "$OUT/$c.toml" > "$OUT/$c-setup.toml"
done
for round in 1 2 3; do
  for c in cost-hs-d cost-bonded-d cost-hs-d-setup cost-bonded-d-setup; do
    /usr/bin/time -f "$c round $round user %U wall %e" -a -o "$OUT/cost-times.txt" \
      "$B" dem cell "$OUT/$c.toml" --out "$OUT/cost-r$round-$c" > "$OUT/cost-r$round-$c.log" 2>&1
  done
done
cat "$OUT/cost-times.txt"
