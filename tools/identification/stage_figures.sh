#!/bin/bash
# Per-reading pictures of the identification set (issue 16 "Pictures"; docs/model-identification.md §8.9):
# porosity, channel aperture w_f, conductivity K, proppant bond failures in tension and in shear, and the
# pillar radius against closure stress, one curve per point of a series, the mean over its seeds with
# ± one sample standard deviation as error bars, from the committed stores data/campaign/ident/*
# (`chanfrac dem stages-figure`: K by Eqs. 6-12 with the sieve d_ave and the nominal tau, as score.py).
#   tools/identification/stage_figures.sh [OUT]   # OUT default /tmp/ident/stages; PNGs into docs/images
# CHANFRAC overrides the binary (default build/ci). No DEM runs: it reads the stores only.
set -euo pipefail
cd "$(dirname "$0")/../.."
B=${CHANFRAC:-build/ci/src/cli/chanfrac}
out=${1:-/tmp/ident/stages}
mkdir -p "$out"
S=data/campaign/ident
base=m20-40_c8_E32_t0.75

declare -A NAME=([a]="reading a (paper as printed)" [b]="reading b (bonds in kPa)"
                 [c]="reading c (E_c in GPa)" [d]="reading d (identified: Hertz-Mindlin, 85 GPa)")
declare -A UNIT=([a]="MPa" [b]="kPa" [c]="MPa" [d]="strength S: failure strain S/500 x 0.59 %")

# draw STEM TITLE (LABEL STORE KEY)...
draw() {
  local stem=$1 title=$2
  shift 2
  local args=()
  while (($#)); do
    args+=(--curve "$1" "$2" "$3")
    shift 3
  done
  "$B" dem stages-figure "${args[@]}" --title "$title" --out "$out" --stem "$stem" >"$out/$stem.log"
  cp "$out/$stem.png" docs/images/
}

tau_curves() { # STORE [TAU...]: sets targs to the curves of the time-ratio series (default: all six)
  local store=$1
  shift
  (($#)) || set -- 0.03 0.1 0.3 0.5 0.75 1.01
  targs=()
  for t in "$@"; do targs+=("tau $t" "$store" "m20-40_c8_E32_t$t"); done
}

for r in a b c d; do
  n=${NAME[$r]}
  draw ident-$r-conc "$n, half-space rock, paper-radius grains: concentration series (20/40, E 32 GPa, tau 0.75)" \
    "6 kg/m2" $S/$r m20-40_c6_E32_t0.75 "8 kg/m2" $S/$r $base "10 kg/m2" $S/$r m20-40_c10_E32_t0.75
  tau_curves $S/$r
  draw ident-$r-tau "$n, paper-radius grains: time-ratio series at fixed r = 5 mm (20/40, 8 kg/m2, E 32 GPa)" \
    "${targs[@]}"
  draw ident-$r-mesh "$n, paper-radius grains: mesh series (8 kg/m2, E 32 GPa, tau 0.75)" \
    "20/40" $S/$r $base "30/50" $S/$r m30-50_c8_E32_t0.75 "40/70" $S/$r m40-70_c8_E32_t0.75
  draw ident-$r-bond "$n, paper-radius grains: bond strengths in the units of the reading (${UNIT[$r]})" \
    "strength 50" $S/$r-bond50 $base "strength 70" $S/$r-bond70 $base "strength 80" $S/$r-bond80 $base \
    "strength 500" $S/$r $base
done

# Variants of the identified reading: sieve-diameter grains (§8.6.1-8.6.2) and the fixed-side geometry (§8.5)
draw ident-d-sieve-conc "reading d, sieve-diameter grains: concentration series (20/40, E 32 GPa, tau 0.75)" \
  "6 kg/m2" $S/d-sieve m20-40_c6_E32_t0.75 "8 kg/m2" $S/d-sieve $base "10 kg/m2" $S/d-sieve m20-40_c10_E32_t0.75
# (fixed side: tau 0.03 cannot be built, r 1.30 mm < the largest grain diameter; its points are failed)
for v in d-sieve d-fixedside; do
  if [ $v = d-sieve ]; then tau_curves $S/$v; else tau_curves $S/$v 0.1 0.3 0.5 0.75 1.01; fi
  case $v in
    d-sieve) t="reading d, sieve-diameter grains: time-ratio series at fixed r = 5 mm (20/40, 8 kg/m2, E 32 GPa)" ;;
    *) t="reading d, paper-radius grains: time-ratio series at fixed cell side l = 13.54 mm (20/40, 8 kg/m2, E 32 GPa)" ;;
  esac
  draw ident-$v-tau "$t" "${targs[@]}"
done
if [ -d $S/c-sieve ]; then
  draw ident-c-sieve-conc "reading c, sieve-diameter grains: concentration series (20/40, E 32 GPa, tau 0.75)" \
    "6 kg/m2" $S/c-sieve m20-40_c6_E32_t0.75 "8 kg/m2" $S/c-sieve $base "10 kg/m2" $S/c-sieve m20-40_c10_E32_t0.75
  tau_curves $S/c-sieve
  draw ident-c-sieve-tau "reading c, sieve-diameter grains: time-ratio series at fixed r = 5 mm (20/40, 8 kg/m2, E 32 GPa)" \
    "${targs[@]}"
fi
ls -l docs/images/ident-*.png
