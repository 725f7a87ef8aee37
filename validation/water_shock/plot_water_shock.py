#!/usr/bin/python3
"""Planar piston into Mie-Grueneisen water: pressure profiles against the exact shock.

Usage: plot_water_shock.py RUN [RUN ...] [-o FILE] [--json FILE]
Each RUN is an undex run of cases/water_shock.toml (any piston speed, any formulation).
Exact (the EOS's reference Hugoniot): U_s = c0 + s u_p, p = rho0 U_s u_p,
rho = rho0 U_s / (U_s - u_p), front at U_s t, piston work p u_p t per unit area.
Prints, per run, the plateau pressure (middle 60 % between piston and front) against exact.
--json FILE also writes, per run, the plateau means of p, rho and v, the front (the last
particle, in x, with p above half the peak), the piston's work and the energy balance
(E - E0 - W) / W, with their exact values: the measures of tests/validation/test_water_shock.cpp.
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

RHO0, C0, S = 1000.0, 1490.0, 1.79


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("-o", "--output", type=Path, default=Path("water_shock.png"))
    ap.add_argument("--json", type=Path, default=None, help="also write the measured numbers to this JSON file")
    a = ap.parse_args()
    measured = []
    fig, ax = plt.subplots(figsize=(9, 5))
    for run in a.runs:
        case = (run / "case.toml").read_text()
        up = float(case.split("[boundaries.xmin]")[1].split("velocities = [")[1].split("]")[0].split(",")[0]) \
            if "[boundaries.xmin]" in case else None
        summary = json.load(open(run / "summary.json"))
        rows = list(csv.DictReader(open(run / "snapshots" / "index.csv")))
        last = max(rows, key=lambda r: float(r["time"]))
        t = float(last["time"])
        d = np.genfromtxt(run / "snapshots" / last["file"], delimiter=",", names=True)
        order = np.argsort(d["x"])
        x, p = d["x"][order], d["p"][order]
        if up is None:
            up = float(np.median(d["vx"][p > 0.5 * p.max()]))
        us = C0 + S * up
        pe = RHO0 * us * up
        front = x[np.nonzero(p > 0.5 * p.max())[0].max()]
        xp = up * t
        sel = (x > xp + 0.2 * (front - xp)) & (x < xp + 0.8 * (front - xp))
        plateau = p[sel].mean()
        cons = summary["conservation"]
        work = cons["boundary_work"]
        measured.append({
            "run": str(run), "formulation": summary["formulation"], "piston_velocity": up, "time": t,
            "dx": float(tomllib.loads(case)["particles"]["dx"]), "particles": summary["particles"],
            "plateau_pressure": float(plateau), "plateau_pressure_exact": pe,
            "plateau_density": float(d["rho"][order][sel].mean()), "plateau_density_exact": RHO0 * us / (us - up),
            "plateau_velocity": float(d["vx"][order][sel].mean()),
            "front": float(front), "front_exact": us * t,
            "piston_work": work, "piston_work_exact": RHO0 * us * up * up * t,
            "energy_balance_error": (cons["end"]["total_energy"] - cons["start"]["total_energy"] - work) / work,
        })
        label = f"u_p = {up:g} m/s, {summary['formulation']}"
        print(f"{label}: plateau p = {plateau:.4e} Pa (exact {pe:.4e}, {100 * (plateau / pe - 1):+.2f} %), "
              f"front {front * 1e3:.3f} mm (exact {us * t * 1e3:.3f}), "
              f"energy balance error {summary['conservation']['energy_balance_error']:.2e}")
        style = {"mls": "-", "conservative": "--"}.get(summary["formulation"], "-.")
        line, = ax.plot(x * 1e3, p / 1e9, style, lw=1.2, label=label)
        ax.plot([xp * 1e3, us * t * 1e3, us * t * 1e3], [pe / 1e9, pe / 1e9, 0], ":", color=line.get_color(), lw=1)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("pressure [GPa]")
    ax.set_title(f"Piston into water at t = {t * 1e6:g} µs (dotted: exact)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)
    if a.json:
        a.json.write_text(json.dumps({"figure": str(a.output), "runs": measured}, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
