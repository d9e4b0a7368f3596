#!/usr/bin/env python3
"""Tables of the issue-14 rock-face studies (docs/rock-face.md) from tools/identification/rock_face_runs.sh
outputs (OUT/<case>/stages.csv).

  python3 tools/identification/rock_face_tables.py backing [OUT]   # platen vs pressure, E 16 vs 40, seeds 1-3
  python3 tools/identification/rock_face_tables.py backing-fine|backing-thick [OUT]   # pressure: 0.25 MPa stages / 17 layers
  python3 tools/identification/rock_face_tables.py face [OUT]      # face settings vs the v2 base
  python3 tools/identification/rock_face_tables.py radius [OUT]    # bonded rock-radius series (+ csv for gnuplot)

Significance (docs/model-identification.md §1 rule 3): |d| > 2 sqrt((s1^2 + s2^2)/n)."""
import csv
import math
import os
import sys

STRESSES = (10.0, 30.0, 50.0)


def stages(out, case):
    path = os.path.join(out, case, "stages.csv")
    if not os.path.exists(path):
        return None
    return {float(r["target_stress_MPa"]): r for r in csv.DictReader(open(path))}


def val(rows, s, key):
    r = rows.get(s) if rows else None
    if r is None:
        return math.nan
    v = float(r[key])
    return v


def sag(rows, s):
    return val(rows, s, "pillar_aperture_mm") - val(rows, s, "channel_aperture_mm")


def mean_sd(xs):
    xs = [x for x in xs if not math.isnan(x)]
    if not xs:
        return math.nan, math.nan, 0
    m = sum(xs) / len(xs)
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else math.nan
    return m, sd, len(xs)


def significant(a, b):
    (m1, s1, n1), (m2, s2, n2) = mean_sd(a), mean_sd(b)
    n = min(n1, n2)
    bound = 2 * math.sqrt((s1 ** 2 + s2 ** 2) / n) if n else math.nan
    return m2 - m1, bound, abs(m2 - m1) > bound


def backing(out, prefix="bk", backings=("platen", "pressure"), stresses=STRESSES):
    seeds = (1, 2, 3)
    for b in backings:
        print(f"\n## backing = {b}")
        print("| σ [MPa] | w_f E 16 [mm] | w_f E 40 [mm] | E 40 − 16 [mm] (paired per seed) | significant (2√((s1²+s2²)/n)) "
              "| sag E 16 / 40 [mm] | φ E 16 / 40 | rock bond failures E 16 / 40 (mean) | converged stages ≤ σ |")
        print("|---|---|---|---|---|---|---|---|---|")
        runs = {(e, s): stages(out, f"{prefix}-{b}-E{e}-s{s}") for e in (16, 40) for s in seeds}
        for sg in stresses:
            w = {e: [val(runs[(e, s)], sg, "channel_aperture_mm") for s in seeds] for e in (16, 40)}
            sa = {e: [sag(runs[(e, s)], sg) for s in seeds] for e in (16, 40)}
            ph = {e: [val(runs[(e, s)], sg, "porosity") for s in seeds] for e in (16, 40)}
            rf = {e: [val(runs[(e, s)], sg, "rock_tensile_failures") + val(runs[(e, s)], sg, "rock_shear_failures")
                      for s in seeds] for e in (16, 40)}
            conv = {e: sum(int(r["converged"]) for s in seeds if runs[(e, s)]
                           for t, r in runs[(e, s)].items() if 0 < t <= sg) for e in (16, 40)}
            tot = {e: sum(1 for s in seeds if runs[(e, s)] for t in runs[(e, s)] if 0 < t <= sg) for e in (16, 40)}
            d, bound, sig = significant(w[16], w[40])
            paired = [b_ - a_ for a_, b_ in zip(w[16], w[40])]
            pm, psd, _ = mean_sd(paired)
            ms = lambda xs: "%.4f ± %.4f" % mean_sd(xs)[:2]
            print(f"| {sg:g} | {ms(w[16])} | {ms(w[40])} | {pm:+.4f} ± {psd:.4f} ({', '.join('%+.4f' % p for p in paired)}) "
                  f"| {'yes' if sig else 'no'} (|Δ| {abs(d):.4f} vs {bound:.4f}) | {mean_sd(sa[16])[0]:.4f} / {mean_sd(sa[40])[0]:.4f} "
                  f"| {mean_sd(ph[16])[0]:.4f} / {mean_sd(ph[40])[0]:.4f} | {mean_sd(rf[16])[0]:.0f} / {mean_sd(rf[40])[0]:.0f} "
                  f"| {conv[16]}/{tot[16]}, {conv[40]}/{tot[40]} |")


def per_run(out, prefix):
    """One line per run: the first stage, the last recorded stage, rock bond failures, closure."""
    print("| run | rock bonds failed at 2.5 MPa (tensile + shear) | w_f / pillar aperture at 2.5 MPa [mm] "
          "| converged stages | last recorded stage [MPa] | rock bonds failed there |")
    print("|---|---|---|---|---|---|")
    for c in sorted(os.listdir(out)):
        rows = stages(out, c) if c.startswith(prefix) else None
        if not rows:
            continue
        last = max(rows)
        rf = lambda s: int(val(rows, s, "rock_tensile_failures") + val(rows, s, "rock_shear_failures"))
        conv = sum(int(r["converged"]) for t, r in rows.items() if t > 0)
        print(f"| {c} | {rf(2.5)} | {val(rows, 2.5, 'channel_aperture_mm'):.3f} / {val(rows, 2.5, 'pillar_aperture_mm'):.3f} "
              f"| {conv}/{len(rows) - 1} | {last:g} | {rf(last)} |")


def backing_fine(out):
    """Pressure backing in small stages: the elastic sag before the plate breaks, per run and E."""
    print("| run | sag at 0.5 / 1.0 / 1.5 / 2.0 MPa [mm] | sag / σ (mean of 0.5–1.5 MPa) [µm/MPa] "
          "| first stage with rock bond failures [MPa] (count) | plate caves in at [MPa] (w_f there [mm]) |")
    print("|---|---|---|---|---|")
    per_e = {}
    for c in sorted(os.listdir(out)):
        rows = stages(out, c) if c.startswith("bkf-") else None
        if not rows:
            continue
        sags = [sag(rows, s) for s in (0.5, 1.0, 1.5, 2.0)]
        slope = sum(x / s for x, s in zip(sags[:3], (0.5, 1.0, 1.5))) / 3 * 1e3  # before any bond fails
        per_e.setdefault(c.split("-")[2], []).append(slope)
        rf = lambda s: val(rows, s, "rock_tensile_failures") + val(rows, s, "rock_shear_failures")
        first = next((s for s in sorted(rows) if s > 0 and rf(s) > 0), math.nan)
        cave = next((s for s in sorted(rows) if s > 0 and val(rows, s, "channel_aperture_mm") <
                     0.5 * val(rows, s, "pillar_aperture_mm")), math.nan)
        print(f"| {c} | {' / '.join('%.4f' % x for x in sags)} | {slope:.1f} | {first:g} ({rf(first):.0f}) "
              f"| {cave:g} ({val(rows, cave, 'channel_aperture_mm'):.3f}) |")
    for e, xs in per_e.items():
        m, sd, n = mean_sd(xs)
        print(f"| {e} | | {m:.2f} ± {sd:.2f} (n {n}) | | |")
    backing(out, "bkf", ("pressure",), (1.0, 2.0))


def face(out):
    cases = [c for c in sorted(os.listdir(out)) if c.startswith("d-v2-") and os.path.isdir(os.path.join(out, c))
             and os.path.exists(os.path.join(out, c, "stages.csv"))]
    print("| case | σ [MPa] | φ | w_f [mm] | Δφ vs base | Δw_f vs base | closure 6 mm − w_f: Δ vs base | sag [mm] (Δ vs base) "
          "| face residual [mm] | loading steps | converged |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for c in cases:
        rows = stages(out, c)
        base = stages(out, c.rsplit("-", 1)[0] + "-base")
        steps = sum(int(r["steps"]) for r in rows.values())
        conv = sum(int(r["converged"]) for t, r in rows.items() if t > 0)
        for sg in STRESSES:
            p, w = val(rows, sg, "porosity"), val(rows, sg, "channel_aperture_mm")
            pb, wb = val(base, sg, "porosity"), val(base, sg, "channel_aperture_mm")
            sa, sb = sag(rows, sg), sag(base, sg)
            print(f"| {c} | {sg:g} | {p:.4f} | {w:.4f} | {100 * (p / pb - 1):+.2f} % | {100 * (w / wb - 1):+.2f} % "
                  f"| {100 * ((6 - w) / (6 - wb) - 1):+.1f} % | {sa:.4f} ({100 * (sa / sb - 1):+.1f} %) "
                  f"| {val(rows, sg, 'face_residual_mm'):.1e} | {steps} | {conv}/{len(rows) - 1} |")


def radius(out):
    radii = ("1", "0.75", "0.5", "0.3333333333", "0.25", "0.2")
    print("| rock R [mm] | φ 10 | w_f 10 | φ 30 | w_f 30 | φ 50 | w_f 50 | sag 50 | steps |")
    print("|---|---|---|---|---|---|---|---|---|")
    with open(os.path.join(out, "radius.csv"), "w") as f:
        f.write("# R_mm w10 w30 w50 phi10 phi30 phi50\n")
        for r in radii:
            rows = stages(out, "R" + r)
            if rows is None:
                continue
            ws = [val(rows, s, "channel_aperture_mm") for s in STRESSES]
            ps = [val(rows, s, "porosity") for s in STRESSES]
            steps = sum(int(x["steps"]) for x in rows.values())
            print(f"| {float(r):.3f} | " + " | ".join(f"{p:.4f} | {w:.4f}" for p, w in zip(ps, ws)) +
                  f" | {sag(rows, 50.0):.4f} | {steps} |")
            f.write(f"{float(r):.6f} " + " ".join(f"{x:.5f}" for x in ws + ps) + "\n")
    hs = stages(out, "hs-a")
    if hs is not None:
        ws = [val(hs, s, "channel_aperture_mm") for s in STRESSES]
        ps = [val(hs, s, "porosity") for s in STRESSES]
        print("| half-space | " + " | ".join(f"{p:.4f} | {w:.4f}" for p, w in zip(ps, ws)) +
              f" | {sag(hs, 50.0):.4f} | {sum(int(x['steps']) for x in hs.values())} |")
        with open(os.path.join(out, "hs.csv"), "w") as f:
            f.write("# w10 w30 w50 phi10 phi30 phi50\n" + " ".join(f"{x:.5f}" for x in ws + ps) + "\n")


if __name__ == "__main__":
    what = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else "/tmp/rockface"
    if what == "runs":
        per_run(out, sys.argv[3] if len(sys.argv) > 3 else "bk-")
        sys.exit(0)
    {"backing": backing, "backing-fine": backing_fine,
     "backing-thick": lambda o: backing(o, "bkt", ("pressure",)), "face": face, "radius": radius}[what](out)
