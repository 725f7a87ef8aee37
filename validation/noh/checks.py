"""Noh's implosion: the checks of `undex validate` (bounds and reasons from
tests/validation/test_noh.cpp; the measuring is validation/noh/plot_noh.py --json)."""
from harness import PAPER_MLS_KNOWN, Check, relative, run_failed, summary

NAME = "noh"
TITLE = "Noh implosion"
ABOUT = ("Cold ideal gas (γ = 5/3) streaming at unit speed toward the axis (cylinder) or the centre (sphere), "
         "to t = 0.6: an infinitely strong shock, the wall heating at the axis and the free-fall state "
         "ahead of it, in 1D cylindrical and spherical geometry in the three formulations (dx = 0.0025); the "
         "cylinder also as a 2D axisymmetric (r, z) slab that must give the 1D answer (MLS and conservative "
         "MLS), the sphere in 2D axisymmetric geometry (MLS, reported) and in a 3D octant (conservative, dx = 0.02).")
REFERENCE = ("W. F. Noh, J. Comput. Phys. 72 (1987) 78: shock at r = t/3, ρ = 4^(α+1) behind it (16, 64), "
             "(1 + t/r)^α ahead of it (validation/noh/plot_noh.py)")

# Bounds of tests/validation/test_noh.cpp, per formulation (and α for the MLS plateau); the conservative
# MLS form conserves energy pair by pair (docs/theory.md), so it is held to the conservative form's.
TOL = {
    ("conservative", 1): dict(shock=3.0, plateau=10.0, energy=1e-4),
    ("conservative", 2): dict(shock=3.0, plateau=10.0, energy=1e-4),
    ("mls_conservative", 1): dict(shock=3.0, plateau=10.0, energy=1e-4),
    ("mls_conservative", 2): dict(shock=3.0, plateau=10.0, energy=1e-4),
    ("mls", 1): dict(shock=12.0, plateau=15.0, energy=0.01),
    ("mls", 2): dict(shock=12.0, plateau=25.0, energy=0.01),
}
SHOCK_REASON = {
    "conservative": "exact jump conditions put the shock at t/3 (measured 0.195 cyl, 0.197 sph); bound 3 %, "
                    "about two particle spacings at the front (test_noh.cpp)",
    "mls": "the MLS form is not conservative and loses 11–13 % of the energy in the infinitely strong shock, so "
           "the shock runs ahead (measured +9 %, +10 %); bound 12 %, a regression guard: the error is the "
           "formulation's (test_noh.cpp)",
    "mls_conservative": "conservative by construction (docs/theory.md), so the exact jump conditions put the shock "
                        "at t/3 (measured +1.4 % cyl, +1.6 % sph); the conservative form's bound, 3 %, about two "
                        "particle spacings at the front (test_noh.cpp)",
}
PLATEAU_REASON = {
    "conservative": "the continuity density overshoots behind a strong shock (the known SPH tilt, up to +10 % at "
                    "the front; measured +7.1 % cyl, +3.3 % sph); bound 10 % (test_noh.cpp)",
    "mls": "the lost energy leaves the plateau low (measured −12.8 % cyl, −19.7 % sph); bounds 15 % cyl, 25 % sph, "
           "regression guards: the error is the formulation's (test_noh.cpp)",
    "mls_conservative": "it conserves energy, so the plateau must reach the exact state up to the continuity "
                        "density's error behind a strong shock: the conservative form's bound, 10 %, set for the "
                        "known SPH tilt there (test_noh.cpp; measured −2.5 % cyl, −5.0 % sph)",
}
ENERGY_REASON = {
    "conservative": "global steps with compatible energy (docs/theory.md) conserve it to round-off (measured 6e-22 "
                    "cyl, 7e-15 sph); bound 1e-4 (test_noh.cpp)",
    "mls": "a validation allows the MLS form 1 % (the accuracy asked of the other answers); it loses 11–13 % in "
           "this shock (test_noh.cpp keeps 20 % as a regression guard), so this check fails by design of the "
           "formulation, not of the bound",
    "mls_conservative": "conservative by construction, and each step's energy compatible (docs/theory.md): energy "
                        "conserved to round-off with global steps (measured −1.3e-14 cyl, −1.4e-14 sph); the "
                        "conservative form's bound, 1e-4 (test_noh.cpp)",
}


def validate(ctx):
    checks, figures = [], []
    figdir = ctx.figure_dir(NAME)
    lines = []  # results.txt: the plot script's lines
    dx = 0.0025
    one_d = {}
    for geom, alpha in (("cylindrical", 1), ("spherical", 2)):
        for f in ("mls", "conservative", "mls_conservative"):
            run = ctx.run(f"noh_{geom}_{f}", f"noh_{geom}.toml", [f"particles.dx={dx!r}", f"solver.formulation={f}"])
            label = f"1D {geom} {f} dx = {dx:g}"
            if not run.ok:
                checks.append(run_failed(NAME, run, label))
                continue
            png = figdir / f"noh_{geom}_{f}.png"
            m = ctx.plot("noh/plot_noh.py", [run.dir, "-o", png], run.dir / "noh.json", lines)
            if m is None:
                continue
            one_d[(geom, f)] = m
            figures.append((png, f"Noh, {geom}, {f}: density and radial velocity at t = 0.6"))
            checks += _checks_1d(label, f, alpha, m, summary(run))

    # The cylinder as a 2D axisymmetric slab of 8 rows between mirror walls, against 1D at
    # the same dx (quick: the test's dx = 0.005, with its own 1D run). Not the conservative
    # form: it goes unstable at the axis-wall corner in (r, z) (test_noh.cpp).
    sdx = 0.005 if ctx.quick else dx
    for f in ("mls", "mls_conservative"):
        sets = [f"particles.dx={sdx!r}", f"solver.formulation={f}"]
        if ctx.quick:
            run = ctx.run(f"noh_cylindrical_{f}_0.005", "noh_cylindrical.toml", sets)
            m = ctx.plot("noh/plot_noh.py", [run.dir, "-o", run.dir / "noh.png"], run.dir / "noh.json", lines) \
                if run.ok else None
            one_d[("cylindrical", f)] = m
            sets += ["geometry.max=[1.0, 0.04]", "regions.0.max=[1.0, 0.04]"]
        slab = ctx.run("noh_cylinder_rz" if f == "mls" else f"noh_cylinder_rz_{f}", "noh_cylinder_rz.toml", sets)
        label = f"2D axisymmetric slab {f} dx = {sdx:g}"
        if not slab.ok:
            checks.append(run_failed(NAME, slab, label))
            continue
        png = figdir / f"noh_cylinder_rz_{f}.png"
        m = ctx.plot("noh/plot_noh.py", [slab.dir, "--alpha", "1", "-o", png], slab.dir / "noh.json", lines)
        line = one_d.get(("cylindrical", f))
        if m is not None and line is not None:
            figures.append((png, f"Noh, cylinder as a 2D axisymmetric slab, {f}"))
            checks += _checks_slab(label, f, m, line, sdx)
            e = summary(slab)["conservation"]["energy_balance_error"]
            if f == "mls":
                checks.append(Check(NAME, label, "energy balance error", e, reason="reported (test_noh.cpp sets no "
                                    "bound for the slab)", reference="conservation of energy", fmt=".2e"))
            else:
                checks.append(Check(NAME, label, "energy balance error", e, "", "|·| ≤", TOL[(f, 1)]["energy"],
                                    "the hoop force's work closes the balance in (r, z) too (docs/theory.md): "
                                    "energy conserved to round-off with global steps (measured −5.3e-15); the 1D cylinder's bound "
                                    "(test_noh.cpp sets none for the slab)", "conservation of energy",
                                    fmt=".2e", bfmt=".0e"))

    if not ctx.quick:
        # Without the smoothing length's sampling floor (solver.h_sampling_floor = 0) the
        # conservative MLS slab loses its z-symmetry at h = 1.6 dx: under the uniaxial
        # compression h shrinks as ρ^(-1/2) below the unchanged spacing along z, and the
        # antisymmetrised (transposed) half of the pair force is then unstable across the
        # rows. Reported, with the run at h = 2.4 dx (also without the floor) that isolates the
        # cause: a kernel wide enough across the rows keeps the flow z-independent.
        f = "mls_conservative"
        for hf, bound in ((1.6, None), (2.4, 1e-8)):
            run = ctx.run(f"noh_cylinder_rz_mls_conservative_nofloor_h{hf:g}", "noh_cylinder_rz.toml",
                          [f"particles.dx={dx!r}", f"solver.formulation={f}", f"particles.h_factor={hf!r}",
                           "solver.h_sampling_floor=0"])
            label = f"2D axisymmetric slab {f} dx = {dx:g}, h = {hf:g} dx, no sampling floor"
            stopped = summary(run) if (run.dir / "summary.json").exists() else {}
            if not run.ok and bound is None and stopped.get("status") == "unstable":
                # The instability the floor prevents, grown until it stops the run: with
                # compatible energy the kinetic energy of the rows' cross-flow is taken from
                # their heat, and a particle near the axis ends with ρ, e < 0 (summary.json).
                checks.append(Check(NAME, label, "stopped as unstable at t", stopped.get("end_time"),
                                    reason="reported: what the sampling floor prevents (the run with it, above, "
                                    "holds the test's 1e-8 and completes); the run ends on its state check",
                                    reference=stopped.get("message", run.message), fmt=".3f"))
                continue
            if not run.ok:
                checks.append(run_failed(NAME, run, label))
                continue
            m = ctx.plot("noh/plot_noh.py", [run.dir, "--alpha", "1", "-o", run.dir / "noh.png"],
                         run.dir / "noh.json", lines)
            if m is None:
                continue
            if bound is None:
                checks.append(Check(NAME, label, "max |v_z| / max |v_r|", m["max_abs_vz_over_max_abs_vr"],
                                    reason="reported: what the sampling floor prevents (the run with it, above, "
                                    "holds the test's 1e-8)", reference="no flow along z", fmt=".2e"))
            else:
                checks.append(Check(NAME, label, "max |v_z| / max |v_r|", m["max_abs_vz_over_max_abs_vr"], "", "<",
                                    bound, "no z-dependence (test_noh.cpp's bound); with a kernel wide enough across "
                                    "the compressed rows the antisymmetrised pair force keeps the flow z-independent "
                                    "to round-off without the floor, which locates the failure the floor prevents",
                                    "no flow along z", fmt=".2e", bfmt=".0e"))

    if not ctx.quick:  # the sphere in (r, z): reported (no test sets bounds for it yet)
        run = ctx.run("noh_axisymmetric", "noh_axisymmetric.toml", ["particles.dx=0.02", "solver.formulation=mls"])
        label = "2D axisymmetric sphere mls dx = 0.02"
        if not run.ok:
            checks.append(run_failed(NAME, run, label))
        else:
            png = figdir / "noh_sphere_rz_mls.png"
            m = ctx.plot("noh/plot_noh.py", [run.dir, "--spherical-rz", "-o", png], run.dir / "noh.json", lines)
            if m is not None:
                figures.append((png, "Noh, sphere in 2D axisymmetric geometry, MLS, dx = 0.02 (all particles against |x|)"))
                checks += _reported(label, m, summary(run))

    if not ctx.quick:  # the sphere in a 3D octant, at the dx 3D affords
        run = ctx.run("noh_octant_3d", "noh_octant_3d.toml", [])
        label = f"3D octant conservative dx = {OCTANT_DX:g}"
        if not run.ok:
            checks.append(run_failed(NAME, run, label))
        else:
            png = figdir / "noh_octant_3d_conservative.png"
            m = ctx.plot("noh/plot_noh.py", [run.dir, "-o", png], run.dir / "noh.json", lines)
            if m is not None:
                figures.append((png, f"Noh, sphere in a 3D octant, conservative, dx = {OCTANT_DX:g} (all particles "
                                     "against |x|)"))
                checks += _checks_octant(label, m, summary(run))

    ctx.results_path(NAME, "results.txt").write_text("".join(lines))
    return checks, figures


OCTANT_DX = 0.02


def _checks_octant(label, m, s):
    """The 1D spherical checks' reasons at the octant's dx: the shock within two particle spacings
    (the 1D bound's reason, 3 % of 0.2 at dx = 0.0025), i.e. 2 · 0.02 / 0.2 = 20 % (measured +9.5 %);
    the pre-shock state and the energy to the conservative form's 1D bounds (measured 0.79 %,
    4.7e-5); the plateau reported."""
    shock_bound = 100 * 2 * OCTANT_DX / 0.2
    post = m["plateau_density_exact"]
    return [
        Check(NAME, label, "shock radius vs t/3 = 0.2", relative(m["shock_radius"], m["shock_radius_exact"]), "%",
              "|·| ≤", shock_bound, "exact jump conditions put the shock at t/3 up to about two particle spacings at "
              "the front (the 1D bound's reason, test_noh.cpp), here 2 · 0.02 / 0.2 = 20 %", REFERENCE, fmt="+.2f",
              bfmt="g", note=f"r_s = {m['shock_radius']:.4f}" if m["shock_radius"] else ""),
        Check(NAME, label, f"plateau ρ (0.25–0.75 r_s) vs {post:g}", relative(m["plateau_density"], post), "%",
              reason="reported: at dx = 0.02 the window 0.05 < |x| < 0.15 lies 2.5 to 7.5 spacings from the centre, "
              "inside the wall-heating zone, which the 1D runs at dx = 0.0025 keep within a few of their 80 spacings "
              "(measured −26 %; the density just behind the shock is 55–57, −12 %); the 1D bound of 10 % needs "
              "dx ≤ 0.005 here, 2 million particles in the octant", reference=REFERENCE, fmt="+.2f",
              note=f"ρ = {m['plateau_density']:.3f}"),
        Check(NAME, label, "pre-shock mean |ρ/ρ_exact − 1| (1.25 r_s < r < 0.4)", 100 * m["pre_shock_relative_l1"],
              "%", "<", 1.0, "ahead of the shock the gas is in free fall and the flow smooth: (1 + t/r)^2 within "
              "1 % (the 1D bound; test_noh.cpp)", REFERENCE, fmt=".2g", bfmt="g"),
        Check(NAME, label, "energy balance error", s["conservation"]["energy_balance_error"], "", "|·| ≤", 1e-4,
              ENERGY_REASON["conservative"] + "; (E − E0 − W)/max(|E0|, |E|, |W|) from summary.json",
              "conservation of energy", fmt=".2e", bfmt=".0e"),
        Check(NAME, label, "L1(ρ) over |x| < 0.4, relative to the mean exact ρ", 100 * m["l1_density_relative"], "%",
              reference=REFERENCE, fmt=".2f", note=f"L1 = {m['l1_density']:.3e}"),
    ]


def _checks_1d(label, f, alpha, m, s):
    tol = TOL[(f, alpha)]
    post = m["plateau_density_exact"]
    return [
        Check(NAME, label, "shock radius vs t/3 = 0.2", relative(m["shock_radius"], m["shock_radius_exact"]), "%",
              "|·| ≤", tol["shock"], SHOCK_REASON[f], REFERENCE, fmt="+.2f", bfmt="g",
              note=f"r_s = {m['shock_radius']:.4f}" if m["shock_radius"] else ""),
        Check(NAME, label, f"plateau ρ (0.25–0.75 r_s) vs {post:g}", relative(m["plateau_density"], post), "%",
              "|·| ≤", tol["plateau"], PLATEAU_REASON[f], REFERENCE, fmt="+.2f", bfmt="g",
              note=f"ρ = {m['plateau_density']:.3f}"),
        Check(NAME, label, "pre-shock mean |ρ/ρ_exact − 1| (1.25 r_s < r < 0.4)", 100 * m["pre_shock_relative_l1"],
              "%", "<", 1.0, "ahead of the shock the gas is in free fall and the flow smooth: (1 + t/r)^α within "
              "1 % (measured < 0.3 %; test_noh.cpp)", REFERENCE, fmt=".2g", bfmt="g"),
        Check(NAME, label, "ρ at the axis over the plateau ρ", m["axis_density"] / m["plateau_density"], "", "<", 1.0,
              "wall heating: the particles at the axis end hotter and less dense than the plateau (test_noh.cpp)",
              "Noh 1987 (wall heating of the numerical solution)", fmt=".3f", bfmt="g"),
        Check(NAME, label, "energy balance error", s["conservation"]["energy_balance_error"], "", "|·| ≤",
              tol["energy"], ENERGY_REASON[f] + "; (E − E0 − W)/max(|E0|, |E|, |W|) from summary.json",
              "conservation of energy", fmt=".2e", bfmt=".0e", known=PAPER_MLS_KNOWN if f == "mls" else ""),
        Check(NAME, label, "L1(ρ) over r < 0.4, relative to the mean exact ρ", 100 * m["l1_density_relative"], "%",
              reference=REFERENCE, fmt=".2f", note=f"L1 = {m['l1_density']:.3e}"),
    ]


def _checks_slab(label, f, m, line, dx):
    why = ("in 2D, h follows the area (ḣ = h ∇·v / 2) while the compression is uniaxial, so behind the shock "
           "the 2D kernel spans twice as many spacings along r as the 1D one and its front differs; bounds: "
           "plateaus within 6 % (measured 5.1 % at dx = 0.005, MLS), shock positions within 3 spacings of the "
           "test's dx = 0.005, i.e. 0.015 (measured 2.2 spacings there) (test_noh.cpp). ")
    if f == "mls":
        reason = why + ("The shock bound stays 0.015 at dx = 0.0025: the difference measured −0.011 at dx = 0.005 and "
                        "−0.012 at 0.0025, it does not shrink with dx, so it is not the kernel-width effect alone — "
                        "the 1D MLS shock runs ahead of the exact one by 9 %, the slab's by 3 % (the MLS form's "
                        "energy loss depends on the geometry)")
        shock_bound = 0.015
    else:
        reason = why + ("The conservative MLS form loses no energy in either geometry, so only the kernel-width "
                        "effect is left (its h stops shrinking at ~1.3 spacings along z, solver.h_sampling_floor, "
                        "so its kernel spans still more spacings along r): 3 spacings at the run's dx")
        shock_bound = 3 * dx
    ref = f"the 1D cylindrical {f} run at the same dx"
    shock_diff = None if None in (m["shock_radius"], line["shock_radius"]) else m["shock_radius"] - line["shock_radius"]
    tol = TOL[(f, 1)]
    return [
        Check(NAME, label, "shock radius minus the 1D one", shock_diff, "", "|·| ≤", shock_bound, reason, ref,
              fmt="+.4f", bfmt="g", note="" if shock_diff is None else f"{shock_diff / dx:+.2f} dx"),
        Check(NAME, label, "plateau ρ vs the 1D plateau", relative(m["plateau_density"], line["plateau_density"]), "%",
              "|·| ≤", 6.0, reason, ref, fmt="+.2f", bfmt="g"),
        Check(NAME, label, "shock radius vs t/3 = 0.2", relative(m["shock_radius"], m["shock_radius_exact"]), "%",
              "|·| ≤", tol["shock"], SHOCK_REASON[f] + "; the same bound as the 1D cylinder", REFERENCE,
              fmt="+.2f", bfmt="g", note=f"r_s = {m['shock_radius']:.4f}" if m["shock_radius"] else ""),
        Check(NAME, label, "plateau ρ (0.25–0.75 r_s) vs 16", relative(m["plateau_density"], 16.0), "%", "|·| ≤",
              tol["plateau"], PLATEAU_REASON[f] + "; the same bound as the 1D cylinder", REFERENCE, fmt="+.2f",
              bfmt="g", note=f"ρ = {m['plateau_density']:.3f}"),
        Check(NAME, label, "max |v_z| / max |v_r|", m["max_abs_vz_over_max_abs_vr"], "", "<", 1e-8,
              "no z-dependence: axial flow is round-off only (test_noh.cpp)", "no flow along z", fmt=".2e", bfmt=".0e"),
        Check(NAME, label, "L1(ρ) over r < 0.4, relative to the mean exact ρ", 100 * m["l1_density_relative"], "%",
              reference=REFERENCE, fmt=".2f", note=f"L1 = {m['l1_density']:.3e}"),
    ]


def _reported(label, m, s):
    why = "reported: no test sets bounds for the sphere in (r, z) yet"
    return [
        Check(NAME, label, "shock radius vs t/3 = 0.2", relative(m["shock_radius"], m["shock_radius_exact"]), "%",
              reason=why, reference=REFERENCE, fmt="+.2f"),
        Check(NAME, label, "plateau ρ vs 64", relative(m["plateau_density"], m["plateau_density_exact"]), "%",
              reason=why, reference=REFERENCE, fmt="+.2f"),
        Check(NAME, label, "L1(ρ) over |x| < 0.4, relative to the mean exact ρ", 100 * m["l1_density_relative"], "%",
              reason=why, reference=REFERENCE, fmt=".2f"),
        Check(NAME, label, "energy balance error", s["conservation"]["energy_balance_error"], reason=why,
              reference="conservation of energy", fmt=".2e"),
    ]
