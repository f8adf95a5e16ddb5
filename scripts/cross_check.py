"""FMI Cross-Check references of the four FMUs: write them, and check them with FMPy.

Usage:
  .venv/bin/python scripts/cross_check.py generate [--out cross-check]
  .venv/bin/python scripts/cross_check.py check [--tree cross-check]

`generate` writes, for each FMU, the folder
  <out>/fmus/2.0/cs/linux64/uav-ugv-landing/<version>/<Model>/
in the layout of the modelica/fmi-cross-check repository, with
- `<Model>_in.csv`: the inputs the FMU's instance received in the default landing (fmus/Landing.ssp:
  TDPA on, 0.5 s one-way delay, touchdown at 43.5 s), sampled every StepSize from 0 to StopTime,
  9 significant digits;
- `<Model>_ref.opt`: StepSize, StartTime, StopTime, RelTol;
- `<Model>_ref.csv`: the FMU run alone by our master's single-FMU mode with that input file
  (`landing-master <Model>.fmu --input-file <Model>_in.csv ...`), a subset of its outputs. As the
  cross-check rules ask, the FMU runs with its default start values, while the landing binds a few
  (aircraft y0 = -10 m and h0 = 16.75 m, ugv x0 = 200 m, a 0.5 s channel delay): the references
  are the FMU's response to realistic inputs, not a replay of the landing;
- `ReadMe.md`, and a copy of the packaged `<Model>.fmu` (not kept in git: scripts/package makes it).

`check` validates a tree with FMPy's vendor-repository validator (fmpy.cross_check.validate_vendor_repo)
and simulates every FMU in FMPy with its `_in.csv` and `_ref.opt` (as FMPy's cross-check does), then
compares with `_ref.csv`: FMPy's band check (fmpy.cross_check.validate_result) must pass and every
value must agree within TOLERANCE (relative to the signal's range, at least 1). FMPy loads the same
binary, so the difference comes only from how the two masters compute the communication points and
interpolate inputs; another platform's C library rounds `sin` or `hypot` differently, so the files
are a tolerance reference, not a bitwise one.
"""
import argparse
import pathlib
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))  # also when loaded by path
import landing_runs  # noqa: E402

ROOT = landing_runs.ROOT
TOOL = "uav-ugv-landing"
PLATFORM = "linux64"
START, STOP, STEP = 0.0, 45.0, 0.05
REL_TOL = 1e-4
# Communication step of the default landing that provides the inputs, s (the SSD's base step).
LANDING_STEP = 0.01
# Largest |ours - FMPy's| / max(1, range of the reference signal) accepted by `check`.
TOLERANCE = 1e-9

# Model -> (instance of the default landing that provides the inputs, outputs in _ref.csv).
MODELS = {
    "Aircraft": ("aircraft", ["x", "y", "h", "h_dot", "V_k", "chi", "V_a", "alpha", "phi", "theta",
                              "psi", "delta_e", "delta_t", "T"]),
    "Ugv": ("ugv", ["x", "y", "V_k", "chi", "delta", "F_x", "f_est", "dx", "dy", "h_rel",
                    "touchdown", "landed", "td_outcome", "t_td"]),
    "Channel": ("link_ag", ["out_x", "out_y", "out_V", "out_f", "out_e_in", "t_sent", "age", "valid",
                            "n_sent", "n_delivered", "n_lost"]),
    "Tdpa": ("tdpa_a", ["V_k_des", "chi_des", "h_des", "h_dot_des", "flare", "phase", "e_in", "E_in",
                        "E_out", "beta", "pc_active", "margin", "n_pc"]),
}


def version():
    for line in (ROOT / "Cargo.toml").read_text().splitlines():
        if line.startswith("version"):
            return line.split("=", 1)[1].strip().strip('"')
    raise RuntimeError("no version in Cargo.toml")


def model_dir(tree, model):
    return pathlib.Path(tree) / "fmus" / "2.0" / "cs" / PLATFORM / TOOL / version() / model


def inputs_of(fmu):
    from fmpy import read_model_description
    md = read_model_description(str(fmu))
    return [v.name for v in md.modelVariables if v.causality == "input"]


def run_master(args):
    p = subprocess.run([str(landing_runs.master_path())] + [str(a) for a in args],
                       capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"landing-master {' '.join(map(str, args))} failed: {p.stderr.strip()}")


def fmt(x):
    """9 significant digits; whole numbers (Booleans, Integers) without a fraction."""
    return str(int(x)) if x == int(x) and abs(x) < 1e15 else f"{x:.9g}"


def generate(out):
    out = pathlib.Path(out)
    fmus = {m: ROOT / "fmus" / f"{m}.fmu" for m in MODELS}
    for m, f in fmus.items():
        if not f.is_file():
            raise SystemExit(f"cross_check.py: {f} not found (run scripts/package)")
    with tempfile.TemporaryDirectory(prefix="cross-check-") as tmp:
        tmp = pathlib.Path(tmp)
        # 1. The inputs every instance receives in the default landing, every StepSize.
        record = [f"{inst}.{name}" for m, (inst, _) in MODELS.items() for name in inputs_of(fmus[m])]
        landing_csv = tmp / "landing.csv"
        args = [landing_runs.SYSTEM, "--start-time", START, "--stop-time", STOP, "--step-size",
                LANDING_STEP, "--decimation", round(STEP / LANDING_STEP), "--output-file", landing_csv]
        for r in record:
            args += ["--record", r]
        run_master(args)
        cols = landing_runs.columns(landing_csv)
        for m, (inst, outputs) in MODELS.items():
            d = model_dir(out, m)
            if d.exists():
                shutil.rmtree(d)
            d.mkdir(parents=True)
            names = inputs_of(fmus[m])
            # 2. <Model>_in.csv
            lines = [",".join(["time"] + names)]
            for i, t in enumerate(cols["time"]):
                lines.append(",".join([fmt(t)] + [fmt(cols[f"{inst}.{n}"][i]) for n in names]))
            (d / f"{m}_in.csv").write_text("\n".join(lines) + "\n")
            # 3. <Model>_ref.opt
            (d / f"{m}_ref.opt").write_text(
                f"StepSize,{STEP}\nStartTime,{START}\nStopTime,{STOP}\nRelTol,{REL_TOL}\n")
            shutil.copyfile(fmus[m], d / f"{m}.fmu")
            # 4. <Model>_ref.csv from the single-FMU mode of our master.
            args = [d / f"{m}.fmu", "--input-file", d / f"{m}_in.csv", "--start-time", START,
                    "--stop-time", STOP, "--step-size", STEP, "--output-file", d / f"{m}_ref.csv"]
            for o in outputs:
                args += ["--record", o]
            run_master(args)
            (d / "ReadMe.md").write_text(readme(m, inst))
            print(f"cross_check.py: wrote {d}")


def readme(model, inst):
    return f"""# {model} ({TOOL} {version()})

FMI 2.0 Co-Simulation FMU of the cooperative UAV/UGV landing (Muskardin et al., "Energy-Based
Cooperative Control for Landing Fixed-Wing UAVs on Mobile Platforms under Communication Delays").

- `{model}_in.csv`: the inputs of the instance `{inst}` in the project's default landing
  (`fmus/Landing.ssp`), every {STEP} s from {START:g} s to {STOP:g} s.
- The FMU runs with its default start values (the landing binds a few others, such as the initial
  positions and the channel delay), so the reference is the FMU's response to realistic inputs, not
  a replay of the landing.
- `{model}_ref.csv`: the FMU alone driven by that file, communication step {STEP} s, computed by the
  project's master (`landing-master {model}.fmu --input-file {model}_in.csv --stop-time {STOP:g}
  --step-size {STEP}`). Real inputs are interpolated linearly, Booleans hold, as FMPy does.
- Regenerate with `scripts/cross_check.py generate`, check with `scripts/cross_check.py check`
  (FMPy's validator and an FMPy run compared within {TOLERANCE:g} of each signal's range).
"""


def simulate_fmpy(d, model):
    from fmpy import simulate_fmu
    from fmpy.util import read_csv, read_ref_opt_file
    opt = read_ref_opt_file(str(d / f"{model}_ref.opt"))
    ref = read_csv(str(d / f"{model}_ref.csv"))
    inp = read_csv(str(d / f"{model}_in.csv"))
    res = simulate_fmu(str(d / f"{model}.fmu"), start_time=opt["StartTime"], stop_time=opt["StopTime"],
                       step_size=opt["StepSize"], output_interval=opt["StepSize"], input=inp,
                       output=list(ref.dtype.names[1:]))
    return opt, ref, res


def compare(ref, res):
    """Largest |res - ref| / max(1, range of ref) over the signals, and its signal; None when the
    time grids differ."""
    import numpy as np
    if len(ref) != len(res) or np.max(np.abs(ref["time"] - res["time"])) > 1e-9:
        return None, "the time grids differ"
    worst, name = 0.0, ""
    for n in ref.dtype.names[1:]:
        y, r = res[n].astype(float), ref[n].astype(float)
        scale = max(1.0, float(np.ptp(r)))
        e = float(np.max(np.abs(y - r))) / scale
        if e > worst:
            worst, name = e, n
    return worst, name


def validate(tree):
    """The problems FMPy's vendor-repository validator finds in a tree (model descriptions, the
    options file, the CSVs' columns and times, file sizes), and a wrong number of FMUs."""
    from fmpy.cross_check.validate_vendor_repo import validate_repo
    fmu_count, _, problems = validate_repo(str(tree))
    if fmu_count != len(MODELS):
        problems.append(f"{tree}: {fmu_count} FMUs validated, expected {len(MODELS)}")
    return problems


def check(tree):
    """A list of problems (empty when the tree validates and FMPy agrees)."""
    from fmpy.cross_check import validate_result
    tree = pathlib.Path(tree)
    problems = validate(tree)
    for m in MODELS:
        d = model_dir(tree, m)
        if not (d / f"{m}.fmu").is_file():
            problems.append(f"{d / (m + '.fmu')} is missing (scripts/cross_check.py generate copies it)")
            continue
        opt, ref, res = simulate_fmpy(d, m)
        band = validate_result(result=res, reference=ref, t_start=opt["StartTime"], t_stop=opt["StopTime"])
        if band is not None:
            problems.append(f"{m}: FMPy's result fails the band check: {band}")
        worst, name = compare(ref, res)
        if worst is None:
            problems.append(f"{m}: {name}")
        elif worst > TOLERANCE:
            problems.append(f"{m}: FMPy differs from the reference by {worst:.3g} of the range in {name}")
        print(f"cross_check.py: {m}: {len(ref)} rows, {len(ref.dtype.names) - 1} outputs, largest "
              f"difference to FMPy {worst:.3g} of the range ({name or '-'})")
    return problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    g = sub.add_parser("generate", help="write the reference tree")
    g.add_argument("--out", default=str(ROOT / "cross-check"))
    c = sub.add_parser("check", help="validate a tree and compare FMPy's runs with it")
    c.add_argument("--tree", default=str(ROOT / "cross-check"))
    a = ap.parse_args(argv)
    if a.cmd == "generate":
        generate(a.out)
        return 0
    problems = check(a.tree)
    for p in problems:
        print(f"cross_check.py: {p}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
