#!/usr/bin/python3
"""The paper's SEP cylinder (its Figs. 5-6): shock and gas-boundary outlines, peak pressure
along the underwater shock, and the measured checks of validation/sep_cylinder/README.md.

Usage: plot_sep.py RUNDIR [-o OUTDIR] [--bound-gpa P] [--steady-times T1,T2] [--strict]

RUNDIR is what `undex run cases/sep_cylinder.toml -o RUNDIR` writes: case.toml,
summary.json, snapshots/ and diagnostics/ (front.csv, interface.csv, detonation.csv,
envelope.csv, mixing.csv and, when the case has gauges, gauges.csv; docs/outputs.md).
Only case.toml and summary.json are required: a figure or check whose input file is
missing is skipped, and the script says which.

Writes into OUTDIR (default RUNDIR): fig5_outline.png, fig6_peak_pressure.png,
pressure_map.png, mixing.png, cone_angle.png, steady_front.png, gauges.png (if gauges.csv
exists), and sep_checks.json; prints the checks. An OUTDIR ending in .png (as `make run`
passes) means its folder, and fig5_outline.png is also saved under that name.

--bound-gpa: the impedance-matching bound for the water shock at the charge surface, from
validation/exact/impedance_match.hpp (its test prints it). Without it the bound is computed
here from the JWL constants (rarefaction branch only), and the JSON says which was used.
--strict: exit with status 1 when a check with a pass/fail criterion fails.
"""
import argparse
import csv
import json
import math
import sys
import tomllib
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

ATM = 101325.0  # atmospheric pressure [Pa], the paper's Fig. 6 unit
MM, US = 1e3, 1e6  # m -> mm, s -> µs
WATER_DEFAULTS = {"rho0": 1000.0, "c0": 1490.0, "s": 1.79, "gamma": 1.65}  # DESIGN §2


def read_csv(path):
    """Columns of a CSV with a header line as float arrays; None when the file is missing."""
    if not path.is_file():
        return None
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return None
    header, body = rows[0], [r for r in rows[1:] if r]
    data = np.array(body, dtype=float).reshape(len(body), len(header))
    return {name: data[:, k] for k, name in enumerate(header)}


def rows_at(table, t, key="time"):
    """The rows of `table` written at output time t (times are printed to 9 digits)."""
    sel = np.isclose(table[key], t, rtol=1e-7, atol=1e-15)
    return {k: v[sel] for k, v in table.items()}


class Run:
    """case.toml + summary.json + the CSVs of one run directory."""

    def __init__(self, rundir):
        self.dir = rundir
        self.case = tomllib.loads((rundir / "case.toml").read_text())
        self.summary = json.loads((rundir / "summary.json").read_text())
        mats = self.case["materials"]
        explosive = [n for n, m in mats.items() if "detonation" in m]
        if not explosive:
            raise SystemExit(f"{rundir}/case.toml: no material with a [detonation] table")
        self.explosive = explosive[0]
        self.jwl = mats[self.explosive]
        water = [n for n, m in mats.items() if m.get("eos") == "mie-gruneisen"]
        self.water_name = water[0] if water else None
        self.water = {k: (mats[self.water_name].get(k, v) if water else v) for k, v in WATER_DEFAULTS.items()}
        # The charge: a box in r–z (r from the axis), or in 3D a cylinder along z on the axis
        # (cases/sep_quarter_3d.toml); z is the last coordinate in both.
        region = next(r for r in self.case["regions"] if r["material"] == self.explosive)
        if region.get("shape", "box") == "cylinder":
            self.r_charge = region["radius"]
            half = 0.5 * region["length"]
            self.z_bottom, self.z_top = region["center"][-1] - half, region["center"][-1] + half
        else:
            self.r_charge = region["max"][0]
            self.z_bottom, self.z_top = region["min"][-1], region["max"][-1]
        self.length = self.z_top - self.z_bottom
        g = self.case["geometry"]
        self.rmax_domain, self.zmin_domain, self.zmax_domain = g["max"][0], g["min"][-1], g["max"][-1]
        self.dx = self.case["particles"]["dx"]
        self.h = self.case["particles"].get("h_factor", 1.6) * self.dx
        ex = self.summary["explosives"][0]
        self.cj = ex["cj_computed"]
        self.D = ex.get("burn_velocity", self.jwl["detonation"]["velocity"])  # lighting speed
        self.t_end = self.case["time"]["end"]
        self.index = {m["name"]: m["index"] for m in self.summary.get("materials", [])}
        self.missing = []
        diag = rundir / "diagnostics"
        self.front = self._optional(diag / "front.csv", "UWS front (fig5, cone angle, steady front)")
        self.iface = self._optional(diag / "interface.csv", "gas-water boundary (fig5)")
        self.det = self._optional(diag / "detonation.csv", "detonation front (speed check)")
        self.env = self._optional(diag / "envelope.csv", "peak-pressure envelope (fig6, surface pressure)")
        self.mix = self._optional(diag / "mixing.csv", "mixing counts (mixing.png)")
        self.gauges = self._optional(diag / "gauges.csv", "gauge histories (gauges.png)")
        self.snapshots = self._snapshots()

    def _optional(self, path, what):
        table = read_csv(path)
        if table is None or len(next(iter(table.values()))) == 0:
            empty = " (header only)" if table is not None else ""
            self.missing.append(f"{path.relative_to(self.dir)}{empty}: {what}")
            return None
        return table

    def _snapshots(self):
        idx = self.dir / "snapshots" / "index.csv"
        if not idx.is_file():
            self.missing.append("snapshots/index.csv: pressure map")
            return []
        with open(idx, newline="") as f:
            return [(float(r["time"]), self.dir / "snapshots" / r["file"]) for r in csv.DictReader(f)]

    def detonation_front_at(self, t):
        """z of the detonation front at output time t, from detonation.csv, else z_bottom + D t."""
        if self.det is not None and len(self.det["time"]):
            rows = rows_at(self.det, t)
            if len(rows["time"]):
                return float(rows[self._det_key()][-1])
        return min(self.z_bottom + self.D * t, self.z_top)

    def _det_key(self):
        return next(k for k in self.det if k != "time")

    def front_times(self):
        return np.unique(self.front["time"]) if self.front is not None else np.array([])

    def front_at(self, t):
        """UWS points at output time t, sorted by z: (z, r, p)."""
        rows = rows_at(self.front, t)
        order = np.argsort(rows["z"])
        return rows["z"][order], rows["r"][order], rows["p"][order]

    def water_shock_speed(self, p):
        """U_s = c0 + s u_p with p = ρ0 U_s u_p (the water's Hugoniot, DESIGN §2)."""
        w = self.water
        up = (-w["c0"] + np.sqrt(w["c0"] ** 2 + 4.0 * w["s"] * np.maximum(p, 0.0) / w["rho0"])) / (2.0 * w["s"])
        return w["c0"] + w["s"] * up


# ---------------------------------------------------------------------------------------
# Checks


def detonation_speed(run, skip=4e-6):
    """Least-squares slope of z_front(t) for t > skip, before the front reaches the far end."""
    if run.det is None:
        return None
    t, z = run.det["time"], run.det[run._det_key()]
    sel = (t > skip * (1 + 1e-9)) & (z < run.z_top - 2.0 * run.dx)
    if sel.sum() < 3:
        return {"note": f"fewer than 3 detonation-front points after {skip * US:g} µs"}
    t, z = t[sel], z[sel]
    A = np.column_stack([t, np.ones_like(t)])
    coef, res, *_ = np.linalg.lstsq(A, z, rcond=None)
    resid = z - A @ coef
    sigma = math.sqrt(resid @ resid / max(len(t) - 2, 1) / ((t - t.mean()) @ (t - t.mean())))
    speed = float(coef[0])
    rel = speed / run.D - 1.0
    tol = 0.01
    return {
        "measured_m_per_s": speed,
        "std_error_m_per_s": sigma,
        "reference_m_per_s": run.D,
        "reference": "the programmed-burn lighting speed (detonation.velocity, summary burn_velocity)",
        "cj_computed_D_m_per_s": run.cj["D"],
        "relative_difference": rel,
        "relative_difference_to_cj_computed": speed / run.cj["D"] - 1.0,
        "fit": {"t_from_us": skip * US, "points": int(len(t)), "t_to_us": float(t[-1] * US)},
        "tolerance": tol,
        "tolerance_reason": "the front is read on the particle lattice (±dx/2) at each output; over "
        "≥ 5 outputs and ≥ 100 mm of run the slope error from that is ≲ 0.3 %; 1 % leaves room for "
        "the burn-fraction threshold's lag changing as h grows",
        "pass": bool(abs(rel) <= tol),
    }


def cone_fit_points(run, t, rmin_over_r0, zmargin):
    """UWS points at t used for the cone fit: behind the detonation front, r/r0 ≥ rmin, away
    from the outer face (r ≤ r_max − 3h, beyond which the front reaches the open boundary's
    missing neighbours) and ≥ zmargin above the lit end (the initiation's curved cap)."""
    z, r, p = run.front_at(t)
    zdet = run.detonation_front_at(t)
    sel = (
        (z < zdet)
        & (r >= rmin_over_r0 * run.r_charge)
        & (r <= run.rmax_domain - 3.0 * run.h)
        & (z >= run.z_bottom + zmargin)
    )
    return z[sel], r[sel], p[sel], zdet


def cone_angle(run, t, rmin_over_r0=4.0):
    if run.front is None:
        return None
    zmargin = 4.0 * run.r_charge
    z, r, p, zdet = cone_fit_points(run, t, rmin_over_r0, zmargin)
    mach = math.degrees(math.asin(run.water["c0"] / run.D))
    if len(z) < 5:
        return {"note": f"fewer than 5 UWS points at r/r0 >= {rmin_over_r0} behind the detonation front",
                "mach_limit_deg": mach}
    A = np.column_stack([z, np.ones_like(z)])
    coef, *_ = np.linalg.lstsq(A, r, rcond=None)
    resid = r - A @ coef
    sb = math.sqrt(resid @ resid / max(len(z) - 2, 1) / ((z - z.mean()) @ (z - z.mean())))
    slope = float(coef[0])
    theta = math.degrees(math.atan(abs(slope)))
    sigma = math.degrees(sb / (1.0 + slope * slope))
    us = run.water_shock_speed(p)
    theta_h = np.degrees(np.arcsin(np.minimum(us / run.D, 1.0)))
    # The front is a cone only far away: split the fit range at its middle radius and fit
    # each half, to see the angle fall toward the Mach limit with r.
    mid = 0.5 * (r.min() + r.max())
    halves = []
    for w in (r < mid, r >= mid):
        if w.sum() >= 5 and np.ptp(z[w]) > 0:
            b = float(np.polyfit(z[w], r[w], 1)[0])
            halves.append(math.degrees(math.atan(abs(b))))
        else:
            halves.append(None)
    return {
        "inner_half_deg": halves[0],
        "outer_half_deg": halves[1],
        "split_r_over_r0": float(mid / run.r_charge),
        "definition": "θ = angle between the underwater shock front and the axis, atan|dr/dz| of a "
        "straight line r(z) fitted to the UWS points at the end time; a steady front moving with the "
        "detonation at D has normal speed U_s = D sin θ, so θ → asin(c0/D) (the Mach angle) far away",
        "measured_deg": theta,
        "std_error_deg": sigma,
        "slope_dr_dz": slope,
        "fit_r_over_r0": [float(r.min() / run.r_charge), float(r.max() / run.r_charge)],
        "fit_z_mm": [float(z.min() * MM), float(z.max() * MM)],
        "points": int(len(z)),
        "time_us": t * US,
        "mach_limit_deg": mach,
        "mach_limit": f"asin(c0/D) with c0 = {run.water['c0']:g} m/s, D = {run.D:g} m/s",
        "hugoniot_consistent_deg": float(np.median(theta_h)),
        "hugoniot_consistent": "median over the fit points of asin(U_s(p)/D), U_s from the water "
        "Hugoniot at the front pressure p of each point (the angle the front's own strength implies)",
        "consistent_with_limit": bool(theta >= mach - 2.0 * sigma),
        "criterion": "θ ≥ θ_Mach − 2σ: the Mach angle is approached from above, since a compressive "
        "shock runs faster than c0; at r/r0 ≤ 16 it is still noticeably above",
        "_points": (z, r, p, coef),
    }


def steady_front(run, t1, t2, rmax_over_r0=6.0):
    """UWS at t1 shifted by D (t2 − t1) along z against the UWS at t2, near the charge."""
    if run.front is None:
        return None
    z2, r2, _ = run.front_at(t2)
    z1, r1, _ = run.front_at(t1)
    shift = run.D * (t2 - t1)
    zmargin = 4.0 * run.r_charge
    zdet1, zdet2 = run.detonation_front_at(t1), run.detonation_front_at(t2)
    keep1 = (z1 < zdet1) & (z1 >= run.z_bottom + zmargin) & (r1 < rmax_over_r0 * run.r_charge)
    z1s, r1s = z1[keep1] + shift, r1[keep1]
    keep2 = (z2 < zdet2) & (r2 < rmax_over_r0 * run.r_charge)
    if keep1.sum() < 3 or keep2.sum() < 3:
        return {"note": "too few UWS points near the charge at one of the two times"}
    lo, hi = max(z1s.min(), z2[keep2].min()), min(z1s.max(), z2[keep2].max())
    both = keep2 & (z2 >= lo) & (z2 <= hi)
    if both.sum() < 3:
        return {"note": "the two fronts do not overlap near the charge"}
    dr = r2[both] - np.interp(z2[both], z1s, r1s)
    mean_abs = float(np.mean(np.abs(dr)))
    span = float(r2[both].max() - r2[both].min())
    return {
        "t1_us": t1 * US,
        "t2_us": t2 * US,
        "shift_mm": shift * MM,
        "shift": f"D (t2 − t1) with D = {run.D:g} m/s",
        "compared_z_mm": [float(lo * MM), float(hi * MM)],
        "compared_r_over_r0_below": rmax_over_r0,
        "points": int(both.sum()),
        "mean_abs_dr_mm": mean_abs * MM,
        "rms_dr_mm": float(np.sqrt(np.mean(dr * dr)) * MM),
        "mean_dr_mm": float(np.mean(dr) * MM),
        "front_r_range_mm": span * MM,
        "mean_abs_dr_relative_to_range": mean_abs / span if span > 0 else None,
        "tolerance_mm": run.dx * MM,
        "tolerance_reason": "each UWS point is a particle in a dx-wide bin, its r known to ~±dx/2 at each "
        "time; a steady front differs between two times by less than one spacing on average",
        "pass": bool(mean_abs <= run.dx),
        "_curves": (z1, r1, z2, r2, shift, lo, hi),
    }


def impedance_bound_python(run):
    """Planar impedance match of the C-J state onto the water (rarefaction branch): the C+
    invariant u = u_CJ + ∫ sqrt(S/ρ0) dV along p_s(V) = A e^(−R1V) + B e^(−R2V) + C V^(−1−ω)
    (validation/exact/impedance_match.hpp), trapezoid on 40001 points; None if the water is
    stiffer than the products (then pass --bound-gpa)."""
    j, cj, w = run.jwl, run.cj, run.water
    A, B, R1, R2, om, rho0 = (j[k] for k in ("A", "B", "R1", "R2", "omega", "rho0"))
    vcj = rho0 / cj["rho"]
    C = (cj["p"] - A * math.exp(-R1 * vcj) - B * math.exp(-R2 * vcj)) * vcj ** (1 + om)

    def pw(u):
        return w["rho0"] * (w["c0"] + w["s"] * u) * u

    if pw(cj["u"]) >= cj["p"]:
        return None
    V = np.linspace(vcj, 4.0 * vcj, 40001)
    S = R1 * A * np.exp(-R1 * V) + R2 * B * np.exp(-R2 * V) + (1 + om) * C * V ** (-(2 + om))
    g = np.sqrt(S / rho0)
    u = cj["u"] + np.concatenate([[0.0], np.cumsum(0.5 * (g[1:] + g[:-1]) * np.diff(V))])
    ps = A * np.exp(-R1 * V) + B * np.exp(-R2 * V) + C * V ** (-(1 + om))
    f = ps - pw(u)
    k = int(np.argmax(f < 0))
    if k == 0:
        return None
    a = f[k - 1] / (f[k - 1] - f[k])
    return float(ps[k - 1] + a * (ps[k] - ps[k - 1])), float(u[k - 1] + a * (u[k] - u[k - 1]))


def surface_pressure(run, bound_pa, bound_source):
    """Largest envelope p_max of the water particles that started within 2 dx of the charge
    surface, away from both ends: ≥ 4 r0 above the lit end, ≥ 2 r0 behind where the detonation
    front was at the end (so the particle has seen the detonation pass)."""
    if run.env is None:
        return None
    e = run.env
    zdet = run.detonation_front_at(run.t_end) if run.det is not None else run.z_top
    zlo, zhi = run.z_bottom + 4.0 * run.r_charge, min(zdet, run.z_top) - 2.0 * run.r_charge
    sel = (e["r0"] > run.r_charge) & (e["r0"] <= run.r_charge + 2.0 * run.dx) & (e["z0"] >= zlo) & (e["z0"] <= zhi)
    if sel.sum() == 0:
        return {"note": "no water particle next to the charge between its ends"}
    p = e["p_max"][sel]
    k = int(np.argmax(p))
    out = {
        "selection": f"water particles that started at r0 < r ≤ r0 + 2 dx, {zlo * MM:.1f} ≤ z ≤ {zhi * MM:.1f} mm",
        "particles": int(sel.sum()),
        "max_gpa": float(p[k] * 1e-9),
        "max_at_z0_mm": float(e["z0"][sel][k] * MM),
        "median_gpa": float(np.median(p) * 1e-9),
        "p90_gpa": float(np.percentile(p, 90) * 1e-9),
        "bound_gpa": bound_pa * 1e-9 if bound_pa else None,
        "bound": bound_source,
    }
    if bound_pa:
        out["max_over_bound"] = float(p[k] / bound_pa)
        out["criterion"] = ("max ≤ bound: the planar head-on impedance match is an upper bound; the "
                            "grazing detonation along the charge surface gives less")
        out["pass"] = bool(p[k] <= bound_pa)
    return out


# ---------------------------------------------------------------------------------------
# Figures


def save(fig, path, saved):
    fig.savefig(path, dpi=130, bbox_inches="tight")
    plt.close(fig)
    saved.append(str(path))


def charge_outline(ax, run, **kw):
    ax.add_patch(plt.Rectangle((run.z_bottom * MM, 0.0), run.length * MM, run.r_charge * MM, fill=False,
                               ls="-", lw=1.0, ec="0.45", **kw))


def fig5_outline(run, t, cone, path, saved):
    fig, ax = plt.subplots(figsize=(13, 4.6))
    z, r, _ = run.front_at(t)
    ax.plot(z * MM, r * MM, ".", ms=3, color="tab:blue", label="UWS (peak-pressure water particle per z-bin)")
    if run.iface is not None:
        rows = rows_at(run.iface, t)
        ax.plot(rows["z"] * MM, rows["r"] * MM, ".", ms=2.5, color="tab:red",
                label="WB (fictitious interface particles)")
    charge_outline(ax, run, label=f"initial charge (r0 = {run.r_charge * MM:g} mm)")
    zdet = run.detonation_front_at(t)
    ax.axvline(zdet * MM, color="k", ls="--", lw=1.0, label=f"detonation front z = {zdet * MM:.1f} mm")
    mach = math.radians(cone["mach_limit_deg"]) if cone else math.asin(run.water["c0"] / run.D)
    zz = np.linspace(run.zmin_domain, zdet, 50)
    ax.plot(zz * MM, (run.r_charge + (zdet - zz) * math.tan(mach)) * MM, ":", color="0.3", lw=1.2,
            label=f"Mach cone from the front, θ = asin(c0/D) = {math.degrees(mach):.1f}°")
    if cone and "_points" in cone:
        zf, _, _, coef = cone["_points"]
        zl = np.array([zf.min(), zf.max()])
        ax.plot(zl * MM, (coef[0] * zl + coef[1]) * MM, "-", color="tab:green", lw=2.0,
                label=f"fitted cone, θ = {cone['measured_deg']:.1f}° (r/r0 ≥ 4)")
    ax.set_xlim(run.zmin_domain * MM, run.zmax_domain * MM)
    ax.set_ylim(0.0, run.rmax_domain * MM)
    ax.set_aspect("equal")
    ax.set_xlabel("z [mm] (along the charge axis)")
    ax.set_ylabel("r [mm]")
    ax.set_title(f"SEP cylinder: outline of the underwater shock (UWS) and gas-water boundary (WB) at "
                 f"t = {t * US:.1f} µs (cf. the paper's Fig. 5)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=3, fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, path, saved)


def fig6_peak_pressure(run, t, bound_pa, surf, path, saved):
    e = run.env
    r_over = e["r"] / run.r_charge
    # Water alongside the charge, reached by the shock (p_max > 10 atm), whose maximum is not in
    # the last 3h/c0 of the run (the shock still passing over it: p_max not final yet).
    late = run.t_end - 3.0 * run.h / run.water["c0"]
    sel = ((e["z0"] >= run.z_bottom) & (e["z0"] <= run.z_top) & (e["p_max"] > 10.0 * ATM) & (e["t_max"] < late)
           & (r_over >= 1.0))
    x, y = r_over[sel], e["p_max"][sel] / ATM
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    ax.loglog(x, y, ".", ms=1.5, color="0.6", alpha=0.25, rasterized=True,
              label="envelope: p_max of each water particle (alongside the charge)")
    binned = None
    if len(x):
        edges = np.geomspace(1.0, x.max() * 1.0001, 26)
        k = np.digitize(x, edges) - 1
        med = [(math.sqrt(edges[i] * edges[i + 1]), np.median(y[k == i]), (k == i).sum())
               for i in range(len(edges) - 1) if (k == i).sum() >= 5]
        if med:
            bx, by, _ = map(np.array, zip(*med))
            ax.loglog(bx, by, "o-", color="k", ms=4, lw=1.5, label="envelope, median per r/r0 bin")
            binned = {"r_over_r0": bx.tolist(), "p_over_atm": by.tolist()}
    if run.front is not None:
        z, r, p = run.front_at(t)
        zdet = run.detonation_front_at(t)
        f = (z >= run.z_bottom) & (z < zdet) & (r >= run.r_charge)
        ax.loglog(r[f] / run.r_charge, p[f] / ATM, "s", ms=3, mfc="none", color="tab:blue", alpha=0.7,
                  label=f"UWS points at t = {t * US:.0f} µs")
    if bound_pa:
        ax.axhline(bound_pa / ATM, color="tab:red", ls="--", lw=1.0,
                   label=f"impedance-match bound {bound_pa * 1e-9:.2f} GPa (planar, head-on)")
    if surf and "max_gpa" in surf:
        ax.loglog([1.0 + run.dx / run.r_charge], [surf["max_gpa"] * 1e9 / ATM], "*", ms=12, color="tab:red",
                  label=f"charge surface, largest p_max = {surf['max_gpa']:.2f} GPa")
    ax.set_xlabel("r / r0 (position at the time of the maximum)")
    ax.set_ylabel("peak pressure / p_atm (101325 Pa)")
    ax.set_title("Peak pressure along the underwater shock (cf. the paper's Fig. 6)")
    ax.grid(which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    save(fig, path, saved)
    return binned


def read_snapshot(path):
    return read_csv(path)


def pressure_map(run, path, saved):
    t, f = run.snapshots[-1]
    s = read_snapshot(f)
    exp_index = run.index.get(run.explosive, 1)
    gas = s["mat"] == exp_index
    unburnt = gas & (s["burn"] < 0.5) if "burn" in s else np.zeros_like(gas)
    burnt = gas & ~unburnt
    water = ~gas
    fig = plt.figure(figsize=(13, 5.0))
    grid = fig.add_gridspec(2, 2, height_ratios=[14, 0.5], hspace=0.25, wspace=0.15)
    ax = fig.add_subplot(grid[0, :])
    ax.set_aspect("equal")
    ax.set_xlim(run.zmin_domain * MM, run.zmax_domain * MM)
    ax.set_ylim(0.0, run.rmax_domain * MM)
    # Squares of side 1.1 h/h_factor (one particle spacing at the start, where the particles tile
    # the plane; h grows as they spread), capped at 4 dx.
    fig.canvas.draw()
    points_per_mm = ax.get_window_extent().width * 72.0 / fig.dpi / ((run.zmax_domain - run.zmin_domain) * MM)
    spacing = np.minimum(s["h"] / (run.h / run.dx), 4.0 * run.dx) if "h" in s else np.full(len(s["r"]), run.dx)
    size = (1.1 * spacing * MM * points_per_mm) ** 2
    pw = np.maximum(s["p"][water], ATM)
    sw = ax.scatter(s["z"][water] * MM, s["r"][water] * MM, c=pw, s=size[water], marker="s", lw=0, cmap="viridis",
                    norm=LogNorm(vmin=ATM, vmax=max(pw.max(), 10 * ATM)), rasterized=True)
    fig.colorbar(sw, cax=fig.add_subplot(grid[1, 0]), orientation="horizontal").set_label("water p [Pa]")
    if burnt.any():
        pg = np.maximum(s["p"][burnt], 1e5)
        sg = ax.scatter(s["z"][burnt] * MM, s["r"][burnt] * MM, c=pg, s=size[burnt], marker="s", lw=0, cmap="inferno",
                        norm=LogNorm(vmin=max(pg.min(), 1e5), vmax=max(pg.max(), 1e6)), rasterized=True)
        fig.colorbar(sg, cax=fig.add_subplot(grid[1, 1]), orientation="horizontal").set_label(
            "detonation products p [Pa]")
    if unburnt.any():
        ax.scatter(s["z"][unburnt] * MM, s["r"][unburnt] * MM, s=size[unburnt], marker="s", lw=0, color="0.75",
                   rasterized=True, label="unburnt explosive (grey)")
    if run.iface is not None:
        rows = rows_at(run.iface, t)
        if len(rows["time"]):
            ax.plot(rows["z"] * MM, rows["r"] * MM, ".", ms=1.5, color="w", label="WB: interface particles (white)")
    ax.set_xlabel("z [mm]")
    ax.set_ylabel("r [mm]")
    ax.set_title(f"Pressure at t = {t * US:.1f} µs (log scale): water (viridis) and detonation products (inferno)")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper left", fontsize=8, markerscale=3, facecolor="0.6", framealpha=0.9)
    save(fig, path, saved)


def mixing_plot(run, path, saved):
    m = run.mix
    fig, ax = plt.subplots(figsize=(7, 4))
    for key, lab in (("mixed_water", "mixed_water: water particles inside the WB outline"),
                     ("mixed_gas", "mixed_gas: products particles outside the WB outline"),
                     ("gaps", "gaps: interface markers whose two sides no longer touch")):
        if key in m:
            ax.plot(m["time"] * US, m[key], "o-", ms=3, label=lab)
    ax.set_xlabel("t [µs]")
    ax.set_ylabel("count")
    ax.set_title("Gas-water mixing diagnostic (diagnostics/mixing.csv)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, path, saved)


def gauge_plot(run, path, saved):
    g = run.gauges
    where = {x.get("name"): x.get("position") for x in run.case.get("gauges", [])}
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    for name in (k for k in g if k != "time"):
        pos = where.get(name)
        lab = name + (f" (r = {pos[0] * MM:g} mm, z = {pos[1] * MM:g} mm)" if pos else "")
        ax.plot(g["time"] * US, g[name] * 1e-6, lw=1.2, label=lab)
    ax.set_xlabel("t [µs]")
    ax.set_ylabel("p [MPa]")
    ax.set_title("Pressure gauges (diagnostics/gauges.csv)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, path, saved)


def steady_plot(run, steady, path, saved):
    z1, r1, z2, r2, shift, lo, hi = steady["_curves"]
    fig, ax = plt.subplots(figsize=(11, 4.2))
    ax.plot(z1 * MM, r1 * MM, ".", ms=2, color="0.65", label=f"UWS at t1 = {steady['t1_us']:.0f} µs")
    ax.plot((z1 + shift) * MM, r1 * MM, ".", ms=3, color="tab:orange",
            label=f"UWS at t1, shifted by D (t2 − t1) = {shift * MM:.1f} mm")
    ax.plot(z2 * MM, r2 * MM, ".", ms=3, color="tab:blue", label=f"UWS at t2 = {steady['t2_us']:.0f} µs")
    ax.axvspan(lo * MM, hi * MM, color="tab:green", alpha=0.08)
    rlim = steady["compared_r_over_r0_below"] * run.r_charge
    ax.axhline(rlim * MM, color="tab:green", ls=":", lw=1)
    charge_outline(ax, run)
    ax.text(0.99, 0.97, f"compared (shaded, r/r0 < {steady['compared_r_over_r0_below']:g}):\nmean |Δr| = "
            f"{steady['mean_abs_dr_mm']:.2f} mm = {steady['mean_abs_dr_relative_to_range']:.1%} of the front's "
            f"r range, n = {steady['points']}", transform=ax.transAxes, va="top", ha="right", fontsize=9,
            bbox=dict(fc="w", ec="0.7"))
    ax.set_aspect("equal")
    ax.set_xlim(run.zmin_domain * MM, run.zmax_domain * MM)
    ax.set_ylim(0.0, run.rmax_domain * MM)
    ax.set_xlabel("z [mm]")
    ax.set_ylabel("r [mm]")
    ax.set_title("Steady front: the shock near the charge travels with the detonation")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.18), ncol=3, fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, path, saved)


def cone_plot(run, t, cone, path, saved):
    z, r, p = run.front_at(t)
    zdet = run.detonation_front_at(t)
    sel = (z < zdet) & (z >= run.z_bottom + 4.0 * run.r_charge) & (r >= run.r_charge) \
        & (r <= run.rmax_domain - 3.0 * run.h)
    z, r, p = z[sel], r[sel], p[sel]
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    # Local angle: a straight-line fit r(z) to the points in each r/r0 bin of width 1.
    loc = []
    for lo in np.arange(1.0, r.max() / run.r_charge, 1.0):
        w = (r >= lo * run.r_charge) & (r < (lo + 1.0) * run.r_charge)
        if w.sum() >= 5 and np.ptp(z[w]) > 0:
            (b, _), cov = np.polyfit(z[w], r[w], 1, cov=True)
            err = math.degrees(math.sqrt(cov[0, 0]) / (1 + b * b))
            loc.append((lo + 0.5, math.degrees(math.atan(abs(b))), err))
    if loc:
        lx, ly, le = map(np.array, zip(*loc))
        ax.errorbar(lx, ly, yerr=le, fmt="o", ms=5, color="tab:blue", capsize=3,
                    label="local θ: straight-line fit r(z) per unit bin of r/r0")
    th = np.degrees(np.arcsin(np.minimum(run.water_shock_speed(p) / run.D, 1.0)))
    ax.plot(r / run.r_charge, th, ".", ms=3, color="tab:orange", alpha=0.6,
            label="asin(U_s(p)/D): from the front's pressure and the water Hugoniot")
    ax.axhline(cone["mach_limit_deg"], color="k", ls="--", lw=1,
               label=f"Mach limit asin(c0/D) = {cone['mach_limit_deg']:.2f}°")
    if "measured_deg" in cone:
        a, b = cone["fit_r_over_r0"]
        ax.plot([a, b], [cone["measured_deg"]] * 2, "-", color="tab:green", lw=2.5,
                label=f"straight-line fit, θ = {cone['measured_deg']:.2f}° ± {cone['std_error_deg']:.2f}°")
    ax.set_xlabel("r / r0")
    ax.set_ylabel("θ [deg] (between the shock front and the axis)")
    ax.set_ylim(0.0, max(35.0, cone.get("measured_deg", 0) * 1.5))
    ax.set_title(f"Cone half-angle of the underwater shock, t = {t * US:.0f} µs")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, path, saved)


# ---------------------------------------------------------------------------------------


def public(d):
    """The check without its private plotting data (keys starting with '_')."""
    return None if d is None else {k: v for k, v in d.items() if not k.startswith("_")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("rundir", type=Path)
    ap.add_argument("-o", "--output", type=Path, default=None, help="output folder (default RUNDIR)")
    ap.add_argument("--bound-gpa", type=float, default=None,
                    help="impedance-matching bound for the water shock at the charge surface [GPa]")
    ap.add_argument("--steady-times", default=None,
                    help="t1,t2 [s] for the steady-front check (default: the first output with the "
                    "detonation past mid-charge, and the last output)")
    ap.add_argument("--strict", action="store_true", help="exit 1 when a pass/fail check fails")
    a = ap.parse_args()

    run = Run(a.rundir)
    out, alias = a.output or a.rundir, None
    if out.suffix.lower() == ".png":
        out, alias = out.parent, out
    out.mkdir(parents=True, exist_ok=True)
    saved = []
    for m in run.missing:
        print(f"plot_sep: no {m}: skipped (optional)")

    times = run.front_times()
    t_end = float(times[-1]) if len(times) else run.t_end

    # Bound: the C++ value when given, else the Python impedance match.
    py = impedance_bound_python(run)
    if a.bound_gpa is not None:
        bound, source = a.bound_gpa * 1e9, "--bound-gpa (validation/exact/impedance_match.hpp)"
    elif py is not None:
        bound, source = py[0], "computed by plot_sep.py (planar impedance match, rarefaction branch)"
    else:
        bound, source = None, "none (water stiffer than the products: pass --bound-gpa)"

    checks = {
        "run": str(a.rundir),
        "case": run.case.get("name"),
        "end_time_us": t_end * US,
        "dx_mm": run.dx * MM,
        "charge_radius_mm": run.r_charge * MM,
        "charge_length_mm": run.length * MM,
        "particles": run.summary.get("particles"),
        "wall_seconds": run.summary.get("wall_seconds"),
        "cj_computed": run.cj,
        "missing_optional_files": run.missing,
    }
    checks["detonation_speed"] = detonation_speed(run)
    cone = cone_angle(run, t_end) if len(times) else None
    checks["cone_half_angle"] = public(cone)

    steady = None
    if len(times) >= 2:
        if a.steady_times:
            t1, t2 = (float(x) for x in a.steady_times.split(","))
            t1 = float(times[np.argmin(np.abs(times - t1))])
            t2 = float(times[np.argmin(np.abs(times - t2))])
        else:
            t2 = float(times[-1])
            mid = run.z_bottom + 0.5 * run.length
            later = [t for t in times[:-1] if run.detonation_front_at(t) >= mid]
            t1 = float(later[0]) if later else float(times[-2])
        steady = steady_front(run, t1, t2) if t1 < t2 else {"note": "t1 must be < t2"}
    checks["steady_front"] = public(steady)

    surf = surface_pressure(run, bound, source)
    if surf is not None and py is not None:
        surf["bound_python_gpa"] = py[0] * 1e-9
        surf["bound_python_interface_velocity_m_per_s"] = py[1]
    checks["surface_pressure"] = surf

    # Figures
    if run.front is not None and len(times):
        fig5_outline(run, t_end, cone, out / "fig5_outline.png", saved)
        if alias is not None:
            fig5_outline(run, t_end, cone, alias, saved)
        if cone and "mach_limit_deg" in cone:
            cone_plot(run, t_end, cone, out / "cone_angle.png", saved)
    if steady and "_curves" in steady:
        steady_plot(run, steady, out / "steady_front.png", saved)
    if run.env is not None:
        checks["peak_pressure_binned"] = fig6_peak_pressure(run, t_end, bound, surf, out / "fig6_peak_pressure.png",
                                                            saved)
    if run.snapshots:
        pressure_map(run, out / "pressure_map.png", saved)
    if run.mix is not None:
        mixing_plot(run, out / "mixing.png", saved)
    if run.gauges is not None:
        gauge_plot(run, out / "gauges.png", saved)
    checks["figures"] = saved

    (out / "sep_checks.json").write_text(json.dumps(checks, indent=2, ensure_ascii=False) + "\n")
    report(checks)
    print(f"plot_sep: wrote {len(saved)} figures and {out / 'sep_checks.json'}")
    failed = [k for k, v in checks.items() if isinstance(v, dict) and v.get("pass") is False]
    if failed:
        print(f"plot_sep: outside tolerance: {', '.join(failed)}")
    return 1 if (a.strict and failed) else 0


def report(c):
    def status(d):
        return "" if "pass" not in d else ("  [pass]" if d["pass"] else "  [FAIL]")

    d = c["detonation_speed"]
    if d and "measured_m_per_s" in d:
        print(f"detonation speed  {d['measured_m_per_s']:.1f} ± {d['std_error_m_per_s']:.1f} m/s vs D = "
              f"{d['reference_m_per_s']:g} ({d['relative_difference']:+.2%}; C-J of the JWL constants "
              f"{d['cj_computed_D_m_per_s']:.1f}, {d['relative_difference_to_cj_computed']:+.2%}){status(d)}")
    elif d:
        print(f"detonation speed  {d['note']}")
    k = c["cone_half_angle"]
    if k and "measured_deg" in k:
        print(f"cone half-angle   θ = {k['measured_deg']:.2f} ± {k['std_error_deg']:.2f}° (front vs axis, "
              f"r/r0 {k['fit_r_over_r0'][0]:.1f}-{k['fit_r_over_r0'][1]:.1f}) vs Mach limit asin(c0/D) = "
              f"{k['mach_limit_deg']:.2f}°, Hugoniot-consistent {k['hugoniot_consistent_deg']:.2f}°"
              + ("" if k["consistent_with_limit"] else "  [below the Mach limit]"))
    elif k:
        print(f"cone half-angle   {k['note']}")
    s = c["steady_front"]
    if s and "mean_abs_dr_mm" in s:
        print(f"steady front      t1 = {s['t1_us']:.0f}, t2 = {s['t2_us']:.0f} µs, shift {s['shift_mm']:.1f} mm: "
              f"mean |Δr| = {s['mean_abs_dr_mm']:.2f} mm ({s['mean_abs_dr_relative_to_range']:.1%} of the "
              f"{s['front_r_range_mm']:.1f} mm r range, n = {s['points']}) vs dx = {s['tolerance_mm']:g} mm"
              f"{status(s)}")
    elif s:
        print(f"steady front      {s['note']}")
    p = c["surface_pressure"]
    if p and "max_gpa" in p:
        b = f"{p['bound_gpa']:.3f} GPa ({p['bound']})" if p["bound_gpa"] else p["bound"]
        print(f"surface pressure  max {p['max_gpa']:.3f} GPa (median {p['median_gpa']:.3f}, n = {p['particles']}) "
              f"vs impedance-match bound {b}{status(p)}")
        if "bound_python_gpa" in p:
            print(f"                  (bound computed here: {p['bound_python_gpa']:.4f} GPa)")
    elif p:
        print(f"surface pressure  {p['note']}")


if __name__ == "__main__":
    sys.exit(main())
