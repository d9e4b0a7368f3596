#!/usr/bin/env python3
"""Writes the identification set's campaign plans (docs/model-identification.md §3).

    python3 tools/identification/make_plans.py [--seeds N]     (from the repository root)

One plan per reading x grain size x series under data/plans/ident/, named
<reading>[-sieve]-<series>.toml; the series of a reading share one store,
data/campaign/ident/<reading>[-sieve] (a point is keyed by mesh, c, E, tau, seed and its hash by the
resolution and stages, so the base case computed by one series is reused by the others). The Fig. 21
bond-strength series has other materials and so its own stores, data/campaign/ident/<reading>[-sieve]-bondS.
Rock: the elastic half-space of data/dem/cell-half-space.toml (docs/rock-face.md), E the point's modulus.
Run each with `chanfrac campaign run PLAN --jobs 1` (tools/identification/run_set.sh). Standard library.
"""
import argparse
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
PLANS = ROOT / "data" / "plans" / "ident"

STAGES = "[2.5, 5, 7.5, 10, 15, 20, 25, 30, 35, 40, 41.4, 45, 50, 55, 60]"
# The platen speed limit per step over the mean proppant radius: 3.7e-4 is 0.50 m/s for reading a at
# 20/40 paper-radius (Δt 4.646e-7 s, r̄ 0.63 mm), the m/s limit of the production cell, so every reading
# and grain size closes the same radii per step (docs/model-identification.md §7).
RESOLUTION = """[resolution]
# The half-space cell of data/dem/cell-half-space.toml (docs/rock-face.md), with the platen speed limit
# per step over the mean grain radius (docs/model-identification.md §7; 3.7e-4 = 0.50 m/s for reading a).
rock.model = "half-space"
rock.poisson_ratio = 0.25
rock.face_grid = 64
rock.face_update_interval = 10
rock.face_relaxation = {omega}
cell.pillar_radius_mm = 5.0
cell.pillar_height_mm = 6.0
proppant.bond_gap_ratio = 0.1
loading.servo_tolerance = 0.005
loading.unbalanced_threshold = 1e-2
loading.max_steps_per_stage = 20000
loading.check_interval = 100
loading.servo_relaxation = 0.2
loading.platen_max_travel_per_step = 3.7e-4
loading.damping = 0.7
loading.density_scaling = true
loading.timestep_safety = 0.8
threads = 1
pack.growth_stages = 6
pack.relax_ratio = 1e-2
pack.max_steps_per_stage = 5000
pack.max_final_steps = 20000
"""

# Face relaxation per reading. The face update u <- u + w (K p - u) of a grain of contact stiffness k on an
# element of self-compliance C contracts only if w (1 + k C) < 2 (C = 4 ln(1 + sqrt 2)/(pi E* h) per h^2 of
# pressure: 1.6e-7 m/N at E 32 GPa, h = 0.21 mm; 3.1e-7 at E 16). Readings a, b (k = 2 D E_c = 2.1e5 N/m,
# k C = 0.03-0.07) keep the setting of docs/rock-face.md, 0.5; reading c (k = 2.1e8 N/m, k C = 34-67)
# needs w < 0.03: 0.02 (base case: w_f within 0.01 % of w = 0.05, 0.5 oscillates with unbalanced ratio 1.5
# and never converges); reading d (Hertz, tangent k ~ 1.3e7 N/m at 80 N, k C up to ~10) 0.1. The converged
# state does not depend on w (the fixed point u = K p); only its stability and speed do.
OMEGA = {"a": 0.5, "b": 0.5, "c": 0.02, "d": 0.1}

# series -> (mesh, concentration, modulus, tau, material suffix)
SERIES = {
    "conc": (["20/40"], [6, 8, 10], [32], [0.75], ""),
    "tau": (["20/40"], [8], [32], [0.03, 0.1, 0.3, 0.5, 0.75, 1.01], ""),
    "modulus": (["20/40"], [8], [16, 24, 32, 40], [0.75], ""),
    "mesh": (["40/70", "30/50", "20/40"], [8], [32], [0.75], ""),
    "bond50": (["20/40"], [8], [32], [0.75], "-bond50"),
    "bond70": (["20/40"], [8], [32], [0.75], "-bond70"),
    "bond80": (["20/40"], [8], [32], [0.75], "-bond80"),
    # the tau geometry at a fixed cell side l = 13.54 mm (r = 5 mm at tau 0.75; protocol §2), its own store
    "tau-fixedside": (["20/40"], [8], [32], [0.03, 0.1, 0.3, 0.5, 0.75, 1.01], ""),
}
FIXED_SIDE = """cell.geometry = "fixed-side"
cell.side_mm = 13.54
"""


def plan(reading, sieve, series, seeds):
    mesh, conc, mod, tau, suffix = SERIES[series]
    grain = "sieve-diameter" if sieve else "paper-radius"
    resolution = RESOLUTION.format(omega=OMEGA[reading])
    if series == "tau-fixedside":
        resolution = resolution.replace("cell.pillar_radius_mm = 5.0\n", FIXED_SIDE)
    tag = reading + ("-sieve" if sieve else "")
    store = tag + suffix + ("-fixedside" if series == "tau-fixedside" else "")
    name = f"ident-{tag}-{series}"
    lst = lambda v: "[" + ", ".join(str(x) if not isinstance(x, str) else f'"{x}"' for x in v) + "]"
    return f"""# Model identification (docs/model-identification.md §3), reading {reading}, grain size {grain},
# series "{series}". Made by tools/identification/make_plans.py; run from the repository root:
#   chanfrac campaign run data/plans/ident/{tag}-{series}.toml --jobs 1
name = "{name}"
output = "build/ident/{name}.h5"
store = "data/campaign/ident/{store}"
materials = "../../materials/reading-{reading}{suffix}.mat"
grain_size = "{grain}"
rock_model = "elastic half-space faces (docs/rock-face.md), E = the point's modulus, nu 0.25, 64 x 64 face grid"
geometry = "periodic square cell of side l from tau (Eq. 5), central pillar r = 5 mm, h0 = 6 mm"

[axes]
mesh = {lst(mesh)}
concentration_kg_m2 = {lst(conc)}
modulus_GPa = {lst(mod)}
tau = {lst(tau)}
stress_MPa = {STAGES}
seeds = {seeds}

{resolution}"""


def cell_config(reading, sieve):
    """The base case of the set as a `chanfrac dem cell` config (timing, the P4 overlaps)."""
    tag = reading + ("-sieve" if sieve else "")
    rmin, rmax = (0.21, 0.42) if sieve else (0.42, 0.84)
    res = RESOLUTION.format(omega=OMEGA[reading]).split("\n", 3)[3]  # the keys without the table header and its comment
    groups = {}
    for ln in res.splitlines():
        if "=" not in ln:
            continue
        k, v = (x.strip() for x in ln.split("=", 1))
        sec, _, leaf = k.rpartition(".")
        groups.setdefault(sec, []).append(f"{leaf} = {v}")
    body = "\n".join(groups.pop(""))
    for sec, keys in groups.items():
        extra = ""
        if sec == "proppant":
            extra = f"radius_min_mm = {rmin}\nradius_max_mm = {rmax}\nconcentration_kg_m2 = 8\n"
        if sec == "rock":
            extra = "modulus_GPa = 32\n"
        if sec == "loading":
            extra = f"stress_MPa = {STAGES}\n"
        if sec == "cell":
            extra = "tau = 0.75\n"
        body += f"\n\n[{sec}]\n" + extra + "\n".join(keys)
    return f"""# Model identification, the base case of the set (20/40, 8 kg/m2, E 32 GPa, tau 0.75) of reading
# {reading}, {"sieve-diameter" if sieve else "paper-radius"} grains, with the plans' resolution and stages
# (tools/identification/make_plans.py): for timing and the P4 contact overlaps (stages.csv overlap_p99).
#   chanfrac dem cell data/dem/ident/cell-{tag}.toml --out /tmp/ident/p4/{tag}-s1
seed = 1
materials = "../../materials/reading-{reading}.mat"
{body}
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=3)
    a = ap.parse_args()
    PLANS.mkdir(parents=True, exist_ok=True)
    for reading in "abcd":
        for sieve in (False, True):
            for series in SERIES:
                tag = reading + ("-sieve" if sieve else "")
                (PLANS / f"{tag}-{series}.toml").write_text(plan(reading, sieve, series, a.seeds))
            cells = ROOT / "data" / "dem" / "ident"
            cells.mkdir(parents=True, exist_ok=True)
            (cells / f"cell-{tag}.toml").write_text(cell_config(reading, sieve))


if __name__ == "__main__":
    main()
