"""What every validation case shares: a check with its bound, and the context that runs
undex and the plot scripts (validation/validate.py drives them; each case's checks are in
validation/<case>/checks.py).

A check is one measured number against one bound, with the reason for the bound and the
source of the reference; a check without a bound is "reported". The measuring is done by
the case's plot script (its --json output), so no analysis is written twice: the checks
modules only pick numbers out of that JSON (or summary.json) and compare them.

A run can be made in both time-stepping modes (Context.run_modes): the case's mode first,
then the other, the same checks on each, marked with their run's mode (in_mode); the report
puts the pairs side by side (report.py).
"""
import json
import math
import os
import shutil
import subprocess
import sys
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent  # the source tree
# Check.known for the checks the paper's MLS form misses by construction (docs/theory.md).
PAPER_MLS_KNOWN = ("the paper's MLS form is not conservative (its shape gradients are not antisymmetric), so it "
                   "does not conserve energy and converges to wrong jump conditions at strong fronts (Hou & "
                   "LeFloch 1994); the mls_conservative form meets this bound")
PYTHON = "/usr/bin/python3"  # the system interpreter, which has numpy and matplotlib
MODES = ("global", "individual")  # solver.time_stepping; the report's side-by-side columns in this order

# Comparison operators: symbol in the report -> predicate(measured, bound).
OPS = {
    "<": lambda m, b: m < b,
    "≤": lambda m, b: m <= b,
    ">": lambda m, b: m > b,
    "≥": lambda m, b: m >= b,
    "|·| ≤": lambda m, b: abs(m) <= b,
    "=": lambda m, b: m == b,
}


@dataclass
class Check:
    """One measured quantity of one run against its bound (op None: reported only)."""

    case: str
    run: str
    quantity: str
    measured: object  # float, bool, or None when it could not be measured
    unit: str = ""
    op: str | None = None
    bound: object = None
    reason: str = ""
    reference: str = ""
    fmt: str = ".4g"
    bfmt: str | None = None  # the bound's format (default fmt)
    note: str = ""  # e.g. the exact value the relative error is taken against
    # A failure that is a documented property of a formulation, not a defect of the code
    # (the paper's MLS form is not conservative): the check still has its bound and shows
    # as "known FAIL" with this explanation; it passes if the number comes within the bound.
    known: str = ""
    mode: str = ""  # the run's solver.time_stepping ("" where not recorded); the label carries it

    @property
    def label(self):
        """The run with its time-stepping mode, e.g. "mls_conservative N = 500 (individual steps)"."""
        return f"{self.run} ({self.mode} steps)" if self.mode else self.run

    @property
    def status(self):
        if self.op is None:
            return "reported"
        if self.measured is None or (isinstance(self.measured, float) and math.isnan(self.measured)):
            return "FAIL"  # not measured is never a known failure
        if self.op == "is":
            ok = self.measured is self.bound
        else:
            ok = OPS[self.op](self.measured, self.bound)
        return "pass" if ok else ("known" if self.known else "FAIL")

    def text(self, value, fmt=None):
        if value is None:
            return "not measured"
        if isinstance(value, bool):
            return "yes" if value else "no"
        if isinstance(value, str):
            return value
        s = format(value, fmt or self.fmt)
        if self.unit == "°":
            return s + "°"
        return f"{s} {self.unit}" if self.unit else s

    def measured_text(self):
        return self.text(self.measured)

    def bound_text(self):
        if self.op is None:
            return "—"
        if self.op == "is":
            return self.text(self.bound)
        return f"{self.op} {self.text(self.bound, self.bfmt)}"

    def as_dict(self):
        return {"case": self.case, "run": self.label, "time_stepping": self.mode or None, "quantity": self.quantity,
                "measured": self.measured, "unit": self.unit, "comparison": self.op, "bound": self.bound,
                "status": self.status, "reason": self.reason, "reference": self.reference, "note": self.note,
                "known": self.known}


@dataclass
class RunResult:
    name: str
    dir: Path
    ok: bool
    message: str = ""
    wall: float = 0.0
    reused: bool = False
    mode: str = ""  # solver.time_stepping, from summary.json ("" when the run wrote none)


@dataclass
class Context:
    """Where runs and figures go, and how undex and the plot scripts are called.

    Full validation of every case (the repository's report): runs in runs/validation/,
    figures and results files in validation/<case>/. --quick or --only: runs in
    runs/validation/quick/ (or runs/validation/), figures in runs/validation/<mode>/<case>/,
    so that the repository's figures stay those of its report."""

    undex: str
    threads: int
    quick: bool
    repo_mode: bool  # a full run of all cases: write validation/<case>/ figures and results
    run_root: Path
    figure_root: Path
    reuse: bool = False
    log: list = field(default_factory=list)
    failures: list = field(default_factory=list)  # (what, message) of runs/scripts that broke
    paired: dict = field(default_factory=dict)  # case -> [(run name, {mode: RunResult})] of run_modes

    def figure_dir(self, case):
        d = self.figure_root / case
        d.mkdir(parents=True, exist_ok=True)
        return d

    def results_path(self, case, name):
        """A results file: validation/<case>/name in repo mode, else beside the figures."""
        return (ROOT / "validation" / case / name) if self.repo_mode else self.figure_dir(case) / name

    def run(self, name, case_file, sets=(), threads=None):
        """`undex run case_file -o run_root/name --set ...`; a failed run is recorded."""
        out = self.run_root / name
        if self.reuse and _completed(out, sets):
            self.say(f"   {name}: reused")
            return RunResult(name, out, True, reused=True, mode=_mode(out))
        if out.exists():
            shutil.rmtree(out)
        cmd = [self.undex, "run", f"cases/{case_file}", "-o", rel(out), "--quiet",
               "--threads", str(threads or self.threads)]
        for s in sets:
            cmd += ["--set", s]
        t0 = time.monotonic()
        p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        wall = time.monotonic() - t0
        out.mkdir(parents=True, exist_ok=True)
        (out / "validate-sets.json").write_text(json.dumps(list(sets)) + "\n")
        ok = p.returncode == 0
        msg = "" if ok else f"undex exited with {p.returncode}: {_last_line(p.stderr)}"
        self.say(f"   {name}: {'done' if ok else 'FAILED'} in {wall:.1f} s" + ("" if ok else f" ({msg})"))
        if not ok:
            self.failures.append((f"run {name}", msg))
        return RunResult(name, out, ok, msg, wall, mode=_mode(out))

    def run_modes(self, case, name, case_file, sets=(), threads=None):
        """The run `run(name, case_file, sets)` (the primary, in the mode the case file and sets
        give), then the same case in the other time-stepping mode into name_<other>:
        [(mode, RunResult)], the primary first. Each check of the primary is to be made on the
        second too, with the same bound (Check.mode tells them apart); the pair is kept for the
        report's side-by-side table of the case."""
        primary = self.run(name, case_file, sets, threads)
        mode = primary.mode or _case_mode(case_file, sets)
        other = MODES[1 - MODES.index(mode)]
        second = self.run(f"{name}_{other}", case_file, [*_without_mode(sets), f"solver.time_stepping={other}"],
                          threads)
        primary.mode, second.mode = mode, second.mode or other  # a run that broke has no summary to say it
        pair = [(mode, primary), (other, second)]
        self.paired.setdefault(case, []).append((name, dict(pair)))
        return pair

    def plot(self, script, args, json_path=None, stdout_to=None):
        """Run validation/<script> with args (and --json json_path); its JSON, or None if it failed."""
        cmd = [PYTHON, f"validation/{script}"] + [rel(a) for a in args]
        if json_path is not None:
            cmd += ["--json", rel(json_path)]
        p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        if stdout_to is not None:
            stdout_to.append(p.stdout)
        if p.returncode != 0:
            msg = f"{script} exited with {p.returncode}: {_last_line(p.stderr)}"
            self.say(f"   {msg}")
            self.failures.append((script, msg))
            return None
        if json_path is None:
            return {}
        return json.loads(Path(json_path).read_text())

    def say(self, line):
        print(line, flush=True)
        self.log.append(line)


def rel(path):
    """A path under the source tree relative to it (the scripts run there): no machine's
    absolute paths in the JSON and results files kept in the repository."""
    text = str(path)
    root = str(ROOT) + os.sep
    return text[len(root):] if text.startswith(root) else text


def _last_line(text):
    lines = [ln for ln in text.strip().splitlines() if ln.strip()]
    return lines[-1] if lines else "(no message)"


def _completed(out, sets):
    """An earlier run with the same --set list that completed (for --reuse-runs)."""
    try:
        ok = json.loads((out / "summary.json").read_text()).get("status") == "completed"
        return ok and json.loads((out / "validate-sets.json").read_text()) == list(sets)
    except (OSError, ValueError):
        return False


def summary(run):
    return json.loads((Path(run.dir) / "summary.json").read_text())


def in_mode(checks, mode):
    """The checks, marked as made on a run in time-stepping mode `mode` (their labels say it)."""
    for c in checks:
        c.mode = mode
    return checks


def _mode(out):
    """solver.time_stepping of the run in out, from its summary.json ("" if it wrote none)."""
    try:
        return json.loads((out / "summary.json").read_text())["time_stepping"]["mode"]
    except (OSError, ValueError, KeyError):
        return ""


def _without_mode(sets):
    return [s for s in sets if not s.replace(" ", "").startswith("solver.time_stepping=")]


def _case_mode(case_file, sets):
    """The mode a run would have had, for a primary run that wrote no summary: the last --set
    of solver.time_stepping, else the case file's, else undex's default."""
    for s in reversed(list(sets)):
        key, _, value = s.partition("=")
        if key.strip() == "solver.time_stepping":
            return value.strip().strip('"')
    case = tomllib.loads((ROOT / "cases" / case_file).read_text())
    return case.get("solver", {}).get("time_stepping", "global")


def run_failed(case, run, what):
    """The check a failed run leaves in place of its checks."""
    return Check(case, what, "run completed", False, op="is", bound=True,
                 reason="every validation run must complete", reference=run.message or "undex")


def relative(measured, exact):
    """100 (measured/exact − 1), in %, or None."""
    return None if measured is None or exact in (None, 0) else 100.0 * (measured / exact - 1.0)


def eprint(*a):
    print(*a, file=sys.stderr, flush=True)


def cpu_model():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown CPU"


def cores():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1
