"""The markdown of validation/report.md: a header (date, version, commit, machine, wall
time), the summary counts, the failing checks, then per case one table row per check with
its reason and reference as numbered notes, and the case's figures (relative links)."""
import os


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


def markdown(header, sections, failures, base, root):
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
            out.append(f"- {c.case} — {c.run}: {c.quantity} = {c.measured_text()} (bound {c.bound_text()})")
        out.append("")
    known = [c for c in all_checks if c.status == "known"]
    if known:
        out.append("Known failures (the formulation's, not the code's; each note says why):")
        out.append("")
        for c in known:
            out.append(f"- {c.case} — {c.run}: {c.quantity} = {c.measured_text()} (bound {c.bound_text()}): "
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
        out += section(mod, cs, figs, wall, base)
    return "\n".join(out) + "\n"


def section(mod, checks, figures, wall, base):
    out = [f"## {mod.TITLE}", "", mod.ABOUT, "", f"Reference: {mod.REFERENCE}. "
           f"Folder: `validation/{mod.NAME}/`; checks: `validation/{mod.NAME}/checks.py`. Wall time {duration(wall)}.", ""]
    notes, order = {}, []
    out.append("| run | quantity | measured | bound | result | note |")
    out.append("|---|---|---|---|---|---|")
    for c in checks:
        key = (c.reason, c.reference)
        if key not in notes:
            notes[key] = len(notes) + 1
            order.append(key)
        measured = c.measured_text() + (f" ({c.note})" if c.note else "")
        result = {"pass": "pass", "FAIL": "**FAIL**", "known": "known FAIL", "reported": "reported"}[c.status]
        out.append(f"| {cell(c.run)} | {cell(c.quantity)} | {cell(measured)} | {cell(c.bound_text())} | {result} | "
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
