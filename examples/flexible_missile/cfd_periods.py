#!/usr/bin/python3
"""Pitch and yaw oscillation periods of flexible-missile runs (README.md, "model = cfd") from a
short record: a least-squares fit of a damped sinusoid on a linear trend,

    y(t) = c0 + c1 t + A exp(-sigma t) cos(omega t + phi),    T = 2 pi / omega,

to flow.alpha and flow.beta over [t0, t1] (t1 default: the end of the shortest record, so every
run is measured over the same window). Start: a scan of omega (T from 0.1 to 0.8 s) with the
linear part solved exactly and sigma = 0, then scipy's curve_fit of all six parameters; the
standard error of T is from its covariance. Needs numpy and scipy (Debian's /usr/bin/python3).

Usage: cfd_periods.py NAME=run.csv [NAME=run.csv ...] [--t0 T] [--t1 T] [--reference NAME]
                      [--plot FILE.png]
Prints one row per run and signal: period, its standard error, amplitude, damping, the RMS fit
residual, the trend c0 + c1 t at the window's end (the mean angle the oscillation decays to), and
the difference from the reference run's period (default: the first run).
"""
import argparse
import csv
import math
import sys

import numpy as np
from scipy.optimize import curve_fit


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:] if r], dtype=float)
    return {n: data[:, i] for i, n in enumerate(head)}


def model(t, c0, c1, a, sigma, omega, phi):
    return c0 + c1 * t + a * np.exp(-sigma * t) * np.cos(omega * t + phi)


def fit(t, y):
    """Returns (T, sd_T, amplitude, sigma, rms residual, trend at t[-1])."""
    best = None
    for period in np.linspace(0.1, 0.8, 701):
        w = 2 * math.pi / period
        basis = np.column_stack([np.ones_like(t), t, np.cos(w * t), np.sin(w * t)])
        coef, *_ = np.linalg.lstsq(basis, y, rcond=None)
        r = float(np.sum((basis @ coef - y) ** 2))
        if best is None or r < best[0]:
            best = (r, w, coef)
    _, w, (c0, c1, ac, as_) = best
    p0 = [c0, c1, math.hypot(ac, as_), 0.0, w, math.atan2(-as_, ac)]
    p, cov = curve_fit(model, t, y, p0=p0, maxfev=20000)
    if p[2] < 0:  # the same curve with a positive amplitude
        p[2], p[5] = -p[2], p[5] + math.pi
    period = 2 * math.pi / p[4]
    sd = period / p[4] * math.sqrt(max(cov[4, 4], 0.0))
    rms = float(np.sqrt(np.mean((model(t, *p) - y) ** 2)))
    return period, sd, p[2], p[3], rms, p[0] + p[1] * t[-1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="NAME=file.csv")
    ap.add_argument("--t0", type=float, default=0.0)
    ap.add_argument("--t1", type=float, default=None)
    ap.add_argument("--reference", default=None)
    ap.add_argument("--plot", default=None, help="draw alpha and beta of every run into this PNG")
    a = ap.parse_args()
    runs = {}
    for spec in a.runs:
        name, _, path = spec.partition("=")
        if not path:
            sys.exit(f"cfd_periods.py: '{spec}' is not NAME=file.csv")
        runs[name] = read(path)
    t1 = a.t1 if a.t1 is not None else min(c["time"][-1] for c in runs.values())
    ref = a.reference or next(iter(runs))
    periods = {}
    rows = []
    for name, c in runs.items():
        keep = (c["time"] >= a.t0 - 1e-12) & (c["time"] <= t1 + 1e-12)
        t = c["time"][keep]
        for sig in ("alpha", "beta"):
            period, sd, amp, sigma, rms, end = fit(t, c["flow." + sig][keep])
            periods[(name, sig)] = period
            rows.append((name, sig, period, sd, amp, sigma, rms, len(t), end))
    print(f"window {a.t0:g} .. {t1:g} s; reference {ref}")
    print("run,signal,period_s,sd_s,amplitude_deg,damping_1/s,rms_deg,points,trend_end_deg,"
          "diff_vs_ref_%")
    for name, sig, period, sd, amp, sigma, rms, n, end in rows:
        diff = 100 * (period / periods[(ref, sig)] - 1)
        print(f"{name},{sig},{period:.5f},{sd:.5f},{math.degrees(amp):.4f},{sigma:.3f},"
              f"{math.degrees(rms):.5f},{n},{math.degrees(end):.5f},{diff:+.2f}")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axs = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        for ax, sig in zip(axs, ("alpha", "beta")):
            for name, c in runs.items():
                keep = c["time"] <= t1 + 1e-12
                ax.plot(c["time"][keep], np.degrees(c["flow." + sig][keep]), lw=0.9,
                        label=f"{name} (T = {periods[(name, sig)]:.4f} s)")
            ax.set_ylabel(f"{sig} [deg]")
            ax.grid(True)
            ax.legend(fontsize=8)
        axs[-1].set_xlabel("time [s]")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)


if __name__ == "__main__":
    main()
