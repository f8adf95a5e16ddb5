"""Plot one landing run written by the master (scripts/run): positions, heights, speeds, PC action."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main(csv_path, png_path):
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    col = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    t = col["time"]
    dx = col["ugv.x"] - col["aircraft.x"]
    dy = col["ugv.y"] - col["aircraft.y"]
    dh = col["aircraft.h"] - col["ugv.h_platform"]
    fig, ax = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    ax[0].plot(t, np.sqrt(dx**2 + dy**2 + dh**2), "k", label="|p_rel| (3-D)")
    ax[0].plot(t, dx, label="x_rel = x_g - x_a")
    ax[0].plot(t, dy, label="y_rel = y_g - y_a")
    ax[0].set_ylabel("m")
    ax[0].set_yscale("symlog", linthresh=1.0)
    ax[0].legend(loc="upper right")
    ax[0].set_title("Default landing: 0.5 s one-way delay, TDPA on")
    ax[1].plot(t, dh, label="h_a - h_platform")
    ax[1].plot(t, col["tdpa_a.h_des"] - col["ugv.h_platform"], "--", label="h_des - h_platform")
    ax[1].set_ylabel("m")
    ax[1].legend(loc="upper right")
    ax[2].plot(t, col["aircraft.V_k"], label="V_k aircraft")
    ax[2].plot(t, col["ugv.V_k"], label="V_k ground vehicle")
    ax[2].plot(t, col["tdpa_a.V_k_des"], ":", label="V_k_des aircraft")
    ax[2].plot(t, col["tdpa_g.V_k_des"], ":", label="V_k_des ground vehicle")
    ax[2].set_ylabel("m/s")
    ax[2].legend(loc="upper right")
    ax[3].plot(t, col["tdpa_a.phase"], label="landing phase (aircraft side: 0 APPROACH, 1 SYNC, 2 DESCENT, 3 FINAL, 4 RETRY, 5 LANDED, 6 HOLD, 7 TOUCHDOWN)")
    ax[3].plot(t, col["tdpa_a.pc_active"] * 0.5 + 9, ".", ms=1, label="PC active, aircraft (offset 9)")
    ax[3].plot(t, col["tdpa_g.pc_active"] * 0.5 + 10, ".", ms=1, label="PC active, ground (offset 10)")
    ax[3].set_xlabel("time (s)")
    ax[3].legend(loc="upper left")
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)
    print(f"wrote {png_path}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
