"""The SEP charge in water: the checks of `undex validate` (plot_sep.py measures and writes
sep_checks.json, with its own tolerances and reasons; the rest of the bounds and reasons
come from tests/validation/test_sep_cylinder.cpp and DESIGN §4)."""
import csv
import json

from harness import PAPER_MLS_KNOWN, Check, in_mode, run_failed, summary

NAME = "sep_cylinder"
TITLE = "SEP cylinder in water (paper Figs. 5–6)"
ABOUT = ("The paper's main problem: a SEP charge 10 mm in diameter and 250 mm long on the axis of an "
         "axisymmetric (r, z) water domain, lit on the axis at its lower end, to 36 µs, at the paper's "
         "dx = 0.5 mm (quick: the test's dx = 1 mm to 16 µs); conservative MLS, fictitious interface particles, cut-out "
         "water. The detonation speed, the shock cone, the steadiness of the front in the detonation's frame, "
         "the water shock at the charge surface, and the mixing of water and products. The coarse run "
         "(dx = 1 mm) with and without the interface particles is reported for the mixing.")
REFERENCE = ("no published numbers in the paper's text: the references follow from the physics "
             "(validation/sep_cylinder/README.md; DESIGN §4)")
HUGONIOT_MARGIN_DEG = 1.0
CAPTIONS = {
    "fig5_outline.png": "SEP: the underwater shock (UWS) and the gas–water boundary at the end time "
                        "(the paper's Fig. 5)",
    "fig6_peak_pressure.png": "SEP: peak pressure along the shock against r/r0 (the paper's Fig. 6)",
    "cone_angle.png": "SEP: the cone half-angle, the Mach limit and the front's own Hugoniot angle",
    "steady_front.png": "SEP: the front at t2 against the front at t1 moved on by D (t2 − t1)",
    "pressure_map.png": "SEP: pressure at the end time",
    "mixing.png": "SEP: water inside the gas, gas outside it, gaps, against time",
    "gauges.png": "SEP: pressure at the gauges",
}


def validate(ctx):
    """The case in its time-stepping mode and in the other (Context.run_modes), the same checks
    on both; the figures in the report are the first's, the other's stay beside its run."""
    checks, figures, lines = [], [], []
    sets = ["particles.dx=1e-3", "time.end=16e-6"] if ctx.quick else []
    label = "dx = 1 mm, to 16 µs" if ctx.quick else "dx = 0.5 mm, to 36 µs"
    pair = ctx.run_modes(NAME, "sep_cylinder_quick" if ctx.quick else "sep_cylinder_full", "sep_cylinder.toml", sets)
    for k, (mode, run) in enumerate(pair):
        if not run.ok:
            checks += in_mode([run_failed(NAME, run, label)], mode)
            continue
        outdir = ctx.figure_dir(NAME) / ("quick" if ctx.quick else "full") if k == 0 else run.dir / "plots"
        checks += in_mode(_run_checks(ctx, label, run, outdir, lines), mode)
        if k == 0:
            figures += [(outdir / name, caption) for name, caption in CAPTIONS.items() if (outdir / name).is_file()]

    if not ctx.quick:  # the interface particles on and off, coarse: reported
        lines.append("\n")
        for iface in ("true", "false"):
            r = ctx.run(f"sep_cylinder_coarse_interface_{iface}", "sep_cylinder.toml",
                        ["particles.dx=1e-3", f"interface.enabled={iface}"])
            lab = f"dx = 1 mm, interface.enabled = {iface}"
            if not r.ok:
                checks.append(run_failed(NAME, r, lab))
                continue
            mix = _mixing(r)
            lines.append(f"-- coarse (dx = 1 mm), interface.enabled = {iface}: mixing per snapshot\n")
            lines.append((r.dir / "diagnostics" / "mixing.csv").read_text())
            why = "reported: the interface particles on against off, for comparison (README)"
            checks += [Check(NAME, lab, "water particles inside the gas at 36 µs", mix[-1]["mixed_water"], reason=why,
                             reference="the gas–water boundary through the interface markers", fmt="g"),
                       Check(NAME, lab, "gas particles outside the gas region at 36 µs", mix[-1]["mixed_gas"],
                             reason=why, reference="the gas–water boundary through the interface markers", fmt="g")]
    if not ctx.quick:  # the 3D quarter against its r–z run
        quarter, figure = _quarter(ctx, lines)
        checks += quarter
        figures += figure
    ctx.results_path(NAME, "results.txt").write_text("".join(lines))
    return checks, figures


def _run_checks(ctx, label, run, outdir, lines):
    """plot_sep.py's checks of one run (its figures and sep_checks.json into outdir), the
    mixing and the energy balance."""
    lines.append(f"-- {run.name}, {run.mode} steps\n")
    if ctx.plot("sep_cylinder/plot_sep.py", [run.dir, "-o", outdir], None, lines) is None:
        return []
    m = json.loads((outdir / "sep_checks.json").read_text())
    checks = _plot_sep_checks(label, m, ctx.quick) + _mixing_checks(label, run, ctx.quick)
    s = summary(run)
    conservative = s.get("formulation") in ("conservative", "mls_conservative")
    checks.append(Check(NAME, label, "energy balance error", s["conservation"]["energy_balance_error"], "", "|·| ≤",
                        1e-3 if conservative else 0.01,
                        "the case's conservative MLS form conserves Σ m (e + v²/2) pair by pair, the chemical energy "
                        "included; the mirrors' and the interface repulsion's work is W, the pressure floor acts "
                        "only through p, and each step conserves its particle's energy (compatible energy, "
                        "docs/theory.md): what is left is the coupling of the pairs across rungs, bound 1e-3 as "
                        "in the TNT slab (test_sep_cylinder.cpp)" if conservative else
                        "a validation allows the MLS form 1 % (the accuracy asked of the other answers; no test "
                        "sets a bound here)", "conservation of energy, the chemical energy e0 included; "
                        "(E − E0 − W)/max(|E0|, |E|, |W|) from summary.json", fmt=".2e", bfmt=".0e",
                        known="" if conservative else PAPER_MLS_KNOWN))
    return checks


def _plot_sep_checks(label, m, quick):
    out = []
    d = m.get("detonation_speed") or {}
    out.append(Check(NAME, label, "detonation front speed vs D = 6970 m/s",
                     100 * d["relative_difference"] if "relative_difference" in d else None, "%", "|·| ≤",
                     100 * d.get("tolerance", 0.01), d.get("tolerance_reason", "plot_sep.py's tolerance"),
                     "the programmed-burn lighting speed D (the paper's 6970 m/s)", fmt="+.2f", bfmt="g",
                     note=f"{d['measured_m_per_s']:.1f} ± {d['std_error_m_per_s']:.1f} m/s" if "measured_m_per_s" in d
                     else d.get("note", "")))
    k = m.get("cone_half_angle") or {}
    theta, sigma, mach = k.get("measured_deg"), k.get("std_error_deg"), k.get("mach_limit_deg")
    fit = (f"θ = {theta:.2f} ± {sigma:.2f}°, r/r0 {k['fit_r_over_r0'][0]:.1f}–{k['fit_r_over_r0'][1]:.1f}"
           if theta is not None else k.get("note", ""))
    mach_ref = "the Mach angle asin(c0/D) = 12.34° (DESIGN §4)"
    out.append(Check(NAME, label, "cone half-angle θ, lower bound θ_Mach − 2σ", theta, "°", "≥",
                     None if theta is None else mach - 2 * sigma,
                     "a compressive shock runs faster than c0, so the angle approaches the Mach angle from above "
                     "(plot_sep.py's criterion; test_sep_cylinder.cpp asserts θ > θ_Mach)", mach_ref, fmt=".2f",
                     bfmt=".2f", note=fit))
    if not quick:
        theta_h = k.get("hugoniot_consistent_deg")
        out.append(Check(
            NAME, label, "cone half-angle θ minus the angle its own pressure implies, asin(U_s(p)/D)",
            None if theta is None or theta_h is None else theta - theta_h, "°", "|·| ≤", HUGONIOT_MARGIN_DEG,
            "a front steady in the detonation's frame has normal speed D sin θ, and a shock of peak p runs at "
            "U_s(p) on the water Hugoniot, so the two angles must agree; 1° allows for the straight line fitted "
            "to a front that curves toward the Mach angle as it weakens (the halves below) and for the smeared "
            "peak's underestimate of p", "the water Hugoniot U_s = c0 + s u_p (DESIGN §2)", fmt="+.2f", bfmt="g",
            note="" if theta_h is None else f"asin(U_s(p)/D) = {theta_h:.2f}°"))
        inner, outer = k.get("inner_half_deg"), k.get("outer_half_deg")
        out.append(Check(
            NAME, label, "cone half-angle of the outer half of the fit range minus the inner half's",
            None if inner is None or outer is None else outer - inner, "°", "<", 0.0,
            "far from the charge the half-angle tends to asin(c0/D) (DESIGN §4): as the front weakens with r its "
            "angle must fall toward the Mach limit", mach_ref, fmt="+.2f", bfmt="g",
            note="" if inner is None or outer is None else
            f"{inner:.2f}° inside r/r0 = {k['split_r_over_r0']:.1f}, {outer:.2f}° outside"))
        out.append(Check(
            NAME, label, "cone half-angle θ minus the Mach limit", None if theta is None else theta - mach, "°",
            reason="reported: within the domain (r/r0 ≤ 13) the front's peak is still 0.2–0.6 GPa, a shock well "
                   "above acoustic strength, so its angle lies above the limit by what the Hugoniot check above "
                   "accounts for; the limit itself is reached only where the front is acoustic",
            reference=mach_ref, fmt="+.2f"))
    s = m.get("steady_front") or {}
    out.append(Check(NAME, label, "steady front: mean |Δr| of the UWS at t2 vs t1 moved on by D (t2 − t1)",
                     s.get("mean_abs_dr_mm"), "mm", "≤", s.get("tolerance_mm", m["dx_mm"]),
                     s.get("tolerance_reason", "one spacing"), "a front steady in the detonation's frame",
                     fmt=".3f", bfmt="g",
                     note=f"t1 = {s['t1_us']:.0f}, t2 = {s['t2_us']:.0f} µs, n = {s['points']}" if "points" in s
                     else s.get("note", "")))
    p = m.get("surface_pressure") or {}
    bound = p.get("bound_gpa")
    ref = ("the planar head-on impedance match of SEP's C-J state onto water, 11.664 GPa "
           "(validation/exact/impedance_match.hpp; plot_sep.py computes the same)")
    out.append(Check(NAME, label, "largest water peak pressure at the charge surface", p.get("max_gpa"), "GPa", "≤",
                     bound, p.get("criterion", "below the impedance match"), ref, fmt=".3f", bfmt=".3f",
                     note=f"median {p['median_gpa']:.3f} GPa, n = {p['particles']}" if "particles" in p else ""))
    out.append(Check(NAME, label, "largest water peak pressure at the charge surface, over a tenth of the bound",
                     p.get("max_gpa"), "GPa", "≥", None if bound is None else bound / 10,
                     "still a strong shock: above a tenth of the impedance match (measured 0.27 of it at dx = 1 mm, "
                     "where the peak is smeared over 2 h; test_sep_cylinder.cpp)", ref, fmt=".3f", bfmt=".3f"))
    return out


def _mixing(run):
    with open(run.dir / "diagnostics" / "mixing.csv", newline="") as fh:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(fh)]


def _gas_particles(run):
    s = summary(run)
    names = [mat["name"] for mat in sorted(s["materials"], key=lambda mat: mat["index"])]
    gas = names.index(s["explosives"][0]["material"])
    with open(run.dir / "snapshots" / "0000.csv", newline="") as fh:
        return sum(1 for row in csv.DictReader(fh) if int(float(row["mat"])) == gas)


def _mixing_checks(label, run, quick):
    mix = _mixing(run)
    gas = _gas_particles(run)
    ref = "the gas–water boundary: the polygon through the interface markers (diagnostics/mixing.csv)"
    out = []
    times = [(16e-6, "16 µs (the test's time)")] + ([] if quick else [(mix[-1]["time"], f"{mix[-1]['time'] * 1e6:.0f} µs")])
    for t, when in times:
        row = min(mix, key=lambda r: abs(r["time"] - t))
        out.append(Check(NAME, label, f"water particles inside the gas at {when}", row["mixed_water"], "", "=", 0.0,
                         "with the interface particles no water particle gets into the gas region "
                         "(test_sep_cylinder.cpp, at 16 µs)", ref, fmt="g", bfmt="g"))
        out.append(Check(NAME, label, f"gas particles outside the gas region at {when}, per cent of the gas",
                         100 * row["mixed_gas"] / gas, "%", "<", 2.0,
                         "a few gas particles sit on the boundary itself, just outside the polygon, where the "
                         "expanding end cap stretches the markers apart (measured 9 of 1250 at dx = 1 mm); bound 2 % "
                         "of the gas (test_sep_cylinder.cpp)", ref, fmt=".2f", bfmt="g",
                         note=f"{row['mixed_gas']:g} of {gas}"))
    return out


# The 3D quarter (cases/sep_quarter_3d.toml: 1.0 million particles at dx = 1 mm to 16 µs) against
# the r–z run of the same bodies at the same dx and end time, its gauges moved to the quarter's
# (quarter.py measures; docs/validation.md).
QUARTER_RZ_SETS = ["particles.dx=0.001", "time.end=16e-6"] + [
    s for k, r in enumerate((10, 15, 20))
    for s in (f"gauges.{k}.name=r{r}_z50", f"gauges.{k}.position=[{r / 1000!r}, 0.05]")]
QUARTER_REF = "the r–z run at the same dx and end time (cases/sep_cylinder.toml, gauges moved to the quarter's)"
QUARTER_LABEL = "3D quarter against r–z, dx = 1 mm, to 16 µs"
# Both runs light the same charge at the same D: the fronts' slopes differ only by their lattice
# reads (measured +0.003 %); bound 1 %, the bound against D.
QUARTER_DETONATION_BOUND = 1.0
QUARTER_DETONATION_REASON = ("both runs burn the same charge at the programmed D, read on their own lattices "
                             "(measured +0.003 %); bound 1 %, the bound against D")
# The cone's angle follows the front's own pressure (U_s(p) = D sin θ), and the 3D kernel resolves
# the peak sharper than the r–z one at one dx (the gauges: +8 % to +20 %; the TNT octant +16 % to
# +18 %): +15 % on a 0.5 GPa front gives +0.54° on the water Hugoniot. Measured +0.58°; bound 1°,
# the margin of the Hugoniot check.
QUARTER_CONE_BOUND = 1.0
QUARTER_CONE_REASON = ("the angle follows the front's pressure, asin(U_s(p)/D), and the 3D kernel resolves the peak "
                       "~15 % higher at one dx (+0.54° on the water Hugoniot at 0.5 GPa; measured +0.58°); bound 1°, "
                       "the margin of the Hugoniot check")
# Each front point is read on its lattice to ±dx/2; the stronger 3D front also runs a little ahead
# (measured rms 0.50 mm, mean +0.41 mm). Bound one dx.
QUARTER_FRONT_BOUND = 1.0
QUARTER_FRONT_REASON = ("each front point is read to ±dx/2 on its own lattice, and the 3D front, the stronger, runs "
                        "a little ahead (measured mean +0.41 mm); bound one dx")
# The six sectors read one front on one lattice at different angles to it: within ±dx/2 of each
# other (measured median 0.13 mm, largest 0.28 mm). Bound dx/2.
QUARTER_SPREAD_BOUND = 0.5
QUARTER_SPREAD_REASON = ("the six sectors read the same front on one lattice, at different angles to it: a lattice "
                         "read of ±dx/2 (measured median 0.13 mm, largest 0.28 mm); bound dx/2")
# As the TNT sphere's octant against r–z (tnt_sphere/checks.py), for the same reason: measured
# +8.5 % to +19.9 % (peaks), +1.38 % to +1.53 % (arrivals).
QUARTER_PEAK_BOUND = 25.0
QUARTER_PEAK_REASON = ("the 3D kernel smears the shock over fewer spacings than the r–z one (the TNT octant: +16 % "
                       "to +18 %; measured here +8.5 % to +19.9 %); bound 25 %, as the TNT octant against r–z")
QUARTER_ARRIVAL_BOUND = 3.0
QUARTER_ARRIVAL_REASON = ("the arrival depends on the peak only through s u_p / U_s (measured +1.38 % to +1.53 %); "
                          "bound 3 %, as the TNT octant against r–z")
# The charge's masses are its cylinder's (both runs scale the lattice masses to the shape's volume);
# what burns by 16 µs is set by the detonation front, read to ±dx/2 over 111 mm (0.45 %).
# Measured −0.11 %; bound 1 %.
QUARTER_ENERGY_BOUND = 1.0
QUARTER_ENERGY_REASON = ("the charge's mass is its cylinder's in both runs, and what burns by 16 µs is set by the "
                         "detonation front, read to ±dx/2 over 111 mm (0.45 %; measured −0.11 %); bound 1 %")


def _quarter(ctx, lines):
    rz = ctx.run("sep_cylinder_rz_for_quarter", "sep_cylinder.toml", QUARTER_RZ_SETS)
    q = ctx.run("sep_quarter_3d", "sep_quarter_3d.toml")
    failed = [run_failed(NAME, r, QUARTER_LABEL) for r in (rz, q) if not r.ok]
    if failed:
        return failed, []
    outdir = ctx.figure_dir(NAME) / "full"
    if ctx.plot("sep_cylinder/quarter.py", [rz.dir, q.dir, "-o", outdir], None, lines) is None:
        return [], []
    m = json.loads((outdir / "sep_quarter.json").read_text())
    a, b, f = m["rz"], m["3d"], m["front"]
    lab = QUARTER_LABEL
    out = [Check(NAME, lab, "detonation front speed, 3D over r–z",
                 100 * (b["detonation_speed_m_per_s"] / a["detonation_speed_m_per_s"] - 1), "%", "|·| ≤",
                 QUARTER_DETONATION_BOUND, QUARTER_DETONATION_REASON, QUARTER_REF, fmt="+.2f", bfmt="g",
                 note=f"r–z {a['detonation_speed_m_per_s']:.0f} m/s, 3D {b['detonation_speed_m_per_s']:.0f} m/s"),
           Check(NAME, lab, "detonation front at 16 µs, 3D minus r–z", b["detonation_front_mm"] - a["detonation_front_mm"],
                 "mm", "|·| ≤", 1.0, "the front is read on the lattice, ±dx/2 in each run; bound one dx",
                 QUARTER_REF, fmt="+.2f", bfmt="g",
                 note=f"r–z {a['detonation_front_mm']:.1f} mm, 3D {b['detonation_front_mm']:.1f} mm"),
           Check(NAME, lab, "cone half-angle θ, 3D minus r–z", b["cone_deg"] - a["cone_deg"], "°", "|·| ≤",
                 QUARTER_CONE_BOUND, QUARTER_CONE_REASON, QUARTER_REF, fmt="+.2f", bfmt="g",
                 note=f"r–z {a['cone_deg']:.2f} ± {a['cone_std_error_deg']:.2f}°, "
                      f"3D {b['cone_deg']:.2f} ± {b['cone_std_error_deg']:.2f}°"),
           Check(NAME, lab, "shock front along the charge: rms of r(3D) − r(r–z) per z bin", f["rms_dr_mm"], "mm",
                 "≤", QUARTER_FRONT_BOUND, QUARTER_FRONT_REASON, QUARTER_REF, fmt=".2f", bfmt="g",
                 note=f"{f['bins']} bins, z = {f['z_mm'][0]:.0f}–{f['z_mm'][1]:.0f} mm; mean {f['mean_dr_mm']:+.2f} mm, "
                      f"largest {f['max_abs_dr_mm']:.2f} mm"),
           Check(NAME, lab, "3D front: spread of r over the six 15° sectors, median per z bin",
                 f["median_sector_spread_mm"], "mm", "≤", QUARTER_SPREAD_BOUND, QUARTER_SPREAD_REASON,
                 "axisymmetry: the same front in every sector", fmt=".2f", bfmt="g",
                 note=f"largest {f['max_sector_spread_mm']:.2f} mm")]
    for name, g in m["gauges"].items():
        out.append(Check(NAME, lab, f"gauge {name}: peak pressure, 3D over r–z", g["peak_pct"], "%", "|·| ≤",
                         QUARTER_PEAK_BOUND, QUARTER_PEAK_REASON, QUARTER_REF, fmt="+.2f", bfmt="g",
                         note=f"r–z {g['rz_peak_Pa'] / 1e6:.4g} MPa, 3D {g['3d_peak_Pa'] / 1e6:.4g} MPa"))
        out.append(Check(NAME, lab, f"gauge {name}: arrival time, 3D over r–z", g["arrival_pct"], "%", "|·| ≤",
                         QUARTER_ARRIVAL_BOUND, QUARTER_ARRIVAL_REASON, QUARTER_REF, fmt="+.2f", bfmt="g",
                         note=f"r–z {g['rz_arrival_us']:.3f} µs, 3D {g['3d_arrival_us']:.3f} µs"))
    out.append(Check(NAME, lab, "chemical energy released, 4 × the quarter's over r–z", m["chemical_energy_pct"], "%",
                     "|·| ≤", QUARTER_ENERGY_BOUND, QUARTER_ENERGY_REASON, QUARTER_REF, fmt="+.2f", bfmt="g"))
    out.append(Check(NAME, "3D quarter dx = 1 mm", "energy balance error", b["energy_balance_error"], "", "|·| ≤", 1e-3,
                     "the conservative MLS form conserves energy pair by pair; bound 1e-3 as the r–z runs",
                     "(E − E0 − W)/max(|E0|, |E|, |W|) from summary.json", fmt=".2e", bfmt="g"))
    out.append(Check(NAME, "3D quarter dx = 1 mm", "wall time on 2 threads", b["wall_seconds"], "s",
                     reason=f"reported: {b['particles']} particles, {b['threads']} threads (r–z: {a['particles']} "
                            f"particles, {a['wall_seconds']:.1f} s on {a['threads']})", fmt=".0f"))
    return out, [(outdir / "sep_quarter.png", "SEP in 3D: the quarter's shock front and gauges against the r–z run")]
