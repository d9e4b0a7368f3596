#!/usr/bin/env bash
# Resolution study of the channel-cell DEM scenario (docs/resolution-study.md).
# Runs `chanfrac dem cell` on every config of data/dem/study/ (or the ones named), one at a time,
# niced, and prints one summary line per run: porosity and channel aperture w_f at 10, 30, 50 MPa
# (nearest stage), stages converged, total steps, wall and CPU seconds.
#   tools/resolution_study.sh [--bin PATH] [--out DIR] [CASE ...]     CASE = config name without .toml
# Defaults: --bin build/study/src/cli/chanfrac (release preset), --out build/study/runs.
# Summary: DIR/summary.csv (appended; one line per run).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin="$here/build/study/src/cli/chanfrac"
out="$here/build/study/runs"
cases=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --bin) bin="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n 2,8p "$0"; exit 0 ;;
    *) cases+=("$1"); shift ;;
  esac
done
[[ -x "$bin" ]] || { echo "resolution_study: no chanfrac binary at $bin (cmake --preset release -B build/study && cmake --build build/study --target chanfrac)" >&2; exit 2; }
if [[ ${#cases[@]} -eq 0 ]]; then
  for f in "$here"/data/dem/study/*.toml; do cases+=("$(basename "$f" .toml)"); done
fi
mkdir -p "$out"
summary="$out/summary.csv"
[[ -s "$summary" ]] || echo "case,phi10,wf10_mm,phi30,wf30_mm,phi50,wf50_mm,stages,converged,steps,wall_s,cpu_s" > "$summary"
for name in "${cases[@]}"; do
  cfg="$here/data/dem/study/$name.toml"
  [[ -f "$cfg" ]] || { echo "resolution_study: no config $cfg" >&2; exit 2; }
  dir="$out/$name"
  mkdir -p "$dir"
  /usr/bin/time -f "%e %U" -o "$dir/time.txt" nice -n 5 "$bin" dem cell "$cfg" --out "$dir" > "$dir/log.txt" 2>&1 \
    || { echo "$name: chanfrac failed (see $dir/log.txt)" >&2; continue; }
  read -r wall cpu < "$dir/time.txt"
  line=$(awk -F, -v name="$name" -v wall="$wall" -v cpu="$cpu" '
    NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    $1 == 0 { next }
    { s = $col["target_stress_MPa"]; n += 1; conv += $col["converged"]; steps += $col["steps"]
      for (k = 0; k < 3; ++k) { t = 10 + 20 * k; d = (s > t ? s - t : t - s)
        if (!(k in best) || d < best[k]) { best[k] = d; phi[k] = $col["porosity"]; wf[k] = $col["channel_aperture_mm"] } } }
    END { printf "%s", name
          for (k = 0; k < 3; ++k) { if (k in best && best[k] < 2.5) printf ",%.4f,%.4f", phi[k], wf[k]; else printf ",," }
          printf ",%d,%d,%d,%s,%s\n", n, conv, steps, wall, cpu }' "$dir/stages.csv")
  echo "$line" | tee -a "$summary"
done
