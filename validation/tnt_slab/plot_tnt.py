#!/usr/bin/python3
"""The paper's 1D TNT slab (its Figs. 3-4): pressure profiles against the C-J pressure and
the exact Taylor wave.

Usage: plot_tnt.py RUN [RUN ...] [-o FILE] [--times 2e-6,4e-6,...] [--json FILE]
With one RUN: its pressure profile at every snapshot (paper Fig. 3) and, dotted, the exact
self-similar Taylor wave behind a C-J detonation lit at the wall (computed here from the
JWL constants in RUN/case.toml: the C-J isentrope through the C-J point of
RUN/summary.json). With several RUNs (e.g. N = 100, 200, 500, 1000): their profiles at
the given times (paper Fig. 4). Prints the peak pressure per snapshot.

--json FILE (one RUN, output every 2 µs) also writes the measures of
tests/validation/test_tnt_slab.cpp, same definitions: the front (the last particle, in x,
with p > P_CJ/2) fitted by least squares over 4-12 µs; the peak pressure and the Taylor-wave
error mean |p − p_Taylor| / P_CJ at 12 µs; the burn fraction in [0, 1], never decreasing
between snapshots (particles matched by x order: in 1D they keep it) and 1 at x < front − 5h
at 12 µs; the energy balance (E − E0 − W) / E0; and, when the run has a gauge named `wall`
(`--set 'gauges=[{name="wall", position=[L − dx/2]}]'`, the first particle's place at the
far wall), its largest pressure over 14-16 µs against the exact reflected shock.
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


def reflected_shock(jwl, cj):
    """Pressure of the shock reflected when the C-J detonation meets a rigid wall head-on,
    the independent numpy version of validation/exact/reflected_shock.hpp: Rankine–Hugoniot
    u1² = (p2 − p1)(v1 − v2), e2 − e1 = ½ (p1 + p2)(v1 − v2), p2 = p_JWL(ρ2, e2), with
    e1 = e0 + ½ p_CJ (1/ρ0 − 1/ρ_CJ) on the products' Hugoniot (Cooper, Explosives
    Engineering, §19; Fickett & Davis, Detonation, §2); bisection in v2."""
    A, B, R1, R2, w, rho0, e0 = (jwl[k] for k in ("A", "B", "R1", "R2", "omega", "rho0", "e0"))
    v1, p1, u1 = 1.0 / cj["rho"], cj["p"], cj["u"]
    e1 = e0 + 0.5 * p1 * (1.0 / rho0 - v1)

    def p2_of(v2):
        rho2, V = 1.0 / v2, rho0 * v2  # V = ρ0/ρ2
        cold = A * (1 - w / (R1 * V)) * np.exp(-R1 * V) + B * (1 - w / (R2 * V)) * np.exp(-R2 * V)
        dv = v1 - v2
        return (cold + w * rho2 * (e1 + 0.5 * p1 * dv)) / (1.0 - 0.5 * w * rho2 * dv)

    lo, hi = 0.3 * v1, v1 * (1.0 - 1e-12)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if (p2_of(mid) - p1) * (v1 - mid) - u1 * u1 > 0.0:
            lo = mid
        else:
            hi = mid
    return float(p2_of(0.5 * (lo + hi)))


def measure(run, snaps, mat, summary, f):
    """The measures of tests/validation/test_tnt_slab.cpp (SlabMeasure) from the snapshots."""
    cj = summary["explosives"][0]["cj_computed"]
    pcj = cj["p"]
    fronts, last_burn = [], None
    min_increase, in_range, burnt_behind = 1.0, True, None
    peak12 = taylor12 = None
    for t, path in snaps:
        d = np.genfromtxt(path, delimiter=",", names=True)
        o = np.argsort(d["x"], kind="stable")
        x, p, h, burn = d["x"][o], d["p"][o], d["h"][o], d["burn"][o]
        front = float(x[p > 0.5 * pcj].max()) if np.any(p > 0.5 * pcj) else 0.0
        if last_burn is not None:
            min_increase = min(min_increase, float(np.min(burn - last_burn)))
        last_burn = burn
        in_range = in_range and bool(np.all((burn >= 0.0) & (burn <= 1.0)))
        if 4e-6 * (1 - 1e-9) <= t <= 12e-6 * (1 + 1e-9):
            fronts.append((t, front))
        if abs(t - 12e-6) < 1e-12:
            peak12 = float(p.max())
            taylor12 = float(np.mean(np.abs(p - f(x, t)))) / pcj
            burnt_behind = bool(np.all(burn[x < front - 5.0 * h] == 1.0))
    ft, fx = np.array(fronts).T
    speed = float(np.polyfit(ft, fx, 1)[0])
    cons = summary["conservation"]
    e0, e1 = cons["start"]["total_energy"], cons["end"]["total_energy"]
    out = {
        "particles": summary["particles"], "formulation": summary["formulation"],
        "cj_computed": cj, "front_fit_times": [float(t) for t in ft],
        "front_speed": speed, "front_speed_relative_to_cj": speed / cj["D"] - 1.0,
        "peak_pressure_12us": peak12, "peak_pressure_12us_over_pcj": peak12 / pcj if peak12 else None,
        "taylor_l1_12us_over_pcj": taylor12,
        "burn_min_increase": min_increase, "burn_in_range": in_range, "burnt_behind_front_12us": burnt_behind,
        "energy_balance_error": (e1 - e0 - cons["boundary_work"]) / e0,
        "chemical_energy_released": cons.get("chemical_energy_released"),
        "reflected_shock_exact": reflected_shock(mat, cj),
    }
    gauges = snaps[0][1].parent.parent / "diagnostics" / "gauges.csv"
    if gauges.is_file():
        g = np.genfromtxt(gauges, delimiter=",", names=True)
        if g.dtype.names and "wall" in g.dtype.names:
            sel = (g["time"] > 14e-6) & (g["time"] <= 16e-6)
            out["wall_peak_14_16us"] = float(np.nanmax(g["wall"][sel]))
            out["wall_peak_over_reflected_exact"] = out["wall_peak_14_16us"] / out["reflected_shock_exact"]
    return out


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
    ap.add_argument("--json", type=Path, default=None, help="also write the measured numbers (one RUN) to this JSON file")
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
    if a.json:
        if len(a.runs) != 1:
            sys.exit("plot_tnt: --json takes one RUN")
        m = {"run": str(a.runs[0]), "figure": str(out)}
        m.update(measure(a.runs[0], snaps, mat, summary, f))
        a.json.write_text(json.dumps(m, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
