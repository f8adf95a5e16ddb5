#!/usr/bin/env python3
"""Plot the TECS decoupling test of the Aircraft FMU (aircraft-fmu/tests/flight.rs,
`tecs_decouples_speed_and_height`) from the CSV it writes when AIRCRAFT_DECOUPLING_CSV is set.

Usage:
    AIRCRAFT_DECOUPLING_CSV=/tmp/tecs.csv cargo test -p aircraft-fmu --release --test flight tecs_decouples
    python3 aircraft-fmu/plot_tecs_decoupling.py /tmp/tecs.csv aircraft-fmu/tecs_decoupling.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main() -> None:
    src = sys.argv[1] if len(sys.argv) > 1 else "tecs_decoupling.csv"
    dst = sys.argv[2] if len(sys.argv) > 2 else "tecs_decoupling.png"
    with open(src, newline="") as f:
        rows = list(csv.DictReader(f))
    col = lambda k: [float(r[k]) for r in rows]  # noqa: E731
    t = col("t")

    fig, ax = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    ax[0][0].set_title("Ground-speed step 20 -> 23 m/s")
    ax[0][1].set_title("Height step 15 -> 25 m")
    ax[0][0].plot(t, col("speed_step_V_k"), label="V_k")
    ax[0][0].plot(t, col("V_k_des_speed_step"), "k--", lw=0.8, label="V_k_des")
    ax[0][0].set_ylabel("ground speed [m/s]")
    ax[1][0].plot(t, col("speed_step_h"), color="C1", label="h")
    ax[1][0].axhspan(15 - 1.5, 15 + 1.5, color="0.9", label="+-1.5 m bound")
    ax[1][0].set_ylabel("height [m]")
    ax[2][0].plot(t, col("speed_step_T_cmd"), color="C2", label="T_cmd")
    ax[2][0].set_ylabel("thrust command [N]")

    ax[0][1].plot(t, col("height_step_V_k"), label="V_k")
    ax[0][1].axhspan(20 - 1.0, 20 + 1.0, color="0.9", label="+-1 m/s bound")
    ax[0][1].set_ylabel("ground speed [m/s]")
    ax[1][1].plot(t, col("height_step_h"), color="C1", label="h")
    ax[1][1].plot(t, col("h_des_height_step"), "k--", lw=0.8, label="h_des")
    ax[1][1].set_ylabel("height [m]")
    ax[2][1].plot(t, col("height_step_T_cmd"), color="C2", label="T_cmd")
    ax[2][1].set_ylabel("thrust command [N]")

    for a in ax.flat:
        a.grid(True, lw=0.3)
        a.legend(loc="best", fontsize=8)
    for a in ax[2]:
        a.set_xlabel("time [s]")
    fig.suptitle("Aircraft FMU: TECS decoupling of speed and height (Aerosonde, still air)")
    fig.tight_layout()
    fig.savefig(dst, dpi=120)
    print(f"wrote {dst}")


if __name__ == "__main__":
    main()
