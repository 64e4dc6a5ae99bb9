"""Rigid body (the RigidBody FMU alone through the module): the torque-free
axisymmetric top against its closed form, the Dzhanibekov body against the
conservation of energy and angular momentum, the ballistic drop in vacuum
against the parabola."""
import os

import numpy as np

import flexflight
from report import Case, plt


def quat_to_matrix(q):
    """R(q) with v_I = R v_B; q = (w, x, y, z) scalar first, one row per time."""
    w, x, y, z = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], -2)


def body(build, **values):
    s = flexflight.System(os.path.join(build, "fmus", "RigidBody.fmu"))
    p = s.parameters()
    tight = {"RigidBody.rtol": 1e-12, "RigidBody.atol": 1e-12}
    s.set({k: v for k, v in tight.items() if k in p})   # when the FMU has these tolerances
    s.set({f"RigidBody.{k}": v for k, v in values.items()})
    return s


def vec(r, name):
    return np.stack([r[f"RigidBody.{name}[{i}]"] for i in range(1, 4)], -1)


def top(build):
    c = Case("Rigid body: torque-free axisymmetric top",
             "RigidBody.fmu alone, no loads, g = 0; Ixx = 0.2, Iyy = Izz = 1 kg m², ω0 = (10, 1, 0) rad/s, "
             "2 s in steps of 10 ms. Closed form (Euler's equations of an axisymmetric body): p = p0, "
             "q + i r = (q0 + i r0) exp(i λ t) with λ = p0 (Ixx − It)/It; the axis precesses about the "
             "constant angular momentum H at |H|/It.")
    Ix, It, w0 = 0.2, 1.0, np.array([10.0, 1.0, 0.0])
    s = body(build, Ixx=Ix, Iyy=It, Izz=It, g=0.0, **{f"omega_B0[{i + 1}]": w0[i] for i in range(3)})
    r = s.run(stop=2.0, step=0.01, record=["RigidBody.omega_B[*]", "RigidBody.quat[*]"])
    t, w = r["time"], vec(r, "omega_B")
    lam = w0[0] * (Ix - It) / It
    z = (w0[1] + 1j * w0[2]) * np.exp(1j * lam * t)
    ref = np.stack([np.full_like(t, w0[0]), z.real, z.imag], -1)
    err = np.max(np.linalg.norm(w - ref, axis=1)) / np.linalg.norm(w0)
    c.below("max |ω_B − ω_closed form| / |ω0| over 2 s", err, 1e-6,
            "closed form of Euler's equations (axisymmetric, torque-free)")
    q = np.stack([r[f"RigidBody.quat[{i}]"] for i in range(1, 5)], -1)
    R = quat_to_matrix(q)
    I = np.diag([Ix, It, It])
    H = np.einsum("nij,jk,nk->ni", R, I, w)
    c.below("max |H_I(t) − H_I(0)| / |H|", np.max(np.linalg.norm(H - H[0], axis=1)) / np.linalg.norm(H[0]),
            1e-6, "conservation of angular momentum (inertial axes)")
    axis = R[:, :, 0]
    h = H[0] / np.linalg.norm(H[0])
    e1 = np.cross(h, [0.0, 0.0, 1.0]); e1 /= np.linalg.norm(e1)
    e2 = np.cross(h, e1)
    phi = np.unwrap(np.arctan2(axis @ e2, axis @ e1))
    rate = np.polyfit(t, phi, 1)[0]
    c.near("precession rate of the axis about H", abs(rate), np.linalg.norm(H[0]) / It, 1e-6,
           "closed form |H| / It", "rad/s")
    cone = np.degrees(np.arccos(axis @ h))
    c.below("variation of the cone angle (axis to H)", np.ptp(cone), 1e-6,
            "closed form: constant, cos θ = Ixx p0 / |H|", "deg")
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.plot(t, w[:, 1], label="q (FMU)")
    ax.plot(t, w[:, 2], label="r (FMU)")
    ax.plot(t[::8], ref[::8, 1], "k.", ms=3, label="closed form")
    ax.plot(t[::8], ref[::8, 2], "k.", ms=3)
    ax.set_xlabel("t [s]"); ax.set_ylabel("rate [rad/s]"); ax.legend(fontsize=7)
    c.figure(fig, "Transverse body rates of the top against the closed form.")
    return c


def dzhanibekov(build):
    c = Case("Rigid body: Dzhanibekov (intermediate-axis) flip",
             "RigidBody.fmu alone, no loads, g = 0; I = diag(1, 2, 3) kg m², ω0 = (1e-3, 5, 1e-3) rad/s "
             "(near the unstable intermediate axis), 30 s in steps of 10 ms. No closed form is needed: "
             "the rotational kinetic energy and the angular momentum (magnitude and inertial vector) "
             "are conserved, and ω_y must reverse (flip) repeatedly.")
    I, w0 = np.diag([1.0, 2.0, 3.0]), np.array([1e-3, 5.0, 1e-3])
    s = body(build, Ixx=1.0, Iyy=2.0, Izz=3.0, g=0.0, **{f"omega_B0[{i + 1}]": w0[i] for i in range(3)})
    r = s.run(stop=30.0, step=0.01, record=["RigidBody.omega_B[*]", "RigidBody.quat[*]"])
    t, w = r["time"], vec(r, "omega_B")
    q = np.stack([r[f"RigidBody.quat[{i}]"] for i in range(1, 5)], -1)
    T = 0.5 * np.einsum("ni,ij,nj->n", w, I, w)
    Hb = w @ I
    H = np.einsum("nij,nj->ni", quat_to_matrix(q), Hb)
    c.below("max |T(t) − T(0)| / T(0)", np.max(np.abs(T - T[0])) / T[0], 1e-6, "conservation of energy")
    c.below("max ||H|(t) − |H|(0)| / |H|(0)",
            np.max(np.abs(np.linalg.norm(Hb, axis=1) - np.linalg.norm(Hb[0]))) / np.linalg.norm(Hb[0]),
            1e-6, "conservation of |H| (body axes)")
    c.below("max |H_I(t) − H_I(0)| / |H|", np.max(np.linalg.norm(H - H[0], axis=1)) / np.linalg.norm(H[0]),
            1e-6, "conservation of the inertial angular momentum vector")
    flips = int(np.sum(np.diff(np.sign(w[:, 1])) != 0))
    c.greater("sign changes of ω_y in 30 s", flips, 1, "Dzhanibekov effect: the intermediate axis is unstable",
              what_other="(at least 2)")
    fig, ax = plt.subplots(figsize=(6, 3))
    for i, n in enumerate("pqr"):
        ax.plot(t, w[:, i], label=n)
    ax.set_xlabel("t [s]"); ax.set_ylabel("rate [rad/s]"); ax.legend(fontsize=7)
    c.figure(fig, "Body rates of the Dzhanibekov body: repeated flips about the intermediate axis.")
    return c


def drop(build):
    c = Case("Rigid body: ballistic flight in vacuum",
             "RigidBody.fmu alone, no loads, g = 9.80665 m/s² along +z (down); r0 = (0, 0, −100) m, "
             "v0 = (50, 0, −20) m/s, 4 s in steps of 10 ms. Reference: r(t) = r0 + v0 t + ½ g t² e_z. "
             "(Every rigid-body case sets the FMU's CVODE rtol = atol = 1e-12 where it has them; the position "
             "error grows in proportion to rtol and to the number of communication steps, each of which "
             "restarts the integrator: 8e-6 m at rtol 1e-10 here.)")
    g, r0, v0 = 9.80665, np.array([0.0, 0.0, -100.0]), np.array([50.0, 0.0, -20.0])
    values = {"g": g}
    values.update({f"r_I0[{i + 1}]": r0[i] for i in range(3)})
    values.update({f"v_I0[{i + 1}]": v0[i] for i in range(3)})
    s = body(build, **values)
    r = s.run(stop=4.0, step=0.01, record=["RigidBody.r_I[*]", "RigidBody.v_I[*]"])
    t, x, v = r["time"], vec(r, "r_I"), vec(r, "v_I")
    ez = np.array([0.0, 0.0, 1.0])
    x_ref = r0 + np.outer(t, v0) + 0.5 * g * np.outer(t * t, ez)
    v_ref = v0 + g * np.outer(t, ez)
    c.below("max |r − r_ref|", np.max(np.linalg.norm(x - x_ref, axis=1)), 1e-6, "the parabola (closed form)", "m")
    c.below("max |v − v_ref|", np.max(np.linalg.norm(v - v_ref, axis=1)), 1e-6, "closed form v0 + g t e_z", "m/s")
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.plot(x[:, 0], -x[:, 2], label="FMU")
    ax.plot(x_ref[::20, 0], -x_ref[::20, 2], "k.", ms=4, label="closed form")
    ax.set_xlabel("x [m]"); ax.set_ylabel("height −z [m]"); ax.legend(fontsize=7)
    c.figure(fig, "Trajectory in vacuum against the parabola.")
    return c


def cases(build):
    return [top, dzhanibekov, drop]
