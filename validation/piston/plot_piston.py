#!/usr/bin/python3
"""The paper's piston problem (its Figs. 1 and 2): 1D cylindrical vs 2D Cartesian.

Usage: plot_piston.py RUN_1D RUN_2D [-o PREFIX] [--json FILE]
Draws PREFIX_profiles.png (density along a radius at every snapshot: lines for the 1D
cylindrical run, circles for the 2D Cartesian run, binned by radius in bins of one
initial spacing) and PREFIX_map.png (the 2D density field at the last snapshot), and
prints, per snapshot, the L1 difference between the two profiles relative to the 1D
density rise (max ρ − ρ0). --json FILE also writes those numbers and the piston's work per
unit length of each run (summary.json; the 2D run is a quarter plane, so its work counts
four times), the measures of tests/validation/test_piston.cpp.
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


def snapshots(run):
    rows = list(csv.DictReader(open(run / "snapshots" / "index.csv")))
    return [(float(r["time"]), np.genfromtxt(run / "snapshots" / r["file"], delimiter=",", names=True)) for r in rows]


def binned(d2, dx, r_lo, r_hi):
    r = np.hypot(d2["x"], d2["y"])
    edges = np.arange(r_lo, r_hi + dx, dx)
    idx = np.digitize(r, edges) - 1
    centres, means = [], []
    for k in range(len(edges) - 1):
        sel = idx == k
        if sel.sum() >= 3:
            centres.append(0.5 * (edges[k] + edges[k + 1]))
            means.append(d2["rho"][sel].mean())
    return np.array(centres), np.array(means)


def compare(d1, d2, dx, rho0=1000.0):
    """L1 difference of the binned 2D profile against the 1D one, over the 1D run's span."""
    order = np.argsort(d1["r"])
    r1, rho1 = d1["r"][order], d1["rho"][order]
    rc, rho2 = binned(d2, dx, r1.min(), r1.max())
    rise = max(rho1.max() - rho0, 1e-12)
    diff = np.abs(rho2 - np.interp(rc, r1, rho1))
    return float(diff.mean() / rise), rc, rho2, rise


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run1d", type=Path)
    ap.add_argument("run2d", type=Path)
    ap.add_argument("--dx", type=float, default=None, help="bin width (default: the 1D run's spacing)")
    ap.add_argument("-o", "--prefix", type=Path, default=None)
    ap.add_argument("--json", type=Path, default=None, help="also write the measured numbers to this JSON file")
    a = ap.parse_args()
    per_time = []
    s1, s2 = snapshots(a.run1d), snapshots(a.run2d)
    dx = a.dx or float(np.median(np.diff(np.sort(s1[0][1]["r"]))))
    prefix = a.prefix or (a.run2d / "piston")
    fig, ax = plt.subplots(figsize=(8, 5))
    worst = 0.0
    for k, ((t1, d1), (t2, d2)) in enumerate(zip(s1, s2)):
        if t1 == 0.0:
            continue
        l1, rc, rho2, rise = compare(d1, d2, dx)
        worst = max(worst, l1)
        per_time.append({"time": t1, "l1_relative_to_rise": l1, "rise": float(rise)})
        print(f"t = {t1 * 1e6:6.2f} us: L1(2D - 1D) / (rho_max - rho0) = {l1:.4f}")
        order = np.argsort(d1["r"])
        line, = ax.plot(d1["r"][order] * 1e3, d1["rho"][order], "-", lw=1.3, label=f"{t1 * 1e6:g} µs, 1D cylindrical")
        ax.plot(rc * 1e3, rho2, "o", mfc="none", ms=4, color=line.get_color(), label=f"{t2 * 1e6:g} µs, 2D Cartesian")
    print(f"worst: {worst:.4f}")
    ax.set_xlabel("r [mm]")
    ax.set_ylabel("density [kg/m³]")
    ax.set_title("Piston problem: lines 1D cylindrical, circles 2D Cartesian (binned by radius)")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(f"{prefix}_profiles.png", dpi=110)

    t, d2 = s2[-1]
    fig, ax = plt.subplots(figsize=(6.2, 5.2))
    sc = ax.scatter(d2["x"] * 1e3, d2["y"] * 1e3, c=d2["rho"], s=1.5, cmap="viridis")
    fig.colorbar(sc, label="density [kg/m³]")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(f"2D Cartesian piston, density at {t * 1e6:g} µs")
    fig.tight_layout()
    fig.savefig(f"{prefix}_map.png", dpi=110)
    if a.json:
        w1 = json.loads((a.run1d / "summary.json").read_text())["conservation"]["boundary_work"]
        w2 = 4.0 * json.loads((a.run2d / "summary.json").read_text())["conservation"]["boundary_work"]
        a.json.write_text(json.dumps({
            "run_1d": str(a.run1d), "run_2d": str(a.run2d), "dx": dx,
            "figures": [f"{prefix}_profiles.png", f"{prefix}_map.png"],
            "snapshots": per_time, "worst_l1_relative_to_rise": worst,
            "end_l1_relative_to_rise": per_time[-1]["l1_relative_to_rise"] if per_time else None,
            "piston_work_1d": w1, "piston_work_2d": w2, "piston_work_ratio_2d_over_1d": w2 / w1,
        }, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
