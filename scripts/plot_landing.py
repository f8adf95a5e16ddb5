"""Plot one landing run written by the master (scripts/run): positions, heights, speeds, PC action.

The title gives the run's parameters (one-way delays, TDPA on/off, turbulence and its seed), the
landing phases of tdpa_a.phase are shaded and named, and the touchdown is marked with its verdict
(within the landing limits, or which limit failed, or the kind of impact), all read from the CSV:
scripts/run records these parameters and the ugv's touchdown outputs. Legends sit right of the axes.

    plot_landing.py CSV PNG
"""
import csv
import sys

import matplotlib
import matplotlib.patches

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

PHASES = ["APPROACH", "SYNC", "DESCENT", "FINAL", "RETRY", "LANDED", "HOLD", "TOUCHDOWN"]
PHASE_COLORS = ["#dde6f5", "#e3f1dc", "#fbe9cf", "#f3d9e8", "#f8d4d0", "#d8efee", "#ececec", "#efe6c8"]
TURBULENCE = {0: "none", 1: "light", 2: "moderate", 3: "severe", 4: "from the mean wind"}
# ugv.td_outcome: 0 pending, 1 landed, 2 outside the landing limits, 3 hard impact, 4 side strike,
# 5 ground strike.
OUTCOMES = {3: "hard impact", 4: "side strike", 5: "ground strike"}
# (touchdown error, its limit, unit, whether the limit bounds the magnitude)
LIMITS = [
    ("dx_td", "dx_td_max", "m", True),
    ("dy_td", "dy_td_max", "m", True),
    ("dvz_td", "dvz_td_max", "m/s", False),
    ("dvxy_td", "dvxy_td_max", "m/s", True),
]
REQUIRED = [
    "link_ag.delay", "link_ga.delay", "tdpa_a.tdpa_on", "aircraft.turbulence", "aircraft.turb_seed",
    "ugv.td_outcome", "ugv.t_td",
] + [f"ugv.{e}" for e, _, _, _ in LIMITS] + [f"ugv.{m}" for _, m, _, _ in LIMITS]


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_landing: {path} has no rows")

    def num(s):
        return {"true": 1.0, "false": 0.0}[s] if s in ("true", "false") else float(s)

    col = {k: np.array([num(r[k]) for r in rows]) for k in rows[0]}
    missing = [k for k in REQUIRED if k not in col]
    if missing:
        sys.exit(f"plot_landing: {path} lacks the columns {', '.join(missing)} (record them, as scripts/run does)")
    return col


def title(col):
    ag, ga = col["link_ag.delay"][0], col["link_ga.delay"][0]
    delay = f"{ag:g} s one-way delay" if ag == ga else f"one-way delays {ag:g} s (air to ground), {ga:g} s (ground to air)"
    tdpa = "TDPA on" if col["tdpa_a.tdpa_on"][0] else "TDPA off"
    turb = int(col["aircraft.turbulence"][0])
    seed = int(col["aircraft.turb_seed"][0])
    return f"Landing: {delay}, {tdpa}, turbulence {TURBULENCE.get(turb, turb)} (seed {seed})"


def verdict(col):
    """(touchdown time or None, the verdict text)."""
    last = {k: v[-1] for k, v in col.items()}
    outcome = int(last["ugv.td_outcome"])
    if outcome == 0:
        return None, f"no touchdown by t = {col['time'][-1]:g} s"
    checks = []
    for err, lim, unit, magnitude in LIMITS:
        v, m = last[f"ugv.{err}"], last[f"ugv.{lim}"]
        shown = abs(v) if magnitude else v
        name = f"|{err[:-3]}|" if magnitude else err[:-3]
        checks.append((shown <= m, f"{name} {shown:.3g} {'<=' if shown <= m else '>'} {m:g} {unit}"))
    if outcome == 1:
        text = "within limits: " + ", ".join(c for _, c in checks)
    elif outcome == 2:
        failed = [c for ok, c in checks if not ok]
        text = "outside the landing limits: " + ", ".join(failed or [c for _, c in checks])
    else:
        text = OUTCOMES.get(outcome, f"outcome {outcome}")
    return last["ugv.t_td"], f"touchdown at t = {last['ugv.t_td']:.2f} s, {text}"


def phase_spans(t, phase):
    """[(start, end, phase)] of the runs of equal phase."""
    spans, start = [], 0
    for i in range(1, len(t) + 1):
        if i == len(t) or phase[i] != phase[start]:
            spans.append((t[start], t[min(i, len(t) - 1)], int(phase[start])))
            start = i
    return spans


def main(csv_path, png_path):
    col = read_csv(csv_path)
    t = col["time"]
    dx = col["ugv.x"] - col["aircraft.x"]
    dy = col["ugv.y"] - col["aircraft.y"]
    dh = col["aircraft.h"] - col["ugv.h_platform"]
    fig, ax = plt.subplots(4, 1, figsize=(12, 11), sharex=True)
    ax[0].plot(t, np.sqrt(dx**2 + dy**2 + dh**2), "k", label="|p_rel| (3-D)")
    ax[0].plot(t, dx, label="x_rel = x_g - x_a")
    ax[0].plot(t, dy, label="y_rel = y_g - y_a")
    ax[0].set_ylabel("m")
    ax[0].set_yscale("symlog", linthresh=1.0)
    ax[1].plot(t, dh, label="h_a - h_platform")
    ax[1].plot(t, col["tdpa_a.h_des"] - col["ugv.h_platform"], "--", label="h_des - h_platform")
    ax[1].set_ylabel("m")
    ax[2].plot(t, col["aircraft.V_k"], label="V_k aircraft")
    ax[2].plot(t, col["ugv.V_k"], label="V_k ground vehicle")
    ax[2].plot(t, col["tdpa_a.V_k_des"], ":", label="V_k_des aircraft")
    ax[2].plot(t, col["tdpa_g.V_k_des"], ":", label="V_k_des ground vehicle")
    ax[2].set_ylabel("m/s")
    ax[3].step(t, col["tdpa_a.pc_active"], where="post", label="PC active, aircraft")
    ax[3].step(t, col["tdpa_g.pc_active"] + 1.5, where="post", label="PC active, ground (offset 1.5)")
    ax[3].set_yticks([0, 1, 1.5, 2.5], ["off", "on", "off", "on"])
    ax[3].set_xlabel("time (s)")
    # The landing phases: shaded on every panel, named above the first.
    spans = phase_spans(t, col["tdpa_a.phase"])
    for a in ax:
        for s, e, p in spans:
            a.axvspan(s, e, color=PHASE_COLORS[p % len(PHASE_COLORS)], lw=0, zorder=0)
    # Names on the wide spans; every phase that occurs in the legend below the panels.
    for s, e, p in spans:
        if e - s > 0.08 * (t[-1] - t[0]):
            ax[0].text((s + e) / 2, 1.01, PHASES[p] if p < len(PHASES) else str(p), transform=ax[0].get_xaxis_transform(),
                       ha="center", va="bottom", fontsize=8)
    seen = sorted({p for _, _, p in spans})
    patches = [matplotlib.patches.Patch(color=PHASE_COLORS[p % len(PHASE_COLORS)],
                                        label=f"{p} {PHASES[p] if p < len(PHASES) else '?'}") for p in seen]
    fig.legend(handles=patches, loc="lower center", ncol=len(patches), fontsize=8,
               title="landing phase (tdpa_a.phase)", title_fontsize=8, frameon=False)
    # The touchdown and its verdict.
    t_td, text = verdict(col)
    if t_td is not None:
        for a in ax:
            a.axvline(t_td, color="crimson", lw=1.2, ls="--", zorder=3)
        ax[1].plot([t_td], [np.interp(t_td, t, dh)], "v", color="crimson", ms=9, zorder=4, label="touchdown")
    fig.suptitle(title(col), fontsize=12)
    ax[0].set_title(text, fontsize=9, color="crimson" if "within" not in text else "darkgreen", pad=16)
    for a in ax:
        a.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, borderaxespad=0)
        a.set_xlim(t[0], t[-1] + 0.02 * (t[-1] - t[0]))
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    fig.savefig(png_path, dpi=110)
    print(f"wrote {png_path}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_landing.py CSV PNG")
    main(sys.argv[1], sys.argv[2])
