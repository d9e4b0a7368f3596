#!/usr/bin/env python3
"""Compare campaign point stores point by point (the platen-speed study, docs/resolution-study.md).

  tools/compare_points.py REFERENCE_STORE STORE [STORE ...]

For every point file in each STORE: the largest relative gap between the channel aperture and the
aperture at the pillar over the stages ("mismatch": a glued rock plate that tore shows up here), rock
bond failures at the last stage (format 2 only, else nan), unconverged stages, total steps and wall
time; and, where REFERENCE_STORE holds the same key, the reference's mismatch and steps and the change
of w_f at 10/30/50 MPa and of the porosity at 30 MPa. Standard library only.
"""
import glob
import os
import sys


def load(path):
    lines = open(path).read().split("\n")
    head = dict(l.split(" ", 1) for l in lines if " " in l and not l[0].isdigit())
    if head.get("status") != "ok":
        return None
    start = next(i for i, l in enumerate(lines) if l.startswith("columns"))
    cols = lines[start].split()[1:]
    rows = []
    for l in lines[start + 1:]:
        if l.startswith("end"):
            break
        rows.append(dict(zip(cols, map(float, l.split()))))
    return float(head["wall_seconds"]), rows


def summary(rows):
    mismatch = max(abs(r["channel_aperture_m"] - r["pillar_aperture_m"]) / r["pillar_aperture_m"] for r in rows)
    last = rows[-1]
    rock = last.get("rock_tensile_failures", float("nan")) + last.get("rock_shear_failures", float("nan"))
    unconverged = sum(1 for r in rows if r["converged"] == 0)
    steps = sum(r["steps"] for r in rows)
    at = {round(r["stress_Pa"] / 1e6, 1): (r["channel_aperture_m"], r["porosity"]) for r in rows}
    return mismatch, rock, unconverged, steps, at


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    ref = argv[1]
    print(f"{'key':26s} {'store':28s} {'mis%':>6s} {'rock':>5s} {'unc':>3s} {'steps':>7s} {'wall':>6s}"
          f" | ref mis% unc steps | dwf% 10/30/50 MPa, dphi% 30 MPa")
    for store in argv[2:]:
        for f in sorted(glob.glob(os.path.join(store, "*.point"))):
            key = os.path.basename(f)[:-len(".point")]
            got = load(f)
            name = os.path.basename(store.rstrip("/"))
            if got is None:
                print(f"{key:26s} {name:28s} FAILED")
                continue
            wall, rows = got
            mis, rock, unc, steps, at = summary(rows)
            line = f"{key:26s} {name:28s} {100 * mis:6.1f} {rock:5.0f} {unc:3d} {steps:7.0f} {wall:6.1f}"
            rf = os.path.join(ref, key + ".point")
            other = load(rf) if os.path.exists(rf) else None
            if other:
                rmis, _, runc, rsteps, rat = summary(other[1])

                def change(s, j):
                    return 100 * (at[s][j] / rat[s][j] - 1) if s in at and s in rat else float("nan")

                line += (f" | {100 * rmis:6.1f} {runc:2d} {rsteps:6.0f} | {change(10, 0):+6.1f} {change(30, 0):+6.1f}"
                         f" {change(50, 0):+6.1f}, {change(30, 1):+6.1f}")
            print(line)


if __name__ == "__main__":
    main(sys.argv)
