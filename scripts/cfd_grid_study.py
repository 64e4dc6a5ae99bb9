#!/usr/bin/env python3
"""Grid-convergence study of a body's steady loads with flexflight-cfd.

For each size scale s of a mesh family (a .geo whose cell sizes all scale with the number `s`),
gmsh makes the mesh and flexflight-cfd solves the steady flow at each angle of attack; the loads
of the last iteration give per mesh

  CX0            axial force coefficient at alpha = 0 (CFx, mesh axes: x aft, along the stream)
  CNa, Cma       (CN - CN0) / sin(alpha), (Cm - Cm0) / sin(alpha) at the first nonzero alpha
                 (CN = CFz, Cm = CMy about the case's moment_center; CN0, Cm0 at alpha = 0 when
                 0 is among the angles, else 0: the mesh's asymmetry drops out)
  xcp            centre of pressure aft of moment_center, in reference lengths:
                 -(Cm - Cm0) / (CN - CN0)
  CN0, Cm0       CN and Cm at alpha = 0 (zero for an exactly symmetric mesh)
  CX, CN, Cm     the coefficients at that alpha

and scripts/grid_convergence.py turns them into the observed order, the Richardson-extrapolated
value and the GCI (Celik et al. 2008). Each run's convergence is recorded as well: the orders
the residual fell and the largest relative change of CX, CN and Cm over the last `--window`
iterations (a base wake keeps the residual of an inviscid flow up; the loads must then be steady).

Usage:
  python3 scripts/cfd_grid_study.py --geo examples/arl_finner/arl_finner_cfd.geo \\
      --case examples/arl_finner/cfd_study.cfg --scales 1.587,1.26,1.0 --alpha 0,2 \\
      --out out/study/arl_finner [--cfd build/fmu_flow/cfd/flexflight-cfd] [--gmsh gmsh]
      [--geo-set family=1]
The case file holds every key but mesh, alpha and output (fmu_flow/cfd/README.md, Case file);
`--set key=value` adds to it. Writes in --out: <name>_s<scale>.msh (kept and reused),
runs.csv (one row per run), study.csv (one row per mesh) and study.md (the GCI tables). Exit
codes: 0 done, 1 a run failed (its log named), 2 bad input.
"""

import argparse
import csv
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def fail(message, code=2):
    print(f"cfd_grid_study: {message}", file=sys.stderr)
    sys.exit(code)


def read_history(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail(f"{path}: no iterations recorded", 1)
    return rows


def steadiness(rows, window):
    """Largest relative change of CFx, CFz, CMy over the last `window` iterations."""
    tail = rows[-window:] if len(rows) >= window else rows
    out = {}
    for key in ("CFx", "CFz", "CMy"):
        values = [float(r[key]) for r in tail]
        scale = max(abs(values[-1]), 1e-12)
        out[key] = (max(values) - min(values)) / scale
    return out


def parse_geo_set(items):
    """--geo-set NAME=NUMBER items as (name, value) pairs; ValueError names a bad one."""
    out = []
    for kv in items:
        k, _, v = (t.strip() for t in kv.partition("="))
        try:
            float(v)
        except ValueError:
            raise ValueError(f"--geo-set {kv}: expected NAME=NUMBER") from None
        if not k:
            raise ValueError(f"--geo-set {kv}: expected NAME=NUMBER")
        out.append((k, v))
    return out


def make_mesh(gmsh, geo, s, geo_set, msh, threads=1):
    """gmsh meshes `geo` at size scale s (and the geo_set numbers) into msh; False on failure
    (the log is msh + '.log')."""
    cmd = [gmsh, "-3", os.path.abspath(geo), "-setnumber", "s", f"{s:g}",
           *[a for k, v in geo_set for a in ("-setnumber", k, v)], "-format", "msh41", "-bin",
           "-nt", str(threads), "-o", msh]
    return run(cmd, msh + ".log") == 0 and os.path.exists(msh)


def run(cmd, log_path):
    with open(log_path, "w") as log:
        result = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT)
    return result.returncode


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--geo", required=True)
    ap.add_argument("--case", required=True)
    ap.add_argument("--scales", required=True, help="comma-separated size scales s")
    ap.add_argument("--alpha", default="0,2", help="comma-separated angles of attack, degrees")
    ap.add_argument("--out", required=True)
    ap.add_argument("--name", default=None, help="mesh name prefix (default: the .geo's name)")
    ap.add_argument("--cfd", default=os.path.join(HERE, "..", "build", "fmu_flow", "cfd",
                                                  "flexflight-cfd"))
    ap.add_argument("--gmsh", default="gmsh")
    ap.add_argument("--gmsh-threads", type=int, default=1,
                    help="gmsh threads (1: its 3-D mesher HXT has made a hanging face on 2)")
    ap.add_argument("--window", type=int, default=100)
    ap.add_argument("--set", action="append", default=[], help="extra case key=value")
    ap.add_argument("--geo-set", action="append", default=[], metavar="NAME=VALUE",
                    help="a number for gmsh (-setnumber NAME VALUE), e.g. the .geo's family "
                         "switch; it goes into the mesh names")
    ap.add_argument("--x-ref", type=float, default=None,
                    help="also Cma_ref: Cma about this point on the axis, in reference lengths "
                         "aft of moment_center (e.g. the centre of gravity)")
    ap.add_argument("--reuse", action="store_true",
                    help="take a run whose history and finished log exist instead of running it")
    args = ap.parse_args()

    try:
        scales = [float(s) for s in args.scales.split(",")]
        alphas = [float(a) for a in args.alpha.split(",")]
    except ValueError as e:
        fail(f"--scales/--alpha: {e}")
    if len(scales) < 3:
        fail("--scales: a grid-convergence study needs at least three meshes")
    if not any(a != 0.0 for a in alphas):
        fail("--alpha: at least one nonzero angle of attack is needed for CNa, Cma")
    for path in (args.geo, args.case, args.cfd):
        if not os.path.exists(path):
            fail(f"{path}: no such file")
    os.makedirs(args.out, exist_ok=True)
    try:
        geo_set = parse_geo_set(args.geo_set)  # (name, value) for gmsh's -setnumber
    except ValueError as e:
        fail(str(e))
    name = args.name or (os.path.splitext(os.path.basename(args.geo))[0] +
                         "".join(f"_{k}{v}" for k, v in geo_set))
    with open(args.case) as f:
        template = f.read()

    runs = []
    per_mesh = []
    for s in scales:
        msh = os.path.join(args.out, f"{name}_s{s:g}.msh")
        if not os.path.exists(msh) and not make_mesh(args.gmsh, args.geo, s, geo_set, msh,
                                                     args.gmsh_threads):
            fail(f"gmsh failed for s = {s:g}: see {msh}.log", 1)
        mesh_row = {"mesh": f"s{s:g}"}
        for a in alphas:
            tag = f"{name}_s{s:g}_a{a:g}"
            cfg = os.path.join(args.out, tag + ".cfg")
            with open(cfg, "w") as f:
                f.write(template)
                f.write(f"\nmesh = {os.path.abspath(msh)}\nalpha = {a:g}\n"
                        f"output = {tag}\nwrite_vtk = false\n")
                for kv in args.set:
                    k, _, v = kv.partition("=")
                    f.write(f"{k.strip()} = {v.strip()}\n")
            log = os.path.join(args.out, tag + ".log")
            history = os.path.join(args.out, tag + "_history.csv")
            done = False
            if args.reuse and os.path.exists(history) and os.path.exists(log):
                with open(log) as f:
                    done = any(line.startswith("done: ") for line in f)
            code = 0
            if not done:
                with open(log, "w") as out:
                    code = subprocess.run([os.path.abspath(args.cfd), os.path.abspath(cfg)],
                                          stdout=out, stderr=subprocess.STDOUT,
                                          cwd=args.out).returncode
            if code != 0:
                fail(f"flexflight-cfd exited {code} for s = {s:g}, alpha = {a:g}: see {log}", 1)
            rows = read_history(os.path.join(args.out, tag + "_history.csv"))
            cells = None
            with open(log) as f:
                for line in f:  # "mesh <path>: <n> cells, <m> faces"
                    if line.startswith("mesh ") and " cells, " in line:
                        cells = int(line.rsplit(": ", 1)[1].split()[0])
            if cells is None:
                fail(f"{log}: no cell count in the log", 1)
            last = rows[-1]
            st = steadiness(rows, args.window)
            rec = {
                "mesh": f"s{s:g}", "scale": s, "cells": cells, "alpha": a,
                "iterations": int(last["iteration"]),
                "orders": -math.log10(max(float(last["relative"]), 1e-300)),
                "CX": float(last["CFx"]), "CN": float(last["CFz"]), "Cm": float(last["CMy"]),
                "dCX": st["CFx"], "dCN": st["CFz"], "dCm": st["CMy"],
                "seconds": float(last["seconds"]),
            }
            runs.append(rec)
            mesh_row["cells"] = cells
            if a == 0.0:
                mesh_row.update(CX0=rec["CX"], CN0=rec["CN"], Cm0=rec["Cm"])
            elif "CNa" not in mesh_row:
                # Slopes from the difference to alpha = 0 when it ran: a symmetric body's CN and
                # Cm at alpha = 0 are the mesh's asymmetry, an error the difference removes.
                sa = math.sin(math.radians(a))
                cn = rec["CN"] - mesh_row.get("CN0", 0.0)
                cm = rec["Cm"] - mesh_row.get("Cm0", 0.0)
                mesh_row.update(CNa=cn / sa, Cma=cm / sa, xcp=-cm / cn, CX=rec["CX"],
                                CN=rec["CN"], Cm=rec["Cm"])
                if args.x_ref is not None:  # M_y about x_ref = M_y + x_ref F_z (x aft, z up)
                    mesh_row["Cma_ref"] = (cm + args.x_ref * cn) / sa
            print(f"s = {s:g}, alpha = {a:g}: {cells} cells, {rec['iterations']} iterations, "
                  f"residual -{rec['orders']:.2f} orders, loads steady to "
                  f"{max(st.values()):.1e} over the last {args.window}, "
                  f"CX {rec['CX']:.6f} CN {rec['CN']:.6f} Cm {rec['Cm']:.6f}", flush=True)
        per_mesh.append(mesh_row)

    with open(os.path.join(args.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(runs[0].keys()))
        w.writeheader()
        w.writerows(runs)
    keys = ["mesh", "cells"] + [k for k in ("CX0", "CNa", "Cma", "Cma_ref", "xcp", "CX", "CN",
                                            "Cm", "CN0", "Cm0")
                                if k in per_mesh[0]]
    study = os.path.join(args.out, "study.csv")
    with open(study, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        w.writerows(per_mesh)
    table = os.path.join(args.out, "study.md")
    code = subprocess.run([sys.executable, os.path.join(HERE, "grid_convergence.py"), study,
                           "--output", table]).returncode
    if code != 0:
        fail(f"grid_convergence.py failed on {study}", 1)
    with open(table) as f:
        print(f.read())
    return 0


if __name__ == "__main__":
    sys.exit(main())
