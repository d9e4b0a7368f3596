#!/usr/bin/env python3
"""Statistics of a campaign's per-point store (docs/campaign.md), straight from the point files.

  tools/store_stats.py modulus   [STORE]   w_f at 50 MPa for E = 16/24/32/40 GPa per (mesh, c, tau)
  tools/store_stats.py porosity  [STORE]   seed-to-seed porosity difference vs pillar aperture / d_ave
  tools/store_stats.py cost      [STORE]   median wall seconds per point by (mesh, tau, c)

STORE defaults to data/campaign/default. Only converged stages of finished points are used (porosity);
the point file format is described in src/campaign/store.hpp. Standard library only.
"""
import collections
import glob
import os
import re
import statistics
import sys

KEY = re.compile(r"m(?P<mesh>[\d-]+)_c(?P<c>[\d.]+)_E(?P<E>[\d.]+)_t(?P<tau>[\d.]+)_s(?P<seed>\d+)\.point$")
D_AVE_M = {"40-70": 0.63e-3, "30-50": 0.9e-3, "20-40": 1.26e-3}  # plan's meshes: (d_min + d_max) / 2


def points(store):
    """Yields (key fields, header dict, stage rows as lists of floats) for every ok point file."""
    for path in sorted(glob.glob(os.path.join(store, "*.point"))):
        m = KEY.search(os.path.basename(path))
        if not m:
            continue
        header, rows = {}, []
        with open(path) as f:
            for line in f:
                if line[:1].isdigit():
                    rows.append([float(x) for x in line.split()])
                else:
                    k, _, v = line.rstrip("\n").partition(" ")
                    header[k] = v
        if header.get("status") == "ok":
            yield m.groupdict(), header, rows


def modulus(store):
    wf = collections.defaultdict(list)
    for k, _, rows in points(store):
        for r in rows:
            if abs(r[0] - 50e6) < 1:
                wf[(k["mesh"], k["c"], float(k["tau"]), int(k["E"]))].append(r[2])
    changes = []
    for mesh, c, tau in sorted({key[:3] for key in wf}):
        vals = [wf.get((mesh, c, tau, e), []) for e in (16, 24, 32, 40)]
        if any(len(v) < 2 for v in vals):
            continue
        means = [statistics.mean(v) for v in vals]
        change = 100 * (means[3] - means[0]) / means[0]
        changes.append(change)
        print(f"{mesh} c{c} tau {tau:<5g} w_f(50 MPa) mm: " + " ".join(f"{m * 1e3:.3f}" for m in means)
              + f"   16->40 GPa {change:+.2f} %")
    if changes:
        print(f"lines {len(changes)}: median {statistics.median(changes):+.2f} %, "
              f"range {min(changes):+.2f} .. {max(changes):+.2f} %")


def porosity(store):
    nodes = collections.defaultdict(dict)
    for k, _, rows in points(store):
        group = (k["mesh"], k["c"], k["E"], k["tau"])
        for r in rows:
            if r[-1] == 1:  # converged
                nodes[group + (r[0],)][k["seed"]] = (r[1], r[3])
    bins = collections.defaultdict(list)
    for key, by_seed in nodes.items():
        if len(by_seed) < 2:
            continue
        (p1, w1), (p2, w2) = list(by_seed.values())[:2]
        ratio = 0.5 * (w1 + w2) / D_AVE_M[key[0]]
        bins[min(int(ratio * 2) / 2, 4.0)].append(abs(p1 - p2))
    for b in sorted(bins):
        v = sorted(bins[b])
        top = "+" if b == 4.0 else f"-{b + 0.5:.1f}"
        print(f"pillar aperture / d_ave {b:.1f}{top}: {len(v):5d} nodes, |phi_s1 - phi_s2| "
              f"median {statistics.median(v):.4f}, 90th percentile {v[int(0.9 * (len(v) - 1))]:.4f}")


def cost(store):
    wall = collections.defaultdict(list)
    for k, h, _ in points(store):
        wall[(k["mesh"], float(k["tau"]), float(k["c"]))].append(float(h["wall_seconds"]))
    for mesh, tau in sorted({key[:2] for key in wall}):
        cells = [(c, wall[(mesh, tau, c)]) for c in (6.0, 8.0, 10.0) if (mesh, tau, c) in wall]
        print(f"{mesh} tau {tau:<5g} " + "  ".join(
            f"c{c:g} {statistics.median(v):6.1f} s (n {len(v)})" for c, v in cells))


def main(argv):
    if len(argv) < 2 or argv[1] not in ("modulus", "porosity", "cost"):
        print(__doc__, file=sys.stderr)
        return 2
    store = argv[2] if len(argv) > 2 else "data/campaign/default"
    if not os.path.isdir(store):
        print(f"store_stats: no store directory {store}", file=sys.stderr)
        return 2
    {"modulus": modulus, "porosity": porosity, "cost": cost}[argv[1]](store)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
