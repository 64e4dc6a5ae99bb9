#!/usr/bin/env python3
"""Benchmark report from a run_benchmark.sh work folder: report.csv and text on stdout.

Cost: microseconds per cell per iteration (flexflight-cfd: its own "us/cell/iteration" over the
run's iterations; rhoCentralFoam: ExecutionTime from the 2nd to the last time step over the
steps and the cells of checkMesh; ClockTime, wall seconds), median over the repeats, with min and max.

Forces converged to 0.1 %: with C = (CX, CN, Cm) = force along x, force along z, moment about y
at (5, 0, 0) (flexflight-cfd CFx, CFz, CMy; rhoCentralFoam forceCoeffs Cd, Cl, Cm with dragDir x,
liftDir z, pitchAxis y), the first sample i after which every later sample j satisfies
|C_j - C_last| <= 1e-3 |C_last| for all three; it counts only if the run went on for at least
25 % more wall time after i (else the run is "not converged"). Wall time is from the start of
the iterations (flexflight-cfd: history column seconds; rhoCentralFoam: ClockTime)."""
import csv
import glob
import os
import re
import statistics
import sys

TOL = 1e-3


def settle(times, values):
    last = values[-1]
    idx = None
    for i in range(len(values) - 1, -1, -1):
        if any(abs(v - l) > TOL * abs(l) for v, l in zip(values[i], last)):
            break
        idx = i
    if idx is None or times[-1] - times[0] < 1.25 * (times[idx] - times[0]):
        return None
    return idx


def ours_cost(path):
    m = re.search(r"([0-9.e+-]+) us/cell/iteration", open(path).read())
    return float(m.group(1)) if m else None


def ours_history(path):
    rows = list(csv.DictReader(open(path)))
    times = [float(r["seconds"]) for r in rows]
    vals = [(float(r["CFx"]), float(r["CFz"]), float(r["CMy"])) for r in rows]
    return times, vals, [int(r["iteration"]) for r in rows]


def foam_steps(log):
    text = open(log).read()
    # ExecutionTime is the process's CPU time; ClockTime (whole seconds) the wall time, used here
    # as for flexflight-cfd.
    steps = re.findall(r"\nTime = ([0-9.e+-]+)\s.*?ClockTime = ([0-9.e+-]+) s", text, re.S)
    return [float(s[0]) for s in steps], [float(s[1]) for s in steps]


def foam_cells(case):
    m = re.search(r"cells: *(\d+)", open(os.path.join(case, "checkMesh.log")).read())
    return int(m.group(1)) if m else 0


def foam_cost(log, cells):
    sim, wall = foam_steps(log)
    if len(wall) < 3 or cells == 0:
        return None
    return 1e6 * (wall[-1] - wall[0]) / (len(wall) - 1) / cells


def foam_history(case, log):
    files = glob.glob(os.path.join(case, "postProcessing", "forceCoeffs", "0", "*.dat"))
    if not files:
        return [], [], []
    header, data = None, []
    for line in open(files[0]):
        if line.startswith("#"):
            words = line[1:].split()
            if words and words[0] == "Time":
                header = words
            continue
        nums = line.split()
        if header and len(nums) == len(header):
            data.append(dict(zip(header, map(float, nums))))
    sim, wall = foam_steps(log)
    step_wall = dict(zip(sim, wall))
    times, vals, steps = [], [], []
    for k, d in enumerate(data):
        t = d["Time"]
        w = step_wall.get(t)
        if w is None:
            continue
        times.append(w)
        vals.append((d["Cd"], d["Cl"], d.get("CmPitch", d.get("Cm"))))
        steps.append(k + 1)
    return times, vals, steps


def pair_speedups(work, code):
    """Speed-up of each repeat r (the 1- and 2-thread runs of r ran one after the other, so a
    slow spell of the machine tends to hit both): t1_r / t2_r."""
    pattern = "time_t{}_{}.log" if code == "flexflight-cfd" else "foam_time_t{}_{}.log"
    ratios = []
    for r in range(1, 100):
        f1, f2 = (os.path.join(work, pattern.format(t, r)) for t in (1, 2))
        if not (os.path.exists(f1) and os.path.exists(f2)):
            break
        if code == "flexflight-cfd":
            c1, c2 = ours_cost(f1), ours_cost(f2)
        else:
            cells = foam_cells(os.path.join(work, "foam_time"))
            c1, c2 = foam_cost(f1, cells), foam_cost(f2, cells)
        if c1 and c2:
            ratios.append(c1 / c2)
    return ratios


def summary(costs):
    costs = [c for c in costs if c is not None]
    if not costs:
        return None, None, None
    return statistics.median(costs), min(costs), max(costs)


def main(work):
    rows = []
    out = []
    fmt = lambda x, f="{:.3f}": "" if x is None else f.format(x)
    load = open(os.path.join(work, "load.txt")).read().strip().replace("\n", "; ")
    results = {}
    gpath = os.path.join(work, "geometry.txt")
    geometry = open(gpath).read().strip() if os.path.exists(gpath) else "projectile"
    cells = ""
    for case in ("foam", "foam_time"):
        if os.path.exists(os.path.join(work, case, "checkMesh.log")):
            cells = foam_cells(os.path.join(work, case))
            break
    for code in ("flexflight-cfd", "rhoCentralFoam"):
        costs = {}
        for t in (1, 2):
            if code == "flexflight-cfd":
                files = sorted(glob.glob(os.path.join(work, f"time_t{t}_*.log")))
                costs[t] = summary([ours_cost(f) for f in files])
            else:
                files = sorted(glob.glob(os.path.join(work, f"foam_time_t{t}_*.log")))
                cells = foam_cells(os.path.join(work, "foam_time")) if files else 0
                costs[t] = summary([foam_cost(f, cells) for f in files])
        # speedup_2t: median 1 thread / median 2 threads; _pairs_*: over the repeats' own ratios;
        # _best: fastest 1-thread run / fastest 2-thread run (this VM's timings only ever get
        # slower through other load, so the fastest run is the code's own cost).
        pairs = pair_speedups(work, code)
        runs = [("2", "projectile_history.csv")] if code == "flexflight-cfd" else [("2", None)]
        if code == "flexflight-cfd":
            runs.append(("2 (order 1)", "projectile_o1_history.csv"))
        for label, hist in runs:
            log = os.path.join(work, "foam", "rhoCentralFoam.log")
            if code == "flexflight-cfd":
                path = os.path.join(work, hist)
                times, vals, its = ours_history(path) if os.path.exists(path) else ([], [], [])
            else:
                case = os.path.join(work, "foam")
                log = os.path.join(case, "rhoCentralFoam.log")
                times, vals, its = foam_history(case, log) if os.path.exists(log) else ([], [], [])
            i = settle(times, vals) if len(times) > 2 else None
            stop = ""
            if code == "rhoCentralFoam" and os.path.exists(log):
                text = open(log).read()
                # (the log's header mentions "Floating point exception trapping" too)
                if "sigFpe::sigHandler" in text or "received signal" in text:
                    sim, _ = foam_steps(log)
                    stop = (f"floating-point exception after {len(sim)} steps, t = {sim[-1]:.3g} s"
                            if sim else "floating-point exception")
                    i = None
            row = {"geometry": geometry, "cells": cells, "code": code, "run": label,
                   "us_cell_iter_1t": fmt(costs[1][0]), "us_cell_iter_1t_min": fmt(costs[1][1]),
                   "us_cell_iter_1t_max": fmt(costs[1][2]),
                   "us_cell_iter_2t": fmt(costs[2][0]), "us_cell_iter_2t_min": fmt(costs[2][1]),
                   "us_cell_iter_2t_max": fmt(costs[2][2]),
                   "speedup_2t": fmt(costs[1][0] / costs[2][0]) if costs[1][0] and costs[2][0] else "",
                   "speedup_2t_pairs_median": fmt(summary(pairs)[0]),
                   "speedup_2t_pairs_min": fmt(summary(pairs)[1]),
                   "speedup_2t_pairs_max": fmt(summary(pairs)[2]),
                   "speedup_2t_best": fmt(costs[1][1] / costs[2][1]) if costs[1][1] and costs[2][1] else "",
                   "iterations_run": its[-1] if its else "",
                   "wall_run_s": fmt(times[-1], "{:.1f}") if times else "",
                   "converged_0.1pct": "yes" if i is not None else "no",
                   "iterations_to_converge": its[i] if i is not None else "",
                   "wall_to_converge_s": fmt(times[i], "{:.1f}") if i is not None else "",
                   "CX": fmt(vals[-1][0], "{:.6g}") if vals else "",
                   "CN": fmt(vals[-1][1], "{:.6g}") if vals else "",
                   "Cm": fmt(vals[-1][2], "{:.6g}") if vals else "",
                   "stopped": stop}
            rows.append(row)
            results[(code, label)] = (times[i] if i is not None else None,
                                      times[-1] if times else None)
    ours = results.get(("flexflight-cfd", "2"), (None, None))[0]
    foam_conv, foam_run = results.get(("rhoCentralFoam", "2"), (None, None))
    foam_stopped = any(r["stopped"] for r in rows if r["code"] == "rhoCentralFoam")
    if ours and foam_conv:
        ratio = f"{foam_conv / ours:.1f}"
    elif foam_stopped:
        ratio = "n/a (rhoCentralFoam stopped on a floating-point exception)"
    elif ours and foam_run:
        ratio = f">= {foam_run / ours:.1f} (rhoCentralFoam not converged in {foam_run:.0f} s)"
    elif ours:
        ratio = "n/a (no rhoCentralFoam force history)"
    else:
        ratio = "n/a (flexflight-cfd second order not converged to 0.1 %)"
    with open(os.path.join(work, "report.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    out.append(f"machine load: {load}")
    for r in rows:
        out.append(", ".join(f"{k}={v}" for k, v in r.items()))
    out.append(f"wall-time ratio rhoCentralFoam / flexflight-cfd (order 2, 2 threads, to 0.1 %): {ratio}")
    o1 = results.get(("flexflight-cfd", "2 (order 1)"), (None, None))[0]
    if o1 and foam_run and not foam_stopped:
        out.append(f"with flexflight-cfd at first order: {(foam_conv or foam_run) / o1:.1f}"
                   + ("" if foam_conv else " (lower bound)"))
    print("\n".join(out))


if __name__ == "__main__":
    main(sys.argv[1])
