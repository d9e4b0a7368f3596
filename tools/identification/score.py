#!/usr/bin/env python3
"""Scores the model-identification readings (docs/model-identification.md §5, §6).

    python3 tools/identification/score.py [--readings a,b,c,d] [--chanfrac PATH] [--p4 DIR] [--format md]

Reads the stores of the identification set (data/campaign/ident/<reading>[-sieve][-bondS], written by the
plans of tools/identification/make_plans.py) and prints every row F1-F25 and P1-P4 per reading: the
measured number, its seed spread, and R (reproduced) / N (not reproduced) / - (not measured) by the
criteria as written in the protocol. K comes from `chanfrac conductivity` (the one home of Eqs. 6-12).
P4 (contact overlaps) is not in the point records: it is read from `chanfrac dem cell` runs of the base
case, <p4-dir>/<reading>[-sieve]-s<seed>/stages.csv (column overlap_p99), when given.
Standard library only (no numpy on the CI machine).
"""
import argparse
import json
import math
import os
import pathlib
import statistics
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
STORES = ROOT / "data" / "campaign" / "ident"
RHO_S = 2650.0      # proppant density of every reading [kg/m3] (data/materials/reading-*.mat)
R0 = 5e-3           # pillar radius as built [m]
EVERY = [5, 7.5, 10, 15, 20, 25, 30, 35, 40, 41.4, 45, 50]   # "at every sigma": the stages 5-50 MPa
CORE = {"F1", "F7", "F10", "F13", "F14", "F17", "F19", "F21"}


# ---------------------------------------------------------------------------------------------------
# store
def read_point(path):
    """One .point file (src/campaign/store.hpp): {key, status, stages: [{column: value}]}."""
    lines = path.read_text().splitlines()
    rec = {"stages": []}
    cols = None
    nstages = 0
    for ln in lines:
        k, _, v = ln.partition(" ")
        if cols is not None and len(rec["stages"]) < nstages:
            vals = [float(x) for x in ln.split()]
            rec["stages"].append(dict(zip(cols, vals)))
            continue
        if k == "columns":
            cols = v.split()
        elif k == "stages":
            nstages = int(v)
        elif k in ("key", "status", "message"):
            rec[k] = v
    return rec


def load_store(name):
    """{(mesh, c, E, tau, seed): stages} of the finished ok points of one store."""
    d = STORES / name
    out = {}
    if not d.is_dir():
        return out
    for p in sorted(d.glob("*.point")):
        r = read_point(p)
        if r.get("status") != "ok":
            continue
        parts = r["key"].split("_")  # m20-40_c8_E32_t0.75_s1
        mesh = parts[0][1:].replace("-", "/")
        key = (mesh, float(parts[1][1:]), float(parts[2][1:]), float(parts[3][1:]), int(parts[4][1:]))
        out[key] = r["stages"]
    return out


def at(stages, sigma, col):
    for s in stages:
        if abs(s["stress_Pa"] * 1e-6 - sigma) < 1e-6:
            return s[col]
    return None


# ---------------------------------------------------------------------------------------------------
# statistics of the protocol (§1 rule 3)
def mean_sd(xs):
    xs = [x for x in xs if x is not None and not math.isnan(x)]
    if not xs:
        return None, None, 0
    return statistics.fmean(xs), (statistics.stdev(xs) if len(xs) > 1 else 0.0), len(xs)


def significant(m1, s1, m2, s2, n):
    """|m1 - m2| > 2 sqrt((s1^2 + s2^2)/n)."""
    return abs(m1 - m2) > 2.0 * math.sqrt((s1 * s1 + s2 * s2) / max(n, 1))


def spearman(x, y):
    def ranks(v):
        order = sorted(range(len(v)), key=lambda i: v[i])
        r = [0.0] * len(v)
        i = 0
        while i < len(v):
            j = i
            while j + 1 < len(v) and v[order[j + 1]] == v[order[i]]:
                j += 1
            for k in range(i, j + 1):
                r[order[k]] = 0.5 * (i + j)
            i = j + 1
        return r
    rx, ry = ranks(x), ranks(y)
    mx, my = statistics.fmean(rx), statistics.fmean(ry)
    num = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    den = math.sqrt(sum((a - mx) ** 2 for a in rx) * sum((b - my) ** 2 for b in ry))
    return num / den if den > 0 else 0.0


def monotone(series, sign):
    """series: [(x, mean, sd, n)] in x order. sign +1 increasing, -1 decreasing (§1 rule 3)."""
    if len(series) < 3:
        return None, "fewer than 3 points"
    rho = spearman([p[0] for p in series], [p[1] for p in series])
    bad = []
    for a, b in zip(series, series[1:]):
        wrong = (b[1] - a[1]) * sign < 0
        if wrong and significant(a[1], a[2], b[1], b[2], min(a[3], b[3])):
            bad.append(f"{a[0]:g}->{b[0]:g}")
    ok = rho * sign >= 0.8 and not bad
    return ok, f"rho {rho:+.2f}" + (f", significant reverse steps {','.join(bad)}" if bad else "")


def greater(a, b):
    """a, b: (mean, sd, n); a > b significantly."""
    return a[0] > b[0] and significant(a[0], a[1], b[0], b[1], min(a[2], b[2]))


# ---------------------------------------------------------------------------------------------------
# K through the project's calculator
class Conductivity:
    def __init__(self, exe):
        self.exe = exe
        self.cache = {}

    def __call__(self, phi, w_m, mesh, tau):
        key = (phi, w_m, mesh, tau)
        if key not in self.cache:
            if not (0.0 < phi < 1.0) or not (w_m > 0.0):
                self.cache[key] = None
            else:
                out = subprocess.run([self.exe, "conductivity", "--porosity", repr(phi), "--aperture-mm",
                                      repr(w_m * 1e3), "--mesh", mesh, "--tau", repr(tau), "--format", "json"],
                                     capture_output=True, text=True, check=True).stdout
                self.cache[key] = json.loads(out)["K_um2_cm"]
        return self.cache[key]


# ---------------------------------------------------------------------------------------------------
class Reading:
    """The points of one reading (one grain size): the main store and the bond-strength stores."""

    def __init__(self, tag, kcalc, tau_store=None):
        self.tag = tag
        self.main = load_store(tag)
        self.taus = self.main if tau_store is None else load_store(tau_store)
        self.bond = {s: load_store(f"{tag}-bond{s}") for s in (50, 70, 80)}
        self.bond[500] = self.main
        self.k = kcalc

    def seeds(self, store, mesh, c, e, tau):
        return {s: st for (m, cc, ee, t, s), st in store.items()
                if m == mesh and cc == c and ee == e and abs(t - tau) < 1e-9}

    def value(self, fn, mesh="20/40", c=8.0, e=32.0, tau=0.75, store=None):
        """(mean, sd, n) over seeds of fn(stages, mesh, tau) (None where fn is None)."""
        pts = self.seeds(self.main if store is None else store, mesh, c, e, tau)
        return mean_sd([fn(st, mesh, tau) for st in pts.values()])

    # per-point quantities --------------------------------------------------------------------------
    @staticmethod
    def col(sigma, name):
        return lambda st, mesh, tau: at(st, sigma, name)

    def kval(self, sigma):
        def f(st, mesh, tau):
            phi, w = at(st, sigma, "porosity"), at(st, sigma, "channel_aperture_m")
            return None if phi is None or w is None else self.k(phi, w, mesh, tau)
        return f

    @staticmethod
    def failures(sigma):
        def f(st, mesh, tau):
            a, b = at(st, sigma, "tensile_failures"), at(st, sigma, "shear_failures")
            return None if a is None else a + b
        return f

    @staticmethod
    def minimum(st, mesh, tau):
        """(sigma_min, phi_min) over the stages up to 50 MPa."""
        pts = [(s["stress_Pa"] * 1e-6, s["porosity"]) for s in st if s["stress_Pa"] <= 50e6 + 1]
        return min(pts, key=lambda p: p[1]) if pts else None

    def reversal(self, st, mesh, tau):
        p50, m = at(st, 50, "porosity"), self.minimum(st, mesh, tau)
        return None if p50 is None or m is None else p50 - m[1]


def mean_abs_slope(st, col, lo, hi):
    """Mean |dy/dsigma| over [lo, hi] MPa: the sum of |increments| between the recorded stages over
    (hi - lo). col: a record column or a function of sigma."""
    xs = [s["stress_Pa"] * 1e-6 for s in st if lo - 1e-9 <= s["stress_Pa"] * 1e-6 <= hi + 1e-9]
    if not xs or abs(xs[0] - lo) > 1e-9 or abs(xs[-1] - hi) > 1e-9:
        return None
    ys = [col(x) if callable(col) else at(st, x, col) for x in xs]
    if None in ys:
        return None
    return sum(abs(b - a) for a, b in zip(ys, ys[1:])) / (hi - lo)


def fmt(v, digits=4):
    if v is None:
        return "n/a"
    m, s, n = v
    if m is None:
        return "n/a"
    return f"{m:.{digits}g} ± {s:.2g} (n {n})"


# ---------------------------------------------------------------------------------------------------
# rows
def u_shape(rd, **pt):
    """F1/F7 for one point: (ok, text). Interior minimum of the seed-mean curve in [7.5, 45] and
    phi(50) - phi(sigma_min) significant."""
    pts = rd.seeds(rd.main, pt.get("mesh", "20/40"), pt.get("c", 8.0), pt.get("e", 32.0), pt.get("tau", 0.75))
    if not pts:
        return None, "no points"
    sig = [s["stress_Pa"] * 1e-6 for s in next(iter(pts.values())) if s["stress_Pa"] <= 50e6 + 1]
    curve = []
    for x in sig:
        curve.append((x,) + mean_sd([at(st, x, "porosity") for st in pts.values()]))
    xmin = min(curve, key=lambda p: p[1])
    p50 = [p for p in curve if abs(p[0] - 50) < 1e-9]
    if not p50:
        return None, "no 50 MPa stage (closed)"
    p50 = p50[0]
    n = min(xmin[3], p50[3])
    rev = p50[1] - xmin[1]
    ok = 7.5 <= xmin[0] <= 45 and rev > 0 and significant(p50[1], p50[2], xmin[1], xmin[2], n)
    return ok, f"min phi {xmin[1]:.3f} at {xmin[0]:g} MPa, phi(50)-min {rev:+.4f} (sd {p50[2]:.2g}/{xmin[2]:.2g})"


TAU_ROWS = {"F13", "F14", "F15", "F17", "F18"}


def rows(rd):
    """[(row, text, verdict)] for one reading (the tau rows on rd.taus)."""
    out = []
    meshes = ["20/40", "30/50", "40/70"]
    concs = [6.0, 8.0, 10.0]
    taus = [0.03, 0.1, 0.3, 0.5, 0.75, 1.01]
    mods = [16.0, 24.0, 32.0, 40.0]

    def verdict(ok):
        return "—" if ok is None else ("R" if ok else "N")

    # F1 U shape per mesh
    res = [u_shape(rd, mesh=m) for m in meshes]
    ok = None if any(r[0] is None for r in res) else all(r[0] for r in res)
    out.append(("F1", "; ".join(f"{m}: {r[1]}" for m, r in zip(meshes, res)), verdict(ok)))
    # F2 reversal ordered 20/40 > 30/50 > 40/70
    rev = {m: rd.value(rd.reversal, mesh=m) for m in meshes}
    ok = None if any(rev[m][0] is None for m in meshes) else (
        greater(rev["20/40"], rev["30/50"]) and greater(rev["30/50"], rev["40/70"]))
    out.append(("F2", ", ".join(f"{m} {fmt(rev[m], 3)}" for m in meshes), verdict(ok)))
    # F3 w_f decreasing in sigma per mesh
    texts, oks = [], []
    for m in meshes:
        ser = [(x,) + rd.value(rd.col(x, "channel_aperture_m"), mesh=m) for x in EVERY]
        ser = [p for p in ser if p[1] is not None]
        o, t = monotone(ser, -1)
        oks.append(o)
        texts.append(f"{m}: {t}")
    out.append(("F3", "; ".join(texts), verdict(None if None in oks else all(oks))))
    # F4 closure w(5) - w(50) ordered 40/70 > 30/50 > 20/40
    clo = {m: rd.value(lambda st, mm, t: None if at(st, 50, "channel_aperture_m") is None else
                       (at(st, 5, "channel_aperture_m") - at(st, 50, "channel_aperture_m")) * 1e3, mesh=m)
           for m in meshes}
    ok = None if any(clo[m][0] is None for m in meshes) else (
        greater(clo["40/70"], clo["30/50"]) and greater(clo["30/50"], clo["20/40"]))
    out.append(("F4", "closure [mm] " + ", ".join(f"{m} {fmt(clo[m], 3)}" for m in meshes), verdict(ok)))
    # F5 K(20/40) > K(30/50) > K(40/70) at every sigma
    fails, have = [], True
    for x in EVERY:
        k = {m: rd.value(rd.kval(x), mesh=m) for m in meshes}
        if any(k[m][0] is None for m in meshes):
            have = False
            continue
        if not (greater(k["20/40"], k["30/50"]) and greater(k["30/50"], k["40/70"])):
            fails.append(f"{x:g}")
    k10 = {m: rd.value(rd.kval(10), mesh=m) for m in meshes}
    out.append(("F5", "K(10 MPa) [um2 cm] " + ", ".join(f"{m} {fmt(k10[m], 3)}" for m in meshes) +
                (f"; order fails at {','.join(fails)} MPa" if fails else ""),
                verdict(None if not have and not fails else not fails)))
    # F6 phi(20/40) < phi(30/50), phi(40/70) at 5-15 MPa
    fails, have = [], True
    for x in [5, 7.5, 10, 15]:
        p = {m: rd.value(rd.col(x, "porosity"), mesh=m) for m in meshes}
        if any(p[m][0] is None for m in meshes):
            have = False
            continue
        if not (greater(p["30/50"], p["20/40"]) and greater(p["40/70"], p["20/40"])):
            fails.append(f"{x:g}")
    p10 = {m: rd.value(rd.col(10, "porosity"), mesh=m) for m in meshes}
    out.append(("F6", "phi(10) " + ", ".join(f"{m} {fmt(p10[m], 3)}" for m in meshes) +
                (f"; fails at {','.join(fails)}" if fails else ""), verdict(None if not have else not fails)))
    # F7 U shape per concentration
    res = [u_shape(rd, c=c) for c in concs]
    ok = None if any(r[0] is None for r in res) else all(r[0] for r in res)
    out.append(("F7", "; ".join(f"c{c:g}: {r[1]}" for c, r in zip(concs, res)), verdict(ok)))
    # F8 aperture falls fast first: mean |dw/dsigma| 5-15 >= 3 x that over 30-50
    texts, oks = [], []
    for c in concs:
        def ratio(st, mesh, tau):
            late = mean_abs_slope(st, "channel_aperture_m", 30, 50)
            early = mean_abs_slope(st, "channel_aperture_m", 5, 15)
            return None if late is None or early is None or late == 0 else early / late
        v = rd.value(ratio, c=c)
        oks.append(None if v[0] is None else v[0] >= 3)
        texts.append(f"c{c:g} {fmt(v, 3)}")
    out.append(("F8", "slope ratio " + ", ".join(texts), verdict(None if None in oks else all(oks))))
    # F9 aperture gap c10 - c8 at 10 and 41.4 MPa
    g = {}
    for x in (10, 41.4):
        a = rd.seeds(rd.main, "20/40", 10.0, 32.0, 0.75)
        b = rd.seeds(rd.main, "20/40", 8.0, 32.0, 0.75)
        common = sorted(set(a) & set(b))
        g[x] = mean_sd([(at(a[s], x, "channel_aperture_m") - at(b[s], x, "channel_aperture_m")) * 1e3
                        for s in common if at(a[s], x, "channel_aperture_m") is not None
                        and at(b[s], x, "channel_aperture_m") is not None])
    if g[10][0] is None or g[41.4][0] is None:
        ok = None
    else:
        ok = (g[41.4][0] < g[10][0] and significant(g[41.4][0], g[41.4][1], g[10][0], g[10][1], g[10][2])
              and 0.82 / 1.5 <= g[10][0] <= 0.82 * 1.5 and 0.39 / 1.5 <= g[41.4][0] <= 0.39 * 1.5)
    out.append(("F9", f"gap [mm] 10 MPa {fmt(g[10], 3)}, 41.4 MPa {fmt(g[41.4], 3)} (paper 0.82, 0.39)",
                verdict(ok)))
    # F10 K(10) > K(8) > K(6) at every sigma
    fails, have = [], True
    for x in EVERY:
        k = {c: rd.value(rd.kval(x), c=c) for c in concs}
        if any(k[c][0] is None for c in concs):
            have = False
            continue
        if not (greater(k[10.0], k[8.0]) and greater(k[8.0], k[6.0])):
            fails.append(f"{x:g}")
    k10 = {c: rd.value(rd.kval(10), c=c) for c in concs}
    out.append(("F10", "K(10 MPa) " + ", ".join(f"c{c:g} {fmt(k10[c], 3)}" for c in concs) +
                (f"; order fails at {','.join(fails)} MPa" if fails else ""),
                verdict(None if not have and not fails else not fails)))
    # F11 K drop 5 -> 10 MPa
    drops = {}
    for c in concs:
        def drop(st, mesh, tau):
            k5, k10_ = rd.kval(5)(st, mesh, tau), rd.kval(10)(st, mesh, tau)
            return None if k5 is None or k10_ is None else 1 - k10_ / k5
        drops[c] = rd.value(drop, c=c)
    if any(drops[c][0] is None for c in concs):
        ok = None
    else:
        ms = [drops[c][0] for c in concs]
        ok = all(0.38 <= m <= 0.68 for m in ms) and max(ms) - min(ms) <= 0.10
    out.append(("F11", "drop " + ", ".join(f"c{c:g} {fmt(drops[c], 3)}" for c in concs) +
                " (paper 0.523/0.535/0.524)", verdict(ok)))
    # F12 K levels off above 30 MPa
    texts, oks = [], []
    for c in concs:
        def lev(st, mesh, tau):
            def lnk(x):
                k = rd.kval(x)(st, mesh, tau)
                return None if k is None else math.log(k)
            late = mean_abs_slope(st, lnk, 30, 50)
            early = mean_abs_slope(st, lnk, 5, 10)
            return None if late is None or early is None or early == 0 else late / early
        v = rd.value(lev, c=c)
        oks.append(None if v[0] is None else v[0] <= 0.25)
        texts.append(f"c{c:g} {fmt(v, 3)}")
    out.append(("F12", "slope ratio 30-50 / 5-10 " + ", ".join(texts), verdict(None if None in oks else all(oks))))
    # F13 reversal decreasing in tau; none at 1.01
    ser = [(t,) + rd.value(rd.reversal, tau=t, store=rd.taus) for t in taus]
    ser = [p for p in ser if p[1] is not None]
    o, t = monotone(ser, -1)
    p101 = rd.value(rd.col(50, "porosity"), tau=1.01, store=rd.taus)
    m101 = rd.value(lambda st, mm, tt: rd.minimum(st, mm, tt)[1], tau=1.01, store=rd.taus)
    last_ok = None if p101[0] is None else not significant(p101[0], p101[1], m101[0], m101[1], p101[2])
    ok = None if o is None or last_ok is None else (o and last_ok)
    out.append(("F13", "reversal " + ", ".join(f"t{p[0]:g} {p[1]:+.4f}±{p[2]:.2g}" for p in ser) + f"; {t}",
                verdict(ok)))
    # F14 failures at 50 MPa decreasing in tau; f(0.1) >= 10 f(1.01)
    ser = [(t,) + rd.value(rd.failures(50), tau=t, store=rd.taus) for t in taus]
    ser = [p for p in ser if p[1] is not None]
    o, t = monotone(ser, -1)
    f01 = rd.value(rd.failures(50), tau=0.1, store=rd.taus)
    f101 = rd.value(rd.failures(50), tau=1.01, store=rd.taus)
    if o is None or f01[0] is None or f101[0] is None:
        ok = None
    else:
        ok = o and (f01[0] >= 10 * f101[0] if f101[0] > 0 else f01[0] > 0)
    out.append(("F14", "failures(50) " + ", ".join(f"t{p[0]:g} {p[1]:.0f}±{p[2]:.2g}" for p in ser) +
                f"; {t}" + ("" if f01[0] is not None else "; tau 0.1 closed before 50 MPa"), verdict(ok)))
    # F15 w_f increasing in tau at every sigma
    fails, have = [], True
    for x in EVERY:
        ser = [(tt,) + rd.value(rd.col(x, "channel_aperture_m"), tau=tt, store=rd.taus) for tt in taus]
        ser = [p for p in ser if p[1] is not None]
        o, _ = monotone(ser, +1)
        if o is None:
            have = False
        elif not o:
            fails.append(f"{x:g}")
    out.append(("F15", "w_f(tau) increasing" + (f"; fails at {','.join(fails)} MPa" if fails else " at every sigma"),
                verdict(None if not have and not fails else not fails)))
    # F16 needs the conventional cell
    out.append(("F16", "needs the conventional uniform layer (issue 17); not run", "—"))
    # F17 K(tau) peak and band at 10, 30, 50 MPa
    texts, oks = [], []
    for x in (10, 30, 50):
        ser = [(tt, rd.value(rd.kval(x), tau=tt, store=rd.taus)[0]) for tt in taus]
        ser = [p for p in ser if p[1] is not None]
        if len(ser) < 3:
            oks.append(None)
            texts.append(f"{x:g} MPa: too few points")
            continue
        i = max(range(len(ser)), key=lambda j: ser[j][1])
        tstar, kmax = ser[i]
        interior = 0 < i < len(ser) - 1
        f = 0.9 * kmax
        lo = hi = None
        for a, b in zip(ser[:i + 1][::-1][1:], ser[:i + 1][::-1]):  # walk down from the peak
            if a[1] < f:
                lo = a[0] + (f - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
                break
        for a, b in zip(ser[i:], ser[i + 1:]):
            if b[1] < f:
                hi = a[0] + (a[1] - f) / (a[1] - b[1]) * (b[0] - a[0])
                break
        ok_here = interior and 0.5 <= tstar <= 1.0 and lo is not None and 0.3 <= lo <= 0.7
        if ok_here and hi is None:
            ok_here = None  # the upper edge lies beyond the series (1.01): not measured
        elif ok_here:
            ok_here = 0.9 <= hi <= 1.6
        oks.append(ok_here)
        texts.append(f"{x:g} MPa: tau* {tstar:g} ({'interior' if interior else 'edge'}), band "
                     f"[{'<' + str(ser[0][0]) if lo is None else f'{lo:.2f}'}, "
                     f"{'>' + str(ser[-1][0]) if hi is None else f'{hi:.2f}'}]")
    ok = False if False in oks else (None if None in oks else True)
    out.append(("F17", "; ".join(texts), verdict(ok)))
    # F18 K decreasing in sigma for each tau
    fails, have, nodata = [], True, []
    for tt in taus:
        ser = [(x,) + rd.value(rd.kval(x), tau=tt, store=rd.taus) for x in EVERY]
        ser = [p for p in ser if p[1] is not None]
        o, _ = monotone(ser, -1)
        if o is None:
            have = False
            nodata.append(f"{tt:g}")
        elif not o:
            fails.append(f"{tt:g}")
    out.append(("F18", "K(sigma) decreasing" + (f"; fails at tau {','.join(fails)}" if fails else
                                                 " at every tau with data") +
                (f"; fewer than 3 stages with K (closed) at tau {','.join(nodata)}" if nodata else ""),
                verdict(None if not have and not fails else not fails)))
    # F19 w_f(E40) - w_f(E16) at 41.4
    a = rd.seeds(rd.main, "20/40", 8.0, 40.0, 0.75)
    b = rd.seeds(rd.main, "20/40", 8.0, 16.0, 0.75)
    common = sorted(set(a) & set(b))
    d = mean_sd([(at(a[s], 41.4, "channel_aperture_m") - at(b[s], 41.4, "channel_aperture_m")) * 1e3
                 for s in common if at(a[s], 41.4, "channel_aperture_m") is not None])
    w16 = rd.value(rd.col(41.4, "channel_aperture_m"), e=16.0)
    if d[0] is None or w16[0] is None:
        ok = None
    else:
        ok = d[0] > 0 and d[0] > 2 * d[1] / math.sqrt(d[2]) and d[0] < 0.3 * w16[0] * 1e3
    out.append(("F19", f"w_f(E40) - w_f(E16) at 41.4 MPa {fmt(d, 3)} mm (paired), "
                       f"w_f(E16) {fmt((w16[0] * 1e3, w16[1] * 1e3, w16[2]) if w16[0] else w16, 4)} mm", verdict(ok)))
    # F20 K increasing in E at 41.4; K(24)/K(16) - 1 > K(40)/K(32) - 1
    ser = [(e,) + rd.value(rd.kval(41.4), e=e) for e in mods]
    ser = [p for p in ser if p[1] is not None]
    o, t = monotone(ser, +1)
    if o is None or len(ser) < 4:
        ok = None
        txt = "n/a"
    else:
        k = {p[0]: p[1] for p in ser}
        r1, r2 = k[24] / k[16] - 1, k[40] / k[32] - 1
        ok = o and r1 > r2
        txt = f"K(24)/K(16)-1 {r1:+.4f}, K(40)/K(32)-1 {r2:+.4f}"
    out.append(("F20", "K(E) at 41.4 " + ", ".join(f"E{p[0]:g} {p[1]:.4g}±{p[2]:.2g}" for p in ser) +
                f"; {t}; {txt}", verdict(ok)))
    # F21 pillar aperture - w_f at 41.4 for each c
    texts, oks = [], []
    for c in concs:
        v = rd.value(lambda st, mm, tt: None if at(st, 41.4, "pillar_aperture_m") is None else
                     (at(st, 41.4, "pillar_aperture_m") - at(st, 41.4, "channel_aperture_m")) * 1e3, c=c)
        oks.append(None if v[0] is None else v[0] > 0 and v[0] > 2 * v[1] / math.sqrt(v[2]))
        texts.append(f"c{c:g} {fmt(v, 3)} mm")
    out.append(("F21", "pillar - channel aperture " + ", ".join(texts), verdict(None if None in oks else all(oks))))
    # F22 failures decreasing in strength; reversal(50) > reversal(500)
    strengths = [50, 70, 80, 500]
    ser = [(s,) + rd.value(rd.failures(50), store=rd.bond[s]) for s in strengths]
    ser = [p for p in ser if p[1] is not None]
    o, t = monotone(ser, -1)
    r50 = rd.value(rd.reversal, store=rd.bond[50])
    r500 = rd.value(rd.reversal, store=rd.bond[500])
    ok = None if o is None or r50[0] is None or r500[0] is None else (o and greater(r50, r500))
    out.append(("F22", "failures(50) " + ", ".join(f"s{p[0]} {p[1]:.0f}±{p[2]:.2g}" for p in ser) +
                f"; {t}; reversal s50 {fmt(r50, 3)}, s500 {fmt(r500, 3)}", verdict(ok)))
    # F23 pillar radius at 41.4: strength 50 > 500
    p50 = rd.value(rd.col(41.4, "pillar_radius_m"), store=rd.bond[50])
    p500 = rd.value(rd.col(41.4, "pillar_radius_m"), store=rd.bond[500])
    ok = None if p50[0] is None or p500[0] is None else greater(p50, p500)
    mm = lambda v: v if v[0] is None else (v[0] * 1e3, v[1] * 1e3, v[2])
    out.append(("F23", f"pillar radius at 41.4 MPa: s50 {fmt(mm(p50), 4)} mm, s500 {fmt(mm(p500), 4)} mm",
                verdict(ok)))
    out.append(("F24", "needs a full table of the reading and `chanfrac design` (issue 17's campaign); not run", "—"))
    out.append(("F25", "needs stages to 160 MPa; the set stops at 60 MPa", "—"))
    return out


# ---------------------------------------------------------------------------------------------------
def material_strain(reading):
    """P3: the bond failure strain sigma_c / E_bar of the reading's material file."""
    vals = {}
    sec = None
    for ln in (ROOT / "data" / "materials" / f"reading-{reading}.mat").read_text().splitlines():
        ln = ln.split("#")[0].strip()
        if ln.startswith("["):
            sec = ln.strip("[]")
        elif "=" in ln and sec == "proppant":
            k, v = (x.strip() for x in ln.split("=", 1))
            vals[k] = v
    return float(vals["bond_tensile_strength"]) / float(vals["bond_modulus"])


def plausibility(rd, reading, p4dir):
    out = []
    # P1: phi >= 0.20 at every stage <= 50 MPa, c >= 6, tau >= 0.3 (every point of the main store)
    worst = None
    for (m, c, e, t, s), st in rd.main.items():
        if t < 0.3 - 1e-9:
            continue
        for x in st:
            if x["stress_Pa"] <= 50e6 + 1 and (worst is None or x["porosity"] < worst[0]):
                worst = (x["porosity"], f"{m} c{c:g} E{e:g} t{t:g} s{s} at {x['stress_Pa'] * 1e-6:g} MPa")
    out.append(("P1", "n/a" if worst is None else f"min phi {worst[0]:.3f} ({worst[1]})",
                "—" if worst is None else ("R" if worst[0] >= 0.20 else "N")))
    # P2: solid volume <= 0.95 pi r_p^2 x pillar aperture at every stage
    worst = None
    for (m, c, e, t, s), st in rd.main.items():
        solid = c * math.pi * R0 * R0 / RHO_S
        for x in st:
            void = math.pi * x["pillar_radius_m"] ** 2 * x["pillar_aperture_m"]
            r = solid / void
            if worst is None or r > worst[0]:
                worst = (r, f"{m} c{c:g} E{e:g} t{t:g} s{s} at {x['stress_Pa'] * 1e-6:g} MPa")
    out.append(("P2", "n/a" if worst is None else f"max solid/void {worst[0]:.3f} ({worst[1]})",
                "—" if worst is None else ("R" if worst[0] <= 0.95 else "N")))
    eps = material_strain(reading)
    out.append(("P3", f"bond failure strain {eps:.3g}", "R" if 1e-3 <= eps <= 3e-2 else "N"))
    vals = []
    if p4dir:
        for f in sorted(pathlib.Path(p4dir).glob(f"{rd.tag}-s[0-9]*/stages.csv")):
            import csv
            for row in csv.DictReader(open(f)):
                if abs(float(row["target_stress_MPa"]) - 50) < 1e-9:
                    vals.append(float(row["overlap_p99"]))
    v = mean_sd(vals)
    out.append(("P4", "n/a (no dem cell runs)" if v[0] is None else f"P99 overlap/diameter at 50 MPa {fmt(v, 3)}",
                "—" if v[0] is None else ("R" if v[0] < 0.05 else "N")))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--readings", default="a,b,c,d,a-sieve,b-sieve,c-sieve,d-sieve")
    ap.add_argument("--chanfrac", default=os.environ.get("CHANFRAC", str(ROOT / "build/release/src/cli/chanfrac")))
    ap.add_argument("--p4", default="", help="directory of the P4 dem cell runs")
    a = ap.parse_args()
    k = Conductivity(a.chanfrac)
    matrix = {}
    for tag in a.readings.split(","):
        if (STORES / f"{tag}-fixedside").is_dir():
            fs = Reading(tag, k, tau_store=f"{tag}-fixedside")
            print(f"## reading {tag}, tau rows at a fixed cell side l = 13.54 mm "
                  f"({len(fs.taus)} points)\n")
            print("| row | measured | score |\n|---|---|---|")
            for r, txt, v in rows(fs):
                if r in TAU_ROWS:
                    print(f"| {r}{' (core)' if r in CORE else ''} | {txt} | {v} |")
            print()
        rd = Reading(tag, k)
        if not rd.main:
            print(f"## reading {tag}: no points\n")
            continue
        reading = tag.split("-")[0]
        print(f"## reading {tag} ({len(rd.main)} points; bond stores "
              + ", ".join(f"{s}: {len(v)}" for s, v in rd.bond.items() if s != 500) + ")\n")
        print("| row | measured | score |\n|---|---|---|")
        allrows = rows(rd) + plausibility(rd, reading, a.p4)
        for r, txt, v in allrows:
            print(f"| {r}{' (core)' if r in CORE else ''} | {txt} | {v} |")
        matrix[tag] = {r: v for r, _, v in allrows}
        nr = sum(1 for r, _, v in allrows if r.startswith("F") and v == "R")
        nn = sum(1 for r, _, v in allrows if r.startswith("F") and v == "N")
        core_n = sum(1 for r, _, v in allrows if r in CORE and v == "N")
        pfail = [r for r, _, v in allrows if r.startswith("P") and v == "N"]
        print(f"\nsummary {tag}: R {nr}, N {nn}, core N {core_n}, plausibility fails {','.join(pfail) or 'none'}\n")
        sys.stdout.flush()
    if matrix:
        tags = list(matrix)
        names = list(next(iter(matrix.values())))
        print("## readings x rows\n")
        print("| row | " + " | ".join(tags) + " |\n|---|" + "---|" * len(tags))
        for r in names:
            print(f"| {r}{' (core)' if r in CORE else ''} | " + " | ".join(matrix[t][r] for t in tags) + " |")
        for what, test in (("R (F rows)", lambda r, v: r.startswith("F") and v == "R"),
                           ("N (F rows)", lambda r, v: r.startswith("F") and v == "N"),
                           ("N (core rows)", lambda r, v: r in CORE and v == "N"),
                           ("N (P rows)", lambda r, v: r.startswith("P") and v == "N")):
            print(f"| {what} | " + " | ".join(str(sum(1 for r in names if test(r, matrix[t][r]))) for t in tags) + " |")
        print()


if __name__ == "__main__":
    main()
