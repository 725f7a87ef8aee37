#!/usr/bin/python3
"""The paper's 1D TNT slab (its Figs. 3-4): pressure profiles against the C-J pressure and
the exact Taylor wave.

Usage: plot_tnt.py RUN [RUN ...] [-o FILE] [--times 2e-6,4e-6,...]
With one RUN: its pressure profile at every snapshot (paper Fig. 3) and, dotted, the exact
self-similar Taylor wave behind a C-J detonation lit at the wall (computed here from the
JWL constants in RUN/case.toml: the C-J isentrope through the C-J point of
RUN/summary.json). With several RUNs (e.g. N = 100, 200, 500, 1000): their profiles at
the given times (paper Fig. 4). Prints the peak pressure per snapshot.
"""
import argparse
import csv
import json
import sys
import tomllib
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def taylor_wave(jwl, cj):
    """Return f(x, t) -> p of the exact Taylor wave (Fickett & Davis, Detonation, §2)."""
    A, B, R1, R2, w, rho0 = (jwl[k] for k in ("A", "B", "R1", "R2", "omega", "rho0"))
    D, pcj, rhocj = cj["D"], cj["p"], cj["rho"]
    Vcj = rho0 / rhocj
    C = (pcj - A * np.exp(-R1 * Vcj) - B * np.exp(-R2 * Vcj)) * Vcj ** (1 + w)

    def ps(V):
        return A * np.exp(-R1 * V) + B * np.exp(-R2 * V) + C * V ** (-(1 + w))

    def c_of(V):  # c² = -v² dp/dv, v = V/rho0
        dpdV = -R1 * A * np.exp(-R1 * V) - R2 * B * np.exp(-R2 * V) - (1 + w) * C * V ** (-(2 + w))
        return np.sqrt(-(V / rho0) ** 2 * rho0 * dpdV)

    # Along the isentrope from V_CJ outward: u(V) = u_CJ - ∫_{V_CJ}^{V} c/V dV (C- invariant,
    # dρ/ρ = -dV/V), until u = 0 (the plateau).
    V = np.linspace(Vcj, 3.0 * Vcj, 20001)
    c = c_of(V)
    integrand = c / V
    I = np.concatenate([[0.0], np.cumsum(0.5 * (integrand[1:] + integrand[:-1]) * np.diff(V))])
    u = cj["u"] - I
    k = np.argmax(u <= 0.0)
    V, c, u = V[: k + 1], c[: k + 1], u[: k + 1]
    xi = u + c  # increases toward the front
    p = ps(V)
    pplat, cplat = p[-1], c[-1]

    def f(x, t):
        s = np.asarray(x) / t
        return np.where(s >= D, 0.0, np.where(s <= cplat, pplat, np.interp(s, xi[::-1], p[::-1])))

    return f, pplat, cplat


def load(run):
    rows = list(csv.DictReader(open(run / "snapshots" / "index.csv")))
    snaps = [(float(r["time"]), run / "snapshots" / r["file"]) for r in rows]
    case = tomllib.loads((run / "case.toml").read_text())
    summary = json.load(open(run / "summary.json"))
    return snaps, case, summary


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("-o", "--output", type=Path, default=None)
    ap.add_argument("--times", default="4e-6,8e-6,12e-6")
    a = ap.parse_args()
    snaps, case, summary = load(a.runs[0])
    mat = next(iter(case["materials"].values()))
    cj = summary["explosives"][0]["cj_computed"]
    f, pplat, cplat = taylor_wave(mat, cj)
    length = case["geometry"]["max"][0] - case["geometry"]["min"][0]
    fig, ax = plt.subplots(figsize=(9, 5))
    if len(a.runs) == 1:
        for t, path in snaps:
            if t <= 0:
                continue
            d = np.genfromtxt(path, delimiter=",", names=True)
            o = np.argsort(d["x"])
            line, = ax.plot(d["x"][o] * 1e3, d["p"][o] / 1e9, "-", lw=1.2, label=f"{t * 1e6:.0f} µs")
            if cj["D"] * t < length:
                xx = np.linspace(0, length, 2000)
                ax.plot(xx * 1e3, f(xx, t) / 1e9, ":", color=line.get_color(), lw=1)
            print(f"t = {t * 1e6:5.1f} us: peak p = {d['p'].max() / 1e9:.3f} GPa ({d['p'].max() / cj['p']:.3f} P_CJ)")
        title = f"TNT slab, N = {summary['particles']}, {summary['formulation']} (dotted: exact Taylor wave)"
    else:
        times = [float(s) for s in a.times.split(",")]
        for run in a.runs:
            sn, _, su = load(run)
            for t in times:
                path = min(sn, key=lambda s: abs(s[0] - t))[1]
                d = np.genfromtxt(path, delimiter=",", names=True)
                o = np.argsort(d["x"])
                ax.plot(d["x"][o] * 1e3, d["p"][o] / 1e9, "-", lw=1, label=f"N = {su['particles']}, {t * 1e6:g} µs")
        for t in times:
            xx = np.linspace(0, length, 2000)
            ax.plot(xx * 1e3, f(xx, t) / 1e9, "k:", lw=1)
        title = "TNT slab: resolution (dotted: exact Taylor wave)"
    ax.axhline(cj["p"] / 1e9, color="k", lw=0.8, ls="--", label=f"P_CJ = {cj['p'] / 1e9:.1f} GPa")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("pressure [GPa]")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    out = a.output or a.runs[0] / "tnt.png"
    fig.savefig(out, dpi=110)
    print(f"Taylor-wave plateau {pplat / 1e9:.3f} GPa, plateau sound speed {cplat:.1f} m/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
