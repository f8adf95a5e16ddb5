"""Offline check of the paper's passivity condition on a recorded landing run.

Usage:
  .venv/bin/python scripts/passivity_check.py RUN.csv [--delay T | --delay-ag T_F --delay-ga T_B]
      [--params-json FILE] [--port 0|1] [--v-land V] [--budget 0|1] [--eps 1e-6] [--json OUT]
  .venv/bin/python scripts/passivity_check.py --run [--system fmus/Landing.ssp] [--stop-time 40]
      [--ssv FILE] [--scenario FILE] [--set INST.VAR=VALUE ...] [--csv OUT.csv] [--eps 1e-6] [--json OUT]

Reference: A. Muskardin et al., "Energy-Based Cooperative Control for Landing Fixed-Wing UAVs on Mobile
Platforms under Communication Delays". Equation numbers below are the paper's.

What is checked
---------------
The landing has two time-delay power networks (TDPNs), one per direction of the cooperation:

  TDPN g->a (the paper's R2L): produced by the ground vehicle (its measured velocity goes to the
      aircraft, the aircraft's effort comes back; `tdpa_g.e_in` accumulates its input energy and sends
      it over `link_ga`, delay T_b), consumed by the aircraft (`tdpa_a`: output port, PO/PC);
  TDPN a->g (the paper's L2R): produced by the aircraft (`tdpa_a.e_in`, over `link_ag`, delay T_f),
      consumed by the ground vehicle (`tdpa_g`).

A TDPN is passive when the energy it holds never becomes negative, eq. 3: E_N(k) = E_M(k) + E_S(k) >= 0.
With the energies of the two ports split into positive parts, eqs. 6 and 7,

  E_in(k)  = dT sum_{j<=k} max( P_in(j), 0)    (energy entering at the producer's input port),
  E_out(k) = dT sum_{j<=k} max( P_out(j), 0)   (energy leaving at the consumer's output port),

the condition the consumer can observe is eqs. 8 and 9: the producer's input energy, delayed by the
channel, must cover the consumer's output energy,

  E_obs^{L2R}(k) = E_in^M(k - T_f(k)) - E_out^S(k) >= 0,    E_obs^{R2L}(k) = E_in^S(k - T_b(k)) - E_out^M(k) >= 0,

and eqs. 10 and 11 are the same statements for the network with its passivity controller, the output
energy reduced by the dissipated E_PC: E_in(k - T) - (E_out(k) - E_PC(k)) >= 0, where
E_out - E_PC is the energy of the commands actually sent. This tool checks eqs. 10/11 on what
actually happened, independently of the Tdpa FMU's own observer:

  margin(k) = E_in(k - T) + E0 - E_out,applied(k) >= -eps          (for every judged step k)

  - E_out,applied(k): the consumer's output energy recomputed from the command it actually sent
    (`tdpa_x.V_k_des`, `tdpa_x.chi_des`) and the effort its vehicle reports as applied for that command
    (aircraft `T_cmd_applied`, `F_lat_cmd_applied`; ground vehicle `f_est_applied`, `f_lat_est_applied`:
    the outputs the SSD connects to `tdpa_x.f_applied` / `f_lat_applied`), eq. 7's positive part, one
    step dT = the communication step. Port `port = 0` (the paper's scalar port):
    P_out = f (V_des - v_land). Port `port = 1` (2-D): P_out = f_vec . (V_des cos chi_des - v_land,
    V_des sin chi_des) with f_vec = f e_t(chi) + f_lat e_n(chi), chi the vehicle's actual course at the
    start of the step. With `effort_mode = 1` the vehicle's trim effort at the start of the step (the
    command's own step) is subtracted from f.
  - E_in(k - T): the producer's input energy (eq. 6) as it reached the consumer: the consumer's held
    received value `tdpa_x.E_in` (the newest packet's value, held through loss). Independently, the
    producer's recorded `e_in` series is carried over the link offline (a packet every `send_period` on
    the send grid, delayed by the link's `delay` -- a constant, or the channel's piecewise-constant
    schedule `delay_step_time*`/`delay_after*` when recorded; delivered at the first communication
    point at or after its arrival, newest by send time, taken by the consumer only in its own epoch)
    and the two must agree to rounding when the channel has no jitter and loses nothing. A margin with
    the shifted series is reported too. The producer's e_in is the FMU's eq. 6 with the partner's
    effort as its packet carries it, the effort the partner's vehicle applied over its previous step
    (`tdpa_x.f_sent`, `fx_sent`, `fy_sent`, from the same applied outputs as above), so the credit
    rests on applied quantities too. When recorded (`--run` records them), both links of that chain
    are checked: the consumer's packet effort must be the effort its vehicle applied (the one E_out
    uses, one row later), and the producer's e_in must be eq. 6, dT sum max(P_in, 0), on the effort it
    received (`f_r`; 2-D `fx_r`, `fy_r`) and its own vehicle's flow (`V_k`; `vx`, `vy`), restarted at
    each of its epochs.
  - E0: the initial storage of the consumed TDPN (`tdpa_x.E0`, the energy-tank reading of passivity
    E_out - E_in <= E0) when the run used `budget = 1`; it is a definition of the run, taken from the
    FMU, constant over an epoch (the FMU fixes it at the epoch's first step with the partner's data,
    before any energy can leave; the comparison with `tdpa_x.margin` credits it from that row on, as
    the FMU does). Both readings are reported: with E0 (the verdict when budget = 1) and without it
    (the paper-literal eqs. 8-11; the verdict when budget = 0, where E0 = 0 anyway).
  - Only the steps whose command was computed with the PC on are judged (`tdpa_x.tdpa_on` of the
    consumer). The accounts restart at every change of the consumer's `tdpa_x.epoch` (the coordinated
    reset: a rising edge of tdpa_on, or the partner's newer epoch), as the FMU's do.

Also reported: the smallest margin over the steps once energy has left the port (E_out,applied > 0;
the overall minimum is often the trivial 0 of the first step), the undelayed network energy of eq. 3,
E_in(k) + E0 - E_out,applied(k) with the producer's own e_in (informational: E_in is monotone, so it
is never below the observed margin), the final energies, and the worst disagreement between the
offline margin and the FMU's own `tdpa_x.margin` output.

Conventions
-----------
- Sign: the effort f is the force the vehicle's controller applies to its vehicle (thrust, drive
  force); power INTO the vehicle at the consumer's port, P_out = f . v > 0, counts as output energy
  (energy leaving the network); P_in = f_partner(t - T) . (v_own - v_land) > 0 is energy entering it.
  The flow is the velocity minus the constant current source v_land (`tdpa_x.v_land`).
- Rows: the CSV of `landing-master --output-file` with `--decimation 1`, run in the system's own
  Gauss-Seidel order (the SSD's stepping-order annotation: the TDPAs, the links, then the vehicles).
  The row at time t_k holds the values after the step that ends at t_k: the command the TDPA computed
  for [t_{k-1}, t_k], the E_in it held for it, and the effort the vehicle applied over that step. So margin(k) is fully known at row k;
  the FMU reports the same quantity one row later (`tdpa_x.margin` at row k+1 pairs the E_in of row k
  with the applied energy up to the command of row k), and the comparison uses that pairing. A packet
  sent at t_n carries the producer's outputs of row n+1 (the links step after the TDPAs).
- Reported times are the row times t_k (end of the step over which the command was applied).

Verdict: PASS when, for both TDPNs, the smallest judged margin (with E0 when budget = 1) is >= -eps,
the offline margin agrees with `tdpa_x.margin` within --agree-tol, and (ideal channel) the shifted
e_in agrees with the held E_in within --agree-tol. Exit status 0 = pass, 1 = fail, 2 = bad input (a
missing column or parameter: the message names it and the `--record` flag to add; or, with --run, a
master failure).

Parameters of the run (port, v_land, effort_mode, budget, link delays and send period) are read from
constant CSV columns when recorded (the master can record parameters: `--record tdpa_a.port`), from
`--params-json` (a JSON object {"inst.var": value}, or the report this tool writes with --json, which
holds them under "parameters"), or from the command line (which wins). Without a recorded or given
`budget`, a recorded `tdpa_x.E0` is credited (it is 0 when the run used budget = 0); a CSV with
neither is refused: pass --budget 0 for a Tdpa FMU that has no E0 output (paper-literal accounting).

`--run` runs `landing-master` on --system (default fmus/Landing.ssp; `LANDING_MASTER` overrides the
binary) in the project's order with the --set/--ssv/--scenario given, stopping on ugv.landed /
ugv.crashed (override with --stop-when), recording exactly the columns and parameters the check
needs, then checks that CSV.
"""
import argparse
import csv
import json
import math
import pathlib
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))  # also when loaded by path
import landing_runs  # noqa: E402
from landing_runs import ROOT, STOP_ON_LANDING, SYSTEM, master_path  # noqa: E402

SEND_PERIOD_DEFAULT = 0.02  # s, the Channel FMU's default

# The two TDPNs: who consumes (the PO/PC on the output port), who produces (input port, sends e_in),
# over which link, and the consumer vehicle's applied-effort outputs (SSD: into tdpa_x.f_applied,
# tdpa_x.f_lat_applied, tdpa_x.f_trim).
TDPNS = [
    {"name": "g->a", "paper": "R2L", "consumer": "tdpa_a", "producer": "tdpa_g", "link": "link_ga",
     "delay_name": "T_b", "vehicle": "aircraft", "f": "T_cmd_applied", "f_lat": "F_lat_cmd_applied",
     "trim": "T_trim", "delay_flag": "--delay-ga"},
    {"name": "a->g", "paper": "L2R", "consumer": "tdpa_g", "producer": "tdpa_a", "link": "link_ag",
     "delay_name": "T_f", "vehicle": "ugv", "f": "f_est_applied", "f_lat": "f_lat_est_applied",
     "trim": "f_trim", "delay_flag": "--delay-ag"},
]
LINK_SCHEDULE = ["delay_step_time", "delay_after", "delay_step_time2", "delay_after2", "delay_step_time3",
                 "delay_after3"]
TDPA_PARAMS = ["port", "v_land", "effort_mode", "budget"]
LINK_PARAMS = ["delay", "send_period", "jitter"] + LINK_SCHEDULE


class BadInput(Exception):
    """The CSV or the parameters do not allow the check (exit status 2)."""


# ----------------------------------------------------------------------------------------------------
# Input


def read_header(path):
    try:
        with open(path, newline="") as f:
            header = next(csv.reader(f))
    except OSError as e:
        raise BadInput(f"cannot read {path}: {e}") from e
    except StopIteration:
        raise BadInput(f"{path} is empty") from None
    if not header or header[0] != "time":
        raise BadInput(f"{path}: the first column must be 'time' (a landing-master --output-file CSV)")
    return header


def _value(text, name, path):
    s = text.strip()
    low = s.lower()
    if low == "true":
        return 1.0
    if low == "false":
        return 0.0
    try:
        return float(s)
    except ValueError:
        raise BadInput(f"{path}: column {name}: not a number: {text!r}") from None


def read_columns(path, header, names):
    """The named columns as lists of floats (booleans as 1/0)."""
    idx = {n: header.index(n) for n in names}
    cols = {n: [] for n in names}
    with open(path, newline="") as f:
        rd = csv.reader(f)
        next(rd)
        for line_no, row in enumerate(rd, start=2):
            if not row:
                continue
            if len(row) != len(header):
                raise BadInput(f"{path}: line {line_no} has {len(row)} fields, the header {len(header)}")
            for n, i in idx.items():
                cols[n].append(_value(row[i], n, path))
    if len(cols["time"]) < 3:
        raise BadInput(f"{path}: {len(cols['time'])} rows: at least 3 needed")
    return cols


def missing_message(missing):
    flags = " ".join(f"--record {m}" for m in missing)
    cols = ", ".join(missing)
    return (f"missing column{'s' if len(missing) > 1 else ''} {cols}: record "
            f"{'them' if len(missing) > 1 else 'it'} with landing-master {flags} (or use --run)")


def load_params_json(path):
    if not path:
        return {}
    try:
        data = json.loads(pathlib.Path(path).read_text())
    except (OSError, ValueError) as e:
        raise BadInput(f"--params-json {path}: {e}") from e
    if isinstance(data, dict) and isinstance(data.get("parameters"), dict):
        data = data["parameters"]
    if not isinstance(data, dict):
        raise BadInput(f"--params-json {path}: expected a JSON object of instance.variable -> value")
    out = {}
    for k, v in data.items():
        if isinstance(v, bool):
            v = float(v)
        if isinstance(v, (int, float)):
            out[k] = float(v)
    return out


class Params:
    """Run parameters: command line > constant CSV column > --params-json > default (where one exists)."""

    def __init__(self, cols, cli, pjson):
        self.cols, self.cli, self.pjson = cols, cli, pjson
        self.source = {}
        self.values = {}
        self.notes = []

    def get(self, name, flag=None, default=None, required=True):
        if name in self.values:
            return self.values[name]
        col_val = None
        if name in self.cols:
            col = self.cols[name]
            if max(col) != min(col):
                raise BadInput(f"column {name} is not constant over the run (a parameter is expected)")
            col_val = col[0]
        if self.cli.get(name) is not None:
            v, src = float(self.cli[name]), f"command line {flag}"
            if col_val is not None and col_val != v:
                self.notes.append(f"{name}: the command line's {v:g} overrides the recorded {col_val:g}")
        elif col_val is not None:
            v, src = col_val, "CSV column"
        elif name in self.pjson:
            v, src = self.pjson[name], "--params-json"
        elif default is not None:
            v, src = default, "default"
            self.notes.append(f"{name} not recorded: assumed {default:g} (record it with --record {name})")
        elif required:
            how = f", pass {flag}" if flag else ""
            raise BadInput(f"parameter {name} unknown: record it with landing-master --record {name}"
                           f"{how} or give it in --params-json")
        else:
            return None
        self.values[name], self.source[name] = v, src
        return v


# ----------------------------------------------------------------------------------------------------
# The check


def time_tol(t):
    return 1e-9 * max(1.0, abs(t))


def delay_of(send_time, sched):
    """The channel's nominal delay of a packet sent at send_time (piecewise constant by send time)."""
    d = sched["delay"]
    for k in ("", "2", "3"):
        ts, da = sched.get("delay_step_time" + k), sched.get("delay_after" + k)
        if ts is not None and da is not None and send_time >= ts - time_tol(ts):
            d = da
    return d


def shifted_e_in(t, e_prod, ep_prod, ep_cons, sched, send_period):
    """The producer's e_in carried over an ideal channel (no jitter, no loss) to the consumer.

    Packet k is sent at s_k = t_0 + k send_period within the link step [t_n, t_{n+1}) that contains it,
    carrying the producer's outputs of row n + 1 (the link steps after the TDPA in the macro step); it
    arrives at s_k + max(delay(s_k), 0) and is visible at the first row m with t_m >= arrival and
    t_m > s_k; the link holds the newest packet by send time; the consumer reads the link's outputs of
    row r - 1 when it computes row r, and takes a packet's e_in only if the packet's epoch equals its
    own, keeping the largest value of the epoch. Returns the held value per row (0 before the first)."""
    n = len(t)
    t0, t_end = t[0], t[-1]
    best_at_row = [-1] * n  # newest packet index that becomes visible at row m
    send_rows = []  # row of the producer's values each packet carries
    k = 0
    row = 0
    while True:
        s = t0 + k * send_period
        if s >= t_end - time_tol(t_end):
            break
        while row + 1 < n and t[row + 1] <= s + time_tol(s):
            row += 1
        send_rows.append(min(row + 1, n - 1))
        arrival = s + max(delay_of(s, sched), 0.0)
        # first row m with t_m >= arrival and t_m > s
        lo = row + 1
        m = lo
        # arrival is close after s; a short scan from the send row is enough
        while m < n and t[m] < arrival - time_tol(arrival):
            m += 1
        if m < n:
            best_at_row[m] = max(best_at_row[m], k)
        k += 1
    held_link = [-1] * n  # packet held by the link's outputs at row m
    cur = -1
    for m in range(n):
        cur = max(cur, best_at_row[m])
        held_link[m] = cur
    out = [0.0] * n
    held = 0.0
    for r in range(1, n):
        if ep_cons[r] != ep_cons[r - 1]:
            held = 0.0
        p = held_link[r - 1]
        if p >= 0:
            src = send_rows[p]
            if ep_prod[src] == ep_cons[r]:
                held = max(held, e_prod[src])
        out[r] = held
    return out


def effort_vector(f, f_lat, chi_act):
    """The 2-D effort in runway axes: f along the course chi_act, f_lat across it, N."""
    s, c = math.sin(chi_act), math.cos(chi_act)
    return f * c - f_lat * s, f * s + f_lat * c


def output_power(port, v_land, f, f_lat, chi_act, v, chi):
    if port == 0:
        return f * (v - v_land)
    fx, fy = effort_vector(f, f_lat, chi_act)
    return fx * (v * math.cos(chi) - v_land) + fy * (v * math.sin(chi))


def epoch_segments(ep):
    """Start row of each row's epoch segment."""
    start = [0] * len(ep)
    for r in range(1, len(ep)):
        start[r] = r if ep[r] != ep[r - 1] else start[r - 1]
    return start


def check_tdpn(spec, c, p, opts):
    """Recompute and judge one TDPN. `c` holds the columns, `p` the resolved parameters."""
    cons, prod, veh = spec["consumer"], spec["producer"], spec["vehicle"]
    t = c["time"]
    n = len(t)
    h = p["h"]
    port, v_land, mode = p[cons]["port"], p[cons]["v_land"], p[cons]["effort_mode"]
    V, X = c[f"{cons}.V_k_des"], c[f"{cons}.chi_des"]
    E_in = c[f"{cons}.E_in"]
    ep = c[f"{cons}.epoch"]
    on = c[f"{cons}.tdpa_on"]
    fmu_margin = c[f"{cons}.margin"]
    f_app = c[f"{veh}.{spec['f']}"]
    f_lat = c[f"{veh}.{spec['f_lat']}"] if port == 1 else [0.0] * n
    chi = c[f"{veh}.chi"] if port == 1 else [0.0] * n
    trim = c[f"{veh}.{spec['trim']}"] if mode == 1 else [0.0] * n
    e0_col = c.get(f"{cons}.E0")
    budget = p[cons]["budget"]
    start = epoch_segments(ep)

    # E0 per epoch: the value once fixed (0 before the first packet of the epoch, when no energy can
    # have left: the command is the neutral one of zero flow).
    e0 = [0.0] * n
    warnings = []
    if e0_col is not None and budget == 1:
        seg_val, bad_seg = {}, set()
        for r in range(n):
            if e0_col[r] != 0.0:
                prev = seg_val.setdefault(start[r], e0_col[r])
                if prev != e0_col[r] and start[r] not in bad_seg:
                    bad_seg.add(start[r])
                    warnings.append(f"{cons}.E0 changes within the epoch starting at t = {t[start[r]]:g} s")
        e0 = [seg_val.get(start[r], 0.0) for r in range(n)]

    # Output energy of the commands sent with the applied effort (eq. 7), restarting at each epoch.
    e_out = [0.0] * n
    acc = 0.0
    for r in range(1, n):
        if start[r] == r:
            acc = 0.0
        # The trim subtracted is the one of the command's own step (row r - 1), as the FMU does, like
        # the course at the start of the step.
        pw = output_power(port, v_land, f_app[r] - trim[r - 1], f_lat[r], chi[r - 1], V[r], X[r])
        if pw > 0.0:
            acc += (h if r < n - 1 else p["h_last"]) * pw
        e_out[r] = acc

    # The credit side, when recorded. (a) The packet of the consumer carries the effort its vehicle
    # applied over the previous step (the one E_out above uses): the row-r effort with the course and
    # trim of row r - 1 is the consumer's packet effort of row r + 1. (b) The producer's e_in is eq. 6 on
    # what it received and its own vehicle's flow: restarted at each of its epochs from the recorded
    # value, the sum of dT max(P_in, 0) must reproduce it.
    d_pkt, t_pkt, n_pkt = None, None, 0
    fs = c.get(f"{cons}.f_sent")
    fxs, fys = c.get(f"{cons}.fx_sent"), c.get(f"{cons}.fy_sent")
    if fs is not None and (port == 0 or (fxs is not None and fys is not None)):
        d_pkt = 0.0
        for r in range(1, n - 1):
            if not (ep[r + 1] == ep[r] == ep[r - 1]):
                continue
            f = f_app[r] - trim[r - 1]
            d = abs(fs[r + 1] - f)
            if port == 1:
                fx, fy = effort_vector(f, f_lat[r], chi[r - 1])
                d = max(d, abs(fxs[r + 1] - fx), abs(fys[r + 1] - fy))
            n_pkt += 1
            if d > d_pkt or t_pkt is None:
                d_pkt, t_pkt = d, t[r + 1]
    d_ein, t_ein = None, None
    pp, pvl = p[prod]["port"], p[prod]["v_land"]
    rcv = [c.get(f"{prod}.{k}") for k in (("f_r", "V_k") if pp == 0 else ("fx_r", "fy_r", "vx", "vy"))]
    if all(x is not None for x in rcv):
        e_rec, ep_p = c[f"{prod}.e_in"], c[f"{prod}.epoch"]
        d_ein, acc = 0.0, e_rec[0]
        for r in range(1, n):
            if ep_p[r] != ep_p[r - 1]:
                acc = e_rec[r]
                continue
            if pp == 0:
                pin = rcv[0][r] * (rcv[1][r] - pvl)
            else:
                pin = rcv[0][r] * (rcv[2][r] - pvl) + rcv[1][r] * rcv[3][r]
            acc += h * max(pin, 0.0)
            d = abs(acc - e_rec[r])
            if d > d_ein or t_ein is None:
                d_ein, t_ein = d, t[r]

    # Delayed input energy by shifting the producer's series over the link.
    sched = {"delay": p[spec["link"]]["delay"]}
    for k in LINK_SCHEDULE:
        if p[spec["link"]].get(k) is not None:
            sched[k] = p[spec["link"]][k]
    e_shift = shifted_e_in(t, c[f"{prod}.e_in"], c[f"{prod}.epoch"], ep, sched, p[spec["link"]]["send_period"])
    ideal = p[spec["link"]]["ideal"]

    judged = [r for r in range(1, n) if on[r] > 0.5]
    res = {
        "tdpn": spec["name"], "paper": spec["paper"], "consumer": cons, "producer": prod, "link": spec["link"],
        "delay_name": spec["delay_name"], "delay": sched["delay"], "port": int(port), "budget": int(budget),
        "judged_steps": len(judged), "epochs": sorted({int(ep[r]) for r in judged}), "warnings": warnings,
        "ideal_channel": ideal,
    }
    if not judged:
        res.update(passed=True, note="the PC is never on: nothing to judge")
        return res

    def worst(values):
        j = min(judged, key=lambda r: values[r])
        return values[j], t[j]

    m_e0 = [E_in[r] + e0[r] - e_out[r] for r in range(n)]
    m_lit = [E_in[r] - e_out[r] for r in range(n)]
    m_shift = [e_shift[r] + e0[r] - e_out[r] for r in range(n)]
    ep_prod = c[f"{prod}.epoch"]
    e_prod = c[f"{prod}.e_in"]
    m_net = [(e_prod[r] if ep_prod[r] == ep[r] else 0.0) + e0[r] - e_out[r] for r in range(n)]
    min_e0, t_e0 = worst(m_e0)
    min_lit, t_lit = worst(m_lit)
    min_shift, t_shift = worst(m_shift)
    min_net, t_net = worst(m_net)
    # The same minimum over the steps once energy has left the port (the start, where every account is 0
    # and the margin is E0 >= 0, says nothing about how closely the PC tracked the budget).
    moved = [r for r in judged if e_out[r] > 0.0]
    if moved:
        j = min(moved, key=lambda r: m_e0[r] if budget == 1 else m_lit[r])
        min_moved, t_moved = (m_e0[j] if budget == 1 else m_lit[j]), t[j]
    else:
        min_moved, t_moved = None, None

    # Offline vs the FMU's margin (reported one row later, same epoch). The FMU credits E0 from the step
    # at which it fixes it (the first one with the partner's data); the comparison credits the E0 the FMU
    # held at that row, so that it compares the energies, not the instant E0 is fixed.
    d_fmu, t_fmu, n_cmp = 0.0, None, 0
    for r in judged:
        if r + 1 < n and ep[r + 1] == ep[r]:
            n_cmp += 1
            e0_fmu = e0_col[r + 1] if (e0_col is not None and budget == 1) else 0.0
            d = abs(E_in[r] + e0_fmu - e_out[r] - fmu_margin[r + 1])
            if t_fmu is None or d > d_fmu:
                d_fmu, t_fmu = d, t[r]
    d_shift, t_dshift = 0.0, None
    for r in judged:
        d = abs(e_shift[r] - E_in[r])
        if t_dshift is None or d > d_shift:
            d_shift, t_dshift = d, t[r]

    verdict_margin = min_e0 if budget == 1 else min_lit
    ok_margin = verdict_margin >= -opts.eps
    ok_fmu = d_fmu <= opts.agree_tol
    ok_shift = (not ideal) or d_shift <= opts.agree_tol
    ok_pkt = d_pkt is None or d_pkt <= opts.agree_tol
    ok_ein = d_ein is None or d_ein <= opts.agree_tol
    last = judged[-1]
    final = {
        "t": t[last], "E_in_received": E_in[last], "E_in_shifted": e_shift[last], "E0": e0[last],
        "E_out_applied": e_out[last], "margin": m_e0[last], "E_in_producer": e_prod[last],
    }
    for k in ("E_out", "E_out_sent", "E_pc"):
        col = c.get(f"{cons}.{k}")
        if col is not None:
            final[f"fmu_{k}"] = col[last]
    pc = c.get(f"{cons}.pc_active")
    if pc is not None:
        res["pc_active_fraction"] = sum(1 for r in judged if pc[r] > 0.5) / len(judged)
    failures = []
    if not ok_margin:
        failures.append(f"margin {verdict_margin:.6g} J < -eps = {-opts.eps:g} J")
    if not ok_fmu:
        failures.append(f"offline margin disagrees with {cons}.margin by {d_fmu:.3g} J > {opts.agree_tol:g} J")
    if not ok_shift:
        failures.append(f"shifted {prod}.e_in disagrees with {cons}.E_in by {d_shift:.3g} J "
                        f"> {opts.agree_tol:g} J")
    if not ok_pkt:
        failures.append(f"{cons}'s packet effort differs from its vehicle's applied effort by {d_pkt:.3g} N "
                        f"> {opts.agree_tol:g} N")
    if not ok_ein:
        failures.append(f"{prod}.e_in differs from eq. 6 on its received effort and flow by {d_ein:.3g} J "
                        f"> {opts.agree_tol:g} J")
    res.update(
        min_margin_e0=min_e0, t_min_margin_e0=t_e0,
        min_margin_no_e0=min_lit, t_min_margin_no_e0=t_lit,
        min_margin_shifted=min_shift, t_min_margin_shifted=t_shift,
        min_network_energy=min_net, t_min_network_energy=t_net,
        verdict_margin=verdict_margin,
        min_margin_after_first_output=min_moved, t_min_margin_after_first_output=t_moved,
        fmu_margin_max_diff=d_fmu, t_fmu_margin_max_diff=t_fmu, fmu_margin_compared=n_cmp,
        shift_max_diff=d_shift, t_shift_max_diff=t_dshift,
        packet_effort_max_diff=d_pkt, t_packet_effort_max_diff=t_pkt, packet_effort_compared=n_pkt,
        producer_e_in_max_diff=d_ein, t_producer_e_in_max_diff=t_ein,
        final=final, failures=failures, passed=not failures,
    )
    return res


# ----------------------------------------------------------------------------------------------------
# Driver


def needed_columns(port, mode, budget):
    cols = ["time"]
    for s in TDPNS:
        cons, prod, veh = s["consumer"], s["producer"], s["vehicle"]
        cols += [f"{cons}.V_k_des", f"{cons}.chi_des", f"{cons}.E_in", f"{cons}.epoch", f"{cons}.tdpa_on",
                 f"{cons}.margin", f"{prod}.e_in", f"{prod}.epoch", f"{veh}.{s['f']}"]
        if port[cons] == 1:
            cols += [f"{veh}.{s['f_lat']}", f"{veh}.chi"]
        if mode[cons] == 1:
            cols.append(f"{veh}.{s['trim']}")
        if budget[cons] == 1:
            cols.append(f"{cons}.E0")
    out = []
    for x in cols:
        if x not in out:
            out.append(x)
    return out


OPTIONAL_COLUMNS = ([f"{s['consumer']}.{k}" for s in TDPNS for k in ("E_out", "E_out_sent", "E_pc", "pc_active")]
                    # The credit side: the effort the consumer's packet carries, and what the producer
                    # received and its vehicle's flow (its input energy, eq. 6, recomputed).
                    + [f"{s['consumer']}.{k}" for s in TDPNS for k in ("f_sent", "fx_sent", "fy_sent")]
                    + [f"{s['producer']}.{k}" for s in TDPNS for k in ("f_r", "fx_r", "fy_r", "vx", "vy", "V_k")])


def param_columns():
    cols = []
    for s in TDPNS:
        cols += [f"{s['consumer']}.{k}" for k in TDPA_PARAMS]
        cols += [f"{s['link']}.{k}" for k in LINK_PARAMS] + [f"{s['link']}.n_lost"]
    return cols


def resolve(cols, header, args):
    pj = load_params_json(args.params_json)
    cli = {}
    for s in TDPNS:
        d = getattr(args, s["delay_flag"][2:].replace("-", "_"))
        cli[f"{s['link']}.delay"] = d if d is not None else args.delay
        cli[f"{s['link']}.send_period"] = args.send_period
        cli[f"{s['consumer']}.port"] = args.port
        cli[f"{s['consumer']}.v_land"] = args.v_land
        cli[f"{s['consumer']}.effort_mode"] = args.effort_mode
        cli[f"{s['consumer']}.budget"] = args.budget
    P = Params(cols, cli, pj)
    p = {}
    for s in TDPNS:
        cons, link = s["consumer"], s["link"]
        q = {
            "port": P.get(f"{cons}.port", "--port"),
            "v_land": P.get(f"{cons}.v_land", "--v-land"),
            "effort_mode": P.get(f"{cons}.effort_mode", "--effort-mode", default=0.0),
        }
        if q["port"] not in (0.0, 1.0):
            raise BadInput(f"{cons}.port = {q['port']:g}: must be 0 (scalar) or 1 (2-D)")
        if q["effort_mode"] not in (0.0, 1.0):
            raise BadInput(f"{cons}.effort_mode = {q['effort_mode']:g}: must be 0 or 1")
        budget = P.get(f"{cons}.budget", "--budget", required=False)
        if budget is None:
            if f"{cons}.E0" in header:
                # E0 is 0 when the run used budget = 0, so crediting the recorded E0 is exact either way
                budget = 1.0
                P.source[f"{cons}.budget"] = f"inferred: {cons}.E0 recorded"
            else:
                raise BadInput(
                    f"missing column {cons}.E0 (and {cons}.budget): record them with landing-master "
                    f"--record {cons}.E0 --record {cons}.budget, or pass --budget 0 if the Tdpa FMU has no "
                    f"E0 output (paper-literal accounting)")
            P.values[f"{cons}.budget"] = budget
        if budget not in (0.0, 1.0):
            raise BadInput(f"{cons}.budget = {budget:g}: must be 0 or 1")
        q["budget"] = budget
        p[cons] = q
        lq = {
            "delay": P.get(f"{link}.delay", s["delay_flag"] + " (or --delay)"),
            "send_period": P.get(f"{link}.send_period", "--send-period", default=SEND_PERIOD_DEFAULT),
        }
        if not (lq["delay"] >= 0 and lq["send_period"] > 0):
            raise BadInput(f"{link}: delay {lq['delay']:g} s must be >= 0 and send_period "
                           f"{lq['send_period']:g} s > 0")
        for k in LINK_SCHEDULE:
            lq[k] = P.get(f"{link}.{k}", required=False)
        jitter = P.get(f"{link}.jitter", required=False)
        lost = cols[f"{link}.n_lost"][-1] if f"{link}.n_lost" in cols else None
        lq["ideal"] = not ((jitter or 0.0) > 0.0 or (lost or 0.0) > 0.0)
        if jitter is None and lost is None:
            lq["ideal_basis"] = f"assumed (record {link}.jitter and {link}.n_lost to verify)"
        else:
            lq["ideal_basis"] = (f"jitter {'not recorded' if jitter is None else f'{jitter:g} s'}, lost packets "
                                 f"{'not recorded' if lost is None else int(lost)}")
        p[link] = lq
    return p, P


def check_csv(path, args):
    header = read_header(path)
    everything = needed_columns({"tdpa_a": 1, "tdpa_g": 1}, {"tdpa_a": 1, "tdpa_g": 1}, {"tdpa_a": 1, "tdpa_g": 1})
    wanted = [x for x in everything + OPTIONAL_COLUMNS + param_columns() if x in header]
    if "time" not in wanted:
        wanted.insert(0, "time")
    basic = [x for x in needed_columns({"tdpa_a": 0, "tdpa_g": 0}, {"tdpa_a": 0, "tdpa_g": 0},
                                       {"tdpa_a": 0, "tdpa_g": 0}) if x not in header]
    if basic:
        raise BadInput(missing_message(basic))
    c = read_columns(path, header, list(dict.fromkeys(wanted)))
    p, P = resolve(c, header, args)
    port = {s["consumer"]: p[s["consumer"]]["port"] for s in TDPNS}
    mode = {s["consumer"]: p[s["consumer"]]["effort_mode"] for s in TDPNS}
    budget = {s["consumer"]: p[s["consumer"]]["budget"] for s in TDPNS}
    missing = [x for x in needed_columns(port, mode, budget) if x not in header]
    if missing:
        raise BadInput(missing_message(missing))
    t = c["time"]
    steps = [b - a for a, b in zip(t, t[1:])]
    h = steps[0]
    bad = [i for i, d in enumerate(steps) if not abs(d - h) <= 1e-6 * h]
    # the last step may be shorter (a stop time that is not a multiple of the step)
    if not h > 0 or (bad and not (bad == [len(steps) - 1] and steps[-1] < h)):
        at = t[bad[0]] if bad else t[0]
        raise BadInput(f"{path}: rows are not one communication step apart (at t = {at:g} s): "
                       f"record with --decimation 1")
    p["h"] = round(h, 12)
    p["h_last"] = round(steps[-1], 12)
    results = [check_tdpn(s, c, p, args) for s in TDPNS]
    return {"csv": str(path), "rows": len(t), "step": p["h"], "eps": args.eps, "agree_tol": args.agree_tol,
            "parameters": dict(P.values), "parameter_sources": P.source, "notes": P.notes,
            "ideal_channel": {s["link"]: p[s["link"]]["ideal_basis"] for s in TDPNS},
            "tdpns": results, "passed": all(r["passed"] for r in results)}


def print_report(rep, out=None):
    w = (out or sys.stdout).write

    def line(label, text):
        w(f"  {label:<27} {text}\n")

    def at(x, tt):
        return f"{x:.6g} J at t = {tt:g} s"

    w(f"passivity check: {rep['csv']} ({rep['rows']} rows, step {rep['step']:g} s, eps {rep['eps']:g} J)\n")
    run = rep.get("run")
    if run:
        land = run.get("landing", {})
        end = run.get("end_time")
        end = f"{end:g}" if isinstance(end, (int, float)) else str(end)
        w(f"  run: ended at t = {end} s ({run.get('stop_reason')}), landed {land.get('landed')}, "
          f"crashed {land.get('crashed')}, retries {land.get('retries')}\n")
    for note in rep["notes"]:
        w(f"  note: {note}\n")
    for r in rep["tdpns"]:
        port = "scalar" if r["port"] == 0 else "2-D"
        w(f"\nTDPN {r['tdpn']} ({r['paper']}): produced by {r['producer']}, consumed by {r['consumer']}; "
          f"E_in over {r['link']}, {r['delay_name']} = {r['delay']:g} s; port {r['port']} ({port}), "
          f"budget {r['budget']}\n")
        for wm in r["warnings"]:
            w(f"  warning: {wm}\n")
        if r["judged_steps"] == 0:
            w(f"  {r['note']}\n  verdict: PASS (vacuous)\n")
            continue
        text = (f"{r['judged_steps']} ({r['consumer']}.tdpa_on, epoch(s) {', '.join(map(str, r['epochs']))})")
        if "pc_active_fraction" in r:
            text += f", PC active {100 * r['pc_active_fraction']:.1f} %"
        line("judged steps", text)
        line("min margin with E0", at(r["min_margin_e0"], r["t_min_margin_e0"])
             + (" <- verdict" if r["budget"] == 1 else ""))
        line("min margin without E0", at(r["min_margin_no_e0"], r["t_min_margin_no_e0"])
             + (" <- verdict" if r["budget"] == 0 else " (paper-literal reading, informational)"))
        if r["min_margin_after_first_output"] is None:
            line("once energy has left", "no output energy in the judged steps")
        else:
            line("once energy has left", at(r["min_margin_after_first_output"],
                                            r["t_min_margin_after_first_output"]) + " (steps with E_out > 0)")
        line("min margin, shifted e_in", at(r["min_margin_shifted"], r["t_min_margin_shifted"]))
        line("min eq. 3 (undelayed e_in)", at(r["min_network_energy"], r["t_min_network_energy"]))
        f = r["final"]
        text = (f"E_in(k-T) {f['E_in_received']:.6g} J, E0 {f['E0']:.6g} J, E_out,applied "
                f"{f['E_out_applied']:.6g} J, margin {f['margin']:.6g} J, producer e_in(k) "
                f"{f['E_in_producer']:.6g} J")
        line(f"final (t = {f['t']:g} s)", text)
        if "fmu_E_out" in f:
            nan = float("nan")
            line("", f"FMU: E_out (unmodified) {f['fmu_E_out']:.6g} J, E_out_sent "
                     f"{f.get('fmu_E_out_sent', nan):.6g} J, E_PC {f.get('fmu_E_pc', nan):.6g} J")
        chan = "ideal channel" if r["ideal_channel"] else "jitter/loss: informational"
        line("held E_in vs shifted e_in", f"worst |diff| {r['shift_max_diff']:.3g} J at t = "
                                          f"{r['t_shift_max_diff']:g} s ({chan})")
        tt = r["t_fmu_margin_max_diff"]
        line(f"offline vs {r['consumer']}.margin", f"worst |diff| {r['fmu_margin_max_diff']:.3g} J"
             f"{'' if tt is None else f' at t = {tt:g} s'} ({r['fmu_margin_compared']} steps)")
        if r.get("packet_effort_max_diff") is None:
            line(f"{r['consumer']}'s packet effort", "not recorded (f_sent, fx_sent, fy_sent): not checked")
        else:
            line(f"{r['consumer']}'s packet effort", f"vs its applied effort: worst |diff| "
                 f"{r['packet_effort_max_diff']:.3g} N at t = {r['t_packet_effort_max_diff']:g} s "
                 f"({r['packet_effort_compared']} steps)")
        if r.get("producer_e_in_max_diff") is None:
            line(f"{r['producer']}.e_in (eq. 6)", "received effort or flow not recorded: not checked")
        else:
            line(f"{r['producer']}.e_in (eq. 6)", f"vs recomputed from its received effort and flow: worst "
                 f"|diff| {r['producer_e_in_max_diff']:.3g} J at t = {r['t_producer_e_in_max_diff']:g} s")
        w(f"  verdict: {'PASS' if r['passed'] else 'FAIL'}")
        if r["failures"]:
            w(": " + "; ".join(r["failures"]))
        w("\n")
    w(f"\n{'PASS' if rep['passed'] else 'FAIL'}\n")


# ----------------------------------------------------------------------------------------------------
# --run


def _md_names(fmu_bytes_or_path):
    with zipfile.ZipFile(fmu_bytes_or_path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    return {v.get("name") for v in root.iter("ScalarVariable")}


def tdpa_variables(system):
    """Variable names of the Tdpa FMU of instance tdpa_a in an SSP archive, folder or .ssd file."""
    import io
    system = pathlib.Path(system)
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    try:
        if system.is_dir() or system.suffix == ".ssd":
            ssd = system / "SystemStructure.ssd" if system.is_dir() else system
            root = ET.parse(ssd).getroot()
            comp = root.find(".//ssd:Component[@name='tdpa_a']", ns)
            return _md_names(ssd.parent / comp.get("source"))
        with zipfile.ZipFile(system) as z:
            root = ET.fromstring(z.read("SystemStructure.ssd"))
            comp = root.find(".//ssd:Component[@name='tdpa_a']", ns)
            return _md_names(io.BytesIO(z.read(comp.get("source"))))
    except (OSError, KeyError, AttributeError, ET.ParseError, zipfile.BadZipFile) as e:
        raise BadInput(f"{system}: cannot read the Tdpa FMU of tdpa_a: {e}") from e


def run_records(tdpa_vars):
    rec = ["time"] + needed_columns({"tdpa_a": 1, "tdpa_g": 1}, {"tdpa_a": 1, "tdpa_g": 1},
                                    {"tdpa_a": 0, "tdpa_g": 0})
    rec += OPTIONAL_COLUMNS
    for s in TDPNS:
        cons, link = s["consumer"], s["link"]
        rec += [f"{cons}.{k}" for k in TDPA_PARAMS if k in tdpa_vars]
        if "E0" in tdpa_vars:
            rec.append(f"{cons}.E0")
        rec += [f"{link}.{k}" for k in LINK_PARAMS] + [f"{link}.n_lost"]
    out = []
    for x in rec:
        if x != "time" and x not in out:
            out.append(x)
    return out


def run_master(args, csv_path):
    tdpa_vars = tdpa_variables(args.system)
    master = master_path()
    if not master.exists():
        raise BadInput(f"{master} is missing: cargo build --release -p landing-master")
    # The master runs in the repository root: every path goes to it absolute.
    csv_path = pathlib.Path(csv_path).resolve()
    summary = pathlib.Path(str(csv_path) + ".summary.json")
    stop_when = args.stop_when if args.stop_when is not None else STOP_ON_LANDING
    case = landing_runs.run_case(
        pathlib.Path(args.system).resolve(), read=None, cwd=ROOT, master=master, output_file=csv_path,
        summary_json=summary, stop_time=args.stop_time, stop_when=[s for s in stop_when if s != "none"],
        ssv=[pathlib.Path(f).resolve() for f in args.ssv],
        scenario=pathlib.Path(args.scenario).resolve() if args.scenario else None, set=args.set,
        record=run_records(tdpa_vars))
    cmd = case.args
    if not case.ok:
        tail = (case.stderr.strip() or case.stdout.strip()).splitlines()[-3:]
        raise BadInput("landing-master failed (exit %d): %s\n  command: %s"
                       % (case.returncode, " / ".join(tail), " ".join(cmd)))
    if "budget" not in tdpa_vars:
        # a Tdpa FMU without the initial storage: the paper-literal accounting
        args.budget = 0.0 if args.budget is None else args.budget
    s = case.summary or {}
    if case.summary is not None:
        try:
            summary.unlink()
        except OSError:
            s = {}
    return cmd, {"end_time": s.get("end_time"), "stop_reason": s.get("stop_reason"),
                 "landing": landing_runs.landing_of(s)}


# ----------------------------------------------------------------------------------------------------


def build_parser():
    ap = argparse.ArgumentParser(
        description="Offline check of the paper's passivity condition (eqs. 3, 6-11) on a landing-master CSV.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="Exit status: 0 pass, 1 fail, 2 bad input (missing column/parameter, master failure).")
    ap.add_argument("csv", nargs="?", help="CSV of landing-master --output-file (not with --run)")
    ap.add_argument("--delay", type=float, help="constant one-way delay of both links, s")
    ap.add_argument("--delay-ag", type=float, help="delay of link_ag (T_f), s")
    ap.add_argument("--delay-ga", type=float, help="delay of link_ga (T_b), s")
    ap.add_argument("--send-period", type=float, help="packet period of both links, s (default: recorded, "
                    f"else the Channel FMU's {SEND_PERIOD_DEFAULT} s)")
    ap.add_argument("--port", type=int, choices=[0, 1], help="port of both TDPAs (default: recorded)")
    ap.add_argument("--v-land", type=float, help="v_land of both TDPAs, m/s (default: recorded)")
    ap.add_argument("--effort-mode", type=int, choices=[0, 1],
                    help="effort_mode of both TDPAs (default: recorded, else 0)")
    ap.add_argument("--budget", type=int, choices=[0, 1],
                    help="budget of both TDPAs: 1 credits tdpa_x.E0 (default: recorded, else 1 if E0 is recorded)")
    ap.add_argument("--params-json", help="JSON object instance.variable -> value (or a report of --json)")
    ap.add_argument("--eps", type=float, default=1e-6, help="passivity tolerance, J (default 1e-6)")
    ap.add_argument("--agree-tol", type=float, default=1e-6,
                    help="tolerance of the offline-vs-FMU and held-vs-shifted agreements, J (default 1e-6)")
    ap.add_argument("--json", help="write the report as JSON")
    g = ap.add_argument_group("--run mode")
    g.add_argument("--run", action="store_true", help="run landing-master first, then check its CSV")
    g.add_argument("--system", default=str(SYSTEM), help="SSP archive or folder (default fmus/Landing.ssp)")
    g.add_argument("--stop-time", type=float, help="stop time, s (default: the SSD's)")
    g.add_argument("--stop-when", action="append",
                   help="master stop condition, repeatable (default ugv.landed, ugv.crashed; 'none' for none)")
    g.add_argument("--ssv", action="append", default=[], help="parameter set, repeatable")
    g.add_argument("--scenario", help="libcosim JSON scenario")
    g.add_argument("--set", action="append", default=[], metavar="INST.VAR=VALUE", help="override, repeatable")
    g.add_argument("--csv", dest="keep_csv", help="keep the run's CSV here")
    return ap


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        if args.run:
            if args.csv:
                raise BadInput("give either a CSV or --run, not both")
            with tempfile.TemporaryDirectory(prefix="passivity-") as tmp:
                path = pathlib.Path(args.keep_csv) if args.keep_csv else pathlib.Path(tmp) / "run.csv"
                cmd, run = run_master(args, path)
                rep = check_csv(path, args)
                rep["command"], rep["run"] = cmd, run
        else:
            if not args.csv:
                raise BadInput("give a CSV of landing-master --output-file, or --run")
            rep = check_csv(args.csv, args)
    except BadInput as e:
        print(f"passivity_check: error: {e}", file=sys.stderr)
        return 2
    print_report(rep)
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(rep, indent=2) + "\n")
    return 0 if rep["passed"] else 1


if __name__ == "__main__":
    sys.exit(main())
