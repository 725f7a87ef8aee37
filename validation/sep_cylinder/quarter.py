#!/usr/bin/python3
"""The SEP case in 3D (cases/sep_quarter_3d.toml, a quarter domain with mirror planes x = 0
and y = 0) against its r–z run (cases/sep_cylinder.toml at the same dx and end time, its
gauges moved to the quarter's): the detonation speed, the cone angle, the shock front along
the charge and the gauges.

Usage: quarter.py RZ_RUNDIR QUARTER_RUNDIR [-o OUTDIR]

Writes OUTDIR/sep_quarter.png (the fronts at the end time and the gauge histories) and
OUTDIR/sep_quarter.json (the measurements), and prints them. The bounds and their reasons are
in checks.py (`undex validate`).

The 3D front (diagnostics/front.csv, docs/outputs.md) has one row per dx-wide z bin and
15° sector of azimuth: six sectors in the quarter. The front along the charge compares, bin by
bin, the median r of the six sectors with the r–z front's r, over the cone fit's range
(plot_sep.cone_fit_points: behind the detonation front, r ≥ 4 r0, 4 r0 above the lit end); the
spread over the sectors (max − min r per bin) says how far the 3D lattice breaks the
axisymmetry.
"""
import argparse
import csv
import importlib.util
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = Path(__file__).resolve().parent
MM, US = 1e3, 1e6


def _plot_sep():
    spec = importlib.util.spec_from_file_location("plot_sep", HERE / "plot_sep.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


ps = _plot_sep()


def gauge_summary(rundir):
    with open(rundir / "diagnostics" / "gauge_summary.csv", newline="") as f:
        return {row["name"]: {k: (v if k == "name" else float(v)) for k, v in row.items()} for row in csv.DictReader(f)}


def front_by_bin(run, t):
    """{z bin index: (z, median r over the bin's rows, max − min r)} of the fit range at t."""
    z, r, _, _ = ps.cone_fit_points(run, t, 4.0, 4.0 * run.r_charge)
    bins = {}
    for zi, ri in zip(z, r):
        bins.setdefault(int(np.floor(zi / run.dx + 1e-9)), []).append((zi, ri))
    return {b: (float(np.mean([p[0] for p in v])), float(np.median([p[1] for p in v])),
                float(max(p[1] for p in v) - min(p[1] for p in v)), len(v)) for b, v in bins.items()}


def measure(rz_dir, q_dir):
    rz, q = ps.Run(rz_dir), ps.Run(q_dir)
    t = min(rz.t_end, q.t_end)
    out = {"time_us": t * US, "dx_mm": q.dx * MM}
    for key, run in (("rz", rz), ("3d", q)):
        d = ps.detonation_speed(run)
        c = ps.cone_angle(run, t)
        out[key] = {
            "detonation_speed_m_per_s": d.get("measured_m_per_s") if d else None,
            "detonation_points": (d or {}).get("fit", {}).get("points"),
            "cone_deg": c.get("measured_deg") if c else None,
            "cone_std_error_deg": c.get("std_error_deg") if c else None,
            "cone_points": c.get("points") if c else None,
            "detonation_front_mm": run.detonation_front_at(t) * MM,
            "energy_balance_error": run.summary["conservation"]["energy_balance_error"],
            "chemical_energy_released_J": run.summary["conservation"]["chemical_energy_released"],
            "particles": run.summary["particles"],
            "wall_seconds": run.summary["wall_seconds"],
            "threads": run.summary["threads"],
        }
    a, b = front_by_bin(rz, t), front_by_bin(q, t)
    common = sorted(set(a) & set(b))
    dr = np.array([b[k][1] - a[k][1] for k in common])
    spread = np.array([b[k][2] for k in common])
    out["front"] = {
        "bins": len(common),
        "z_mm": [a[common[0]][0] * MM, a[common[-1]][0] * MM] if common else None,
        "rms_dr_mm": float(np.sqrt(np.mean(dr ** 2))) * MM if common else None,
        "mean_dr_mm": float(np.mean(dr)) * MM if common else None,
        "max_abs_dr_mm": float(np.max(np.abs(dr))) * MM if common else None,
        "median_sector_spread_mm": float(np.median(spread)) * MM if common else None,
        "max_sector_spread_mm": float(np.max(spread)) * MM if common else None,
        "sectors_per_bin": int(np.median([b[k][3] for k in common])) if common else None,
    }
    g2, g3 = gauge_summary(rz_dir), gauge_summary(q_dir)
    out["gauges"] = {
        name: {"rz_peak_Pa": g2[name]["p_peak"], "3d_peak_Pa": g3[name]["p_peak"],
               "peak_pct": 100 * (g3[name]["p_peak"] / g2[name]["p_peak"] - 1),
               "rz_arrival_us": g2[name]["t_arrival"] * US, "3d_arrival_us": g3[name]["t_arrival"] * US,
               "arrival_pct": 100 * (g3[name]["t_arrival"] / g2[name]["t_arrival"] - 1)}
        for name in g3 if name in g2
    }
    # The quarter holds a quarter of the charge: 4 × its released energy is the whole charge's.
    e2, e3 = out["rz"]["chemical_energy_released_J"], out["3d"]["chemical_energy_released_J"]
    out["chemical_energy_pct"] = 100 * (4 * e3 / e2 - 1) if e2 else None
    return rz, q, t, a, b, out


def figure(rz, q, t, a, b, path):
    fig, (ax, ag) = plt.subplots(1, 2, figsize=(12, 4.6))
    z3, r3, _ = q.front_at(t)
    ax.scatter(z3 * MM, r3 * MM, s=4, c="tab:orange", alpha=0.5, label="3D quarter: front per z bin and 15° sector")
    z2, r2, _ = rz.front_at(t)
    ax.plot(z2 * MM, r2 * MM, "-", c="tab:blue", lw=1.2, label="r–z: front per z bin")
    keys = sorted(b)
    ax.plot([b[k][0] * MM for k in keys], [b[k][1] * MM for k in keys], "-", c="tab:red", lw=1.2,
            label="3D: median over the sectors (compared range)")
    ps.charge_outline(ax, rz)
    ax.axvline(q.detonation_front_at(t) * MM, c="0.5", ls=":", lw=1, label="detonation front (3D)")
    ax.set_xlabel("z [mm]")
    ax.set_ylabel("r [mm]")
    ax.set_title(f"underwater shock front at {t * US:g} µs, dx = {q.dx * MM:g} mm")
    ax.set_xlim(min(z2.min(), z3.min()) * MM - 10, q.detonation_front_at(t) * MM + 20)
    ax.set_ylim(0, max(r2.max(), r3.max()) * MM + 15)
    ax.set_aspect("equal")
    ax.legend(fontsize=7, loc="upper right")
    for run, style, lab in ((rz, "-", "r–z"), (q, "--", "3D")):
        g = ps.read_csv(run.dir / "diagnostics" / "gauges.csv")
        for k, name in enumerate(n for n in g if n != "time"):
            ag.plot(g["time"] * US, g[name] / 1e6, style, c=f"C{k}", lw=1, label=f"{name} {lab}")
    ag.set_xlabel("t [µs]")
    ag.set_ylabel("p [MPa]")
    ag.set_title("gauges, 45° between the mirror planes in 3D")
    ag.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rz", type=Path)
    ap.add_argument("quarter", type=Path)
    ap.add_argument("-o", "--outdir", type=Path)
    args = ap.parse_args()
    outdir = args.outdir or args.quarter
    outdir.mkdir(parents=True, exist_ok=True)
    rz, q, t, a, b, out = measure(args.rz, args.quarter)
    figure(rz, q, t, a, b, outdir / "sep_quarter.png")
    (outdir / "sep_quarter.json").write_text(json.dumps(out, indent=1) + "\n")
    json.dump(out, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
