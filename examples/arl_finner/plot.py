#!/usr/bin/env python3
"""Plots and figures of the ARL finned-projectile run.

usage: plot.py RESULTS.csv OUTDIR

Writes OUTDIR/arl_pitch_yaw.png (pitch and yaw angle against range), OUTDIR/arl_swerve.png
(y and z against range) and OUTDIR/arl_yaw_spin.png (total angle of attack, spin), and prints
the initial and the largest total angle of attack, the range, time of flight, Mach numbers and
the epicyclic (fast and slow) frequencies and damping rates fitted to the complex yaw xi(s) = (v - e)_y + i (v - e)_z (v the velocity direction, e the
body axis, inertial axes) by linear prediction in arc length s. Needs python3-matplotlib.
"""
import csv
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:]])
    return {name: data[:, i] for i, name in enumerate(head)}


def complex_yaw(c):
    w, x, y, z = (c[f"body.quat[{i}]"] for i in range(1, 5))
    e = np.stack([1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)])
    v = np.stack([c[f"body.v_I[{i}]"] for i in range(1, 4)])
    v = v / np.linalg.norm(v, axis=0)
    return (v[1] - e[1]) + 1j * (v[2] - e[2])


def epicyclic_modes(s, xi, ds=0.1, order=3):
    """Roots l + i f (per metre) of a linear-prediction fit of xi on a uniform s grid; the
    third root takes the slow gravity drift. Returns the two oscillatory ones, fast first."""
    grid = np.arange(s[0], s[-1], ds)
    u = np.interp(grid, s, xi.real) + 1j * np.interp(grid, s, xi.imag)
    A = np.stack([u[order - 1 - k:len(u) - 1 - k] for k in range(order)], axis=1)
    a, *_ = np.linalg.lstsq(A, -u[order:], rcond=None)
    roots = np.log(np.roots(np.concatenate([[1.0], a])).astype(complex)) / ds
    roots = sorted(roots, key=lambda r: -abs(r.imag))[:2]
    return sorted(roots, key=lambda r: -r.imag)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    c = load(sys.argv[1])
    out = sys.argv[2].rstrip("/")
    x = c["body.r_I[1]"]
    deg = 180 / np.pi
    pitch, yaw = c["body.euler[2]"] * deg, c["body.euler[1]"] * deg
    V = np.linalg.norm(np.stack([c[f"body.v_I[{i}]"] for i in range(1, 4)]), axis=0)
    s = np.concatenate([[0.0], np.cumsum(0.5 * (V[1:] + V[:-1]) * np.diff(c["time"]))])

    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(x, pitch, label="pitch angle θ")
    ax.plot(x, yaw, label="yaw angle ψ")
    ax.set_xlabel("range x [m]")
    ax.set_ylabel("angle [deg]")
    ax.set_title("ARL finned projectile, Mach 3: pitch and yaw")
    ax.grid(True)
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{out}/arl_pitch_yaw.png", dpi=120)

    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(x, c["body.r_I[2]"], label="y (right)")
    ax.plot(x, c["body.r_I[3]"], label="z (down)")
    ax.set_xlabel("range x [m]")
    ax.set_ylabel("lateral position [m]")
    ax.set_title("ARL finned projectile: swerve and drop")
    ax.grid(True)
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{out}/arl_swerve.png", dpi=120)

    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax[0].plot(x, c["body.alpha_total"] * deg)
    ax[0].set_ylabel("total angle of attack [deg]")
    ax[0].grid(True)
    ax[1].plot(x, c["body.omega_B[1]"])
    ax[1].set_ylabel("spin p [rad/s]")
    ax[1].set_xlabel("range x [m]")
    ax[1].grid(True)
    fig.tight_layout()
    fig.savefig(f"{out}/arl_yaw_spin.png", dpi=120)

    modes = epicyclic_modes(s, complex_yaw(c))
    print(f"initial total angle of attack {c['body.alpha_total'][0] * deg:.4f} deg "
          f"(body axis against the velocity at t = 0)")
    print(f"range {x[-1] - x[0]:.2f} m (x {x[0]:.3f} -> {x[-1]:.3f} m) in {c['time'][-1]:.4f} s; Mach {c['flow.mach'][0]:.3f} -> "
          f"{c['flow.mach'][-1]:.3f}; spin {c['body.omega_B[1]'][0]:.0f} -> "
          f"{c['body.omega_B[1]'][-1]:.0f} rad/s; max total yaw "
          f"{np.max(c['body.alpha_total']) * deg:.3f} deg")
    for name, r in zip(("fast", "slow"), modes):
        print(f"{name} mode: {r.imag:+.4f} rad/m = {r.imag * np.mean(V):+.1f} rad/s "
              f"({r.imag * np.mean(V) / (2 * np.pi):+.2f} Hz) at the mean speed, "
              f"damping {r.real:+.5f} 1/m = {r.real * np.mean(V):+.2f} 1/s")
    print(f"wrote {out}/arl_pitch_yaw.png, {out}/arl_swerve.png, {out}/arl_yaw_spin.png")


if __name__ == "__main__":
    main()
