#!/usr/bin/python3
"""PNG histograms of an rt_tests/run report folder: wake-up latency (timer vs
cyclictest, and the daemon loop), execution time of the loop, DDS latency."""
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_hist(path):
    """Bins and counts of the first column of a cyclictest -h file."""
    xs, ys = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            parts = line.split()
            if len(parts) >= 2 and int(parts[1]) > 0:
                xs.append(int(parts[0]))
                ys.append(int(parts[1]))
    return xs, ys


def plot_hists(files, title, out):
    edges = [10 ** (i / 20) for i in range(0, 5 * 20 + 1)]  # 1 µs .. 100 ms
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for label, path in files:
        if os.path.exists(path):
            xs, ys = read_hist(path)
            if xs:
                ax.hist([max(x, 1) for x in xs], weights=ys, bins=edges, histtype="step",
                        label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("µs (log scale)")
    ax.set_ylabel("samples per bin (20 bins per decade)")
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def main():
    report = sys.argv[1] if len(sys.argv) > 1 else "build/rt-report"
    plot_hists([("PeriodicTimer", f"{report}/timer-ours.hist"),
                ("cyclictest", f"{report}/timer-cyclictest.hist")],
               "Timer wake-up latency", f"{report}/timer-wakeup.png")
    loops = sorted(glob.glob(f"{report}/loop-*-wakeup.hist"))
    plot_hists([(os.path.basename(p)[5:-12], p) for p in loops],
               "Daemon loop wake-up latency (vehicles-load)", f"{report}/loop-wakeup.png")
    execs = sorted(glob.glob(f"{report}/loop-*-exec.hist"))
    plot_hists([(os.path.basename(p)[5:-10], p) for p in execs],
               "Daemon loop execution time per tick (vehicles-load)", f"{report}/loop-exec.png")
    lat_file = f"{report}/dds-latencies.txt"
    if os.path.exists(lat_file):
        by_topic = {}
        with open(lat_file) as f:
            for line in f:
                name, value = line.split()
                by_topic.setdefault(name, []).append(float(value))
        fig, ax = plt.subplots(figsize=(8, 4.5))
        for name, values in sorted(by_topic.items()):
            edges = [10 ** (i / 20) for i in range(0, 5 * 20 + 1)]
            ax.hist([max(v, 1) for v in values], bins=edges, histtype="step", label=name,
                    log=True)
        ax.set_xscale("log")
        ax.set_xlabel("latency, µs (reception − header.wall_time_ns), log scale")
        ax.set_ylabel("samples")
        ax.set_title("lauvsimd DDS end-to-end latency, lauv_1")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(f"{report}/dds-latency.png", dpi=100)
        plt.close(fig)


if __name__ == "__main__":
    main()
