"""The planar water shock: the checks of `undex validate` (bounds and reasons from
tests/validation/test_water_shock.cpp; the measuring is plot_water_shock.py --json)."""
from harness import PAPER_MLS_KNOWN, Check, in_mode, relative, run_failed

NAME = "water_shock"
TITLE = "Planar water shock"
ABOUT = ("A piston driven at u_p = 200, 500 and 1000 m/s into Mie–Grüneisen water (ρ0 = 1000, c0 = 1490 m/s, "
         "s = 1.79), 1D planar, to 10 µs, dx = 0.1 mm (quick: 0.2 mm, the test's): the shock state and speed "
         "on the water's Hugoniot, the piston's work and the energy balance, in the three formulations.")
REFERENCE = ("the EOS's reference Hugoniot: U_s = c0 + s u_p, p = ρ0 U_s u_p, ρ = ρ0 U_s/(U_s − u_p), front at "
             "U_s t, piston work p u_p t per unit area (validation/water_shock/plot_water_shock.py)")

MLS_WHY = ("the MLS form is not conservative: it loses energy in the shock, the more the stronger the shock "
           "(measured balance errors 0.7 %, 3.5 %, 8.8 % at 200, 500, 1000 m/s), and its plateau pressure is low by "
           "about half that (−0.5 %, −1.7 %, −4.0 %); bounds set from those figures to guard against regressions "
           "(test_water_shock.cpp)")
CONS_WHY = "the conservative form satisfies the jump conditions, so its plateau must reach the exact state (test_water_shock.cpp)"
MLSC_WHY = ("the conservative MLS form conserves energy and momentum pair by pair (docs/theory.md), so it satisfies "
            "the jump conditions and is held to the conservative form's bounds")
# The conservative formulations: why, and the measured plateau p and ρ errors the reasons quote.
CONS = {"conservative": (CONS_WHY, "within 0.25 %", "within 0.06 %"),
        "mls_conservative": (MLSC_WHY, "within 0.07 %", "within 0.014 %")}


def validate(ctx):
    """Every run in the case's time-stepping mode; the mls_conservative ones also in the other
    (Context.run_modes), measured apart so that the figure stays the primary runs'."""
    checks, primary, second = [], [], []
    dx = 2e-4 if ctx.quick else 1e-4
    for f in ("mls", "conservative", "mls_conservative"):
        for up in (200, 500, 1000):
            name = f"water_shock_{up}_{f}"
            sets = [f"boundaries.xmin.velocity={up}", f"particles.dx={dx!r}", f"solver.formulation={f}"]
            pair = ctx.run_modes(NAME, name, "water_shock.toml", sets) if f == "mls_conservative" else \
                [(None, ctx.run(name, "water_shock.toml", sets))]
            for k, (mode, run) in enumerate(pair):
                if run.ok:
                    (primary if k == 0 else second).append(run)
                else:
                    checks += in_mode([run_failed(NAME, run, f"u_p = {up} m/s, {f}")], mode or run.mode)
    png = ctx.figure_dir(NAME) / "water_shock.png"
    lines = []
    figures = []
    if primary:
        lines.append(f"-- {primary[0].mode} steps:\n")
        m = ctx.plot("water_shock/plot_water_shock.py", [*[r.dir for r in primary], "-o", png],
                     ctx.run_root / "water_shock.json", lines)
        if m is not None:
            checks += [c for run, r in zip(primary, m["runs"]) for c in in_mode(_checks(r), run.mode)]
            figures.append((png, "Piston into water: pressure at 10 µs, three formulations, against the exact "
                                 "shock (dotted)"))
    if second:  # the other mode: measured the same way, its figure beside the runs
        lines.append(f"-- {second[0].mode} steps:\n")
        m = ctx.plot("water_shock/plot_water_shock.py", [*[r.dir for r in second], "-o",
                     ctx.run_root / f"water_shock_{second[0].mode}.png"],
                     ctx.run_root / f"water_shock_{second[0].mode}.json", lines)
        if m is not None:
            checks += [c for run, r in zip(second, m["runs"]) for c in in_mode(_checks(r), run.mode)]
    ctx.results_path(NAME, "results.txt").write_text("".join(lines))
    return checks, figures


def _checks(r):
    cons = r["formulation"] in CONS
    label = f"u_p = {r['piston_velocity']:g} m/s, {r['formulation']}"
    why, m_p, m_rho = CONS.get(r["formulation"], (MLS_WHY, "", ""))
    dx = r["dx"]
    return [
        Check(NAME, label, "plateau pressure vs ρ0 U_s u_p", relative(r["plateau_pressure"], r["plateau_pressure_exact"]),
              "%", "|·| ≤", 1.0 if cons else 5.0,
              why + (f": bound 1 % (measured {m_p})" if cons else ": bound 5 %"), REFERENCE, fmt="+.2f",
              bfmt="g", note=f"exact {r['plateau_pressure_exact'] / 1e9:.4g} GPa"),
        Check(NAME, label, "plateau density vs ρ0 U_s/(U_s − u_p)",
              relative(r["plateau_density"], r["plateau_density_exact"]), "%", "|·| ≤", 0.2 if cons else 1.0,
              why + (f": bound 0.2 % (measured {m_rho})" if cons else ": bound 1 %"), REFERENCE, fmt="+.3f",
              bfmt="g", note=f"exact {r['plateau_density_exact']:.1f} kg/m³"),
        Check(NAME, label, "plateau velocity vs u_p", relative(r["plateau_velocity"], r["piston_velocity"]), "%",
              "|·| ≤", 1.0, "the water behind the shock moves with the piston: 1 % (test_water_shock.cpp)", REFERENCE,
              fmt="+.3f", bfmt="g"),
        Check(NAME, label, "front position minus U_s t", 1e3 * (r["front"] - r["front_exact"]), "mm", "|·| ≤", 0.8,
              "the smeared shock is 3–4 h wide and starts late off the impulsively started piston: the test's "
              "bound, 4 spacings at its dx = 0.2 mm (measured −3 to +1 spacing there). The lag is measured to be "
              "about the same distance at dx = 0.1 mm (≈ 0.5 mm in the conservative form), not the same number "
              "of spacings, so the bound stays 0.8 mm rather than 4 × 0.1 mm", REFERENCE, fmt="+.3f", bfmt="g",
              note=f"{(r['front'] - r['front_exact']) / dx:+.1f} dx"),
        Check(NAME, label, "piston work vs p u_p t", relative(r["piston_work"], r["piston_work_exact"]), "%", "|·| ≤",
              3.0 if cons else 10.0,
              "the mirror particles' rate of work, integrated, against p u_p t: within 3 % in the conservative "
              "forms (the front lags by up to 3 spacings of 160, measured −1.7 %; mls_conservative +0.01 to "
              "+0.22 %), 10 % MLS (measured −8.7 % at 1000 m/s) (test_water_shock.cpp)", REFERENCE, fmt="+.2f",
              bfmt="g"),
        Check(NAME, label, "energy balance (E − E0 − W)/W", r["energy_balance_error"], "", "|·| ≤",
              1e-3 if cons else 0.01,
              "the conservative forms close to round-off with global steps (compatible energy, docs/theory.md; "
              "measured ≤ 1.6e-15) and to the coupling across rungs with individual steps (mls_conservative "
              "1.0e-5 to 2.4e-5), bound 1e-3 (test_water_shock.cpp)" if cons
              else "a validation allows the MLS form 1 % (the accuracy asked of the other answers); its "
              "formulation loses 0.7–8.8 % in these shocks (test_water_shock.cpp keeps 10 % as a regression guard)",
              "conservation of energy with the piston's work", fmt=".2e", bfmt=".0e",
              known="" if cons else PAPER_MLS_KNOWN),
    ]
