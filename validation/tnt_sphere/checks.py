"""A spherical TNT charge in water, 1D spherical against r–z (the `sphere` shape): the checks
of `undex validate`. The gauges' peaks and arrival times at 20, 30 and 40 mm come from each
run's diagnostics/gauge_summary.csv."""
import csv

from harness import Check, run_failed, summary

NAME = "tnt_sphere"
TITLE = "Spherical TNT charge in water: 1D spherical against r–z"
ABOUT = ("A 10 mm TNT sphere (6.83 g, its mass exact: the r–z run's masses are scaled to the sphere's volume) lit "
         "at its centre in water, to 16 µs, run in 1D spherical geometry and in r–z with the `sphere` shape (a half "
         "disc), same dx (0.5 mm; quick: 1 mm) and parameters: the gauges on the equator at 20, 30 and 40 mm must "
         "see the same shock. The 1D run at half the spacing is reported beside them.")
REFERENCE = "the 1D spherical run at the same dx (cases/tnt_sphere_1d.toml)"
GAUGES = ("r20", "r30", "r40")

# The peak is resolution-limited: the 1D peak at 20 mm rises 26 % from dx = 1 to 0.5 mm, 16 % from 0.5
# to 0.25 mm and 10 % from 0.25 to 0.125 mm (measured). The r–z kernel smears the shock over fewer
# spacings along r than the 1D one, so at one dx the r–z peak is higher, by about what one halving of dx
# gives the 1D run (r–z at dx is within −8.6 % to −0.8 % of 1D at dx/2 at 1 mm, −2.4 % to +3.4 % at 0.5 mm). The difference shrinks with dx:
# measured +15 % to +21 % at 1 mm, +13 % to +14 % at 0.5 mm. Bounds 25 % (quick, 1 mm), 20 % (0.5 mm).
PEAK_BOUND = {True: 25.0, False: 20.0}
# The arrival (the first sample above ambient + 10 % of the peak rise) is the shock speed integrated
# over the path, U_s = c0 + s u_p: it depends on the peak only through s u_p / U_s, so it agrees far
# closer: measured +0.5 % to +2.3 % at 1 mm, −0.1 % to −0.8 % at 0.5 mm. Bounds 3 % (quick), 2 %.
ARRIVAL_BOUND = {True: 3.0, False: 2.0}


def _gauges(run):
    with open(run.dir / "diagnostics" / "gauge_summary.csv", newline="") as f:
        return {row["name"]: row for row in csv.DictReader(f)}


def validate(ctx):
    dx = 1e-3 if ctx.quick else 5e-4
    sets = [f"particles.dx={dx!r}"]
    one = ctx.run("tnt_sphere_1d", "tnt_sphere_1d.toml", sets)
    two = ctx.run("tnt_sphere_rz", "tnt_sphere_rz.toml", sets)
    fine = ctx.run("tnt_sphere_1d_half_dx", "tnt_sphere_1d.toml", [f"particles.dx={dx / 2!r}"])
    failed = [run_failed(NAME, r, r.name) for r in (one, two, fine) if not r.ok]
    if failed:
        return failed, []
    g1, g2, gf = _gauges(one), _gauges(two), _gauges(fine)
    label = f"r–z against 1D spherical, dx = {dx * 1e3:g} mm"
    checks = []
    for name in GAUGES:
        a, b, c = g1[name], g2[name], gf[name]
        peak = 100 * (float(b["p_peak"]) / float(a["p_peak"]) - 1)
        arrival = 100 * (float(b["t_arrival"]) / float(a["t_arrival"]) - 1)
        checks.append(Check(NAME, label, f"gauge {name}: peak pressure, r–z over 1D", peak, "%", "|·| ≤", PEAK_BOUND[ctx.quick],
                            "the peak is resolution-limited and the geometries' kernels smear the shock over "
                            "different numbers of spacings, about one halving of dx apart (the 1D peak rises 26 % and "
                            "16 % per halving at 20 mm); the difference shrinks with dx: measured +15 % to +21 % at "
                            "1 mm, +13 % to +14 % at 0.5 mm; bound 25 % at 1 mm, 20 % at 0.5 mm",
                            REFERENCE, fmt="+.2f", bfmt="g",
                            note=f"1D {float(a['p_peak']) / 1e6:.4g} MPa, r–z {float(b['p_peak']) / 1e6:.4g} MPa"))
        checks.append(Check(NAME, label, f"gauge {name}: arrival time, r–z over 1D", arrival, "%", "|·| ≤",
                            ARRIVAL_BOUND[ctx.quick],
                            "the arrival integrates the shock speed c0 + s u_p over the path, which depends on the "
                            "peak only weakly (measured +0.5 % to +2.3 % at 1 mm, −0.1 % to −0.8 % at 0.5 mm); "
                            "bound 3 % at 1 mm, 2 % at 0.5 mm",
                            REFERENCE, fmt="+.2f", bfmt="g",
                            note=f"1D {float(a['t_arrival']) * 1e6:.4g} µs, r–z {float(b['t_arrival']) * 1e6:.4g} µs"))
        checks.append(Check(NAME, f"r–z at dx = {dx * 1e3:g} mm against 1D at {dx * 5e2:g} mm",
                            f"gauge {name}: peak pressure, r–z over 1D at half the spacing",
                            100 * (float(b["p_peak"]) / float(c["p_peak"]) - 1), "%", None, None,
                            "reported: how far the r–z kernel's resolution is from the 1D one's at half the spacing",
                            REFERENCE, fmt="+.2f"))
    for r, geom in ((one, "1D spherical"), (two, "r–z")):
        s = summary(r)
        released = s["conservation"]["chemical_energy_released"]
        checks.append(Check(NAME, f"{geom} dx = {dx * 1e3:g} mm", "chemical energy released over m_sphere e0",
                            100 * (released / (1630.0 * 4.0 / 3.0 * 3.141592653589793 * 1e-6 * 4294478.5) - 1), "%",
                            "|·| ≤", 0.1,
                            "the charge burns completely by 16 µs and its mass is the sphere's (1D: shells are exact; "
                            "r–z: masses scaled to the sphere's volume, whose quadrature is within 4e-6); bound 0.1 %",
                            "m = ρ0 · 4/3 π R³, e0 = 4.294 MJ/kg", fmt="+.3f", bfmt="g"))
    if not ctx.quick:
        checks += _octant(ctx)
    return checks, []


# The 3D octant against r–z at the dx 3D affords (1 mm; 125 000 particles, about 6 min on 2
# threads). The 3D kernel resolves the shock sharper again than the r–z one at one dx, as r–z
# does 1D: measured +16 % to +18 % above r–z (+35 % to +41 % above 1D, whose peak rises 26 %
# from 1 to 0.5 mm). Bound 25 %, the r–z-against-1D bound at 1 mm, for the same reason.
# Arrivals: measured +0.03 % to +2.3 %; bound 3 %, as r–z against 1D at 1 mm.
OCTANT_PEAK_BOUND = 25.0
OCTANT_ARRIVAL_BOUND = 3.0


def _octant(ctx):
    sets = ["particles.dx=0.001"]
    rz = ctx.run("tnt_sphere_rz_1mm", "tnt_sphere_rz.toml", sets)
    octant = ctx.run("tnt_sphere_octant", "tnt_sphere_octant.toml", sets)
    failed = [run_failed(NAME, r, r.name) for r in (rz, octant) if not r.ok]
    if failed:
        return failed
    g2, g3 = _gauges(rz), _gauges(octant)
    label = "3D octant against r–z, dx = 1 mm"
    ref = "the r–z run at the same dx (cases/tnt_sphere_rz.toml); 3D gauges on the octant's diagonal"
    checks = []
    for name in GAUGES:
        b, c = g2[name], g3[name]
        checks.append(Check(NAME, label, f"gauge {name}: peak pressure, 3D over r–z",
                            100 * (float(c["p_peak"]) / float(b["p_peak"]) - 1), "%", "|·| ≤", OCTANT_PEAK_BOUND,
                            "the 3D kernel smears the shock over fewer spacings again than the r–z one (measured +16 % "
                            "to +18 % at 1 mm, the r–z run +15 % to +21 % above 1D there); bound 25 %, as r–z against "
                            "1D at 1 mm", ref, fmt="+.2f", bfmt="g",
                            note=f"r–z {float(b['p_peak']) / 1e6:.4g} MPa, 3D {float(c['p_peak']) / 1e6:.4g} MPa"))
        checks.append(Check(NAME, label, f"gauge {name}: arrival time, 3D over r–z",
                            100 * (float(c["t_arrival"]) / float(b["t_arrival"]) - 1), "%", "|·| ≤",
                            OCTANT_ARRIVAL_BOUND,
                            "the arrival depends on the peak only through s u_p / U_s (measured +0.03 % to +2.3 %); "
                            "bound 3 %, as r–z against 1D at 1 mm", ref, fmt="+.2f", bfmt="g",
                            note=f"r–z {float(b['t_arrival']) * 1e6:.4g} µs, 3D {float(c['t_arrival']) * 1e6:.4g} µs"))
    released = summary(octant)["conservation"]["chemical_energy_released"]
    checks.append(Check(NAME, "3D octant dx = 1 mm", "chemical energy released over m_sphere e0 / 8",
                        100 * (released / (1630.0 * 4.0 / 3.0 * 3.141592653589793 * 1e-6 * 4294478.5 / 8) - 1), "%",
                        "|·| ≤", 0.1,
                        "an eighth of the sphere, its masses scaled to the octant's volume (quadrature within 6e-5 "
                        "of π R³ / 6); bound 0.1 %", "m = ρ0 · π R³ / 6, e0 = 4.294 MJ/kg", fmt="+.3f", bfmt="g"))
    checks.append(Check(NAME, "3D octant dx = 1 mm", "energy balance error",
                        summary(octant)["conservation"]["energy_balance_error"], "", "|·| ≤", 1e-3,
                        "the conservative MLS form conserves energy pair by pair and each step its particle's "
                        "(compatible energy), so what is left is the coupling across rungs; bound 1e-3 as the "
                        "other mls_conservative cases (measured 3.2e-5; 2.4e-4 with the plain leap-frog)", "(E − E0 − W)/max(|E0|, |E|, |W|) from summary.json",
                        fmt=".2e", bfmt="g"))
    return checks
