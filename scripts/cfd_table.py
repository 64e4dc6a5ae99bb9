#!/usr/bin/env python3
"""A body's coefficient-model table from a flexflight-cfd steady sweep.

gmsh meshes the body (a .geo whose cell sizes scale with the number `s`, as the grid-convergence
families), one flexflight-cfd run solves the steady flow at every (Mach, alpha) of the sweep, and
the table of the Flow FMU's coefficient model (fmu_flow/README.md, "Coefficient model") is
written from it:

  CX0, CX2, CNa, Cma, CN2, Cm2   the sweep's least-squares fit per Mach number (fmu_flow/cfd's
                                 sweep.hpp: CN = CN0 + CNa s + CN2 s|s|, s = sin alpha; CN2, Cm2
                                 need two sizes of alpha besides 0), Cm about --moment-center
  Cld                            the roll moment at alpha = 0 over --cant (fins canted by that
                                 angle in the mesh); 0 without --cant
  Cmq, Clp                       from --strip-table (linear in Mach): a steady sweep has no rates

It also writes convergence.csv: per point the iterations, the residual's orders and how far CX,
CN and Cm moved over the last 100 iterations, relative to the loads at the same Mach number's
smallest nonzero alpha (the grid study's "steady"). The run's summary goes to standard output.

Usage:
  python3 scripts/cfd_table.py --geo examples/arl_finner/arl_finner_cfd.geo --scale 0.63 \\
      --case examples/arl_finner/cfd_study.cfg --mach 2.8,2.95,3.1 --alpha 0,2,5,10 \\
      --moment-center 0.09211 --strip-table build/fmu_flow/aero/fmu/arl_finner_coefficients.csv \\
      --cant 0.021468 --out out/cfd_tables/arl_finner --name arl_finner
      [--geo-set family=1] [--set key=value] [--cfd build/fmu_flow/cfd/flexflight-cfd]
      [--gmsh gmsh] [--threads 2]
  python3 scripts/cfd_table.py table SWEEP_PREFIX STRIP_TABLE CANT OUT.csv
  python3 scripts/cfd_table.py convergence SWEEP_PREFIX
The case file holds the reference area and length and the solver keys (CFL, iterations); the
sweep, mesh, moment centre, output and sea-level free stream (ISA: 101325 Pa, 288.15 K, unless
--set) are added. Writes in --out: <name>_s<scale>.msh (kept and reused), sweep.cfg, sweep.log,
the sweep's tables, convergence.csv and <name>_cfd_coefficients.csv; --reuse takes a finished
sweep there and fits its table again (flexflight-cfd --refit). Exit codes: 0 done, 1 a run
failed (its log named), 2 bad input.
"""

import argparse
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from cfd_grid_study import make_mesh, parse_geo_set  # noqa: E402  (the same folder)


def fail(message, code=2):
    print(f"cfd_table: {message}", file=sys.stderr)
    sys.exit(code)


def read_table(path):
    """A CSV table with '#' comment lines, as dicts of floats."""
    try:
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    except OSError as e:
        fail(f"{path}: {e.strerror}", 1)
    if len(rows) < 2:
        fail(f"{path}: no data rows", 1)
    head = rows[0]
    try:
        return [dict(zip(head, map(float, r))) for r in rows[1:]]
    except ValueError as e:
        fail(f"{path}: {e}", 1)


def interpolate(rows, mach, name):
    """Column `name` of a table at `mach`, linear in Mach, end rows held outside (as the model)."""
    if mach <= rows[0]["mach"]:
        return rows[0].get(name, 0.0)
    for a, b in zip(rows, rows[1:]):
        if mach <= b["mach"]:
            f = (mach - a["mach"]) / (b["mach"] - a["mach"])
            return a.get(name, 0.0) + f * (b.get(name, 0.0) - a.get(name, 0.0))
    return rows[-1].get(name, 0.0)


def make_table(prefix, strip_path, cant, out, comments=()):
    """The model table from <prefix>_coefficients.csv and <prefix>_sweep.csv (a sweep's files)."""
    fit = read_table(prefix + "_coefficients.csv")
    sweep = read_table(prefix + "_sweep.csv")
    strip = read_table(strip_path)
    with open(prefix + "_coefficients.csv") as f:  # the sweep's reruns and failures
        notes = [ln for ln in f if ln.startswith(("# rerun", "# FAILED"))]
    with open(out, "w") as f:
        for c in comments:
            f.write(f"# {c}\n")
        f.writelines(notes)
        name = os.path.basename(prefix)
        f.write(f"# CX0, CX2, CNa, Cma, CN2, Cm2: the sweep's fit ({name}_coefficients.csv);\n"
                f"# Cld = Cl(alpha = 0) / cant ({cant} rad; 0: none) from {name}_sweep.csv;\n"
                f"# Cmq, Clp: the strip model's table {os.path.basename(strip_path)}\n")
        f.write("mach,CX0,CX2,CNa,Cma,CN2,Cm2,Cmq,Clp,Cld\n")
        for r in fit:
            m = r["mach"]
            cl = [-p["CMx"] for p in sweep if p["mach"] == m and p["alpha_deg"] == 0.0]
            cld = cl[0] / cant if cl and cant != 0.0 else 0.0
            cn2, cm2 = r.get("CN2", 0.0), r.get("Cm2", 0.0)
            cmq, clp = interpolate(strip, m, "Cmq"), interpolate(strip, m, "Clp")
            f.write(f"{m!r},{r['CX0']!r},{r['CX2']!r},{r['CNa']!r},{r['Cma']!r},{cn2!r},"
                    f"{cm2!r},{cmq!r},{clp!r},{cld!r}\n")
            print(f"Mach {m:g}: CX0 {r['CX0']:.4f} CX2 {r['CX2']:.3f} CNa {r['CNa']:.3f} "
                  f"Cma {r['Cma']:.3f} CN2 {cn2:.3f} Cm2 {cm2:.3f} Cld {cld:.3f} (CFD); "
                  f"Cmq {cmq:.1f} Clp {clp:.2f} (strip)")


def convergence(prefix, out=sys.stdout, window=100):
    """Per sweep point: iterations, orders, load ranges over the last `window` iterations.
    Returns the points, the largest relative range and the solver time summed over the points."""
    points = read_table(prefix + "_sweep.csv")
    scale = {}
    for p in sorted(points, key=lambda p: abs(p["alpha_deg"]), reverse=True):
        if p["alpha_deg"] != 0.0:  # the last written is the smallest nonzero alpha
            scale[p["mach"]] = (abs(p["CFx"]), abs(p["CFz"]), abs(p["CMy"]))
    out.write("mach,alpha_deg,iterations,orders,steady_CX,steady_CN,steady_Cm,steady\n")
    worst = seconds = 0.0
    for p in points:
        hist = read_table(f"{prefix}_M{p['mach']:g}_a{p['alpha_deg']:g}_history.csv")[-window:]
        seconds += hist[-1]["seconds"] if "seconds" in hist[-1] else 0.0
        ref = scale.get(p["mach"], (1.0, 1.0, 1.0))
        moved = [(max(h[k] for h in hist) - min(h[k] for h in hist)) / max(r, 1e-300)
                 for k, r in zip(("CFx", "CFz", "CMy"), ref)]
        worst = max(worst, max(moved))
        out.write(f"{p['mach']:g},{p['alpha_deg']:g},{int(p['iterations'])},{p['orders']:.2f},"
                  f"{moved[0]:.2e},{moved[1]:.2e},{moved[2]:.2e},{max(moved):.2e}\n")
    return points, worst, seconds


def run_sweep(args):
    try:
        machs = [float(m) for m in args.mach.split(",")]
        alphas = [float(a) for a in args.alpha.split(",")]
    except ValueError as e:
        fail(f"--mach/--alpha: {e}")
    if len({abs(a) for a in alphas if a != 0.0}) < 1 or len(set(alphas)) < 2:
        fail("--alpha: the fit needs two angles of attack or more, one of them nonzero")
    for path in (args.geo, args.case, args.cfd, args.strip_table):
        if not os.path.exists(path):
            fail(f"{path}: no such file")
    os.makedirs(args.out, exist_ok=True)
    try:
        geo_set = parse_geo_set(args.geo_set)
    except ValueError as e:
        fail(str(e))
    name = args.name or os.path.splitext(os.path.basename(args.geo))[0]
    msh = os.path.join(args.out, f"{name}_s{args.scale:g}.msh")
    if not os.path.exists(msh) and not make_mesh(args.gmsh, args.geo, args.scale, geo_set, msh):
        fail(f"gmsh failed for s = {args.scale:g}: see {msh}.log", 1)
    cfg = os.path.join(args.out, "sweep.cfg")
    with open(args.case) as f:
        template = f.read()
    with open(cfg, "w") as f:
        f.write(template)
        f.write(f"\npressure = 101325\ntemperature = 288.15\nmesh = {os.path.abspath(msh)}\n"
                f"moment_center = {args.moment_center!r} 0 0\n"
                f"sweep_mach = {' '.join(f'{m:g}' for m in machs)}\n"
                f"sweep_alpha = {' '.join(f'{a:g}' for a in alphas)}\n"
                "output = sweep\nwrite_vtk = false\n")
        for kv in args.set:
            k, _, v = kv.partition("=")
            f.write(f"{k.strip()} = {v.strip()}\n")
    log = os.path.join(args.out, "sweep.log")
    done = False
    if args.reuse and os.path.exists(os.path.join(args.out, "sweep_sweep.csv")):
        with open(log) as f:
            done = any(line.startswith("wrote ") for line in f)
    if done:  # the sweep's points as they are, the table fitted again (no solving)
        code = subprocess.run([os.path.abspath(args.cfd), "--refit", "sweep_sweep.csv"],
                              cwd=args.out).returncode
    else:
        for old in ("sweep_sweep.csv", "sweep_coefficients.csv"):  # no stale table if it fails
            if os.path.exists(os.path.join(args.out, old)):
                os.remove(os.path.join(args.out, old))
        with open(log, "w") as f:
            code = subprocess.run([os.path.abspath(args.cfd), "sweep.cfg", "--threads",
                                   str(args.threads)], stdout=f, stderr=subprocess.STDOUT,
                                  cwd=args.out).returncode
    prefix = os.path.join(args.out, "sweep")
    # Exit codes 2 and 3: some points failed after their reruns; the others' tables were written
    # (their comments name the failures), so the table is made and the run then fails.
    partial = code in (2, 3) and os.path.exists(prefix + "_coefficients.csv")
    if code != 0 and not partial:
        fail(f"flexflight-cfd exited {code}: see {log}", 1)
    cells = None
    with open(log) as f:
        for line in f:  # "mesh <path>: <n> cells, <m> faces"
            if line.startswith("mesh ") and " cells, " in line:
                cells = int(line.rsplit(": ", 1)[1].split()[0])
    with open(os.path.join(args.out, "convergence.csv"), "w") as f:
        points, worst, seconds = convergence(prefix, f)
    with open(os.path.join(args.out, "convergence.csv")) as f:
        sys.stdout.write(f.read())
    least = min(p["orders"] for p in points)
    table = os.path.join(args.out, f"{name}_cfd_coefficients.csv")
    mc = args.moment_center
    make_table(prefix, args.strip_table, args.cant, table, comments=(
        f"{name}: coefficient-model table from a flexflight-cfd steady sweep "
        f"(scripts/cfd_table.py), Euler, second order, no friction in CX0;",
        f"mesh {os.path.basename(args.geo)} at s = {args.scale:g}"
        + "".join(f", {kv}" for kv in args.geo_set) + f" ({cells} cells); "
        f"case {os.path.basename(args.case)}; sea level (101325 Pa, 288.15 K);",
        f"moments about x = {mc!r} m from the nose (the table's x_ref); "
        f"Mach {args.mach}, alpha {args.alpha} deg;",
        f"convergence: residual down {least:.2f} orders or more, loads steady to {worst:.1e} "
        f"over the last 100 iterations (convergence.csv); {seconds:.0f} s of solver time"))
    print(f"wrote {table} ({len(points)} points, {cells} cells, {seconds:.0f} s)")
    if partial:
        fail(f"some sweep points failed and are not in the table: see {log}", 1)


def main():
    if len(sys.argv) == 6 and sys.argv[1] == "table":
        try:
            cant = float(sys.argv[4])
        except ValueError:
            fail(f"CANT: {sys.argv[4]} is not a number")
        make_table(sys.argv[2], sys.argv[3], cant, sys.argv[5])
        return
    if len(sys.argv) == 3 and sys.argv[1] == "convergence":
        convergence(sys.argv[2])
        return
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--geo", required=True)
    ap.add_argument("--scale", type=float, required=True, help="the .geo's size scale s")
    ap.add_argument("--case", required=True)
    ap.add_argument("--mach", required=True, help="comma-separated Mach numbers")
    ap.add_argument("--alpha", required=True, help="comma-separated angles of attack, degrees")
    ap.add_argument("--moment-center", type=float, required=True,
                    help="the table's moment reference on the axis, m from the nose (mesh x)")
    ap.add_argument("--strip-table", required=True, help="table whose Cmq and Clp are taken")
    ap.add_argument("--cant", type=float, default=0.0, help="fin cant of the mesh, rad")
    ap.add_argument("--out", required=True)
    ap.add_argument("--name", default=None, help="file name prefix (default: the .geo's name)")
    ap.add_argument("--cfd", default=os.path.join(HERE, "..", "build", "fmu_flow", "cfd",
                                                  "flexflight-cfd"))
    ap.add_argument("--gmsh", default="gmsh")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--set", action="append", default=[], help="extra case key=value")
    ap.add_argument("--geo-set", action="append", default=[], metavar="NAME=VALUE",
                    help="a number for gmsh (-setnumber NAME VALUE)")
    ap.add_argument("--reuse", action="store_true",
                    help="take a finished sweep in --out as it is and fit its table again "
                         "(flexflight-cfd --refit) instead of solving")
    run_sweep(ap.parse_args())


if __name__ == "__main__":
    main()
