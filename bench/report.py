#!/usr/bin/python3
"""The tables of `make bench`: bench.csv, bench.md and scaling.png from the micro-benchmark
CSV (micro.csv, Google Benchmark's format), the end-to-end runs listed in e2e.tsv
(each folder holds the run's summary.json and /usr/bin/time -v's report, time.txt) and
LAMMPS's figures on the 3D box (peer.tsv, peer_pairs.tsv; bench/peer/lammps_sph.sh).
docs/performance.md explains the columns and the targets of issue #6."""

import argparse
import csv
import json
import os
import platform
import re
import subprocess
import sys
from collections import defaultdict
from datetime import datetime, timezone

COLUMNS = ["name", "threads", "particles", "steps", "particle_updates", "wall_s", "particle_steps_per_s",
           "pairs_per_s", "energy_error", "peak_rss_mb", "bytes_per_particle", "kind", "process_wall_s", "load1", "repeats"]

# The targets of issue #6.
FULL_SEP_WALL_S = 60.0
RHS_2D_PAIRS_PER_S = 1.5e8
SPEEDUP_2 = 1.8
SCALING_SPREAD = 0.20
BYTES_PER_PARTICLE = 1024.0
# The targets of issue #14: the wall times on 2 threads, and the SEP case's energy balance.
INDIVIDUAL_FULL_SEP_WALL_S = 60.0
INDIVIDUAL_COARSE_SEP_WALL_S = 8.0
INDIVIDUAL_ENERGY = 1e-4
# The targets of issue #16 on the 3D box, 2 threads: parity with LAMMPS's SPH package as the
# issue measured it (1.35e8), and half of it for the conservative MLS form's two passes (7e7).
BOX_CONSERVATIVE_PAIRS_PER_S = 1.35e8
BOX_MLS_PAIRS_PER_S = 7e7

SCALING_FAMILY = "RhsMls2DAxisymmetric"
SEARCH_FAMILIES = ("NeighbourSweep2D", "VerletListTraversal2D")
FAMILY_LABEL = {
    "RhsMls1DPlanar": "MLS RHS, 1D planar",
    "RhsMls2DAxisymmetric": "MLS RHS, 2D axisymmetric",
    "RhsMls3D": "MLS RHS, 3D",
    "RhsConservative2DAxisymmetric": "conservative RHS, 2D axisymmetric",
    "RhsMlsConservative2DAxisymmetric": "conservative MLS RHS (two passes), 2D axisymmetric",
    "CellListBuild1D": "cell-list build, 1D",
    "CellListBuild2D": "cell-list build, 2D",
    "CellListBuild3D": "cell-list build, 3D",
    "NeighbourSweep2D": "cell sweep (every pass), 2D",
    "VerletListTraversal2D": "list kept across steps, 2D",
}
E2E_LABEL = {"tnt_slab": "TNT slab, N = 1000 (1D)", "sep_coarse": "SEP charge, dx = 1 mm (2D r-z)",
             "sep_full": "SEP charge, dx = 0.5 mm (2D r-z)",
             "sep_coarse_mls": "SEP charge, dx = 1 mm, the paper's MLS form (2D r-z)",
             "sep_full_mls": "SEP charge, dx = 0.5 mm, the paper's MLS form (2D r-z)",
             "sep_coarse_ind": "SEP charge, dx = 1 mm, individual time steps (2D r-z)",
             "sep_full_ind": "SEP charge, dx = 0.5 mm, individual time steps (2D r-z)",
             "tnt_charge": "TNT charge in water, dx = 1 mm (2D r-z)",
             "tnt_charge_ind": "TNT charge in water, dx = 1 mm, individual time steps (2D r-z)",
             "box3d": "3D box, 43³ ideal gas, conservative, 200 steps",
             "box3d_mls": "3D box, 43³ ideal gas, conservative MLS, 200 steps"}


def list_bytes(label):
    """The list's bytes per particle from a neighbour-search benchmark's label, else None."""
    m = re.search(r"list_bytes_per_particle=([0-9.]+)", label)
    return float(m.group(1)) if m else None


def read_micro(path):
    """Rows of Google Benchmark's CSV (the context lines before the header skipped)."""
    if not os.path.exists(path):
        return []
    with open(path) as f:
        lines = f.read().splitlines()
    start = next((k for k, line in enumerate(lines) if line.startswith("name,")), None)
    if start is None:
        return []
    rows = []
    for r in csv.DictReader(lines[start:]):
        if r.get("error_occurred") == "true":
            print(f"report: {r['name']} failed: {r.get('error_message')}", file=sys.stderr)
            continue
        # Repetitions (--benchmark_repetitions) repeat the name; their aggregates (…_mean,
        # _median, _stddev, _cv) are skipped and the fastest repetition kept.
        m = re.fullmatch(r"([^/]+)/N:(\d+)(?:/omp:(\d+))?(?:/skin:(\d+))?/real_time", r["name"])
        if not m:
            continue
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[r["time_unit"]]
        rows.append({
            "family": m.group(1), "n_arg": int(m.group(2)), "threads": int(m.group(3) or 1),
            "particles": int(float(r["particles"])), "iterations": int(r["iterations"]),
            "pass_s": float(r["real_time"]) * scale,
            "particle_steps_per_s": float(r["particle_steps_per_s"]),
            "pairs_per_s": float(r["pairs_per_s"] or 0.0), "ns_per_pair": float(r["ns_per_pair"] or 0.0),
            "ns_per_particle_step": float(r["ns_per_particle_step"]),
            "pairs_per_particle": float(r["pairs_per_particle"] or 0.0),
            "skin": int(m.group(4)) if m.group(4) else None,
            "list_bytes": list_bytes(r.get("label") or ""),
        })
    best = {}
    for r in rows:
        key = (r["family"], r["n_arg"], r["threads"], r["skin"])
        r["repeats"] = best[key]["repeats"] + 1 if key in best else 1
        if key not in best or r["pass_s"] < best[key]["pass_s"]:
            best[key] = r
        else:
            best[key]["repeats"] = r["repeats"]
    return list(best.values())


def parse_time_v(path):
    """Peak resident set size [MB] and elapsed wall time [s] from /usr/bin/time -v."""
    rss_kb, wall = None, None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.startswith("Maximum resident set size"):
                rss_kb = float(line.rsplit(":", 1)[1])
            elif line.startswith("Elapsed (wall clock) time"):
                parts = [float(p) for p in line.rsplit(" ", 1)[1].split(":")]
                wall = sum(p * 60.0 ** k for k, p in enumerate(reversed(parts)))
    return (rss_kb * 1024.0 / 1e6 if rss_kb is not None else None), wall


def read_e2e(path):
    """One record per (name, threads): the fastest of its repeats."""
    if not os.path.exists(path):
        return []
    runs = defaultdict(list)
    with open(path) as f:
        for r in csv.DictReader(f, delimiter="\t"):
            with open(os.path.join(r["dir"], "summary.json")) as g:
                s = json.load(g)
            rss_mb, process_wall = parse_time_v(os.path.join(r["dir"], "time.txt"))
            runs[(r["name"], int(r["threads"]))].append({
                "name": r["name"], "threads": int(r["threads"]), "particles": s["particles"], "steps": s["steps"],
                "wall_s": s["wall_seconds"], "particle_steps_per_s": s["particle_steps_per_second"],
                "pairs_per_s": s["pairs_per_second"], "peak_rss_mb": rss_mb, "pairs": s.get("neighbour_pairs"),
                "stepping_s": s.get("stepping_seconds"), "stepping_pairs_per_s": s.get("stepping_pairs_per_second"),
                "particle_updates": s.get("time_stepping", {}).get("particle_steps"),
                "energy_error": s.get("conservation", {}).get("energy_balance_error"),
                "bytes_per_particle": rss_mb * 1e6 / s["particles"] if rss_mb else None,
                "process_wall_s": process_wall, "load1": float(r["load1"]), "status": s.get("status"),
            })
    return [{**min(rs, key=lambda r: r["wall_s"]), "repeats": len(rs)} for rs in runs.values()]


def read_peer(results):
    """LAMMPS's rows of peer.tsv (or the one row that says why there are none), and the
    pairs within h that LAMMPS itself counted at the first and the last step."""
    path = os.path.join(results, "peer.tsv")
    if not os.path.exists(path):
        return [], {}
    with open(path) as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    counted = {}
    pairs_path = os.path.join(results, "peer_pairs.tsv")
    if os.path.exists(pairs_path):
        with open(pairs_path) as f:
            counted = {int(r["step"]): float(r["pairs_within_h"]) for r in csv.DictReader(f, delimiter="\t")}
    return rows, counted


def peer_number(r, key, cast=float):
    v = r.get(key)
    return None if v in (None, "", "-") else cast(v)


def peer_csv_rows(peer):
    return [{"name": "lammps_sph_box3d", "threads": int(r["ranks"]), "particles": int(r["particles"]),
             "steps": int(r["steps"]), "wall_s": float(r["loop_s"]), "particle_steps_per_s":
             int(r["particles"]) * int(r["steps"]) / float(r["loop_s"]), "pairs_per_s": float(r["pairs_per_s"]),
             "peak_rss_mb": peer_number(r, "peak_rss_mb"), "bytes_per_particle": peer_number(r, "bytes_per_particle"),
             "kind": "peer", "process_wall_s": peer_number(r, "process_wall_s"), "load1": peer_number(r, "load1"),
             "repeats": 1} for r in peer if r.get("status") == "completed"]


def peer_section(e2e, peer, counted):
    """The table "3D box against LAMMPS SPH": pairs/s per code and core count, undex/LAMMPS."""
    out = ["## 3D box against LAMMPS SPH", ""]
    done = [r for r in peer if r.get("status") == "completed"]
    if not done:
        why = "; ".join(f"{r.get('status')}: {r.get('note')}" for r in peer) or "peer.tsv is missing"
        return out + [f"LAMMPS was not measured ({why}).", ""]
    lmp = {int(r["ranks"]): r for r in done}
    ours = {(r["name"], r["threads"]): r for r in e2e if r["name"] in ("box3d", "box3d_mls")}
    ppp = int(done[0]["pairs_per_step"]) / int(done[0]["particles"])
    out += ["The same 43³ = 79 507 particles and 56 neighbours: undex (`cases/bench_box_3d.toml`, six mirror walls) "
            "and LAMMPS's SPH package (`bench/peer/box_43.lmp`: `sph/rhosum` + `sph/idealgas`, periodic, h = 2.3, "
            "skin 0.4), 1 and 2 cores back to back (undex threads, LAMMPS MPI ranks). "
            "Pairs: directed pairs j ≠ i within the kernel's support, per step. undex counts its own: "
            "the time steps' pairs over their own time (summary.json `stepping_pairs_per_second`; "
            "set-up and writing left out, as LAMMPS's loop time leaves them out), and beside it "
            "`neighbour_pairs` over the whole run's `wall_seconds`; LAMMPS's are the lattice's "
            f"{ppp:.0f} per particle × 200 steps over its own loop time (set-up left out). "
            "undex's pairs/particle/pass: `neighbour_pairs` over the particles and the 201 passes (one at set-up); "
            "its h follows the density, LAMMPS's is fixed. docs/performance.md says more.", "",
            "| code | form | cores | stepping time [s] | pairs/particle/pass | pairs/s | undex / LAMMPS | "
            "whole run [s] | pairs/s, whole run | peak RSS [MB] | bytes/particle | load at start |",
            "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for cores in sorted(lmp):
        r = lmp[cores]
        out.append(f"| LAMMPS | sph/rhosum + sph/idealgas | {cores} | {float(r['loop_s']):.2f} (loop) | {ppp:.0f} | "
                   f"{float(r['pairs_per_s']):.3g} | 1 | {fmt(peer_number(r, 'process_wall_s'), '.2f')} (process) | – | "
                   f"{fmt(peer_number(r, 'peak_rss_mb'), '.1f')} | "
                   f"{fmt(peer_number(r, 'bytes_per_particle'), '.0f')} | {fmt(peer_number(r, 'load1'), '.2f')} |")
        for name, form in (("box3d", "conservative"), ("box3d_mls", "conservative MLS")):
            u = ours.get((name, cores))
            if not u:
                continue
            # One right-hand-side pass a step and one at set-up.
            per = u["pairs"] / (u["particles"] * (u["steps"] + 1)) if u.get("pairs") else None
            rate = u.get("stepping_pairs_per_s")
            ratio = f"**{rate / float(r['pairs_per_s']):.2f}**" if rate else "–"
            out.append(f"| undex | {form} | {cores} | {fmt(u.get('stepping_s'), '.2f')} | {fmt(per, '.1f')} | "
                       f"{fmt(rate, '.3g')} | {ratio} | {u['wall_s']:.2f} | {u['pairs_per_s']:.3g} | "
                       f"{fmt(u['peak_rss_mb'], '.1f')} | {fmt(u['bytes_per_particle'], '.0f')} | {u['load1']:.2f} |")
    if counted:
        steps = " and ".join(f"{v / int(done[0]['particles']):.2f} at step {k}" for k, v in sorted(counted.items()))
        out += ["", f"LAMMPS's own count of the pairs within h (compute coord/atom, a separate run): {steps} per particle "
                f"(the lattice's {ppp:.0f} at the start; the particles move as the shock and the rarefaction run)."]
    r1 = lmp.get(min(lmp))
    builds = "; ".join(f"{c} rank{'s' if c > 1 else ''}: {r['neighbour_builds']} list builds, "
                       f"{r['dangerous_builds']} dangerous" for c, r in sorted(lmp.items()))
    out += ["", f"LAMMPS's neighbour lists ({builds}). Its peak RSS is the sum over ranks of each rank's own; "
            f"bytes/particle over the {r1['particles']} particles.", ""]
    return out


def kind_of(r):
    """The micro-benchmark's kind: a neighbour build, a neighbour search, or a RHS pass."""
    if r["family"].startswith("CellList"):
        return "neighbour-build"
    return "neighbour-search" if r["family"] in SEARCH_FAMILIES else "rhs"


def csv_rows(e2e, micro):
    rows = []
    for r in e2e:
        rows.append({**{c: r.get(c) for c in COLUMNS}, "kind": "end-to-end"})
    for r in micro:
        kind = kind_of(r)
        skin = f"/skin:{r['skin']}" if r["skin"] is not None else ""
        rows.append({
            "name": f"{r['family']}/N:{r['n_arg']}{skin}", "threads": r["threads"], "particles": r["particles"],
            "steps": r["iterations"], "wall_s": r["pass_s"] * r["iterations"],
            "particle_steps_per_s": r["particle_steps_per_s"], "pairs_per_s": r["pairs_per_s"] or None,
            "peak_rss_mb": None, "bytes_per_particle": None, "kind": kind, "process_wall_s": None,
            "load1": None, "repeats": r["repeats"],
        })
    return rows


def fmt(x, spec):
    return "–" if x is None else format(x, spec)


def speedups_e2e(e2e):
    by = {(r["name"], r["threads"]): r for r in e2e}
    return {n: by[(n, 1)]["wall_s"] / by[(n, 2)]["wall_s"]
            for n, t in by if t == 1 and (n, 2) in by and by[(n, 2)]["wall_s"] > 0}


def speedups_micro(micro):
    by = {(r["family"], r["n_arg"], r["threads"]): r for r in micro}
    return {(f, n): by[(f, n, 1)]["pass_s"] / by[(f, n, 2)]["pass_s"] for f, n, t in by if t == 1 and (f, n, 2) in by}


def spread(values):
    return max(values) / min(values) - 1.0 if values else None


def machine():
    cpu = platform.processor() or "?"
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next((line.split(":", 1)[1].strip() for line in f if line.startswith("model name")), cpu)
    except OSError:
        pass
    try:
        rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True,
                               text=True).stdout.strip()
        rev += " (with uncommitted changes)" if dirty else ""
    except OSError:
        rev = "?"
    return cpu, os.cpu_count(), rev


def omp_env():
    env = {k: v for k, v in os.environ.items() if k.startswith(("OMP_", "GOMP_"))}
    return ", ".join(f"{k}={v}" for k, v in sorted(env.items())) or "defaults (no OMP_* variables)"


def marginal_bytes(e2e):
    """Bytes per particle beyond the process's fixed cost: the slope of peak RSS against
    particles between the smallest and the largest run (1 thread)."""
    rs = sorted((r for r in e2e if r["threads"] == 1 and r["peak_rss_mb"]), key=lambda r: r["particles"])
    if len(rs) < 2 or rs[-1]["particles"] == rs[0]["particles"]:
        return None
    a, b = rs[0], rs[-1]
    return (b["peak_rss_mb"] - a["peak_rss_mb"]) * 1e6 / (b["particles"] - a["particles"]), a, b


def verdict(ok):
    return "–" if ok is None else ("pass" if ok else "**miss**")


def markdown(e2e, micro, peer, counted, load_start, load_end, quick):
    cpu, cores, rev = machine()
    now = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    out = [f"# undex benchmarks", "",
           f"{now}, commit {rev}; {cpu}, {cores} cores; load average {load_start or '?'} at the start, "
           f"{load_end or '?'} at the end{' (BENCH_QUICK: no full SEP, no 1e6 sizes)' if quick else ''}.",
           f"OpenMP environment: {omp_env()}. How to read this: docs/performance.md.", ""]
    loads = [float(x.split()[0]) for x in (load_start, load_end) if x]
    if cores and any(v > cores / 2 for v in loads):
        out += [f"**The machine was shared** (1-minute load up to {max(loads):.2f} on {cores} cores): "
                "timings, above all the 2-thread ones, are pessimistic.", ""]

    sp = speedups_e2e(e2e)
    out += ["## End-to-end runs", "",
            "| run | threads | particles | steps | particle updates | wall [s] | particle-steps/s | pairs/s | "
            "peak RSS [MB] | bytes/particle | energy error | 2-thread speed-up | load at start |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in sorted(e2e, key=lambda r: (list(E2E_LABEL).index(r["name"]) if r["name"] in E2E_LABEL else 9, r["threads"])):
        best = f" (best of {r['repeats']})" if r["repeats"] > 1 else ""
        status = "" if r["status"] in (None, "completed") else f" [{r['status']}]"
        out.append(f"| {E2E_LABEL.get(r['name'], r['name'])}{status} | {r['threads']} | {r['particles']} | {r['steps']} | "
                   f"{fmt(r['particle_updates'], '.3g')} | "
                   f"{r['wall_s']:.2f}{best} | {r['particle_steps_per_s']:.3g} | {r['pairs_per_s']:.3g} | "
                   f"{fmt(r['peak_rss_mb'], '.1f')} | {fmt(r['bytes_per_particle'], '.0f')} | "
                   f"{fmt(r['energy_error'], '.2g')} | "
                   f"{fmt(sp.get(r['name']) if r['threads'] == 2 else None, '.2f')} | {r['load1']:.2f} |")
    out += ["", "steps: time levels (with individual time steps, the levels at which some particle is "
            "evaluated); particle updates: the particles evaluated, summed over the levels "
            "(summary.json `time_stepping.particle_steps`); energy error: `conservation.energy_balance_error`.",
            "", "wall: the solver's own wall time (summary.json `wall_seconds`, set-up and writing included); "
            "peak RSS from `/usr/bin/time -v`. The TNT slab has fewer particles than the parallel threshold "
            "(2048), so it runs serially on 2 threads; its bytes/particle are the process's fixed cost.", ""]
    mb = marginal_bytes(e2e)
    if mb:
        out += [f"Memory beyond the fixed cost: {mb[0]:.0f} bytes per particle (peak RSS from "
                f"{mb[1]['peak_rss_mb']:.1f} MB at {mb[1]['particles']} particles to {mb[2]['peak_rss_mb']:.1f} MB "
                f"at {mb[2]['particles']}).", ""]

    if peer or any(r["name"].startswith("box3d") for r in e2e):
        out += peer_section(e2e, peer, counted)

    spm = speedups_micro(micro)
    rhs = [r for r in micro if kind_of(r) == "rhs"]
    out += ["## Right-hand-side pass (micro-benchmarks)", "",
            "| pass | N | threads | ms/pass | pairs/particle | pairs/s | ns/pair | ns/particle-step | 2-thread speed-up |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in sorted(rhs, key=lambda r: (list(FAMILY_LABEL).index(r["family"]), r["threads"], r["n_arg"])):
        s = spm.get((r["family"], r["n_arg"])) if r["threads"] == 2 else None
        out.append(f"| {FAMILY_LABEL.get(r['family'], r['family'])} | {r['particles']} | {r['threads']} | "
                   f"{r['pass_s'] * 1e3:.3f} | {r['pairs_per_particle']:.1f} | {r['pairs_per_s']:.3g} | "
                   f"{r['ns_per_pair']:.2f} | {r['ns_per_particle_step']:.1f} | {fmt(s, '.2f')} |")
    out += ["", "Pairs include the particle itself (the MLS sums run over j = i too; the conservative pass skips it).", ""]

    cl = [r for r in micro if r["family"].startswith("CellList")]
    if cl:
        out += ["## Neighbour build (micro-benchmarks)", "",
                "| build | N | threads | ms/build | particles/s | ns/particle | 2-thread speed-up |",
                "|---|---:|---:|---:|---:|---:|---:|"]
        for r in sorted(cl, key=lambda r: (r["family"], r["threads"], r["n_arg"])):
            s = spm.get((r["family"], r["n_arg"])) if r["threads"] == 2 else None
            out.append(f"| {FAMILY_LABEL.get(r['family'], r['family'])} | {r['particles']} | {r['threads']} | "
                       f"{r['pass_s'] * 1e3:.3f} | {r['particle_steps_per_s']:.3g} | {r['ns_per_particle_step']:.2f} | "
                       f"{fmt(s, '.2f')} |")
        out.append("")

    search = [r for r in micro if kind_of(r) == "neighbour-search"]
    if search:
        out += ["## Neighbour search (micro-benchmarks)", "",
                "The neighbours within 2 h of every particle into the pass's stack cache, by the cell sweep "
                "every pass makes, or from lists kept across steps with a skin (their builds, which would "
                "recur every few steps, not charged).", "",
                "| search | N | threads | skin | ms/pass | neighbours/particle | ns/particle | list bytes/particle |",
                "|---|---:|---:|---:|---:|---:|---:|---:|"]
        for r in sorted(search, key=lambda r: (r["family"], r["skin"] or 0, r["threads"], r["n_arg"])):
            out.append(f"| {FAMILY_LABEL.get(r['family'], r['family'])} | {r['particles']} | {r['threads']} | "
                       f"{str(r['skin']) + ' %' if r['skin'] is not None else '–'} | {r['pass_s'] * 1e3:.3f} | "
                       f"{r['pairs_per_particle']:.1f} | {r['ns_per_particle_step']:.1f} | "
                       f"{fmt(r['list_bytes'], '.0f')} |")
        out.append("")

    # Scaling: time per particle-step of the 2D axisymmetric MLS pass against N.
    scal = defaultdict(list)
    for r in micro:
        if r["family"] == SCALING_FAMILY:
            scal[r["threads"]].append(r)
    out += ["## Scaling (2D axisymmetric MLS pass)", "",
            "| threads | " + " | ".join(f"N = {r['particles']}" for r in sorted(scal.get(1, []), key=lambda r: r["n_arg"]))
            + " | spread (max/min − 1) |",
            "|---:|" + "---:|" * (len(scal.get(1, [])) + 1)]
    for t in sorted(scal):
        rs = sorted(scal[t], key=lambda r: r["n_arg"])
        out.append(f"| {t} | " + " | ".join(f"{r['ns_per_particle_step']:.0f} ns" for r in rs)
                   + f" | {spread([r['ns_per_particle_step'] for r in rs]):.0%} |")
    out += ["", "Plot: scaling.png (ns per particle-step against N).", ""]

    # The targets of issue #6.
    by = {(r["name"], r["threads"]): r for r in e2e}
    big = "sep_full" if ("sep_full", 2) in by else ("sep_coarse" if ("sep_coarse", 2) in by else None)
    full2 = by.get(("sep_full", 2))
    rhs2 = {r["n_arg"]: r for r in micro if r["family"] == SCALING_FAMILY and r["threads"] == 2}
    rhs2_ref = rhs2.get(100000) or (rhs2[max(rhs2)] if rhs2 else None)
    spr = [spread([r["ns_per_particle_step"] for r in scal[t]]) for t in sorted(scal) if len(scal[t]) > 1]
    spr_max = max(spr) if spr else None
    nmax = max((r["particles"] for r in scal.get(1, [])), default=None)
    bpp = by[(big, 2)]["bytes_per_particle"] if big else None
    rows = [
        ("full SEP (dx = 0.5 mm) on 2 threads", f"< {FULL_SEP_WALL_S:.0f} s",
         f"{full2['wall_s']:.1f} s" if full2 else "not run", verdict(full2["wall_s"] < FULL_SEP_WALL_S) if full2 else "–"),
        ("2D MLS RHS on 2 threads", f"≥ {RHS_2D_PAIRS_PER_S:.2g} pairs/s",
         f"{rhs2_ref['pairs_per_s']:.3g} pairs/s (N = {rhs2_ref['particles']})" if rhs2_ref else "not run",
         verdict(rhs2_ref["pairs_per_s"] >= RHS_2D_PAIRS_PER_S) if rhs2_ref else "–"),
        (f"2-thread speed-up, end to end ({big or '–'})", f"≥ {SPEEDUP_2}",
         fmt(sp.get(big), ".2f") if big else "not run", verdict(sp[big] >= SPEEDUP_2) if big in sp else "–"),
        ("2-thread speed-up, 2D MLS RHS", f"≥ {SPEEDUP_2}",
         fmt(spm.get((SCALING_FAMILY, rhs2_ref["n_arg"])) if rhs2_ref else None, ".2f") +
         (f" (N = {rhs2_ref['particles']})" if rhs2_ref else ""),
         verdict(spm[(SCALING_FAMILY, rhs2_ref["n_arg"])] >= SPEEDUP_2)
         if rhs2_ref and (SCALING_FAMILY, rhs2_ref["n_arg"]) in spm else "–"),
        (f"time per particle-step, N = 1e4 to {nmax or '–'}", f"within {SCALING_SPREAD:.0%}",
         f"{spr_max:.0%} (the larger spread of 1 and 2 threads)" if spr_max is not None else "not run",
         verdict(spr_max <= SCALING_SPREAD) if spr_max is not None else "–"),
        (f"memory ({big or '–'}, peak RSS / particles)", f"< {BYTES_PER_PARTICLE:.0f} B",
         f"{bpp:.0f} B" if bpp else "not run",
         verdict(bpp < BYTES_PER_PARTICLE) if bpp else "–"),
    ]
    out += ["## Targets (issue #6)", "", "| target | goal | measured | |", "|---|---|---|---|"]
    out += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in rows]
    out.append("")
    # The targets of issue #14 (individual time steps).
    ind = []
    # The issue asks the full case's wall time and the coarse case's time of stepping.
    for size, goal, key, what in (("full", INDIVIDUAL_FULL_SEP_WALL_S, "wall_s", "wall"),
                                  ("coarse", INDIVIDUAL_COARSE_SEP_WALL_S, "stepping_s", "stepping")):
        r, g = by.get((f"sep_{size}_ind", 2)), by.get((f"sep_{size}", 2))
        ok = r is not None and r.get(key) is not None
        ind.append((f"{size} SEP, individual steps, 2 threads, {what}", f"≤ {goal:.0f} s",
                    f"{r[key]:.1f} s" + (f" (global {g[key]:.1f} s: {g[key] / r[key]:.2f}x)" if g and g.get(key) else "")
                    if ok else "not run", verdict(r[key] <= goal) if ok else "–"))
        ind.append((f"{size} SEP, individual steps, energy balance", f"≤ {INDIVIDUAL_ENERGY:.0e}",
                    fmt(r["energy_error"], ".2g") if r else "not run",
                    verdict(abs(r["energy_error"]) <= INDIVIDUAL_ENERGY) if r and r["energy_error"] is not None else "–"))
    out += ["## Targets (issue #14)", "", "| target | goal | measured | |", "|---|---|---|---|"]
    out += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in ind]
    out.append("")
    # The targets of issue #16 (3D speed, on the box, 2 threads): pairs/s of the time steps.
    box = []
    for name, form, goal in (("box3d", "conservative", BOX_CONSERVATIVE_PAIRS_PER_S),
                             ("box3d_mls", "conservative MLS", BOX_MLS_PAIRS_PER_S)):
        r = by.get((name, 2))
        rate = r.get("stepping_pairs_per_s") if r else None
        box.append((f"3D box, {form}, 2 threads", f"≥ {goal:.3g} pairs/s", fmt(rate, ".3g") + " pairs/s" if rate else "not run",
                    verdict(rate >= goal) if rate else "–"))
        bpp3 = r["bytes_per_particle"] if r else None
        box.append((f"3D box, {form}, peak RSS / particles", f"≤ {BYTES_PER_PARTICLE:.0f} B",
                    f"{bpp3:.0f} B" if bpp3 else "not run", verdict(bpp3 <= BYTES_PER_PARTICLE) if bpp3 else "–"))
    out += ["## Targets (issue #16)", "", "| target | goal | measured | |", "|---|---|---|---|"]
    out += [f"| {a} | {b} | {c} | {d} |" for a, b, c, d in box]
    out.append("")
    return "\n".join(out)


def plot(micro, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 4.8))
    styles = {1: "o-", 2: "s--"}  # line style per thread count, colour per pass
    families = ["RhsMls2DAxisymmetric", "RhsMls1DPlanar", "RhsMls3D", "RhsConservative2DAxisymmetric",
                "RhsMlsConservative2DAxisymmetric"]
    for colour, fam in zip(["C0", "C2", "C4", "C3", "C1"], families):
        for t in (1, 2):
            rs = sorted((r for r in micro if r["family"] == fam and r["threads"] == t), key=lambda r: r["particles"])
            if rs:
                ax.plot([r["particles"] for r in rs], [r["ns_per_particle_step"] for r in rs], styles[t], color=colour,
                        label=f"{FAMILY_LABEL[fam]}, {t} thread{'s' if t > 1 else ''}",
                        lw=2.0 if fam == SCALING_FAMILY else 1.0, ms=5 if fam == SCALING_FAMILY else 3)
    ref = sorted((r for r in micro if r["family"] == SCALING_FAMILY and r["threads"] == 1), key=lambda r: r["particles"])
    if ref:
        y0 = ref[0]["ns_per_particle_step"]
        ax.axhspan(y0, y0 * (1 + SCALING_SPREAD), color="0.85", zorder=0, label="target: within 20 % of\nN = 1e4, 1 thread")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("particles N")
    ax.set_ylabel("ns per particle-step (one right-hand-side pass)")
    ax.set_title("Right-hand-side pass: time per particle-step against N")
    ax.grid(True, which="both", alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--results", default="bench/results")
    ap.add_argument("--load-start", default=None)
    ap.add_argument("--load-end", default=None)
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    micro = read_micro(os.path.join(a.results, "micro.csv"))
    e2e = read_e2e(os.path.join(a.results, "e2e.tsv"))
    peer, counted = read_peer(a.results)
    if not micro and not e2e:
        sys.exit("report: no micro.csv or e2e.tsv in " + a.results)
    with open(os.path.join(a.results, "bench.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in csv_rows(e2e, micro) + peer_csv_rows(peer):
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else ("" if v is None else v)) for k, v in r.items()})
    with open(os.path.join(a.results, "bench.md"), "w") as f:
        f.write(markdown(e2e, micro, peer, counted, a.load_start, a.load_end, a.quick) + "\n")
    if micro:
        plot(micro, os.path.join(a.results, "scaling.png"))
    print(f"report: wrote {a.results}/bench.csv, bench.md" + (", scaling.png" if micro else ""))


if __name__ == "__main__":
    main()
