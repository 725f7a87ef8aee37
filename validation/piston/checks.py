"""The paper's piston problem: the checks of `undex validate` (bounds and reasons from
tests/validation/test_piston.cpp; the measuring is validation/piston/plot_piston.py --json)."""
from harness import PAPER_MLS_KNOWN, Check, in_mode, run_failed, summary

NAME = "piston"
TITLE = "Piston problem (paper Figs. 1–2)"
ABOUT = ("A cylinder in water expanding at a constant 200 m/s (r from 5 mm), to 12 µs, run as 1D cylindrical "
         "and as 2D Cartesian (a quarter plane with mirror walls on both axes and a radial piston), same dx "
         "(0.25 mm; quick: 0.5 mm, the test's) and parameters, MLS and conservative MLS: the density profiles "
         "along a radius and the piston's work must agree.")
REFERENCE = ("the 1D cylindrical run (the paper's Figs. 1–2 compare the same two geometries by eye); "
             "validation/piston/plot_piston.py")

ENERGY = {
    "mls": (0.01, "a validation allows the MLS form 1 % (the accuracy asked of the other answers; test_piston.cpp "
                  "prints the balance and sets no bound)"),
    "mls_conservative": (1e-3, "the conservative MLS form conserves energy pair by pair and each step's energy is "
                               "compatible (docs/theory.md), so the balance with the piston's work closes to "
                               "round-off while the particles share one rung (measured −4.0e-16 1D, −1.3e-14 2D at "
                               "0.25 mm, in both step modes); the conservative form's bound for a piston into "
                               "water, 1e-3 (test_water_shock.cpp)"),
}


def validate(ctx):
    """Both geometries in the case's time-stepping mode; the mls_conservative pair also in the
    other mode (Context.run_modes), compared the same way, its figures beside the runs."""
    dx = 5e-4 if ctx.quick else 2.5e-4
    checks, figs, lines = [], [], []  # lines: results.txt, the plot script's output
    for f in ("mls", "mls_conservative"):
        sets = [f"particles.dx={dx!r}", f"solver.formulation={f}"]
        tag = "" if f == "mls" else f"_{f}"
        if f == "mls":
            pairs = [[(None, ctx.run(f"piston_cylindrical{tag}", "piston_cylindrical.toml", sets)),
                      (None, ctx.run(f"piston_cartesian{tag}", "piston_cartesian.toml", sets))]]
        else:  # per mode, the 1D and the 2D run
            pairs = zip(ctx.run_modes(NAME, f"piston_cylindrical{tag}", "piston_cylindrical.toml", sets),
                        ctx.run_modes(NAME, f"piston_cartesian{tag}", "piston_cartesian.toml", sets))
        for k, ((mode, one), (_, two)) in enumerate(pairs):
            mode = mode or one.mode
            failed = in_mode([run_failed(NAME, r, r.name) for r in (one, two) if not r.ok], mode)
            checks += failed
            if not failed:
                # the primary mode's figures go in the report, the other's beside its runs
                prefix = ctx.figure_dir(NAME) / f"piston{tag}" if k == 0 else ctx.run_root / f"piston{tag}_{mode}"
                c, fg = _compare(ctx, f, dx, one, two, prefix, lines)
                checks += in_mode(c, mode)
                figs += fg if k == 0 else []
    ctx.results_path(NAME, "results.txt").write_text("".join(lines))
    return checks, figs


def _compare(ctx, f, dx, one, two, prefix, lines):
    lines.append(f"{f}, {one.mode} steps:\n")
    m = ctx.plot("piston/plot_piston.py", [one.dir, two.dir, "-o", prefix], ctx.run_root / f"{prefix.name}.json",
                 lines)
    if m is None:
        return [], []
    label = f"1D cylindrical vs 2D Cartesian {f}, dx = {dx * 1e3:g} mm"
    # The work difference comes from the first shell at the piston and halves with dx
    # (measured 4.6 % at 0.5 mm, 2.1 % at 0.25 mm): bound 8 % at 0.5 mm, so 4 % at 0.25 mm.
    work_bound = 8.0 if ctx.quick else 4.0
    checks = [
        Check(NAME, label, "worst L1(ρ_2D − ρ_1D) over the snapshots, relative to the density rise",
              100 * m["worst_l1_relative_to_rise"], "%", "<", 5.0,
              "the two runs differ in their lattices (shells vs rings, the same spacing) and the 2D front carries the "
              "ring-binning noise of about one spacing; bound 5 % of the density rise (measured MLS 2.6 % at 0.5 mm, "
              "1.5 % at 0.25 mm, conservative MLS 1.7 %, 1.2 %; test_piston.cpp checks the end time, this the worst "
              "snapshot)", REFERENCE,
              fmt=".2f", bfmt="g"),
        Check(NAME, label, "piston work, 2D (×4) over 1D", 100 * (m["piston_work_ratio_2d_over_1d"] - 1), "%", "|·| ≤",
              work_bound, "the difference comes from the first shell at the piston and halves with dx (measured "
              "MLS 4.6 % at 0.5 mm, 2.1 % at 0.25 mm, conservative MLS 2.5 %, 1.0 %); test_piston.cpp's bound is "
              "8 % at 0.5 mm, so 4 % at 0.25 mm",
              "the 1D run's work", fmt="+.2f", bfmt="g"),
    ]
    bound, why = ENERGY[f]
    for r, geom in ((one, "1D cylindrical"), (two, "2D Cartesian")):
        checks.append(Check(NAME, f"{geom} {f} dx = {dx * 1e3:g} mm", "energy balance error",
                            summary(r)["conservation"]["energy_balance_error"], "", "|·| ≤", bound,
                            why + "; (E − E0 − W)/max(|E0|, |E|, |W|) from summary.json",
                            "conservation of energy with the piston's work", fmt=".2e", bfmt=".0e",
                            known=PAPER_MLS_KNOWN if f == "mls" else ""))
    figs = [(f"{prefix}_profiles.png", f"Piston, {f}: density along a radius, 1D cylindrical (lines) and 2D "
             "Cartesian (circles, binned by radius)"),
            (f"{prefix}_map.png", f"Piston, {f}: the 2D density field at 12 µs")]
    return checks, figs
