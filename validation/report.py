"""The markdown of validation/report.md: a header (date, version, commit, machine, wall
time), the summary counts, the failing checks, then per case one table row per check with
its reason and reference as numbered notes, and the case's figures (relative links). A case
with runs made in both time-stepping modes (Context.run_modes) first gets a side-by-side
table of the checks made in both and the runs' wall time and work per mode."""
import json
import os

from harness import MODES


def counts(checks):
    out = {"checks": len(checks), "pass": 0, "FAIL": 0, "known": 0, "reported": 0}
    for c in checks:
        out[c.status] += 1
    return out


def cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def duration(seconds):
    m, s = divmod(int(round(seconds)), 60)
    return f"{m} min {s:02d} s" if m else f"{s} s"


def anchor(title):
    return "".join(ch for ch in title.lower().replace(" ", "-") if ch.isalnum() or ch in "-_")


def markdown(header, sections, failures, base, root, paired=None):
    all_checks = [c for _, cs, _, _ in sections for c in cs]
    n = counts(all_checks)
    out = ["# Validation report", "",
           "Written by `undex validate` (`validation/validate.py`); the next full run rewrites it. What each case "
           "tests, its reference and why each bound is what it is: [docs/validation.md](" +
           os.path.relpath(root / "docs" / "validation.md", base).replace(os.sep, "/") + ") "
           "(this file's links assume the source tree).", "",
           "| | |", "|---|---|",
           f"| date | {header['date']} |",
           f"| undex | {cell(header['undex'])} |",
           f"| commit | `{header['commit']}` |",
           f"| machine | {cell(header['machine'])} |",
           f"| wall time | {duration(header['wall'])} (all cases, runs and plots) |",
           f"| command | `{header['command']}` ({header['mode']}) |"]
    if header.get("reused"):
        out.append("| runs | **reused** from an earlier validation (`--reuse-runs`): the wall time is not the runs' |")
    out += ["", f"**{n['checks']} checks: {n['pass']} pass, {n['FAIL']} fail, {n['known']} known failures, "
            f"{n['reported']} reported** (a reported quantity has no bound; a known failure misses its bound for "
            "a documented property of a formulation, explained in its note).", ""]
    failed = [c for c in all_checks if c.status == "FAIL"]
    if failed:
        out.append("Failing checks:")
        out.append("")
        for c in failed:
            out.append(f"- {c.case} — {c.label}: {c.quantity} = {c.measured_text()} (bound {c.bound_text()})")
        out.append("")
    known = [c for c in all_checks if c.status == "known"]
    if known:
        out.append("Known failures (the formulation's, not the code's; each note says why):")
        out.append("")
        for c in known:
            out.append(f"- {c.case} — {c.label}: {c.quantity} = {c.measured_text()} (bound {c.bound_text()}): "
                       f"{c.known}")
        out.append("")
    if failures:
        out.append("Runs or scripts that broke:")
        out.append("")
        out += [f"- {what}: {msg}" for what, msg in failures]
        out.append("")
    out.append("| case | checks | pass | fail | known | reported | wall time |")
    out.append("|---|---|---|---|---|---|---|")
    for mod, cs, _, wall in sections:
        k = counts(cs)
        out.append(f"| [{mod.TITLE}](#{anchor(mod.TITLE)}) | {k['checks']} | {k['pass']} | {k['FAIL']} | "
                   f"{k['known']} | {k['reported']} | {duration(wall)} |")
    out.append("")
    for mod, cs, figs, wall in sections:
        out += section(mod, cs, figs, wall, base, (paired or {}).get(mod.NAME, []))
    return "\n".join(out) + "\n"


RESULT = {"pass": "pass", "FAIL": "**FAIL**", "known": "known FAIL", "reported": "reported"}


def section(mod, checks, figures, wall, base, paired=()):
    out = [f"## {mod.TITLE}", "", mod.ABOUT, "", f"Reference: {mod.REFERENCE}. "
           f"Folder: `validation/{mod.NAME}/`; checks: `validation/{mod.NAME}/checks.py`. Wall time {duration(wall)}.", ""]
    out += modes(checks, paired)
    notes, order = {}, []
    out.append("| run | quantity | measured | bound | result | note |")
    out.append("|---|---|---|---|---|---|")
    for c in checks:
        key = (c.reason, c.reference)
        if key not in notes:
            notes[key] = len(notes) + 1
            order.append(key)
        measured = c.measured_text() + (f" ({c.note})" if c.note else "")
        result = RESULT[c.status]
        out.append(f"| {cell(c.label)} | {cell(c.quantity)} | {cell(measured)} | {cell(c.bound_text())} | {result} | "
                   f"[{notes[key]}](#{mod.NAME}-note-{notes[key]}) |")
    out.append("")
    out.append("Notes (the reason for each bound, and the reference where it is not the case's):")
    out.append("")
    for k, (reason, reference) in enumerate(order, 1):
        text = reason or "reported, no bound"
        ref = f" Reference: {reference}." if reference and reference != mod.REFERENCE else ""
        out.append(f"{k}. <a id=\"{mod.NAME}-note-{k}\"></a>{text}.{ref}")
    out.append("")
    for path, caption in figures:
        rel = os.path.relpath(path, base).replace(os.sep, "/")
        out.append(f"![{caption}]({rel})")
        out.append("")
    return out


def modes(checks, paired):
    """The side-by-side tables of a case's runs made in both time-stepping modes: each check
    made in both (same run, same quantity), and each run pair's wall time and work."""
    if not paired:
        return []
    both = {}
    for c in checks:
        if c.mode:
            both.setdefault((c.run, c.quantity), {})[c.mode] = c
    out = [f"Both time-stepping modes (`solver.time_stepping`): {len(paired)} run{'s' if len(paired) > 1 else ''} "
           "made in each, the same checks with the same bounds on each (the per-check table below has both, "
           "the run's label saying which). Result: the status in both modes, or each mode's where they differ.", "",
           f"| run | quantity | {' | '.join(MODES)} | bound | result |", "|---|---|" + "---|" * len(MODES) + "---|---|"]
    for (run, quantity), by_mode in both.items():
        if not all(m in by_mode for m in MODES):
            continue
        cs = [by_mode[m] for m in MODES]
        # one bound and one status where the modes share them, else each mode's
        bound = cs[0].bound_text() if len({c.bound_text() for c in cs}) == 1 else \
            ", ".join(f"{m}: {c.bound_text()}" for m, c in zip(MODES, cs))
        result = RESULT[cs[0].status] if len({c.status for c in cs}) == 1 else \
            ", ".join(f"{m} {RESULT[c.status]}" for m, c in zip(MODES, cs))
        out.append(f"| {cell(run)} | {cell(quantity)} | " + " | ".join(cell(c.measured_text()) for c in cs) +
                   f" | {cell(bound)} | {result} |")
    out += ["", "The runs' own wall time (summary.json `wall_seconds`), their particle steps (particle updates) and "
            "work fraction (particle steps over time levels × particles; 1 with global steps), and the particle steps "
            f"of {MODES[1]} over {MODES[0]} steps, the work the modes did against each other:", "",
            "| run | " + " | ".join(f"wall time, {m}" for m in MODES) + " | " +
            " | ".join(f"particle steps, {m}" for m in MODES) + " | " +
            " | ".join(f"work fraction, {m}" for m in MODES) + f" | particle steps, {MODES[1]} / {MODES[0]} |",
            "|---|" + "---|" * (3 * len(MODES) + 1)]
    for name, by_mode in paired:
        stats = [_stepping(by_mode.get(m)) for m in MODES]
        ratio = f"{stats[1]['n'] / stats[0]['n']:.3f}" if stats[0]["n"] and stats[1]["n"] else "—"
        out.append(f"| {cell(name)} | " + " | ".join(s["wall"] for s in stats) + " | " +
                   " | ".join(s["steps"] for s in stats) + " | " + " | ".join(s["work"] for s in stats) +
                   f" | {ratio} |")
    out.append("")
    return out


def _stepping(run):
    """Wall time, particle steps and work fraction of a run, as table text ("—" if it has no summary)."""
    try:
        s = json.loads((run.dir / "summary.json").read_text())
        t = s["time_stepping"]
        return {"wall": f"{s['wall_seconds']:.2f} s", "steps": f"{t['particle_steps']:,}".replace(",", " "),
                "work": f"{t['work_fraction']:.3f}", "n": t["particle_steps"]}
    except (AttributeError, OSError, ValueError, KeyError):
        return {"wall": "—", "steps": "—", "work": "—", "n": None}
