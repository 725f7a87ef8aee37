"""The paper's TNT slab: the checks of `undex validate` (bounds and reasons from
tests/validation/test_tnt_slab.cpp and the issue's 1 % on the detonation speed; the
measuring is validation/tnt_slab/plot_tnt.py --json)."""
from harness import PAPER_MLS_KNOWN, Check, in_mode, relative, run_failed

NAME = "tnt_slab"
TITLE = "TNT slab (paper Figs. 3–4)"
ABOUT = ("A 100 mm TNT slab (JWL, Dobratz & Crawford constants) between rigid walls, lit at the left wall at "
         "t = 0, programmed and C-J volume burn, 1D planar, to 20 µs, N = 100, 200, 500, 1000, 2000 particles in "
         "both formulations (quick: the test's series, MLS 100–1000, conservative 200 and 1000): the detonation "
         "speed, the peak pressure against P_CJ with resolution (the paper's Fig. 4), the Taylor wave behind "
         "the front, the shock reflected at the far wall, the burn fraction, and the energy of the detonation.")
REFERENCE = ("the C-J state of the JWL constants (summary.json cj_computed) and the exact Taylor wave behind a "
             "C-J detonation lit at a wall (G. I. Taylor, Proc. R. Soc. A 200 (1950) 235; Fickett & Davis, "
             "Detonation, 1979, §2; validation/exact/taylor_wave.hpp, numpy in plot_tnt.py)")
REFLECTED = ("the shock reflected head-on from a rigid wall by the C-J state, Rankine–Hugoniot on the JWL "
             "products (Cooper, Explosives Engineering, §19; validation/exact/reflected_shock.hpp = 47.59 GPa, "
             "numpy in plot_tnt.py)")

SPEED_WHY = {
    "conservative": "the issue's bound: the hydrodynamic front (where p passes P_CJ/2) moves at D; the conservative "
                    "form does (measured +0.07 % at N = 200 and 1000; test_tnt_slab.cpp: 1 %)",
    "mls": "the issue's bound, 1 %: the hydrodynamic front must move at D. The MLS form gains 1.0–1.4 % of the "
           "energy across the burn front (it is not conservative), which overdrives its detonation: measured "
           "+1.5 to +1.8 % at N = 200–1000, not converging with N (test_tnt_slab.cpp keeps 2.5 % as a "
           "regression guard). The programmed burn alone, which would pin the front to D, goes unstable in the "
           "MLS form",
    "mls_conservative": "the issue's bound, 1 %, from N = 500 (test_tnt_slab.cpp): the conservative MLS form's error "
                        "falls with N (measured +1.05, +0.55, +0.10 % at N = 200, 500, 1000); at N = 200 the peak "
                        "still rises over the fit window (0.75 → 0.86 P_CJ from 4 to 12 µs), which carries the "
                        "P_CJ/2 point forward",
}
ENERGY_WHY = {
    "conservative": "the chemical energy e0 is in e from the start, and each step conserves its particle's energy "
                    "(compatible energy, docs/theory.md), so Σ m (e + v²/2) is conserved up to the coupling of "
                    "the pairs across rungs: bound 1e-3 (test_tnt_slab.cpp)",
    "mls": "a validation allows the MLS form 1 % (the accuracy asked of the detonation speed); the formulation "
           "gains 1.0–1.4 % at this strong front (test_tnt_slab.cpp keeps 5 % as a regression guard)",
    "mls_conservative": "the conservative MLS form conserves Σ m (e + v²/2) pair by pair and each step its "
                        "particle's energy (compatible energy), so only the coupling of the pairs across rungs is "
                        "left (round-off with global steps): bound 1e-3, as the conservative form "
                        "(test_tnt_slab.cpp)",
}


def validate(ctx):
    series = ({"mls": (100, 200, 500, 1000), "conservative": (200, 1000), "mls_conservative": (200, 500, 1000)}
              if ctx.quick else {**{f: (100, 200, 500, 1000, 2000) for f in ("mls", "conservative")},
                                 "mls_conservative": (100, 200, 500, 1000, 2000, 4000)})
    checks, figures, lines = [], [], []
    figdir = ctx.figure_dir(NAME)
    for f, ns in series.items():
        done = {}  # per run of the pair (0: the case's time-stepping mode, 1: the other), [(n, run, m)]
        for n in ns:
            dx = 0.1 / n
            gauge = f'gauges=[{{name="wall", position=[{0.1 - 0.5 * dx!r}]}}]'  # the last particle's place
            name = f"tnt_{f}_{n}"
            sets = [f"particles.dx={dx!r}", f"solver.formulation={f}", gauge, "output.gauge_interval=0"]
            # the mls_conservative series in both modes (Context.run_modes), the others in the case's
            pair = ctx.run_modes(NAME, name, "tnt_slab.toml", sets) if f == "mls_conservative" else \
                [(None, ctx.run(name, "tnt_slab.toml", sets))]
            for k, (mode, run) in enumerate(pair):
                mode = mode or run.mode
                label = f"{f} N = {n}"
                if not run.ok:
                    checks += in_mode([run_failed(NAME, run, label)], mode)
                    continue
                shown = n == 1000 and k == 0  # the report's figure; the other mode's stays beside its run
                png = figdir / f"tnt_{f}_{n}.png" if shown else run.dir / "tnt.png"
                out = []
                m = ctx.plot("tnt_slab/plot_tnt.py", [run.dir, "-o", png], run.dir / "tnt.json", out)
                lines.append(f"-- {f} N = {n}, {mode} steps\n" +
                             "".join(ln + "\n" for ln in "".join(out).splitlines()
                                     if "12.0 us" in ln or "16.0 us" in ln or "plateau" in ln))
                if m is None:
                    continue
                if shown:
                    figures.append((png, f"TNT slab, {f}, N = 1000: pressure every 2 µs (dotted: exact Taylor wave)"))
                done.setdefault(k, []).append((n, run, m))
                checks += in_mode(_run_checks(f, n, m), mode)
        for series_runs in done.values():
            checks += in_mode(_series_checks(f, series_runs), series_runs[0][1].mode)
        primary = done.get(0, [])
        if len(primary) > 1:
            png = figdir / f"tnt_{f}_resolution.png"
            if ctx.plot("tnt_slab/plot_tnt.py", [*[r.dir for _, r, _ in primary], "--times", "4e-6,8e-6,12e-6",
                                                 "-o", png]) is not None:
                figures.append((png, f"TNT slab, {f}: resolution N = {', '.join(str(n) for n, _, _ in primary)} at 4, "
                                     "8, 12 µs (the paper's Fig. 4)"))
    ctx.results_path(NAME, "results.txt").write_text("".join(lines))
    return checks, figures


def _run_checks(f, n, m):
    label = f"{f} N = {n}"
    if f == "mls_conservative":
        return _run_checks_mls_conservative(label, n, m)
    cons = f == "conservative"
    out = []
    if n >= 200:
        out.append(Check(NAME, label, "front speed (4–12 µs) vs D_CJ", 100 * m["front_speed_relative_to_cj"], "%",
                         "|·| ≤", 1.0, SPEED_WHY[f], REFERENCE, fmt="+.2f", bfmt="g",
                         note=f"{m['front_speed']:.0f} vs {m['cj_computed']['D']:.0f} m/s",
                         known=PAPER_MLS_KNOWN if f == "mls" else ""))
    else:
        out.append(Check(NAME, label, "front speed (4–12 µs) vs D_CJ", 100 * m["front_speed_relative_to_cj"], "%",
                         reason="reported: at N = 100 the front is 10 particles wide (the test checks N ≥ 200)",
                         reference=REFERENCE, fmt="+.2f"))
    taylor = 100 * m["taylor_l1_12us_over_pcj"]
    if not cons and n >= 200:
        out.append(Check(NAME, label, "Taylor-wave error mean |p − p_T|/P_CJ at 12 µs", taylor, "%", "<", 3.0,
                         "the error comes from the smeared front, a band of a few h where p jumps by P_CJ; in the "
                         "MLS form the overdriven front sits ahead of the exact one by a distance that grows with "
                         "time, not with 1/N (measured 3.3, 2.4, 1.9, 2.2 % at N = 100–1000): bound 3 % from N = 200 "
                         "on (test_tnt_slab.cpp)", REFERENCE, fmt=".2f", bfmt="g"))
    elif cons and n >= 1000:
        out.append(Check(NAME, label, "Taylor-wave error mean |p − p_T|/P_CJ at 12 µs", taylor, "%", "<", 2.0,
                         "the smeared front's band falls with N in the conservative form (measured 2.6 → 1.5 % "
                         "from N = 200 to 1000): bound 2 % at N ≥ 1000 (test_tnt_slab.cpp)", REFERENCE, fmt=".2f",
                         bfmt="g"))
    else:
        out.append(Check(NAME, label, "Taylor-wave error mean |p − p_T|/P_CJ at 12 µs", taylor, "%",
                         reason="reported: the test bounds it from N = 200 (MLS) and N = 1000 (conservative)",
                         reference=REFERENCE, fmt=".2f"))
    peak = m["peak_pressure_12us_over_pcj"]
    if n >= 1000:
        out.append(Check(NAME, label, "peak pressure at 12 µs vs P_CJ", relative(peak, 1.0), "%", "|·| ≤",
                         25.0 if cons else 3.0,
                         "conservative: the artificial viscosity carries part of the front's stress, so p itself "
                         "peaks low (measured 0.80, 0.81 P_CJ at N = 200, 1000: p + q reaches P_CJ, p does not); "
                         "bound 25 % (test_tnt_slab.cpp)" if cons else
                         "the peak approaches P_CJ with resolution (the paper's Fig. 4): within 3 % at N ≥ 1000 "
                         "(measured 0.82, 0.92, 1.003, 1.005 P_CJ at N = 100–1000; test_tnt_slab.cpp)",
                         REFERENCE, fmt="+.2f", bfmt="g", note=f"{peak:.3f} P_CJ"))
        wall = m.get("wall_peak_over_reflected_exact")
        out.append(Check(NAME, label, "largest p at the far wall, 14–16 µs, vs the exact reflected shock",
                         relative(wall, 1.0), "%", "|·| ≤", 35.0 if cons else 5.0,
                         "the particle at the wall samples the smeared peak; conservative: as at the detonation "
                         "front the viscosity carries part of the stress and p peaks low (measured 0.71, 0.74), "
                         "bound 35 % (test_tnt_slab.cpp)" if cons else
                         "MLS: within 5 % at N ≥ 1000 (measured 0.75, 0.88, 0.99, 1.005 of the exact at N = "
                         "100–1000; test_tnt_slab.cpp)", REFLECTED, fmt="+.2f", bfmt="g",
                         note="" if wall is None else f"{m['wall_peak_14_16us'] / 1e9:.2f} GPa"))
    return out + _burn_and_energy_checks(f, label, m, 1e-3 if cons else 0.01)


def _run_checks_mls_conservative(label, n, m):
    f = "mls_conservative"
    out = []
    speed = 100 * m["front_speed_relative_to_cj"]
    note = f"{m['front_speed']:.0f} vs {m['cj_computed']['D']:.0f} m/s"
    if n >= 500:
        out.append(Check(NAME, label, "front speed (4–12 µs) vs D_CJ", speed, "%", "|·| ≤", 1.0, SPEED_WHY[f],
                         REFERENCE, fmt="+.2f", bfmt="g", note=note))
    else:
        out.append(Check(NAME, label, "front speed (4–12 µs) vs D_CJ", speed, "%",
                         reason="reported: the test bounds it from N = 500 (" + SPEED_WHY[f] + ")",
                         reference=REFERENCE, fmt="+.2f", note=note))
    taylor = 100 * m["taylor_l1_12us_over_pcj"]
    if n >= 1000:
        out.append(Check(NAME, label, "Taylor-wave error mean |p − p_T|/P_CJ at 12 µs", taylor, "%", "<", 2.0,
                         "the smeared front's band, as in the conservative form: bound 2 % at N ≥ 1000 (measured "
                         "2.1, 1.1, 0.73 % at N = 200, 500, 1000; test_tnt_slab.cpp)", REFERENCE, fmt=".2f",
                         bfmt="g"))
        peak = m["peak_pressure_12us_over_pcj"]
        out.append(Check(NAME, label, "peak pressure at 12 µs vs P_CJ", relative(peak, 1.0), "%", "|·| ≤", 10.0,
                         "the peak converges to P_CJ with resolution (the paper's Fig. 4; measured 0.858, 0.918, "
                         "0.946 P_CJ at N = 200, 500, 1000, the gap falling as N^−0.6): within 10 % at N ≥ 1000 "
                         "(test_tnt_slab.cpp), and see the series checks", REFERENCE, fmt="+.2f", bfmt="g",
                         note=f"{peak:.3f} P_CJ"))
        wall = m.get("wall_peak_over_reflected_exact")
        out.append(Check(NAME, label, "largest p at the far wall, 14–16 µs, vs the exact reflected shock",
                         relative(wall, 1.0), "%", "|·| ≤", 15.0,
                         "the front arrives 5 % low at N = 1000 and the wall particle samples the reflection's "
                         "smeared peak (measured 0.79, 0.87, 0.91 of the exact at N = 200, 500, 1000): bound 15 % "
                         "at N ≥ 1000, rising with N (test_tnt_slab.cpp)", REFLECTED, fmt="+.2f", bfmt="g",
                         note="" if wall is None else f"{m['wall_peak_14_16us'] / 1e9:.2f} GPa"))
    else:
        out.append(Check(NAME, label, "Taylor-wave error mean |p − p_T|/P_CJ at 12 µs", taylor, "%",
                         reason="reported: the test bounds it from N = 1000, and its fall with N",
                         reference=REFERENCE, fmt=".2f"))
    return out + _burn_and_energy_checks(f, label, m, 1e-3)


def _burn_and_energy_checks(f, label, m, energy_bound):
    return [
        Check(NAME, label, "burn fraction within [0, 1] at every snapshot", m["burn_in_range"], "", "is", True,
              "a fraction (test_tnt_slab.cpp)", "the burn model"),
        Check(NAME, label, "smallest change of a particle's burn fraction between snapshots", m["burn_min_increase"],
              "", "≥", 0.0, "burning never reverses (test_tnt_slab.cpp)", "the burn model", fmt=".3g", bfmt="g"),
        Check(NAME, label, "burn fraction = 1 behind the front (x < front − 5h) at 12 µs",
              m["burnt_behind_front_12us"], "", "is", True,
              "the C-J volume burn completes within the front's few h (test_tnt_slab.cpp)", "the burn model"),
        Check(NAME, label, "energy balance (E − E0 − W)/E0", m["energy_balance_error"], "", "|·| ≤",
              energy_bound, ENERGY_WHY[f], "conservation of energy, the chemical energy e0 included",
              fmt=".3e", bfmt=".0e", known=PAPER_MLS_KNOWN if f == "mls" else ""),
    ]


def _series_checks(f, done):
    """Across the resolutions: the MLS peak rises with N; the conservative peak, wall peak and
    Taylor error improve from N = 200 to the finest."""
    out = []
    by_n = {n: m for n, _, m in done}
    if f == "mls":
        for (n0, _, m0), (n1, _, m1) in zip(done, done[1:]):
            out.append(Check(NAME, f"mls N = {n0} → {n1}", "peak pressure at 12 µs, finer over coarser",
                             m1["peak_pressure_12us"] / m0["peak_pressure_12us"], "", "≥", 0.99,
                             "the peak rises with N toward P_CJ (the paper's Fig. 4), to within 1 % once converged "
                             "(test_tnt_slab.cpp)", REFERENCE, fmt=".4f", bfmt="g"))
    elif f == "mls_conservative":
        for (n0, _, m0), (n1, _, m1) in zip(done, done[1:]):
            label = f"mls_conservative N = {n0} → {n1}"
            out.append(Check(NAME, label, "peak pressure at 12 µs, finer over coarser",
                             m1["peak_pressure_12us"] / m0["peak_pressure_12us"], "", ">", 1.0,
                             "the peak rises with N toward P_CJ (the paper's Fig. 4; test_tnt_slab.cpp)", REFERENCE,
                             fmt=".4f", bfmt="g"))
            ratio = abs(m1["front_speed_relative_to_cj"]) / max(abs(m0["front_speed_relative_to_cj"]), 1e-12)
            if n0 >= 200:
                out.append(Check(NAME, label, "|front speed − D_CJ|, finer over coarser", ratio, "", "<", 1.0,
                                 "a conservative scheme converges to the right jump conditions, so the front's speed "
                                 "error falls with N (test_tnt_slab.cpp, N = 200 → 500 → 1000)", REFERENCE,
                                 fmt=".3f", bfmt="g"))
            else:
                out.append(Check(NAME, label, "|front speed − D_CJ|, finer over coarser", ratio, "",
                                 reason="reported: at N = 100 the front is 10 particles wide and its speed is not yet "
                                        "resolved, as for the single runs (the test checks N ≥ 200)",
                                 reference=REFERENCE, fmt=".3f"))
        if 200 in by_n and 1000 in by_n:
            gap0 = 1.0 - by_n[200]["peak_pressure_12us_over_pcj"]
            gap1 = 1.0 - by_n[1000]["peak_pressure_12us_over_pcj"]
            out.append(Check(NAME, "mls_conservative N = 200 → 1000", "gap of the peak to P_CJ, finer over coarser",
                             gap1 / gap0, "", "≤", 0.5, "the peak converges to P_CJ (measured gap ∝ N^−0.6, so a "
                             "5× finer spacing at least halves it; test_tnt_slab.cpp)", REFERENCE, fmt=".3f",
                             bfmt="g"))
    elif 200 in by_n and len(by_n) > 1:
        top = max(by_n)
        a, b = by_n[200], by_n[top]
        label = f"conservative N = 200 → {top}"
        out += [
            Check(NAME, label, "peak pressure at 12 µs, finer over coarser",
                  b["peak_pressure_12us"] / a["peak_pressure_12us"], "", "≥", 1.0,
                  "the peak rises with N (test_tnt_slab.cpp)", REFERENCE, fmt=".4f", bfmt="g"),
            Check(NAME, label, "wall peak, finer over coarser",
                  b["wall_peak_14_16us"] / a["wall_peak_14_16us"] if "wall_peak_14_16us" in a else None, "", "≥", 1.0,
                  "the reflected peak rises with N (test_tnt_slab.cpp)", REFLECTED, fmt=".4f", bfmt="g"),
            Check(NAME, label, "Taylor-wave error, finer over coarser",
                  b["taylor_l1_12us_over_pcj"] / a["taylor_l1_12us_over_pcj"], "", "<", 1.0,
                  "the front's band narrows with N (test_tnt_slab.cpp)", REFERENCE, fmt=".3f", bfmt="g"),
        ]
    return out
