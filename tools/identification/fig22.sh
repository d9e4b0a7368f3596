#!/bin/bash
# Pillar profiles at 41.7 MPa with failed bonds by mode (paper Fig. 22; docs/model-identification.md §10):
# the base-case cell (20/40, 8 kg/m2, E 32 GPa, tau 0.75, half-space rock, the identification set's
# settings: data/dem/ident/cell-<r>.toml) of readings a (paper-literal) and d (identified) with bond
# strengths 50 and 500 (in the units of the reading, §2), seed 1, loaded in the set's stages to 41.7 MPa.
#   tools/identification/fig22.sh [OUT]      # OUT default /tmp/ident/fig22; images into docs/images
# CHANFRAC overrides the binary (default build/ci).
set -euo pipefail
cd "$(dirname "$0")/../.."
B=${CHANFRAC:-build/ci/src/cli/chanfrac}
out=${1:-/tmp/ident/fig22}
mkdir -p "$out"
stages='stress_MPa = [2.5, 5, 7.5, 10, 15, 20, 25, 30, 35, 40, 41.7]'
for r in a d; do
  for s in 50 500; do
    mat=reading-$r.mat
    [ "$s" = 50 ] && mat=reading-$r-bond50.mat
    sed -e "s#^materials = .*#materials = \"$PWD/data/materials/$mat\"#" -e "s#^stress_MPa = .*#$stages#" \
      data/dem/ident/cell-$r.toml > "$out/cell-$r-$s.toml"
    /usr/bin/time -f "$r $s: %U s user CPU" "$B" dem cell "$out/cell-$r-$s.toml" --profile-csv --out "$out/$r-$s" \
      > "$out/$r-$s.log"
  done
  # snapshot 011: the 11th stage (41.7 MPa); 000 is the packed cell before loading
  "$B" dem profile-figure --out docs/images --stem fig22-reading-$r \
    --panel "reading $r, bond strength 50 (units of the reading), 41.7 MPa" "$out/$r-50" 011 \
    --panel "reading $r, bond strength 500, 41.7 MPa" "$out/$r-500" 011
done
