"""Projectile linear theory (McCoy, Modern Exterior Ballistics, ch. 10)
against the coupled 6-DOF: the ARL system (RigidBody + Flow through the
module) flown with a coefficient table of constant coefficients written
here, g = 0 and constant density, so the theory's assumptions hold. The
complex yaw xi(s) is fitted with two damped exponentials (Prony) and
compared with the theory's fast and slow modes."""
import math
import os
import tempfile

import numpy as np

import flexflight
from report import Case, plt
from case_rigid_body import quat_to_matrix

# Constant coefficients of the kind of the ARL finner at Mach 3 (per radian).
COEFFS = dict(CX0=0.33, CX2=0.0, CNa=6.8, Cma=-8.7, Cmq=-110.0, Cld=0.0, CNpa=0.0, Cmpa=0.0)


def mccoy(m, Ix, Iy, d, S, rho, p0, V0, k):
    """Fast and slow roots l + i f (per metre): McCoy's formulas in the
    coefficient model's conventions (CL_alpha = CNa - CX0, CD = CX0)."""
    rs = rho * S / (2 * m)
    P = Ix * p0 / (Iy * V0)
    M = rho * S * d * k["Cma"] / (2 * Iy)
    H = rs * (k["CNa"] - 2 * k["CX0"] - m * d * d / Iy * k["Cmq"])
    T = rs * (k["CNa"] - k["CX0"] + m * d * d / Ix * k["Cmpa"])
    D = math.sqrt(P * P - 4 * M)
    return [complex(-(H - P * (2 * T - H) / D) / 2, (P + D) / 2),
            complex(-(H + P * (2 * T - H) / D) / 2, (P - D) / 2)]


def prony(xi, h):
    """xi[n+2] + a1 xi[n+1] + a0 xi[n] = 0 by least squares; roots as l + i f."""
    A = np.stack([xi[1:-1], xi[:-2]], 1)
    a = np.linalg.lstsq(A, -xi[2:], rcond=None)[0]
    disc = np.sqrt(a[0] * a[0] - 4 * a[1] + 0j)
    r = sorted([np.log((-a[0] + disc) / 2) / h, np.log((-a[0] - disc) / 2) / h], key=lambda z: -z.imag)
    return r


def isa_sea_level():
    R, gamma, T0, p0 = 287.05287, 1.4, 288.15, 101325.0   # ISA 1976 at 0 m
    return p0 / (R * T0), math.sqrt(gamma * R * T0)


def linear_theory(build):
    c = Case("Projectile linear theory: epicyclic frequencies and damping",
             "ARL system (RigidBody + Flow, Gauss–Seidel, step 10 µs) through the module, 120 m of flight, "
             "with a constant-coefficient table (CX0 0.33, CNα 6.8, Cmα −8.7, Cmq −110; Clp = −CX0 Ix/(m d²) so "
             "that p d/V stays constant), g = 0, at sea level; small yaw (body axis 0.17° off the velocity, "
             "rates (2500, 4, −2) rad/s). Mass, inertia and caliber are the case's (read from the system). "
             "The complex yaw ξ(s) is fitted by Prony's method on a 0.1 m arc-length grid.")
    ssp = os.path.join(build, "examples", "arl_finner", "arl_finner.ssp")
    s = flexflight.System(ssp)
    m, Ix, Iy, d = s["body.mass"], s["body.Ixx"], s["body.Iyy"], s["flow.d_ref"]
    S = math.pi * d * d / 4
    rho, a = isa_sea_level()
    V0, p0, tilt = 3.0 * a, 2500.0, 0.003
    k = dict(COEFFS)
    k["Clp"] = -k["CX0"] * Ix / (m * d * d)
    with tempfile.TemporaryDirectory() as tmp:
        table = os.path.join(tmp, "constant_coefficients.csv")
        cols = ["mach", "CX0", "CX2", "CNa", "Cma", "Cmq", "Clp", "Cld", "CNpa", "Cmpa", "xcp"]
        xcp = s["flow.x_ref"] / d - k["Cma"] / k["CNa"]   # centre of pressure [calibers], informative
        with open(table, "w") as f:
            f.write(",".join(cols) + "\n")
            for mach in (0.5, 5.0):
                row = dict(k, mach=mach, xcp=xcp)
                f.write(",".join(repr(row[cn]) for cn in cols) + "\n")
        s.set({"flow.coefficients_file": table, "flow.x_ref": s["flow.x_cg"], "flow.h0": 0.0,
               "body.g": 0.0,
               "body.v_I0[1]": V0 * math.cos(tilt), "body.v_I0[2]": 0.0, "body.v_I0[3]": -V0 * math.sin(tilt),
               "body.euler0[1]": 0.0, "body.euler0[2]": 0.0, "body.euler0[3]": 0.0,
               "body.omega_B0[1]": p0, "body.omega_B0[2]": 4.0, "body.omega_B0[3]": -2.0,
               "body.r_I0[1]": 0.0, "body.r_I0[2]": 0.0, "body.r_I0[3]": 0.0})
        r = s.run(stop=0.122, record=["body.v_I[*]", "body.quat[*]", "body.omega_B[1]"])
    t = r["time"]
    v = np.stack([r[f"body.v_I[{i}]"] for i in range(1, 4)], -1)
    q = np.stack([r[f"body.quat[{i}]"] for i in range(1, 5)], -1)
    V = np.linalg.norm(v, axis=1)
    e = quat_to_matrix(q)[:, :, 0]
    u = v / V[:, None]
    xi = (u[:, 1] - e[:, 1]) + 1j * (u[:, 2] - e[:, 2])
    s_arc = np.concatenate([[0.0], np.cumsum(0.5 * (V[1:] + V[:-1]) * np.diff(t))])
    h = 0.1
    grid = np.arange(0.0, 120.0 + 1e-9, h)
    if s_arc[-1] < grid[-1]:
        raise RuntimeError(f"the flight covered {s_arc[-1]:.1f} m only, 120 m needed")
    xg = np.interp(grid, s_arc, xi.real) + 1j * np.interp(grid, s_arc, xi.imag)
    fit = prony(xg, h)
    ref = mccoy(m, Ix, Iy, d, S, rho, p0, V0, k)
    drift = (r["body.omega_B[1]"][-1] / V[-1]) / (p0 / V[0]) - 1
    c.below("max yaw |ξ| (small-yaw assumption)", float(np.max(np.abs(xi))), 0.02, "linear theory's premise", "rad")
    c.below("drift of p d / V over the flight", abs(drift), 1e-3, "constant by the choice of Clp")
    for i, name in enumerate(["fast", "slow"]):
        c.near(f"{name} mode frequency f", fit[i].imag, ref[i].imag, 0.01,
               "McCoy: f = (P ± √(P² − 4M))/2, from the coefficients", "rad/m")
        c.near(f"{name} mode damping rate λ", fit[i].real, ref[i].real, 0.05,
               "McCoy: λ = −(H ∓ P(2T − H)/√(P² − 4M))/2", "1/m")
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot(np.degrees(xg.real), np.degrees(xg.imag), lw=0.7, label="6-DOF (FMUs)")
    K = np.linalg.lstsq(np.stack([np.exp(ref[0] * grid), np.exp(ref[1] * grid)], 1), xg, rcond=None)[0]
    model = K[0] * np.exp(ref[0] * grid) + K[1] * np.exp(ref[1] * grid)
    ax.plot(np.degrees(model.real[::3]), np.degrees(model.imag[::3]), "k.", ms=1.5,
            label="linear theory (amplitudes fitted)")
    ax.set_xlabel("ξ horizontal [deg]"); ax.set_ylabel("ξ vertical [deg]"); ax.set_aspect("equal")
    ax.legend(fontsize=7)
    c.figure(fig, "Complex yaw over 120 m: the coupled 6-DOF against the two-mode linear-theory solution "
                  "(roots from the theory, only the two complex amplitudes fitted).")
    return c


def cases(build):
    return [linear_theory]
