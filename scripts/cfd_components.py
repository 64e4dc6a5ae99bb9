#!/usr/bin/env python3
"""Normal force and pitching moment of a body's parts from a flexflight-cfd surface file.

Splits the wall faces of `<output>_surface.vtp` into the body's parts and integrates (p - p_inf)
over each: body faces are those on the profile r(x) of a station table (x,r; within --tol of the
local radius), split at the given x cuts; faces off the profile are the fins; faces of the base
plane (normal along x at the profile's last station) are the base; --fin-cuts splits the fins
by their faces' x likewise (e.g. wings and tails). Per part it prints CX, CN and
Cm about the moment centre (mesh axes as flexflight-cfd's: x aft, z up; CN = CFz, Cm = CMy)
and, with --alpha, CN_alpha and Cm_alpha = (C - C(alpha = 0)) / sin(alpha) when --zero gives
the alpha = 0 surface of the same mesh (else C / sin(alpha)). The parts' sum is checked against
the whole wall.

Usage:
  python3 scripts/cfd_components.py SURFACE.vtp --case CASE.cfg --profile BODY.csv
      --cuts nose=0.0986,cylinder=0.11966,boattail=inf [--alpha 2 [--zero SURFACE0.vtp]]
      [--fin-cuts wings=3.0,tails=inf] [--tol 0.02] [--format md|csv]
The case file gives mach, p_inf (101325), gamma (1.4), ref_area, ref_length, moment_center
(flexflight-cfd's keys and defaults). --cuts names the body's parts by their aft ends, in order.
Exit codes: 0 done, 2 bad input.
"""

import argparse
import math
import sys
import xml.etree.ElementTree as ET

import numpy as np


def fail(message):
    print(f"cfd_components: {message}", file=sys.stderr)
    sys.exit(2)


def read_surface(vtp):
    """Boundary faces: centroid, vector area (as the polygon winds), pressure, patch."""
    try:
        piece = ET.parse(vtp).getroot().find(".//Piece")
    except (OSError, ET.ParseError) as e:
        fail(f"{vtp}: {e}")
    if piece is None:
        fail(f"{vtp}: no Piece element")

    def array(parent, name):
        node = piece.find(parent)
        for a in node if node is not None else []:
            if a.get("Name") == name:
                return np.array(a.text.split(), float)
        fail(f"{vtp}: no {parent} array '{name}'")

    points = np.array(piece.find("Points")[0].text.split(), float).reshape(-1, 3)
    conn = array("Polys", "connectivity").astype(int)
    offsets = array("Polys", "offsets").astype(int)
    centroid = np.empty((len(offsets), 3))
    vector_area = np.empty((len(offsets), 3))
    start = 0
    for i, end in enumerate(offsets):
        v = points[conn[start:end]]
        c = v.mean(axis=0)
        centroid[i] = c
        vector_area[i] = 0.5 * sum(np.cross(v[k] - c, v[(k + 1) % len(v)] - c) for k in range(len(v)))
        start = end
    return centroid, vector_area, array("CellData", "pressure"), array("CellData", "patch").astype(int)


def read_case(path):
    keys = {}
    try:
        with open(path) as f:
            for line in f:
                line = line.split("#", 1)[0].strip()
                if "=" in line:
                    k, _, v = line.partition("=")
                    keys[k.strip()] = v.strip()
    except OSError as e:
        fail(f"{path}: {e}")
    try:
        return {"mach": float(keys["mach"]), "p_inf": float(keys.get("p_inf", 101325.0)),
                "gamma": float(keys.get("gamma", 1.4)),
                "ref_area": float(keys.get("ref_area", 1.0)),
                "ref_length": float(keys.get("ref_length", 1.0)),
                "moment_center": np.array([float(x) for x in keys.get("moment_center", "0 0 0").split()])}
    except (KeyError, ValueError) as e:
        fail(f"{path}: {e}")


def read_profile(path):
    """Station table x,r: '#' comment lines, a header line, then the rows."""
    try:
        with open(path) as f:
            lines = [ln.strip() for ln in f if ln.strip() and not ln.lstrip().startswith("#")]
    except OSError as e:
        fail(f"{path}: {e}")
    header = [h.strip() for h in lines[0].split(",")] if lines else []
    if "x" not in header or "r" not in header:
        fail(f"{path}: needs a header line with columns x,r")
    ix, ir = header.index("x"), header.index("r")
    try:
        rows = np.array([[float(v) for v in ln.split(",")] for ln in lines[1:]])
    except ValueError as e:
        fail(f"{path}: {e}")
    return rows[:, ix], rows[:, ir]


def parts_of(centroid, normal, x_prof, r_prof, cuts, tol, fin_cuts=()):
    """Part index per face: 0..len(cuts)-1 body parts, then the fin parts (one without
    fin_cuts, else one per fin cut), then the base."""
    n_fins = max(len(fin_cuts), 1)
    x, r = centroid[:, 0], np.hypot(centroid[:, 1], centroid[:, 2])
    d = 2.0 * r_prof.max()
    on_profile = np.abs(r - np.interp(x, x_prof, r_prof)) < tol * d
    base = (np.abs(x - x_prof[-1]) < 1e-3 * d) & (np.abs(normal[:, 0]) > 0.99)
    part = np.full(len(x), len(cuts), int)
    ends = [c for _, c in cuts]
    body = on_profile & ~base
    part[body] = np.searchsorted(ends, x[body])
    part[body & (part >= len(cuts))] = len(cuts) - 1
    fins = ~on_profile & ~base
    if fin_cuts:
        k = np.minimum(np.searchsorted([c for _, c in fin_cuts], x[fins]), n_fins - 1)
        part[fins] = len(cuts) + k
    part[base] = len(cuts) + n_fins
    return part


def coefficients(surface, case, wall_patches, parts, n_parts):
    centroid, vector_area, p, patch = surface
    wall = np.isin(patch, wall_patches)
    q = 0.5 * case["gamma"] * case["p_inf"] * case["mach"] ** 2
    force = (p - case["p_inf"])[:, None] * vector_area
    moment = np.cross(centroid - case["moment_center"], force)
    out = np.zeros((n_parts + 1, 3))
    for k in range(n_parts):
        sel = wall & (parts == k)
        out[k] = [force[sel, 0].sum(), force[sel, 2].sum(), moment[sel, 1].sum()]
    out[n_parts] = [force[wall, 0].sum(), force[wall, 2].sum(), moment[wall, 1].sum()]
    out[:, :2] /= q * case["ref_area"]
    out[:, 2] /= q * case["ref_area"] * case["ref_length"]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("surface")
    ap.add_argument("--case", required=True)
    ap.add_argument("--profile", required=True)
    ap.add_argument("--cuts", required=True, help="name=x_end,... (x_end may be inf)")
    ap.add_argument("--fin-cuts", default=None,
                    help="the fins' parts, name=x_end,... by the faces' x (default: one part)")
    ap.add_argument("--alpha", type=float, default=None, help="angle of attack of SURFACE, deg")
    ap.add_argument("--zero", default=None, help="the alpha = 0 surface of the same mesh")
    ap.add_argument("--tol", type=float, default=0.02, help="profile tolerance, diameters")
    ap.add_argument("--wall-patch", type=int, action="append", default=None,
                    help="patch numbers of the wall (default: every patch whose faces touch the profile)")
    ap.add_argument("--format", choices=("md", "csv"), default="md")
    args = ap.parse_args()

    def parse_cuts(text, option):
        out = []
        for item in text.split(","):
            name, eq, x = item.partition("=")
            try:
                out.append((name.strip(), float(x)))
            except ValueError:
                fail(f"{option}: '{item}' is not name=x")
            if not eq or not name.strip():
                fail(f"{option}: '{item}' is not name=x")
        if [c for _, c in out] != sorted(c for _, c in out):
            fail(f"{option}: the x ends must increase")
        return out

    cuts = parse_cuts(args.cuts, "--cuts")
    fin_cuts = parse_cuts(args.fin_cuts, "--fin-cuts") if args.fin_cuts else []
    case = read_case(args.case)
    x_prof, r_prof = read_profile(args.profile)
    names = [n for n, _ in cuts] + ([n for n, _ in fin_cuts] or ["fins"]) + ["base"]

    def evaluate(path):
        surface = read_surface(path)
        centroid, vector_area, _, patch = surface
        normal = vector_area / np.linalg.norm(vector_area, axis=1)[:, None]
        parts = parts_of(centroid, normal, x_prof, r_prof, cuts, args.tol, fin_cuts)
        wall_patches = args.wall_patch
        if wall_patches is None:  # the patches with faces on the body's profile
            wall_patches = sorted(set(patch[parts < len(cuts)].tolist()))
        return coefficients(surface, case, wall_patches, parts, len(names))

    def table(c):
        """Per part, then the parts' sum and the whole wall: (CX, CN, Cm)."""
        return list(c[:-1]) + [c[:-1].sum(axis=0), c[-1]]

    values = table(evaluate(args.surface))
    zero = table(evaluate(args.zero)) if args.zero else [np.zeros(3)] * len(values)
    rows = []
    for name, v, v0 in zip(names + ["sum of the parts", "whole wall"], values, zero):
        row = {"part": name, "CX": v[0], "CN": v[1], "Cm": v[2]}
        if args.alpha:
            s = math.sin(math.radians(args.alpha))
            row["CN_alpha"] = (v[1] - v0[1]) / s
            row["Cm_alpha"] = (v[2] - v0[2]) / s
        rows.append(row)
    keys = list(rows[0])
    if args.format == "csv":
        print(",".join(keys))
        for r in rows:
            print(",".join(r["part"] if k == "part" else f"{r[k]:.10g}" for k in keys))
    else:
        print("| " + " | ".join(keys) + " |")
        print("|" + "---|" * len(keys))
        for r in rows:
            print("| " + " | ".join(r["part"] if k == "part" else f"{r[k]:.5g}" for k in keys) + " |")


if __name__ == "__main__":
    main()
