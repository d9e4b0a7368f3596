#!/usr/bin/env python3
"""Per-seed numbers of the rock-E store (data/plans/rock-E.toml, issue 14, docs/rock-face.md): w_f, the sag
(pillar - channel aperture) and K at fixed tau nodes for E 16 and 40 GPa at 10 / 30 / 50 MPa, with the
significance rule of docs/model-identification.md §1 (|d| > 2 sqrt((s1^2 + s2^2)/n)). K from
`chanfrac conductivity` (the one home of Eqs. 5-12), as tools/identification/score.py does.

  CHANFRAC=build/ci/src/cli/chanfrac python3 tools/identification/rock_e_seeds.py [STORE]"""
import json
import math
import os
import subprocess
import sys

STORE = sys.argv[1] if len(sys.argv) > 1 else "data/campaign/ident/rock-E"
EXE = os.environ.get("CHANFRAC", "build/ci/src/cli/chanfrac")
STRESSES = (10e6, 30e6, 50e6)


def load(path):
    cols, rows = None, {}
    for line in open(path):
        f = line.split()
        if not f:
            continue
        if f[0] == "columns":
            cols = f[1:]
        elif cols and len(f) == len(cols) and f[0][0].isdigit():
            r = dict(zip(cols, map(float, f)))
            rows[r["stress_Pa"]] = r
    return rows


def K(phi, w_m, tau):
    out = subprocess.run([EXE, "conductivity", "--porosity", repr(phi), "--aperture-mm", repr(w_m * 1e3), "--mesh",
                          "20/40", "--tau", repr(tau), "--format", "json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)["K_um2_cm"]


def stats(xs):
    m = sum(xs) / len(xs)
    return m, math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1))


def row(label, a, b, fmt):
    (m1, s1), (m2, s2) = stats(a), stats(b)
    bound = 2 * math.sqrt((s1 ** 2 + s2 ** 2) / len(a))
    d = m2 - m1
    paired = [y - x for x, y in zip(a, b)]
    print(f"| {label} | {fmt % m1} ± {fmt % s1} | {fmt % m2} ± {fmt % s2} | {100 * d / m1:+.2f} % "
          f"({', '.join('%+.2f' % (100 * p / x) for p, x in zip(paired, a))} %) | "
          f"{'yes' if abs(d) > bound else 'no'} (|Δ| {fmt % abs(d)} vs {fmt % bound}) |")


pts = {}
for e in (16, 40):
    for t in ("0.1", "0.2", "0.3", "0.75"):
        for s in (1, 2, 3):
            pts[(e, t, s)] = load(os.path.join(STORE, f"m20-40_c8_E{e}_t{t}_s{s}.point"))
print("| quantity | E 16 (mean ± sd, 3 seeds) | E 40 | E 40 vs 16 (per seed) | significant |")
print("|---|---|---|---|---|")
for sg in STRESSES:
    g = lambda e, t, key: [pts[(e, t, s)][sg][key] for s in (1, 2, 3)]
    row(f"w_f [mm], τ 0.75, {sg / 1e6:g} MPa", [1e3 * x for x in g(16, "0.75", "channel_aperture_m")],
        [1e3 * x for x in g(40, "0.75", "channel_aperture_m")], "%.4f")
    sag = lambda e: [1e3 * (p - c) for p, c in zip(g(e, "0.75", "pillar_aperture_m"), g(e, "0.75", "channel_aperture_m"))]
    row(f"sag [mm], τ 0.75, {sg / 1e6:g} MPa", sag(16), sag(40), "%.4f")
    for t in ("0.1", "0.2", "0.3"):
        k = lambda e: [K(p, w, float(t)) for p, w in zip(g(e, t, "porosity"), g(e, t, "channel_aperture_m"))]
        row(f"K [µm²·cm], τ {t}, {sg / 1e6:g} MPa", k(16), k(40), "%.4g")
