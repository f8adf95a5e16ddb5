"""The default landing in FMPy: `fmpy.ssp.simulate_ssp` on fmus/Landing.ssp.

Usage: .venv/bin/python scripts/fmpy_landing.py [--stop-time 30] [--plot out/fmpy_landing.png]

FMPy parses the SSD's ParameterBindings but does not apply them (only its `parameter_set`
argument), so this script reads the inline (and `source=`) bindings from the SSD itself and passes
them as the parameter set. What FMPy's loop is (fmpy/ssp/simulation.py, 0.3.32): Jacobi, every
connection lagged by one step; every connector starts at 0 (no initial propagation, so the first
step of each FMU sees zero inputs); the row labelled t holds the values after the step that
*starts* at t; time accumulates (t += h); only SSD connectors are recorded. The summary below is
therefore what the connectors show (there is no `ugv.landed` connector).
"""
import argparse
import pathlib
import sys
import time
import xml.etree.ElementTree as ET
import zipfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
SSP = ROOT / "fmus" / "Landing.ssp"
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}


def _parameters(parameter_set, prefix):
    """(name, type, value) of every ssv:Parameter of an ssv:ParameterSet element."""
    out = []
    for p in parameter_set.iterfind("ssv:Parameters/ssv:Parameter", NS):
        (v,) = list(p)
        kind, text = v.tag.split("}")[1], v.get("value")
        if kind == "Real":
            value = float(text)
        elif kind == "Integer":
            value = int(text)
        elif kind == "Boolean":
            value = text.strip().lower() in ("true", "1")
        else:
            raise ValueError(f"parameter {p.get('name')}: ssv:{kind} is not supported")
        out.append((prefix + p.get("name"), kind, value))
    return out


def ssd_bindings(ssp=SSP):
    """The SSD's ParameterBindings as a list of ("instance.variable", type, value), in document order."""
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))

        def bindings(element, prefix):
            out = []
            for b in element.iterfind("ssd:ParameterBindings/ssd:ParameterBinding", NS):
                full = prefix + b.get("prefix", "")
                if b.get("source"):
                    sets = [ET.fromstring(z.read(b.get("source")))]
                else:
                    sets = b.findall("ssd:ParameterValues/ssv:ParameterSet", NS)
                for s in sets:
                    out += _parameters(s, full)
            return out

        system = root.find("ssd:System", NS)
        result = []
        for c in system.iterfind("ssd:Elements/ssd:Component", NS):
            result += bindings(c, c.get("name") + ".")
        return result + bindings(system, "")


def parameter_set(bindings):
    """An fmpy.ssp ParameterSet for `simulate_ssp(parameter_set=...)` (names "instance.variable")."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    return ParameterSet(parameters=[Parameter(name=n, type=t, value=v) for n, t, v in bindings])


def simulate(stop_time=30.0, step_size=0.01, extra=()):
    """Run the landing in FMPy; `extra` are further (name, type, value) bindings, applied last."""
    from fmpy.ssp.simulation import simulate_ssp

    ps = parameter_set(ssd_bindings() + list(extra))
    return simulate_ssp(str(SSP), stop_time=stop_time, step_size=step_size, parameter_set=ps)


def relative_position(res):
    """Platform minus aircraft (x, y, h), m."""
    return (res["ugv.x"] - res["aircraft.x"], res["ugv.y"] - res["aircraft.y"],
            res["ugv.h_platform"] - res["aircraft.h"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stop-time", type=float, default=30.0, help="s (default 30; the full landing: 80)")
    parser.add_argument("--step-size", type=float, default=0.01, help="s (default 0.01)")
    parser.add_argument("--plot", default=str(ROOT / "out" / "fmpy_landing.png"), help="PNG to write")
    opts = parser.parse_args()
    if not SSP.exists():
        sys.exit(f"{SSP} not found: run scripts/package")

    bindings = ssd_bindings()
    print("parameter_set from the SSD's ParameterBindings:", ", ".join(f"{n}={v}" for n, _, v in bindings))
    t0 = time.perf_counter()
    res = simulate(opts.stop_time, opts.step_size)
    wall = time.perf_counter() - t0
    t = res["time"] + opts.step_size  # FMPy labels a row with the start of its step
    dx, dy, dh = relative_position(res)
    norm = np.sqrt(dx**2 + dy**2 + dh**2)
    i_min = int(np.argmin(norm))
    print(f"steps              {len(t)} (t = 0 .. {t[-1]:.2f} s, step {opts.step_size} s, Jacobi)")
    print(f"wall time          {wall:.2f} s ({len(t) / wall:.0f} steps/s)")
    print(f"|rel| start / end  {norm[0]:.2f} m / {norm[-1]:.2f} m")
    print(f"|rel| smallest     {norm[i_min]:.3f} m at t = {t[i_min]:.2f} s")
    print(f"rel at the end     x {dx[-1]:.3f} m, y {dy[-1]:.3f} m, h {dh[-1]:.3f} m")
    print(f"V_k_des at the end UAV {res['tdpa_a.V_k_des'][-1]:.3f} m/s, UGV {res['tdpa_g.V_k_des'][-1]:.3f} m/s")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax1.semilogy(t, norm, color="k")
    ax1.set_ylabel("|relative position| (m)")
    ax1.set_title(f"Landing in FMPy simulate_ssp (Jacobi, h = {opts.step_size} s)")
    for values, label in [(dx, "x"), (dy, "y"), (dh, "h")]:
        ax2.plot(t, values, label=f"{label} (platform - aircraft)")
    ax2.set_ylabel("relative position (m)")
    ax2.set_xlabel("time (s)")
    ax2.legend()
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
    fig.tight_layout()
    pathlib.Path(opts.plot).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(opts.plot, dpi=110)
    print(f"wrote {opts.plot}")


if __name__ == "__main__":
    main()
