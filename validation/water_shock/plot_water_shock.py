#!/usr/bin/python3
"""Planar piston into Mie-Grueneisen water: pressure profiles against the exact shock.

Usage: plot_water_shock.py RUN [RUN ...] [-o FILE]
Each RUN is an undex run of cases/water_shock.toml (any piston speed, any formulation).
Exact (the EOS's reference Hugoniot): U_s = c0 + s u_p, p = rho0 U_s u_p, front at U_s t.
Prints, per run, the plateau pressure (middle 60 % between piston and front) against exact.
"""
import argparse
import csv
import json
import sys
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
    a = ap.parse_args()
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
        label = f"u_p = {up:g} m/s, {summary['formulation']}"
        print(f"{label}: plateau p = {plateau:.4e} Pa (exact {pe:.4e}, {100 * (plateau / pe - 1):+.2f} %), "
              f"front {front * 1e3:.3f} mm (exact {us * t * 1e3:.3f}), "
              f"energy balance error {summary['conservation']['energy_balance_error']:.2e}")
        style = "-" if summary["formulation"] == "mls" else "--"
        line, = ax.plot(x * 1e3, p / 1e9, style, lw=1.2, label=label)
        ax.plot([xp * 1e3, us * t * 1e3, us * t * 1e3], [pe / 1e9, pe / 1e9, 0], ":", color=line.get_color(), lw=1)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("pressure [GPa]")
    ax.set_title(f"Piston into water at t = {t * 1e6:g} µs (dotted: exact)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
