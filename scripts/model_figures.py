#!/usr/bin/python3
"""Validation figures of docs/model.md, made by running the lauvsim tool.

    scripts/model_figures.py [--lauvsim build/release/tools/lauvsim/lauvsim] [--out docs/figures]

Every number plotted comes from `lauvsim simulate|trim|stability --json/--csv`;
nothing is computed here except differences between runs.
"""
import argparse
import csv
import io
import json
import math
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

VEHICLE = "config/vehicles/lauv.yaml"
THRUST = 8.5


def unwrap_deg(angles):
    """Radians in (−π, π] to continuous degrees."""
    out, prev, offset = [], None, 0.0
    for a in angles:
        if prev is not None and abs(a - prev) > math.pi:
            offset -= math.copysign(2 * math.pi, a - prev)
        out.append(math.degrees(a + offset))
        prev = a
    return out


def run(tool, *args):
    out = subprocess.run([tool, *args], check=True, capture_output=True, text=True)
    return out.stdout


def trim(tool, ds_list, zg=None):
    args = ["trim", "--vehicle", VEHICLE, "--thrust", str(THRUST), "--ds", ds_list, "--json"]
    if zg is not None:
        args += ["--zg", str(zg)]
    return json.loads(run(tool, *args))


def simulate(tool, duration, dt, integrator, fins, initial, every=1):
    with tempfile.NamedTemporaryFile("r", suffix=".csv", delete=False) as f:
        path = f.name
    try:
        run(tool, "simulate", "--vehicle", VEHICLE, "--duration", str(duration), "--dt", str(dt),
            "--integrator", integrator, "--thrust", str(THRUST), "--fins", fins,
            "--initial", initial, "--csv", path, "--csv-every", str(every))
        with open(path) as f:
            rows = list(csv.DictReader(f))
    finally:
        os.unlink(path)
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def cruise_initial(tool):
    """The δs = 0 equilibrium as an initial state (deep, thruster at its rpm)."""
    p = trim(tool, "0")["points"][0]
    rpm = 2500 * math.sqrt(THRUST / 14.4)
    return (f"z=100,u={p['u']},w={p['w']},theta_deg={p['theta_deg']},rpm={rpm}",
            p)


def step_responses(tool, out):
    initial, _ = cruise_initial(tool)
    fig, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    for ds in (0.05, 0.1, 0.2):
        r = simulate(tool, 60, 0.01, "ode", f"0,{ds},0,{ds}", initial, every=5)
        axes[0][0].plot(r["t"], [math.degrees(x) for x in r["theta"]], label=f"δs = {ds} rad")
        axes[1][0].plot(r["t"], r["z"], label=f"δs = {ds} rad")
    for dr in (0.05, 0.1, 0.2):
        r = simulate(tool, 60, 0.01, "ode", f"{dr},0,{dr},0", initial, every=5)
        axes[0][1].plot(r["t"], unwrap_deg(r["psi"]), label=f"δr = {dr} rad")
        axes[1][1].plot(r["t"], [math.degrees(x) for x in r["phi"]], label=f"δr = {dr} rad")
    axes[0][0].set_ylabel("pitch θ (deg)")
    axes[1][0].set_ylabel("depth z (m)")
    axes[0][1].set_ylabel("yaw ψ (deg, unwrapped)")
    axes[1][1].set_ylabel("roll φ (deg)")
    for a in axes[1]:
        a.set_xlabel("t (s)")
    for a in axes.flat:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle("Step responses from the δs = 0 equilibrium at X_prop = 8.5 N (ODE, dt = 0.01 s)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "step_responses.png"), dpi=110)
    plt.close(fig)


def ode_vs_rk4(tool, out):
    initial = "z=100,u=1.4,v=0.1,w=-0.05,p=0.2,q=-0.1,r=0.3,rpm=1900"
    fins = "-0.05,0.1,-0.05,0.1"
    T = 20
    ref = simulate(tool, T, 0.001, "rk4", fins, initial, every=10)  # samples every 0.01 s
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    ends = {}
    for dt, every in ((0.01, 1), (0.005, 2), (0.0025, 4)):
        r = simulate(tool, T, dt, "ode", fins, initial, every=every)
        n = min(len(r["t"]), len(ref["t"]))
        err_z = [abs(r["z"][i] - ref["z"][i]) for i in range(n)]
        err_th = [abs(math.degrees(r["theta"][i] - ref["theta"][i])) for i in range(n)]
        axes[0].semilogy(r["t"][:n], [max(e, 1e-12) for e in err_z], label=f"ODE dt = {dt} s")
        axes[1].semilogy(r["t"][:n], [max(e, 1e-12) for e in err_th], label=f"ODE dt = {dt} s")
        ends[dt] = err_z[n - 1]
    axes[0].set_ylabel("|z_ODE − z_RK4| (m)")
    axes[1].set_ylabel("|θ_ODE − θ_RK4| (deg)")
    for a in axes:
        a.set_xlabel("t (s)")
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle("ODE dWorldStep against the RK4 reference (dt = 0.001 s): error halves with dt")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "ode_vs_rk4.png"), dpi=110)
    plt.close(fig)
    return ends


def trim_sweep(tool, out):
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    sweeps = {}
    for zg in (0.01, 0.03):
        t = trim(tool, "-0.3:0.3:0.01", zg)
        pts = [p for p in t["points"] if p.get("equilibrium")]
        sweeps[zg] = t
        ds = [p["ds"] for p in pts]
        axes[0].plot(ds, [p["theta_deg"] for p in pts], label=f"z_G = {zg} m")
        axes[1].plot(ds, [p["zdot"] for p in pts], label=f"z_G = {zg} m")
        axes[2].plot(ds, [max(q[0] for q in p["poles3"]) for p in pts], label=f"z_G = {zg} m")
    axes[0].set_ylabel("θ at equilibrium (deg)")
    axes[1].set_ylabel("ż at equilibrium (m/s, + diving)")
    axes[2].set_ylabel("max Re(pole), (w, q, θ) (1/s)")
    axes[2].axhline(0, color="k", lw=0.8)
    for a in axes:
        a.set_xlabel("δs (rad)")
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle(f"Vertical-plane equilibria at X_prop = {THRUST} N")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "trim_sweep.png"), dpi=110)
    plt.close(fig)
    return sweeps


def routh_study(tool, out):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.5), sharey=True)
    summary = {}
    for ax, damping in zip(axes, (True, False)):
        args = ["stability", "--vehicle", VEHICLE, "--thrust", str(THRUST), "--ds", "0",
                "--search", "-5:5", "--json"]
        res = json.loads(run(tool, *args))
        r = [x for x in res["results"] if x["linear_damping"] == damping][0]
        stable = r["pi"]["stable_gains"] if r["pi"]["stable_count"] else []
        summary[damping] = (r["p"]["stable_count"], r["pi"]["stable_count"], r["pi"]["tested"])
        if stable:
            ax.scatter([g[0] for g in stable], [g[1] for g in stable], s=9, color="tab:green",
                       label="stable (Routh–Hurwitz)")
        ax.set_xlim(-5.2, 5.2)
        ax.set_ylim(-5.2, 5.2)
        ax.set_xlabel("k_p")
        ax.set_title(("with" if damping else "without") + " linear damping: "
                     f"{summary[damping][1]} of {summary[damping][2]} PI gains stable",
                     fontsize=9)
        ax.grid(True, alpha=0.3)
        if stable:
            ax.legend(fontsize=8)
    axes[0].set_ylabel("k_i")
    fig.suptitle("Closed pitch loop (paper eq. 7), δs0 = 0, k_d = 0, 41 × 41 grid")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "routh_hurwitz.png"), dpi=110)
    plt.close(fig)
    return summary


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lauvsim", default="build/release/tools/lauvsim/lauvsim")
    ap.add_argument("--out", default="docs/figures")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    step_responses(a.lauvsim, a.out)
    ends = ode_vs_rk4(a.lauvsim, a.out)
    trim_sweep(a.lauvsim, a.out)
    summary = routh_study(a.lauvsim, a.out)
    print("ODE−RK4 depth error at t = 20 s:",
          ", ".join(f"dt {dt}: {e:.3e} m" for dt, e in sorted(ends.items(), reverse=True)))
    for damping, (p, pi, n) in summary.items():
        print(f"{'with' if damping else 'without'} linear damping: {p} of 41 P gains, "
              f"{pi} of {n} PI gains stable")
    print(f"figures written to {a.out}/")


if __name__ == "__main__":
    sys.exit(main())
