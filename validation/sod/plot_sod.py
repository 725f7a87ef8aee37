#!/usr/bin/python3
"""Plot an undex Sod shock-tube run against the exact Riemann solution.

Usage:
    /usr/bin/python3 validation/sod/plot_sod.py RUNDIR [RUNDIR2] [-o FILE]
                                               [--gamma 1.4] [--x0 0.5] [--json FILE]

Reads RUNDIR/snapshots/index.csv (header ``index,time,file``; ``file`` is
relative to snapshots/), takes the snapshot with the latest time and draws
density, velocity, pressure and specific internal energy against x together
with the exact solution, in a 2x2 figure saved as RUNDIR/sod.png (or FILE).
A second run directory (e.g. a 2D strip run, or the other formulation) is
overlaid. Snapshot CSVs are 1D planar (x,vx,rho,p,e,h,mat) or 2D Cartesian
(x,y,vx,vy,rho,p,e,h,mat); 2D particles are all drawn against x.

Prints, for each run, the L1 density error mean_i |rho_i - rho_exact(x_i, t)|
over all particles. --json FILE also writes, per run, that error, the particle count
and, for a 2D run, max|v_y| / max|v_x| (cross-flow); when RUNDIR2 is a 1D run, the
mean |rho_1 - rho_2(x)| of the first run against the second's profile (sorted by x,
linearly interpolated), as tests/validation/test_sod.cpp compares the 2D strip with 1D.

The exact solution is an independent numpy implementation of E. F. Toro,
"Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed.,
Springer 2009, §4.2-4.5 (pressure function, Newton iteration for p*,
sampling); the C++ reference is validation/exact/riemann.hpp.
Initial state (Sod 1978): rho=1, p=1, u=0 for x < x0; rho=0.125, p=0.1, u=0
for x > x0.
"""

import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SOD_LEFT = (1.0, 0.0, 1.0)  # rho, u, p
SOD_RIGHT = (0.125, 0.0, 0.1)


# ---------------------------------------------------------------------------
# Exact Riemann solution (Toro ch. 4)
# ---------------------------------------------------------------------------
class ExactRiemann:
    """Exact ideal-gas Riemann solution; states are (rho, u, p) tuples."""

    def __init__(self, left, right, gamma):
        self.gamma = g = float(gamma)
        self.left, self.right = left, right
        (rl, ul, pl), (rr, ur, pr) = left, right
        if min(rl, pl, rr, pr) <= 0.0 or g <= 1.0:
            raise ValueError("need rho > 0, p > 0 on both sides and gamma > 1")
        self.cl = math.sqrt(g * pl / rl)
        self.cr = math.sqrt(g * pr / rr)
        # Pressure positivity condition, Toro eq. (4.40).
        if 2.0 * (self.cl + self.cr) / (g - 1.0) <= ur - ul:
            raise ValueError("initial data generate vacuum")
        self.p_star = self._solve_p_star()
        fl, _ = self._f(self.p_star, left, self.cl)
        fr, _ = self._f(self.p_star, right, self.cr)
        self.u_star = 0.5 * (ul + ur) + 0.5 * (fr - fl)  # Toro eq. (4.9)
        self.rho_star_l = self._star_density(left)
        self.rho_star_r = self._star_density(right)

    def _f(self, p, w, c):
        """Toro eqs. (4.6)-(4.7) and derivative (4.37)."""
        g = self.gamma
        rho, _, pk = w
        if p > pk:  # shock
            a = 2.0 / ((g + 1.0) * rho)
            b = (g - 1.0) / (g + 1.0) * pk
            q = math.sqrt(a / (p + b))
            return (p - pk) * q, q * (1.0 - 0.5 * (p - pk) / (b + p))
        pr = p / pk  # rarefaction
        return (2.0 * c / (g - 1.0) * (pr ** ((g - 1.0) / (2.0 * g)) - 1.0),
                pr ** (-(g + 1.0) / (2.0 * g)) / (rho * c))

    def _solve_p_star(self):
        """Newton on f(p) = f_L + f_R + du (Toro eq. 4.44), two-rarefaction
        initial guess (Toro §4.3.2), stop at relative change 1e-12."""
        g = self.gamma
        (_, ul, pl), (_, ur, pr) = self.left, self.right
        z = (g - 1.0) / (2.0 * g)
        p = ((self.cl + self.cr - 0.5 * (g - 1.0) * (ur - ul))
             / (self.cl / pl ** z + self.cr / pr ** z)) ** (1.0 / z)
        floor = 1e-14 * min(pl, pr)
        p = max(p, floor)
        for _ in range(200):
            fl, dl = self._f(p, self.left, self.cl)
            fr, dr = self._f(p, self.right, self.cr)
            p_new = max(p - (fl + fr + ur - ul) / (dl + dr), floor)
            change = 2.0 * abs(p_new - p) / (p_new + p)
            p = p_new
            if change < 1e-12:
                return p
        raise RuntimeError("Newton iteration for p* did not converge")

    def _star_density(self, w):
        """Toro eqs. (4.50)/(4.57) behind a shock, (4.53)/(4.60) behind a fan."""
        g = self.gamma
        rho, _, pk = w
        ratio = self.p_star / pk
        if self.p_star > pk:
            g6 = (g - 1.0) / (g + 1.0)
            return rho * (ratio + g6) / (g6 * ratio + 1.0)
        return rho * ratio ** (1.0 / g)

    def _side(self, xi, w, c, rho_star, sign):
        """Sample one side of the contact; sign = -1 left, +1 right (Toro §4.5)."""
        g = self.gamma
        gm, gp = g - 1.0, g + 1.0
        rho, u, p = w
        n = xi.size
        out_rho = np.full(n, rho_star)
        out_u = np.full(n, self.u_star)
        out_p = np.full(n, self.p_star)
        ratio = self.p_star / p
        if self.p_star > p:  # shock, speed from Toro eqs. (4.52)/(4.59)
            s = u + sign * c * math.sqrt(gp / (2 * g) * ratio + gm / (2 * g))
            outside = sign * (xi - s) >= 0.0
        else:  # rarefaction, head/tail from Toro eqs. (4.55)/(4.62)
            head = u + sign * c
            tail = self.u_star + sign * c * ratio ** (gm / (2 * g))
            outside = sign * (xi - head) >= 0.0
            fan = ~outside & (sign * (xi - tail) > 0.0)
            # Inside the fan, Toro eqs. (4.56)/(4.63).
            base = 2.0 / gp - sign * gm / (gp * c) * (u - xi[fan])
            out_rho[fan] = rho * base ** (2.0 / gm)
            out_u[fan] = 2.0 / gp * (-sign * c + 0.5 * gm * u + xi[fan])
            out_p[fan] = p * base ** (2.0 * g / gm)
        out_rho[outside], out_u[outside], out_p[outside] = rho, u, p
        return out_rho, out_u, out_p

    def sample(self, xi):
        """(rho, u, p, e) arrays at xi = (x - x0)/t."""
        xi = np.asarray(xi, dtype=float)
        left = xi <= self.u_star
        rho, u, p = (np.empty_like(xi) for _ in range(3))
        for mask, w, c, rs, sign in ((left, self.left, self.cl, self.rho_star_l, -1.0),
                                     (~left, self.right, self.cr, self.rho_star_r, 1.0)):
            r_, u_, p_ = self._side(xi[mask], w, c, rs, sign)
            rho[mask], u[mask], p[mask] = r_, u_, p_
        return rho, u, p, p / ((self.gamma - 1.0) * rho)

    def at(self, x, x0, t):
        x = np.asarray(x, dtype=float)
        if t <= 0.0:  # the initial discontinuity
            xi = np.where(x < x0, -np.inf, np.inf)
        else:
            xi = (x - x0) / t
        return self.sample(xi)


# ---------------------------------------------------------------------------
# Reading a run directory
# ---------------------------------------------------------------------------
def last_snapshot(run_dir):
    """(time, column dict) of the latest snapshot of an undex run directory."""
    snap_dir = os.path.join(run_dir, "snapshots")
    index_path = os.path.join(snap_dir, "index.csv")
    try:
        with open(index_path, newline="") as fh:
            rows = list(csv.DictReader(fh))
    except OSError as err:
        sys.exit(f"plot_sod: cannot read {index_path}: {err.strerror}")
    if not rows or not {"index", "time", "file"} <= set(rows[0]):
        sys.exit(f"plot_sod: {index_path} needs a header 'index,time,file' and one row per snapshot")
    last = max(rows, key=lambda r: (float(r["time"]), int(r["index"])))
    path = os.path.join(snap_dir, last["file"].strip())
    try:
        data = np.genfromtxt(path, delimiter=",", names=True, dtype=float)
    except OSError as err:
        sys.exit(f"plot_sod: cannot read snapshot {path}: {err}")
    data = np.atleast_1d(data)
    cols = {name: np.asarray(data[name]) for name in data.dtype.names}
    missing = {"x", "vx", "rho", "p", "e"} - set(cols)
    if missing:
        sys.exit(f"plot_sod: {path} lacks column(s) {', '.join(sorted(missing))}")
    return float(last["time"]), cols, path


def run_label(run_dir, other):
    name = os.path.basename(os.path.normpath(run_dir))
    if other is not None and os.path.basename(os.path.normpath(other)) == name:
        return os.path.normpath(run_dir)
    return name


# ---------------------------------------------------------------------------
def main(argv=None):
    ap = argparse.ArgumentParser(description="Plot an undex Sod run against the exact solution.")
    ap.add_argument("run_dir", help="undex run directory (holds snapshots/index.csv)")
    ap.add_argument("run_dir2", nargs="?", help="optional second run directory to overlay")
    ap.add_argument("-o", "--output", help="output image (default RUN_DIR/sod.png)")
    ap.add_argument("--gamma", type=float, default=1.4, help="ratio of specific heats (1.4)")
    ap.add_argument("--x0", type=float, default=0.5, help="diaphragm position (0.5)")
    ap.add_argument("--json", help="also write the measured numbers to this JSON file")
    args = ap.parse_args(argv)

    exact = ExactRiemann(SOD_LEFT, SOD_RIGHT, args.gamma)
    runs = []
    for rd, other in ((args.run_dir, args.run_dir2), (args.run_dir2, args.run_dir)):
        if rd is None:
            continue
        t, cols, path = last_snapshot(rd)
        rho_ex = exact.at(cols["x"], args.x0, t)[0]
        l1 = float(np.mean(np.abs(cols["rho"] - rho_ex)))
        dim = 2 if "y" in cols else 1
        label = run_label(rd, other)
        print(f"{label}: t = {t:.6g}, {cols['x'].size} particles ({dim}D), "
              f"L1 density error = {l1:.6e}")
        runs.append(dict(label=label, t=t, cols=cols, l1=l1, dim=dim, run_dir=rd))

    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True)
    panels = (("rho", 0, r"density $\rho$"), ("vx", 1, r"velocity $v_x$"),
              ("p", 2, r"pressure $p$"), ("e", 3, r"specific internal energy $e$"))
    xmin = min(float(np.min(r["cols"]["x"])) for r in runs)
    xmax = max(float(np.max(r["cols"]["x"])) for r in runs)
    xg = np.linspace(xmin, xmax, 4001)
    exact_times = sorted({r["t"] for r in runs})
    exact_profiles = [(t, exact.at(xg, args.x0, t)) for t in exact_times]

    styles = (dict(color="tab:blue", marker="o"), dict(color="tab:red", marker="s"))
    for ax, (key, k, ylabel) in zip(axes.flat, panels):
        for i, (t, prof) in enumerate(exact_profiles):
            lab = "exact" if len(exact_profiles) == 1 else f"exact, t = {t:.4g}"
            ax.plot(xg, prof[k], color="black", lw=1.2, ls="-" if i == 0 else "--",
                    label=lab, zorder=3)
        for r, st in zip(runs, styles):
            size = 1.5 if r["dim"] == 2 else 2.5
            ax.plot(r["cols"]["x"], r["cols"][key], ls="none", marker=st["marker"],
                    ms=size, mew=0, color=st["color"], alpha=0.5 if r["dim"] == 2 else 0.8,
                    label=f"{r['label']} ({r['dim']}D)", zorder=1 if r["dim"] == 2 else 2)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("$x$")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    axes[0, 0].legend(handles, labels, loc="lower left", markerscale=3, fontsize="small")

    times = ", ".join(f"t = {t:.4g}" for t in exact_times)
    l1s = "; ".join(f"{r['label']}: {r['l1']:.3e}" for r in runs)
    fig.suptitle(f"Sod shock tube ($\\gamma$ = {args.gamma:g}, $x_0$ = {args.x0:g}), {times}\n"
                 f"L1 density error  {l1s}")
    fig.tight_layout()
    out = args.output or os.path.join(args.run_dir, "sod.png")
    fig.savefig(out, dpi=130)
    print(f"wrote {out}")
    if args.json:
        write_json(args.json, runs, out)
    return 0


def write_json(path, runs, figure):
    """The measured numbers of each run (and of the first against the second) as JSON."""
    out = {"figure": str(figure), "runs": []}
    for r in runs:
        c = r["cols"]
        entry = {"run": r["run_dir"], "label": r["label"], "time": r["t"], "particles": int(c["x"].size),
                 "dimension": r["dim"], "l1_density": r["l1"]}
        if r["dim"] == 2:
            entry["max_abs_vy_over_max_abs_vx"] = float(np.max(np.abs(c["vy"])) / np.max(np.abs(c["vx"])))
        out["runs"].append(entry)
    if len(runs) == 2 and runs[1]["dim"] == 1:
        ref = runs[1]["cols"]
        order = np.argsort(ref["x"])
        prof = np.interp(runs[0]["cols"]["x"], ref["x"][order], ref["rho"][order])
        out["l1_density_first_vs_second"] = float(np.mean(np.abs(runs[0]["cols"]["rho"] - prof)))
    with open(path, "w") as fh:
        json.dump(out, fh, indent=2)
        fh.write("\n")


if __name__ == "__main__":
    sys.exit(main())
