"""The paper's piston problem: the checks of `undex validate` (bounds and reasons from
tests/validation/test_piston.cpp; the measuring is validation/piston/plot_piston.py --json)."""
from harness import Check, run_failed, summary

NAME = "piston"
TITLE = "Piston problem (paper Figs. 1–2)"
ABOUT = ("A cylinder in water expanding at a constant 200 m/s (r from 5 mm), to 12 µs, run as 1D cylindrical "
         "and as 2D Cartesian (a quarter plane with mirror walls on both axes and a radial piston), same dx "
         "(0.25 mm; quick: 0.5 mm, the test's) and parameters, MLS: the density profiles along a radius and "
         "the piston's work must agree.")
REFERENCE = ("the 1D cylindrical run (the paper's Figs. 1–2 compare the same two geometries by eye); "
             "validation/piston/plot_piston.py")


def validate(ctx):
    dx = 5e-4 if ctx.quick else 2.5e-4
    sets = [f"particles.dx={dx!r}"]
    one = ctx.run("piston_cylindrical", "piston_cylindrical.toml", sets)
    two = ctx.run("piston_cartesian", "piston_cartesian.toml", sets)
    checks = [run_failed(NAME, r, r.name) for r in (one, two) if not r.ok]
    if checks:
        return checks, []
    prefix = ctx.figure_dir(NAME) / "piston"
    lines = []
    m = ctx.plot("piston/plot_piston.py", [one.dir, two.dir, "-o", prefix], ctx.run_root / "piston.json", lines)
    ctx.results_path(NAME, "results.txt").write_text("".join(lines))
    if m is None:
        return checks, []
    label = f"1D cylindrical vs 2D Cartesian, dx = {dx * 1e3:g} mm"
    # The work difference comes from the first shell at the piston and halves with dx
    # (measured 4.6 % at 0.5 mm, 2.1 % at 0.25 mm): bound 8 % at 0.5 mm, so 4 % at 0.25 mm.
    work_bound = 8.0 if ctx.quick else 4.0
    checks += [
        Check(NAME, label, "worst L1(ρ_2D − ρ_1D) over the snapshots, relative to the density rise",
              100 * m["worst_l1_relative_to_rise"], "%", "<", 5.0,
              "the two runs differ in their lattices (shells vs rings, the same spacing) and the 2D front carries the "
              "ring-binning noise of about one spacing; bound 5 % of the density rise (measured 2.6 % at 0.5 mm, "
              "1.5 % at 0.25 mm; test_piston.cpp checks the end time, this the worst snapshot)", REFERENCE,
              fmt=".2f", bfmt="g"),
        Check(NAME, label, "piston work, 2D (×4) over 1D", 100 * (m["piston_work_ratio_2d_over_1d"] - 1), "%", "|·| ≤",
              work_bound, "the difference comes from the first shell at the piston and halves with dx (measured "
              "4.6 % at 0.5 mm, 2.1 % at 0.25 mm); test_piston.cpp's bound is 8 % at 0.5 mm, so 4 % at 0.25 mm",
              "the 1D run's work", fmt="+.2f", bfmt="g"),
    ]
    for r, geom in ((one, "1D cylindrical"), (two, "2D Cartesian")):
        s = summary(r)
        checks.append(Check(NAME, f"{geom} mls dx = {dx * 1e3:g} mm", "energy balance error", s["conservation"]["energy_balance_error"], "",
                            "|·| ≤", 0.01,
                            "a validation allows the MLS form 1 % (the accuracy asked of the other answers; "
                            "test_piston.cpp prints the balance and sets no bound); (E − E0 − W)/max(|E0|, |E|, |W|) "
                            "from summary.json", "conservation of energy with the piston's work", fmt=".2e",
                            bfmt=".0e"))
    figs = [(f"{prefix}_profiles.png", "Piston: density along a radius, 1D cylindrical (lines) and 2D Cartesian "
             "(circles, binned by radius)"), (f"{prefix}_map.png", "Piston: the 2D density field at 12 µs")]
    return checks, figs
