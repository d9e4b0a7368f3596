#!/usr/bin/env python3
"""One-case campaign plans from data/plans/v2.toml with some [resolution] keys changed (docs/campaign.md
"Table v2": the interleaved evidence for the v2 settings, and the cost sample).

    python3 tools/identification/v2_variants.py OUTDIR VARIANT 'key=value;key=value' MESH C E TAU CONV SEEDS

writes OUTDIR/VARIANT-<mesh>-c<C>-E<E>-t<TAU>-u<CONV>.toml (prints its path): v2's stages, material and
resolution with the overrides, axes of one (mesh, c, E, tau), seeds SEEDS ("1, 2, 3"), a [conventional]
point at the same tau when CONV is 1, store OUTDIR/VARIANT. Run each with `chanfrac campaign run PLAN
--jobs 1` from the repository root (under /usr/bin/time for CPU seconds). Standard library only.
Used 2026-12-17: variant A = the identification set's rock.face_relaxation 0.1 and
loading.servo_relaxation 0.2, F = v2 as it is (no override); the cost sample = v2 with seed 1:
    python3 tools/identification/v2_variants.py build/tmp/cmp A 'rock.face_relaxation=0.1;loading.servo_relaxation=0.2' 20/40 8 24 0.75 1 '1, 2, 3'
    python3 tools/identification/v2_variants.py build/tmp/cmp F '' 20/40 8 24 0.75 1 '1, 2, 3'
    python3 tools/identification/v2_variants.py build/tmp/v2final S '' 40/70 8 24 0.75 0 1
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    out, var, over, mesh, c, e, tau, conv, seeds = sys.argv[1:10]
    src = (ROOT / "data/plans/v2.toml").read_text()
    head, rest = src.split("[axes]", 1)
    res = rest[rest.index("[resolution]"):]
    for kv in filter(None, over.split(";")):
        k, v = (x.strip() for x in kv.split("=", 1))
        pat = re.compile(r"^" + re.escape(k) + r" = .*$", re.M)
        if not pat.search(res):
            sys.exit(f"{k}: not a [resolution] key of data/plans/v2.toml")
        res = pat.sub(f"{k} = {v}", res)
    stress = re.search(r"^stress_MPa = .*$", rest, re.M).group(0)
    name = f"{var}-{mesh.replace('/', '')}-c{c}-E{e}-t{tau}-u{conv}"
    h = head.replace('store = "data/campaign/v2"', f'store = "{out}/{var}"')
    h = h.replace('output = "data/tables/v2.h5"', f'output = "{out}/{name}.h5"')
    h = h.replace('materials = "../materials/identified.mat"',
                  f'materials = "{ROOT / "data/materials/identified.mat"}"')
    h = re.sub(r"^name = .*$", f'name = "{name}"', h, flags=re.M)
    axes = (f'[axes]\nmesh = ["{mesh}"]\nconcentration_kg_m2 = [{c}]\nmodulus_GPa = [{e}]\n'
            f"tau = [{tau}]\n{stress}\nseeds = [{seeds}]\n\n")
    conventional = f"[conventional]\ntau = [{tau}]\n\n" if conv == "1" else ""
    path = pathlib.Path(out) / f"{name}.toml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(h + axes + conventional + res)
    print(path)


if __name__ == "__main__":
    main()
