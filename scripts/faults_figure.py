#!/usr/bin/python3
"""Draws docs/figures/faults.png: the example autopilot flying its default
mission without faults, with the starboard fin jammed (fin-stuck.yaml) and
with the pressure sensor frozen (depth-stuck.yaml), from lauvsimd's
ground-truth traces (--trace CSV) of the three runs.

usage: faults_figure.py CLEAN_DIR FIN_DIR DEPTH_DIR OUT.png
(each DIR as scripts/run-mission leaves it: truth.csv; scripts/faults-figure
runs the three missions and calls this.)
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def trace(folder):
    cols = {"t": [], "z": [], "theta": [], "fin1": [], "fin3": []}
    with open(f"{folder}/truth.csv", newline="") as f:
        for row in csv.DictReader(f):
            cols["t"].append(float(row["sim_time_s"]))
            cols["z"].append(float(row["z"]))
            cols["theta"].append(math.degrees(float(row["theta"])))
            cols["fin1"].append(math.degrees(float(row["fin1"])))
            cols["fin3"].append(math.degrees(float(row["fin3"])))
    return cols


def main(argv):
    if len(argv) != 5:
        print(__doc__, file=sys.stderr)
        return 2
    clean, fin, depth = (trace(d) for d in argv[1:4])
    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(9, 9))
    ax[0].plot(clean["t"], clean["z"], label="no fault", color="0.4")
    ax[0].plot(fin["t"], fin["z"], label="fin 1 jammed at +6°, 25–45 s")
    ax[0].plot(depth["t"], depth["z"], label="depth sensor stuck, 8–18 s")
    ax[0].axhline(5.0, color="0.7", linestyle=":", label="commanded 5 m")
    ax[0].invert_yaxis()
    ax[0].set_ylabel("depth, truth (m)")
    ax[0].legend(loc="lower right", fontsize=8)
    ax[1].axvspan(25, 45, color="C0", alpha=0.1)
    ax[1].plot(fin["t"], fin["fin1"], label="fin 1 (jammed)", color="C0")
    ax[1].plot(fin["t"], fin["fin3"], label="fin 3 (the autopilot compensates)", color="C3")
    ax[1].plot(clean["t"], clean["fin3"], label="fin 3 without the fault", color="0.6", lw=0.8)
    ax[1].set_ylabel("horizontal fins (deg)")
    ax[1].legend(loc="lower right", fontsize=8)
    ax[2].axvspan(8, 18, color="C1", alpha=0.1)
    ax[2].plot(clean["t"], clean["theta"], label="no fault", color="0.4")
    ax[2].plot(depth["t"], depth["theta"], label="depth sensor stuck", color="C1")
    ax[2].set_ylabel("pitch (deg)")
    ax[2].set_xlabel("sim time (s)")
    ax[2].legend(loc="lower right", fontsize=8)
    for a in ax:
        a.grid(True, alpha=0.3)
    fig.suptitle("lauvsim-autopilot under injected faults (lock-step runs, ground truth)")
    fig.tight_layout()
    fig.savefig(argv[4], dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
