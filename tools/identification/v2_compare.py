#!/usr/bin/env python3
"""Compares variant stores of tools/identification/v2_variants.py against variant A (docs/campaign.md
"Table v2"): per case, mean (sample sd) over seeds of w_f, porosity and tensile failures at 5-160 MPa,
|variant - A| in units of A's seed sd, and the loading steps and unconverged stages.

    python3 tools/identification/v2_compare.py OUTDIR A,F        (from the repository root)
"""
import sys, pathlib, statistics as st, math
R = pathlib.Path(sys.argv[1])
def read(p):
    rec = {}; cols = None; rows = []
    for ln in p.read_text().splitlines():
        k, _, v = ln.partition(" ")
        if k == "columns": cols = v.split(); continue
        if k in ("wall_seconds", "initial_bonds"): rec[k] = float(v)
        if cols and ln and ln[0].isdigit() and len(ln.split()) == len(cols):
            rows.append(dict(zip(cols, map(float, ln.split()))))
    rec["rows"] = rows; return rec
SIG = [5e6, 10e6, 30e6, 50e6, 100e6, 160e6]
variants = sys.argv[2].split(",")
cases = sorted({p.name.rsplit("_s", 1)[0] for p in (R / "A").glob("*.point")})
for case in cases:
    print(f"## {case}")
    data = {}
    for v in variants:
        pts = sorted((R / v).glob(case + "_s*.point"))
        data[v] = [read(p) for p in pts]
    base = data["A"]
    def val(rec, s, col):
        for r in rec["rows"]:
            if abs(r["stress_Pa"] - s) < 1: return r[col]
        return None   # closed/stopped
    hdr = "| quantity | " + " | ".join(f"{v} mean (sd)" for v in variants) + " | " + " | ".join(f"|{v}-A|/sd_A" for v in variants[1:]) + " |"
    print(hdr); print("|" + "---|" * (1 + 2 * len(variants) - 1))
    for col, scale, unit in (("channel_aperture_m", 1e3, "w_f mm"), ("porosity", 1, "phi"), ("tensile_failures", 1, "tens fail")):
        for s in SIG:
            ms = {}
            for v in variants:
                xs = [val(r, s, col) for r in data[v]]
                if any(x is None for x in xs) or len(xs) < 2: ms[v] = None; continue
                xs = [x * scale for x in xs]; ms[v] = (st.mean(xs), st.stdev(xs), len(xs))
            if ms.get("A") is None: continue
            cells = " | ".join("—" if ms[v] is None else f"{ms[v][0]:.4g} ({ms[v][1]:.2g})" for v in variants)
            sdA = ms["A"][1]
            rel = " | ".join("—" if ms[v] is None else (f"{abs(ms[v][0]-ms['A'][0])/sdA:.2f}" if sdA > 0 else ("0" if ms[v][0] == ms["A"][0] else "inf")) for v in variants[1:])
            print(f"| {unit} @ {s/1e6:g} | {cells} | {rel} |")
    # cost
    line = []
    for v in variants:
        if not data[v]: continue
        steps = [sum(r["steps"] for r in rec["rows"]) for rec in data[v]]
        unconv = [sum(1 for r in rec["rows"] if r["converged"] == 0) for rec in data[v]]
        nst = [len(rec["rows"]) for rec in data[v]]
        line.append(f"{v}: loading steps {st.mean(steps):.0f}, unconverged stages {st.mean(unconv):.1f}, stages {st.mean(nst):.0f}, wall {st.mean([r['wall_seconds'] for r in data[v]]):.1f} s")
    print("; ".join(line)); print()
