"""CFD (flexflight-cfd, a CLI-only case; meshes by gmsh from tests/cfd/geo):
Mach 3 over a 10° ramp against the θ–β–M oblique-shock relation, and over
10° and 15° cones against the Taylor–Maccoll solution integrated here."""
import math
import os
import subprocess
import xml.etree.ElementTree as ET

import numpy as np

from report import Case, plt

G, MACH = 1.4, 3.0


def oblique_beta(m, theta, g=G):
    """Weak shock angle for deflection theta: bisection on the θ–β–M relation."""
    f = lambda b: 2 / math.tan(b) * (m * m * math.sin(b) ** 2 - 1) / (m * m * (g + math.cos(2 * b)) + 2) - math.tan(theta)
    lo = math.asin(1 / m) + 1e-9
    # the weak branch: from the Mach angle up to the angle of the largest deflection
    bs = np.linspace(lo, math.pi / 2 - 1e-6, 2000)
    vals = [f(b) for b in bs]
    k = next(i for i in range(1, len(bs)) if vals[i - 1] < 0 <= vals[i])
    lo, hi = bs[k - 1], bs[k]
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if f(mid) < 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def normal_shock_p(mn, g=G):
    return 1 + 2 * g / (g + 1) * (mn * mn - 1)


def taylor_maccoll(m, theta_c, g=G, h=-2e-4):
    """Shock angle and surface pressure ratio p_c/p_inf of the cone (RK4 on
    the Taylor–Maccoll ODE from the shock to V_theta = 0, shooting on beta)."""
    def shoot(beta):
        mn1 = m * math.sin(beta)
        mn2 = math.sqrt((1 + 0.5 * (g - 1) * mn1 ** 2) / (g * mn1 ** 2 - 0.5 * (g - 1)))
        delta = math.atan(2 / math.tan(beta) * (mn1 ** 2 - 1) / (m * m * (g + math.cos(2 * beta)) + 2))
        m2 = mn2 / math.sin(beta - delta)
        v = 1 / math.sqrt(2 / ((g - 1) * m2 * m2) + 1)
        vr, vt, th = v * math.cos(beta - delta), -v * math.sin(beta - delta), beta

        def rhs(t, r, dr):
            a = 0.5 * (g - 1) * (1 - r * r - dr * dr)
            return (r * dr * dr - a * (2 * r + dr / math.tan(t))) / (a - dr * dr)
        while vt < 0 and th > 1e-4:
            k1r, k1t = vt, rhs(th, vr, vt)
            k2r, k2t = vt + 0.5 * h * k1t, rhs(th + 0.5 * h, vr + 0.5 * h * k1r, vt + 0.5 * h * k1t)
            k3r, k3t = vt + 0.5 * h * k2t, rhs(th + 0.5 * h, vr + 0.5 * h * k2r, vt + 0.5 * h * k2t)
            k4r, k4t = vt + h * k3t, rhs(th + h, vr + h * k3r, vt + h * k3t)
            vrn = vr + h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r)
            vtn = vt + h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t)
            if vtn >= 0:
                f = vt / (vt - vtn)
                return th + f * h, vr + f * (vrn - vr), m2
            vr, vt, th = vrn, vtn, th + h
        return th, vr, m2
    lo, hi = math.asin(1 / m) + 1e-6, math.asin(1 / m) + 0.6
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        if shoot(mid)[0] < theta_c:
            lo = mid
        else:
            hi = mid
    beta = 0.5 * (lo + hi)
    _, vr, m2 = shoot(beta)
    mc2 = 2 / (g - 1) * vr * vr / (1 - vr * vr)
    p2 = normal_shock_p(m * math.sin(beta), g)
    pc = p2 * ((1 + 0.5 * (g - 1) * m2 * m2) / (1 + 0.5 * (g - 1) * mc2)) ** (g / (g - 1))
    return beta, pc


def read_surface(vtp):
    """Boundary faces of <output>_surface.vtp: centroid, area, pressure, patch."""
    poly = ET.parse(vtp).getroot().find(".//Piece")
    arr = lambda parent, name: next(a for a in poly.find(parent) if a.get("Name") == name)
    pts = np.array(poly.find("Points")[0].text.split(), float).reshape(-1, 3)
    conn = np.array(arr("Polys", "connectivity").text.split(), int)
    offs = np.array(arr("Polys", "offsets").text.split(), int)
    cells = poly.find("CellData")
    get = lambda n: np.array(next(a for a in cells if a.get("Name") == n).text.split(), float)
    p, patch = get("pressure"), get("patch")
    cen, area, start = [], [], 0
    for o in offs:
        v = pts[conn[start:o]]
        c0 = v.mean(0)
        a = 0.5 * np.linalg.norm(sum(np.cross(v[i] - c0, v[(i + 1) % len(v)] - c0) for i in range(len(v))))
        cen.append(c0); area.append(a); start = o
    return np.array(cen), np.array(area), p, patch


def run_cfd(build, source, tmp, name, geo, numbers, cfg):
    msh = os.path.join(tmp, f"{name}.msh")
    cmd = ["gmsh", "-3", os.path.join(source, "tests", "cfd", "geo", f"{geo}.geo"), "-format", "msh41", "-o", msh]
    for k, v in numbers.items():
        cmd += ["-setnumber", k, str(v)]
    subprocess.run(cmd, check=True, capture_output=True)
    case = os.path.join(tmp, f"{name}.cfg")
    with open(case, "w") as f:
        f.write(f"mesh = {msh}\noutput = {name}\n" + "".join(f"{k} = {v}\n" for k, v in cfg.items()))
    subprocess.run([os.path.join(build, "fmu_flow", "cfd", "flexflight-cfd"), case, "--threads", "2"],
                   check=True, capture_output=True, cwd=tmp)
    hist = np.genfromtxt(os.path.join(tmp, f"{name}_history.csv"), delimiter=",", names=True, comments="#")
    surface = read_surface(os.path.join(tmp, f"{name}_surface.vtp"))
    return surface, hist


def wedge(build, source, tmp, h=0.01):
    c = Case("CFD: Mach 3 over a 10° ramp (oblique shock)",
             f"flexflight-cfd, Euler, 2nd order, tests/cfd/geo/wedge.geo at h = {h} (slab of prisms), steady to "
             "8 orders. Value: the area-weighted mean wall pressure on the ramp 0.4 < r < 0.9 from the corner. "
             "Reference: the θ–β–M relation (weak shock) and the normal-shock pressure jump at M sin β, solved here.")
    surface, hist = run_cfd(build, source, tmp, "wedge", "wedge", {"h": h},
                            {"mach": MACH, "cfl": 20, "cfl_start": 2, "max_iterations": 3000})
    beta = oblique_beta(MACH, math.radians(10))
    ref = normal_shock_p(MACH * math.sin(beta))
    p_inf = 101325.0
    cen, area, p, _ = surface
    # the ramp wall: the faces that lie on y = x tan 10°, x > 0
    ramp = np.abs(cen[:, 1] - cen[:, 0] * math.tan(math.radians(10))) < 1e-6
    ramp &= cen[:, 0] > 0
    r = np.linalg.norm(cen[:, :2], axis=1)
    sel = ramp & (r > 0.4) & (r < 0.9)
    p2 = float(np.sum(p[sel] * area[sel]) / np.sum(area[sel]))
    c.near("ramp pressure ratio p2/p1", p2 / p_inf, ref, 0.01,
           f"oblique shock θ–β–M: β = {math.degrees(beta):.3f}°")
    res = hist["res_rho"] if "res_rho" in hist.dtype.names else None
    if res is not None:
        c.below("density residual after the run / first", float(res[-1] / res[0]), 1e-8, "steady state reached (8 orders)")
    fig, ax = plt.subplots(figsize=(6, 3))
    o = np.argsort(r[ramp])
    ax.plot(r[ramp][o], p[ramp][o] / p_inf, ".", ms=2, label="wall (flexflight-cfd)")
    ax.axhline(ref, color="k", lw=0.8, label="θ–β–M")
    ax.axvspan(0.4, 0.9, color="0.9")
    ax.set_xlabel("distance from the corner [m]"); ax.set_ylabel("p / p∞"); ax.legend(fontsize=7)
    c.figure(fig, "Ramp wall pressure; the shaded band is averaged.")
    return c


def cone_pressure(build, source, tmp, deg, h, beta):
    """Mean wall pressure p_c/p_inf over 0.5 < x < 0.95, and every cone face's x and p/p_inf."""
    surface, _ = run_cfd(build, source, tmp, f"cone{deg:g}_h{h:g}", "cone",
                         {"h": h, "cone": deg, "outer": math.degrees(beta) + 8.0},
                         {"mach": MACH, "cfl": 20, "cfl_start": 2, "max_iterations": 3000})
    cen, area, p, _ = surface
    on_cone = np.abs(np.hypot(cen[:, 1], cen[:, 2]) - cen[:, 0] * math.tan(math.radians(deg))) < 1e-3 * cen[:, 0] + 1e-9
    sel = on_cone & (cen[:, 0] > 0.5) & (cen[:, 0] < 0.95)
    o = np.argsort(cen[on_cone, 0])
    return (float(np.sum(p[sel] * area[sel]) / np.sum(area[sel])) / 101325.0,
            cen[on_cone, 0][o], p[on_cone][o] / 101325.0)


def cone(build, source, tmp, deg, h=0.01):
    c = Case(f"CFD: Mach 3 over a {deg:g}° cone (Taylor–Maccoll)",
             f"flexflight-cfd, Euler, 2nd order, tests/cfd/geo/cone.geo (2° axisymmetric slice) at h = {h}. "
             "Value: mean wall pressure over 0.5 < x < 0.95. Reference: the Taylor–Maccoll ODE integrated "
             "here (RK4, shooting on the shock angle), surface pressure by the oblique shock and isentropic "
             "compression to the surface Mach number.")
    beta, ref = taylor_maccoll(MACH, math.radians(deg))
    pc, x, p = cone_pressure(build, source, tmp, deg, h, beta)
    c.near("cone surface pressure p_c/p∞", pc, ref, 0.01, f"Taylor–Maccoll, shock angle {math.degrees(beta):.3f}°")
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.plot(x, p, ".", ms=2, label="wall (flexflight-cfd)")
    ax.axhline(ref, color="k", lw=0.8, label="Taylor–Maccoll")
    ax.axvspan(0.5, 0.95, color="0.9")
    ax.set_xlabel("x [m]"); ax.set_ylabel("p / p∞"); ax.legend(fontsize=7)
    c.figure(fig, f"{deg:g}° cone surface pressure; the shaded band is averaged.")
    return c


def grid_convergence(build, source, tmp, deg=10.0):
    c = Case(f"CFD: grid convergence, {deg:g}° cone at Mach 3",
             "The cone's mean surface pressure (0.5 < x < 0.95) on three meshes of constant refinement ratio "
             "r = 2 (h = 0.04, 0.02, 0.01). Observed order p = ln((f1 − f2)/(f2 − f3))/ln r, Richardson "
             "extrapolation f_ext = f3 + (f3 − f2)/(r^p − 1), Roache's grid convergence index on the fine mesh "
             "GCI = 1.25 |(f3 − f2)/f3|/(r^p − 1). References: the scheme's formal order (2, at least 1 with the "
             "limiter) and the Taylor–Maccoll value for the extrapolated pressure.")
    beta, ref = taylor_maccoll(MACH, math.radians(deg))
    hs = [0.04, 0.02, 0.01]
    f = [cone_pressure(build, source, tmp, deg, h, beta)[0] for h in hs]
    r = 2.0
    if (f[0] - f[1]) * (f[1] - f[2]) <= 0:
        c.notes.append(f"non-monotone convergence: {f}")
        c.below("monotone convergence (sign changes)", 1, 0, "three meshes, constant ratio")
        return c
    p = math.log((f[0] - f[1]) / (f[1] - f[2])) / math.log(r)
    f_ext = f[2] + (f[2] - f[1]) / (r ** p - 1)
    gci = 1.25 * abs((f[2] - f[1]) / f[2]) / (r ** p - 1)
    c.near("observed order of accuracy p", p, 2.0, 0.5, "formal order 2 of the MUSCL scheme (accepted 1 to 3)",
           relative=True)
    c.near("Richardson-extrapolated p_c/p∞", f_ext, ref, 0.01, "Taylor–Maccoll (integrated here)")
    c.below("GCI of the fine mesh", gci, 0.01, "Roache's GCI (safety factor 1.25)")
    c.notes.append("p_c/p∞ on h = 0.04, 0.02, 0.01: " + ", ".join(f"{x:.6f}" for x in f) +
                   f"; Taylor–Maccoll {ref:.6f}.")
    fig, ax = plt.subplots(figsize=(5, 3))
    ax.plot(hs, f, "o-", label="flexflight-cfd")
    ax.plot([0.0], [f_ext], "rs", label="Richardson extrapolation")
    ax.axhline(ref, color="k", lw=0.8, label="Taylor–Maccoll")
    ax.set_xlabel("mesh size h"); ax.set_ylabel("p_c / p∞"); ax.legend(fontsize=7)
    c.figure(fig, "Cone surface pressure against the mesh size.")
    return c


def cases(build):
    import tempfile
    source = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

    def in_temp(f, *args):
        def run(build):
            with tempfile.TemporaryDirectory() as tmp:
                return f(build, source, tmp, *args)
        run.__name__ = f.__name__
        return run
    return [in_temp(wedge), in_temp(cone, 10.0), in_temp(cone, 15.0), in_temp(grid_convergence)]
