#!/usr/bin/python3
"""Draws a mission's track from lauvsimd's ground-truth trace (--trace CSV):
depth, pitch and heading over time, one panel each. Used by make run.

usage: mission_track.py TRUTH.csv OUT.png
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def unwrapped_degrees(angles_rad):
    """Headings in degrees without the 0/360 jump: the first in [-180, 180),
    each next one the turn from the previous (so a vehicle that points north
    and yaws a little either way stays near 0, and a full turn reads 360)."""
    out = []
    for a in angles_rad:
        d = math.degrees(a)
        if out:
            d += 360.0 * round((out[-1] - d) / 360.0)
        else:
            d = (d + 180.0) % 360.0 - 180.0
        out.append(d)
    return out


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    t, depth, pitch, heading = [], [], [], []
    with open(argv[1], newline="") as f:
        for row in csv.DictReader(f):
            t.append(float(row["sim_time_s"]))
            depth.append(float(row["z"]))
            pitch.append(math.degrees(float(row["theta"])))
            heading.append(float(row["psi"]))
    if not t:
        print(f"{argv[1]}: no samples", file=sys.stderr)
        return 1
    heading = unwrapped_degrees(heading)
    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(8, 7))
    ax[0].plot(t, depth)
    ax[0].invert_yaxis()
    ax[0].set_ylabel("depth (m)")
    ax[1].plot(t, pitch)
    ax[1].set_ylabel("pitch (deg)")
    ax[2].plot(t, heading)
    ax[2].set_ylabel("heading (deg, unwrapped)")
    ax[2].set_xlabel("sim time (s)")
    for a in ax:
        a.grid(True, alpha=0.3)
    fig.suptitle("lauvsim: mission track (ground truth)")
    fig.tight_layout()
    fig.savefig(argv[2], dpi=100)
    print(f"track: {argv[2]} ({len(t)} samples, {t[-1]:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
