#!/usr/bin/env python3
"""Numerical settings of a campaign against its baseline, by the decision rule of docs/campaign.md
("Table v2" -> "Cost study at 40/70"). Standard library only; K from `chanfrac conductivity`.

    python3 tools/compare_settings.py steps STORE [GLOB]
        where a store's loading steps go: stages capped unconverged, slow converged ones, bond failures
    python3 tools/compare_settings.py compare RUNS BASE X [X...] [--chanfrac BIN] [--d-ave-mm D] [--stages N]
        RUNS/<case>-s<seed>/<variant>/*.point (one point per directory, as build/cost/run_stream.sh of
        the study writes them; a case is everything before "-s<seed>"): per case and candidate X, node
        states, z of w_f, pillar aperture, phi, tensile failures and K at stages open in both, CPU s
        (RUNS/<case>-s<seed>/<variant>.time, /usr/bin/time -f "%U %S %e") and loading steps; then the
        verdict of rules 1 and 2 per candidate.
"""
import collections
import json
import math
import pathlib
import statistics as st
import subprocess
import sys

FLOORS = {"w_f": 1e-3, "pillar_ap": 1e-3, "phi": 1e-4, "tens": 1.0}  # mm, mm, 1, failures; K: 0.1 %


def read_point(path):
    """The stage rows of a point file (src/campaign/store.hpp) as dicts, plus tau_actual."""
    cols, rows, tau = None, [], None
    for ln in path.read_text().splitlines():
        key, _, val = ln.partition(" ")
        if key == "columns":
            cols = val.split()
        elif key == "tau_actual":
            tau = float(val)
        elif cols and ln[:1].isdigit() and len(ln.split()) == len(cols):
            rows.append(dict(zip(cols, map(float, ln.split()))))
    return rows, tau


def steps_report(store, glob):
    agg = collections.defaultdict(collections.Counter)
    for p in sorted(pathlib.Path(store).glob(glob + ".point")):
        rows, _ = read_point(p)
        mesh = p.name.split("_")[0]
        a = agg[mesh]
        a["points"] += 1
        prev = 0
        for r in rows:
            fail = r["tensile_failures"] + r["shear_failures"]
            burst = fail - prev >= 10
            prev = fail
            a["steps"] += r["steps"]
            if not r["converged"]:
                a["capped"] += 1
                a["capped_steps"] += r["steps"]
                a["capped_burst"] += burst
                a["capped_below_2e-2"] += r["unbalanced_ratio"] < 2e-2
            elif r["steps"] > 10000:
                a["slow"] += 1
                a["slow_steps"] += r["steps"]
                a["slow_burst"] += burst
    for mesh, a in sorted(agg.items()):
        n, s = a["points"], a["steps"]
        print(f"{mesh}: {n} points, {s / n:.0f} loading steps per point")
        if a["capped"]:
            print(f"  capped unconverged: {a['capped'] / n:.1f} stages per point, {a['capped_steps'] / s:.1%} of "
                  f"the steps; >= 10 bonds broken in the stage {a['capped_burst'] / a['capped']:.0%}; "
                  f"ratio < 2e-2 at the cap {a['capped_below_2e-2'] / a['capped']:.0%}")
        if a["slow"]:
            print(f"  converged after > 10000 steps: {a['slow'] / n:.2f} stages per point, "
                  f"{a['slow_steps'] / s:.1%} of the steps; >= 10 bonds broken {a['slow_burst'] / a['slow']:.0%}")


def seed_state(row, closed_before, d_ave_m):
    closed = closed_before or row["channel_aperture_m"] <= 0.1 * d_ave_m
    inside = 0 < row["porosity"] < 1 and row["channel_aperture_m"] > 0
    return ("closed" if closed else ("open" if row["converged"] and inside else "unsettled")), closed


def node_states(points, stages, d_ave_m):
    """The table's node rule (src/campaign/node_state.cpp) over one case's seeds."""
    per_seed = []
    for rows in points:
        out, closed = ["closed"] * stages, False
        for k, r in enumerate(rows):
            out[k], closed = seed_state(r, closed, d_ave_m)
        per_seed.append(out)
    nodes = []
    for k in range(stages):
        s = [p[k] for p in per_seed]
        n_open, n_closed = s.count("open"), s.count("closed")
        if n_closed > n_open:
            nodes.append("closed")
        elif "unsettled" not in s and n_open > 0:
            nodes.append("open")
        else:
            nodes.append("hole")
    return nodes


K_CACHE = {}


def conductivity(binary, phi, w_mm, tau):
    key = (phi, w_mm, tau)
    if key not in K_CACHE:
        out = subprocess.run([binary, "conductivity", "--porosity", repr(phi), "--aperture-mm", repr(w_mm),
                              "--mesh", "40/70", "--tau", repr(tau), "--format", "json"],
                             check=True, capture_output=True, text=True).stdout
        K_CACHE[key] = json.loads(out)["K_um2_cm"]
    return K_CACHE[key]


def quantities(rows, k, tau, binary):
    r = rows[k]
    w = r["channel_aperture_m"] * 1e3
    return {"w_f": w, "pillar_ap": r["pillar_aperture_m"] * 1e3, "phi": r["porosity"],
            "tens": r["tensile_failures"], "K": conductivity(binary, r["porosity"], w, tau)}


def z_score(xs, ys, name):
    floor = FLOORS.get(name, 1e-3 * abs(st.mean(xs)))
    sx, sy = max(st.stdev(xs), floor), max(st.stdev(ys), floor)
    return (st.mean(ys) - st.mean(xs)) / math.sqrt((sx * sx + sy * sy) / len(xs))


def load_case(runs, case, variant):
    pts, cpu, steps = [], [], []
    for d in sorted(runs.glob(case + "-s*")):
        files = sorted((d / variant).glob("*.point"))
        if not files:
            return None
        rows, tau = read_point(files[0])
        pts.append((rows, tau))
        steps.append(sum(r["steps"] for r in rows))
        t = d / (variant + ".time")
        if t.exists():
            u, s, _ = map(float, t.read_text().split()[:3])
            cpu.append(u + s)
    return pts, cpu, steps


def compare(runs, base, cands, binary, d_ave_m, stages):
    runs = pathlib.Path(runs)
    cases = sorted({d.name.rsplit("-s", 1)[0] for d in runs.iterdir() if d.is_dir()})
    tally = {x: collections.defaultdict(list) for x in cands}
    nodes_tally = {x: collections.Counter() for x in cands}
    for case in cases:
        b = load_case(runs, case, base)
        if b is None or len(b[0]) < 2:
            print(f"## {case}: {base} incomplete")
            continue
        bnodes = node_states([p[0] for p in b[0]], stages, d_ave_m)
        print(f"## {case}: {base} {len(b[0])} seeds, loading steps {st.mean(b[2]):.0f}"
              + (f", CPU s {st.mean(b[1]):.1f}" if b[1] else "")
              + f"; nodes open/closed/hole {bnodes.count('open')}/{bnodes.count('closed')}/{bnodes.count('hole')}")
        for x in cands:
            c = load_case(runs, case, x)
            if c is None or len(c[0]) != len(b[0]):
                print(f"  {x}: incomplete")
                continue
            xnodes = node_states([p[0] for p in c[0]], stages, d_ave_m)
            nt = nodes_tally[x]
            nt["nodes"] += stages
            nt["same"] += sum(u == v for u, v in zip(bnodes, xnodes))
            nt["base_open"] += bnodes.count("open")
            nt["open_to_hole"] += sum(u == "open" and v == "hole" for u, v in zip(bnodes, xnodes))
            nt["hole_to_open"] += sum(u == "hole" and v == "open" for u, v in zip(bnodes, xnodes))
            zs = collections.defaultdict(list)
            for k in range(stages):
                if bnodes[k] != "open" or xnodes[k] != "open":
                    continue
                qb = [quantities(rows, k, tau, binary) for rows, tau in b[0]]
                qx = [quantities(rows, k, tau, binary) for rows, tau in c[0]]
                for name in qb[0]:
                    zs[name].append((k, z_score([q[name] for q in qb], [q[name] for q in qx], name)))
            line = []
            for name, v in zs.items():
                z = [t[1] for t in v]
                tally[x][name].extend(z)
                tally[x][name + "_casemean"].append(st.mean(z))
                worst = max(v, key=lambda t: abs(t[1]))
                line.append(f"{name} max|z| {abs(worst[1]):.2f} (stage {worst[0] + 1}) mean z {st.mean(z):+.2f}")
            cost = f"loading steps {st.mean(c[2]):.0f} ({st.mean(c[2]) / st.mean(b[2]) - 1:+.0%})"
            if c[1] and b[1]:
                cost += f", CPU s {st.mean(c[1]):.1f} ({st.mean(c[1]) / st.mean(b[1]) - 1:+.0%})"
            elif c[1]:
                cost += f", CPU s {st.mean(c[1]):.1f}"
            print(f"  {x}: {cost}; nodes open/closed/hole {xnodes.count('open')}/{xnodes.count('closed')}/"
                  f"{xnodes.count('hole')}, same state {sum(u == v for u, v in zip(bnodes, xnodes))}/{stages}")
            print("     " + "; ".join(line))
    print("\n## verdict by rules 1 and 2 (rule 3, the restart, from the saving: docs/campaign.md)")
    for x in cands:
        nt = nodes_tally[x]
        if not nt["nodes"]:
            continue
        ok1 = nt["same"] >= 0.95 * nt["nodes"] and nt["open_to_hole"] <= 0.02 * nt["base_open"]
        print(f"{x}: rule 1 {'pass' if ok1 else 'FAIL'}: same state {nt['same']}/{nt['nodes']}, open->hole "
              f"{nt['open_to_hole']} of {nt['base_open']} open, hole->open {nt['hole_to_open']}")
        for name in ("w_f", "pillar_ap", "phi", "tens", "K"):
            z = tally[x][name]
            if not z:
                continue
            frac = sum(abs(v) <= 2 for v in z) / len(z)
            cm = tally[x][name + "_casemean"]
            ok = frac >= 0.85 and max(map(abs, z)) <= 4 and max(map(abs, cm)) <= 1
            print(f"   {name}: {'pass' if ok else 'FAIL'}: |z| <= 2 at {frac:.0%} of {len(z)}, max |z| "
                  f"{max(map(abs, z)):.2f}, case mean z {min(cm):+.2f} .. {max(cm):+.2f}")


def main():
    args = sys.argv[1:]
    if args[:1] == ["steps"] and len(args) in (2, 3):
        steps_report(args[1], args[2] if len(args) == 3 else "*")
        return
    if args[:1] == ["compare"] and len(args) >= 4:
        binary, d_ave, stages = "build/ci/src/cli/chanfrac", 0.63, 33
        rest = []
        it = iter(args[1:])
        for a in it:
            if a == "--chanfrac":
                binary = next(it)
            elif a == "--d-ave-mm":
                d_ave = float(next(it))
            elif a == "--stages":
                stages = int(next(it))
            else:
                rest.append(a)
        compare(rest[0], rest[1], rest[2:], binary, d_ave * 1e-3, stages)
        return
    sys.exit(__doc__)


if __name__ == "__main__":
    main()
