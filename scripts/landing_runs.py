"""Running the landing master (`landing-master`) from the scripts: one landing per process.

The pieces that scripts/experiments.py, sweep.py, touchdown_study.py, fidelity.py, delay_margin.py
and passivity_check.py share: where the binary is, the command line of one run, running it (with its
CSV and summary JSON in a temporary directory when the caller does not keep them), reading the CSV
back, and the outcome of a landing. Every run steps in the system's own Gauss-Seidel order, the
stepping-order annotation of fmus/landing/SystemStructure.ssd, which the master uses when no
`--order` is given (`stepping_order` reads it, for the scripts that report it).

`master_args(system, **options)` turns every keyword into one flag, in the order the keywords are
given (`stop_time=150` -> `--stop-time 150`; a list or tuple repeats the flag, `record=["a", "b"]`
-> `--record a --record b`; None leaves the flag out). The master reads each kind of flag into its
own list (master/src/main.rs, `parse_args`), so only the order within one kind (`--set`, `--ssv`,
`--record`, `--stop-when`) changes a run; the scripts still keep their own order, because some of
them print or store the command line.
"""
import csv
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
SYSTEM = ROOT / "fmus" / "Landing.ssp"
LANDING = ROOT / "fmus" / "landing"  # the parameter sets and scenarios packaged with the system

# The SSD annotation of the recommended stepping order (master/src/ssp.rs, STEPPING_ORDER_ANNOTATION).
STEPPING_ORDER_TYPE = "org.uav-ugv-landing.stepping-order"
STOP_ON_LANDING = ("ugv.landed", "ugv.crashed")  # --stop-when of a run that ends with the landing
FLAGS = {"start_time", "stop_time", "step_size", "algorithm", "ssv", "set", "stop_when", "scenario",
         "output_file", "record", "decimation", "summary_json", "timeout"}  # master/src/main.rs, `parse_args`

LANDED = "landed"
CRASHED = "crashed"
OUTSIDE = "touchdown outside the limits"
NO_TOUCHDOWN = "no touchdown"


def stepping_order(system=SYSTEM):
    """The stepping order of `system` (.ssp or folder) as the master's default uses it: the `order`
    of its SSD's stepping-order annotation (comma-separated instance names), or None without one."""
    system = pathlib.Path(system)
    if system.is_dir():
        root = ET.parse(system / "SystemStructure.ssd").getroot()
    else:
        with zipfile.ZipFile(system) as z:
            root = ET.fromstring(z.read("SystemStructure.ssd"))
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon"}
    for a in root.iterfind("ssd:System/ssd:Annotations/ssc:Annotation", ns):
        if a.get("type") == STEPPING_ORDER_TYPE:
            return ",".join(n.strip() for n in a[0].get("order").split(","))
    return None


def master_path():
    """The master binary: $LANDING_MASTER, else target/release/landing-master."""
    return pathlib.Path(os.environ.get("LANDING_MASTER", ROOT / "target" / "release" / "landing-master"))


def master_or_exit(message):
    """The master binary; exits with `message` (its `{}` the binary's path) when there is none."""
    exe = master_path()
    if not exe.exists():
        sys.exit(message.format(exe))
    return exe


def missing(system=SYSTEM):
    """Why a run cannot start (no master binary, or no packaged system), or None."""
    if not master_path().exists():
        return f"{master_path()} not found: build it (cargo build --release -p landing-master) or set LANDING_MASTER"
    if not pathlib.Path(system).exists():
        return f"{system} not found: run scripts/package"
    return None


def master_args(system, master=None, **options):
    """The command line of one run: master, system, then the options in their order (no `--order`:
    the system's own stepping order)."""
    args = [str(master or master_path()), str(system)]
    for name, value in options.items():
        if name not in FLAGS:
            raise TypeError(f"master_args: no master flag for {name!r}")
        if value is None:
            continue
        flag = "--" + name.replace("_", "-")
        for v in value if isinstance(value, (list, tuple)) else [value]:
            args += [flag, str(v)]
    return args


def value(text):
    """A CSV cell as a float (the master writes booleans as true / false)."""
    return float(text == "true") if text in ("true", "false") else float(text)


def last_row(path):
    """The last row of a master CSV, column name -> float."""
    with open(path) as f:
        last = list(csv.DictReader(f))[-1]
    return {k: value(v) for k, v in last.items()}


def columns(path):
    """Every column of a master CSV, column name -> list of floats."""
    with open(path) as f:
        rows = list(csv.reader(f))
    return {h: [value(r[i]) for r in rows[1:]] for i, h in enumerate(rows[0])}


def read_summary(path):
    """The master's --summary-json, or None when it is missing or not JSON."""
    try:
        return json.loads(pathlib.Path(path).read_text())
    except (OSError, ValueError):
        return None


TIMEOUT_EXIT = 3  # the master's exit status when its --timeout stopped the run (master/src/main.rs)


class Case:
    """One finished run: its command line, exit status (None when it was killed after `kill_after`),
    stdout / stderr, wall time (s), what `read` made of its CSV (None when the run failed) and its
    summary (None when not asked for or unreadable)."""

    def __init__(self, args, proc, wall):
        self.args, self.returncode, self.stdout, self.stderr = args, proc.returncode, proc.stdout, proc.stderr
        self.wall, self.data, self.summary = wall, None, None

    @property
    def killed(self):
        return self.returncode is None

    @property
    def timed_out(self):
        """The master's --timeout stopped it, or it was killed for not returning."""
        return self.killed or self.returncode == TIMEOUT_EXIT

    @property
    def ok(self):
        return self.returncode == 0


def run_case(system, *, read=last_row, cwd=None, tmp_prefix=None, master=None, kill_after=None, **options):
    """Run the master once with `master_args(system, master, **options)` and wait for it.

    `output_file=True` / `summary_json=True` put the CSV / summary into a temporary directory removed
    afterwards (a path keeps them there). When the run succeeds and writes a CSV, `read(csv_path)` is
    `case.data` (read before the directory goes); `case.summary` is the summary JSON when asked for.
    `kill_after` (s): a master still running then is killed (`case.killed`); the master's own
    `timeout` option stops a run more gently, between two steps, with its rows and summary written."""
    with tempfile.TemporaryDirectory(prefix=tmp_prefix) as tmp:
        for key, name in [("output_file", "run.csv"), ("summary_json", "summary.json")]:
            if options.get(key) is True:
                options[key] = pathlib.Path(tmp) / name
        args = master_args(system, master, **options)
        t0 = time.perf_counter()
        try:
            proc = subprocess.run(args, capture_output=True, text=True, cwd=cwd, timeout=kill_after)
        except subprocess.TimeoutExpired as e:
            text = lambda b: b.decode(errors="replace") if isinstance(b, bytes) else (b or "")
            proc = subprocess.CompletedProcess(args, None, text(e.stdout),
                                               text(e.stderr) + f"\nkilled: still running after {kill_after:g} s")
        case = Case(args, proc, time.perf_counter() - t0)
        if options.get("summary_json") is not None:
            case.summary = read_summary(options["summary_json"])
        if case.ok and options.get("output_file") is not None and read is not None:
            case.data = read(options["output_file"])
    return case


def outcome(landed, crashed, touchdown):
    """The outcome of a landing from ugv.landed, ugv.crashed and ugv.touchdown (or their summary)."""
    return LANDED if landed else CRASHED if crashed else OUTSIDE if touchdown else NO_TOUCHDOWN


def landing_of(summary):
    """The landing report of a summary JSON (empty when there is none)."""
    return (summary or {}).get("domain", {}).get("landing", {})


def wilson(k, n, z=1.96):
    """Wilson score interval of k successes in n trials (95 % for z = 1.96):
    (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n); (0, 1) for n = 0."""
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    den = 1.0 + z * z / n
    mid = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return (max(0.0, mid - half), min(1.0, mid + half))
