"""Sod's shock tube: the checks of `undex validate` (bounds and reasons from
tests/validation/test_sod.cpp; the measuring is validation/sod/plot_sod.py --json)."""
from harness import PAPER_MLS_KNOWN, Check, run_failed, summary

NAME = "sod"
TITLE = "Sod shock tube"
ABOUT = ("Planar ideal gas (γ = 1.4), ρ, p = 1, 1 | 0.125, 0.1 at x0 = 0.5, to t = 0.2: shock capturing, "
         "the contact and the rarefaction fan, in 1D at dx = 1/400 and 1/800 in the three formulations, and "
         "as a 2D Cartesian strip (8 particles across, mirror walls) that must give the 1D answer.")
REFERENCE = ("exact Riemann solution, E. F. Toro, Riemann Solvers and Numerical Methods for Fluid Dynamics, "
             "3rd ed. 2009, §4.2–4.5 (validation/sod/plot_sod.py; C++: validation/exact/riemann.hpp)")

L1_BOUND = {400: 0.0096, 800: 0.0082}
L1_REASON = ("the L1 error is dominated by the smeared shock and contact (a few h wide, so ∝ dx) plus, in the "
             "MLS form, a 1.5 % overshoot of the plateau velocity; the DESIGN's 1D prototype measured 0.008 "
             "(1/400) and 0.006 (1/800); the bound allows 20 % above those (tests/validation/test_sod.cpp)")
ENERGY_BOUND = {"conservative": 1e-5, "mls": 5e-3, "mls_conservative": 1e-5}
ENERGY_REASON = {
    "conservative": "fixed walls: the conservative form with compatible energy (docs/theory.md) conserves "
                    "Σ m (e + v²/2) to round-off (measured −1.4e-14, 1.3e-14; the plain leap-frog's O(dt²) error "
                    "was 7e-7); bound 1e-5 (test_sod.cpp)",
    "mls": "the MLS form is not conservative: the DESIGN's prototype drifted 0.2 %; bound 0.5 % (test_sod.cpp; "
           "tighter than the 1 % allowed the MLS form elsewhere)",
    "mls_conservative": "fixed walls: the conservative MLS form's pair terms are antisymmetric (docs/theory.md), so it "
                        "conserves Σ m (e + v²/2) to round-off with compatible energy, like the conservative form "
                        "(measured −1.1e-14 at 1/400, 6.3e-15 at 1/800); the conservative form's bound, 1e-5",
}


def validate(ctx):
    checks, figures, table = [], [], []
    figdir = ctx.figure_dir(NAME)
    runs = {}
    for f in ("mls", "conservative", "mls_conservative"):
        for n in (400, 800):
            run = ctx.run(f"sod_{f}_{n}", "sod.toml", [f"particles.dx={1 / n!r}", f"solver.formulation={f}"])
            label = f"1D {f} dx = 1/{n}"
            if not run.ok:
                checks.append(run_failed(NAME, run, label))
                continue
            png = figdir / f"sod_{f}_{n}.png" if n == 800 else run.dir / "sod.png"
            m = ctx.plot("sod/plot_sod.py", [run.dir, "-o", png], run.dir / "sod.json")
            if m is None:
                continue
            if n == 800:
                figures.append((png, f"Sod, {f}, dx = 1/800, against the exact solution"))
            runs[(f, n)] = (run, m["runs"][0])
            checks += _run_checks(label, f, n, run, m["runs"][0]["l1_density"])
            table.append(_table_row(label, run, m["runs"][0]["l1_density"]))
        if (f, 400) in runs and (f, 800) in runs:
            ratio = runs[(f, 800)][1]["l1_density"] / runs[(f, 400)][1]["l1_density"]
            checks.append(Check(NAME, f"1D {f}", "L1(ρ) at 1/800 over L1(ρ) at 1/400", ratio, op="<", bound=1.0,
                                fmt=".3f", bfmt="g", reason="the error must fall with dx (test_sod.cpp)", reference=REFERENCE))

    if ctx.quick:  # the strip takes 3-9 s; tests/validation/test_sod.cpp runs it in ctest
        if table:
            _write_results(ctx, table)
        return checks, figures
    strip = ctx.run("sod_strip", "sod_strip.toml")
    if not strip.ok:
        checks.append(run_failed(NAME, strip, "2D strip mls dx = 1/400"))
    elif ("mls", 400) in runs:
        line = runs[("mls", 400)]
        png = figdir / "sod_strip_vs_1d.png"
        m = ctx.plot("sod/plot_sod.py", [strip.dir, line[0].dir, "-o", png], strip.dir / "sod.json")
        if m is not None:
            figures.append((png, "Sod: the 2D strip (all particles against x) over the 1D run, MLS, dx = 1/400"))
            s, l1_line = m["runs"][0], line[1]["l1_density"]
            label = "2D strip mls dx = 1/400"
            checks += _run_checks(label, "mls", 400, strip, s["l1_density"], mass=True)
            checks.append(Check(
                NAME, label, "L1(ρ_2D − ρ_1D) over the 1D run's L1(ρ − ρ_exact)",
                m["l1_density_first_vs_second"] / l1_line, op="<", bound=0.5, fmt=".3f", bfmt="g",
                reason="the 2D kernel weights its neighbours differently, so the fronts differ a little; a "
                       "y-dependence or a wall leak would show as a difference of the order of the error itself: "
                       "bound half the 1D error (test_sod.cpp)",
                reference="the 1D run at the same dx", note=f"L1(2D − 1D) = {m['l1_density_first_vs_second']:.3e}"))
            checks.append(Check(
                NAME, label, "max |v_y| / max |v_x|", s["max_abs_vy_over_max_abs_vx"], op="<", bound=1e-8, fmt=".2e", bfmt=".0e",
                reason="the strip is symmetric row by row: cross-flow is round-off only (test_sod.cpp)",
                reference="no flow across the strip"))
            table.append(_table_row(label, strip, s["l1_density"]))

    if table:
        _write_results(ctx, table)
    return checks, figures


def _run_checks(label, f, n, run, l1, mass=True):
    s = summary(run)
    out = [Check(NAME, label, "L1(ρ) = mean |ρ − ρ_exact| at t = 0.2", l1, op="<", bound=L1_BOUND[n], fmt=".3e", bfmt=".2g",
                 reason=L1_REASON, reference=REFERENCE)]
    out.append(Check(NAME, label, "energy balance error", s["conservation"]["energy_balance_error"], op="|·| ≤",
                     bound=ENERGY_BOUND[f], fmt=".2e", bfmt=".0e", reason=ENERGY_REASON[f] + "; (E − E0 − W)/max(|E0|, |E|, |W|) "
                     "from summary.json", reference="conservation of energy (walls fixed, W = 0)",
                     known=PAPER_MLS_KNOWN if f == "mls" else ""))
    if mass:
        out.append(Check(NAME, label, "relative mass change", s["conservation"]["relative_mass_change"], op="=",
                         bound=0.0, fmt=".1e", bfmt="g", reason="particles keep their masses and none is lost: Σ m is the same "
                         "to the bit (test_sod.cpp)", reference="conservation of mass"))
    return out


def _table_row(label, run, l1):
    s = summary(run)
    return (f"| {label} | {s['particles']} | {l1:.4e} | {s['conservation']['energy_balance_error']:.2e} | "
            f"{s['steps']} | {s['wall_seconds']:.2f} | {s['pairs_per_second']:.3e} |")


def _write_results(ctx, rows):
    text = ["# Sod shock tube: results of the last `undex validate`", "",
            "L1 = mean |ρ − ρ_exact| over the particles at t = 0.2 (exact: Toro 2009, §4).", "",
            "| run | particles | L1(ρ) | energy balance error | steps | wall s | pairs/s |",
            "|---|---|---|---|---|---|---|", *rows, "",
            "Plots: `sod_mls_800.png`, `sod_conservative_800.png`, `sod_mls_conservative_800.png`, "
            "`sod_strip_vs_1d.png`.",
            "The checks with their bounds and reasons: `validation/report.md` (from `validation/sod/checks.py`)."]
    ctx.results_path(NAME, "results.md").write_text("\n".join(text) + "\n")
