"""Beam and modal structure: the free-free Euler–Bernoulli frequencies of a
uniform beam from flexflight-beam-modes (a CLI-only case) against
cos(βL) cosh(βL) = 1 solved here, and the Modal FMU's step response and
static solution (through the module) against the oscillator's closed form."""
import math
import os
import subprocess
import tempfile

import numpy as np

import flexflight
from report import Case, plt

# A solid steel rod, r = 40 mm, L = 3 m.
E, RHO, NU, RADIUS, LENGTH = 200e9, 7850.0, 0.3, 0.04, 3.0


def free_free_beta_l(n):
    """n-th root of cos x cosh x = 1 (as cos x - 1/cosh x = 0), by bisection."""
    f = lambda x: math.cos(x) - 1.0 / math.cosh(x)
    a, b = (n + 0.5) * math.pi - 0.5, (n + 0.5) * math.pi + 0.5
    for _ in range(200):
        mid = 0.5 * (a + b)
        if (f(mid) < 0) == (f(a) < 0):
            a = mid
        else:
            b = mid
    return 0.5 * (a + b)


def read_modes(path):
    modes = []
    with open(path) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "mode":
                kv = dict(zip(w[2::2], w[3::2]))
                modes.append({"frequency": float(kv["frequency"]), "kind": kv.get("kind", "other")})
    return modes


def beam_description(path):
    A, I = math.pi * RADIUS ** 2, math.pi * RADIUS ** 4 / 4
    G = E / (2 * (1 + NU))
    sec = [E * A, G * 2 * I, E * I, E * I, 0.9 * G * A, 0.9 * G * A, RHO * A, RHO * 2 * I, 0.0, 0.0]
    with open(path, "w") as f:
        f.write("flexflight-beam 1\ntitle uniform steel rod (validation)\ntheory euler-bernoulli\n")
        for s in (0.0, LENGTH):
            f.write("station " + " ".join(repr(x) for x in [s] + sec) + "\n")
    return E * I, RHO * A


def rod_modes(build, tmp):
    """The rod's modal file by flexflight-beam-modes (40 elements, 8 modes)."""
    beam, modal = os.path.join(tmp, "rod.beam"), os.path.join(tmp, "rod.modal")
    EI, m = beam_description(beam)
    subprocess.run([os.path.join(build, "fmu_modal", "flexflight-beam-modes"), beam, "-o", modal,
                    "--modes", "8", "--elements", "40", "-q"], check=True, capture_output=True)
    return EI, m, modal


def free_free(build, tmp):
    c = Case("Beam: free-free Euler–Bernoulli frequencies",
             f"flexflight-beam-modes on a uniform solid steel rod (r = {RADIUS * 1e3:.0f} mm, L = {LENGTH} m, "
             "E = 200 GPa, ρ = 7850 kg/m³, no rotary inertia), 40 elements. Reference: "
             "ω_n = (β_n L)² √(EI/(m L⁴)), β_n L the roots of cos βL cosh βL = 1 found here by bisection.")
    EI, m, modal = rod_modes(build, tmp)
    bend = [x["frequency"] for x in read_modes(modal) if x["kind"] == "bending_z"]
    ns, fe, an = [], [], []
    for n in (1, 2, 3):
        bl = free_free_beta_l(n)
        ref = bl * bl * math.sqrt(EI / (m * LENGTH ** 4)) / (2 * math.pi)
        c.near(f"bending mode {n} frequency (pitch plane)", bend[n - 1], ref, 1e-4,
               f"Euler–Bernoulli free-free, β{n}L = {bl:.4f}", "Hz")
        ns.append(n); fe.append(bend[n - 1]); an.append(ref)
    fig, ax = plt.subplots(figsize=(5, 3))
    ax.plot(ns, an, "ko", mfc="none", ms=9, label="closed form")
    ax.plot(ns, fe, "r+", ms=9, label="flexflight-beam-modes")
    ax.set_xlabel("mode"); ax.set_ylabel("frequency [Hz]"); ax.legend(fontsize=7)
    c.figure(fig, "Free-free bending frequencies of the uniform rod.")
    return c


def modal_fmu(build, modal):
    c = Case("Modal FMU: step response and static solution",
             "Modal.fmu alone through the module with the rod's modal file (first mode, mass-normalised), "
             "damping ratio ζ = 0.05, a constant generalised force Q = 2 (input start value), 0.2 s in steps "
             "of 1 ms; then static = true. Reference: q(t) = Q/ω² (1 − e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t)), "
             "static q = Q/ω² (the paper's Eq. 12 and 13 for one mode).")
    s = flexflight.System(os.path.join(build, "fmus", "Modal.fmu"))
    zeta, Q = 0.05, 2.0
    s.set({"Modal.modal_file": modal, "Modal.n_modes": 1, "Modal.file_damping": False,
           "Modal.damping_ratio[1]": zeta, "Modal.modal.Q[1]": Q})
    f1 = read_modes(modal)[0]["frequency"]
    w = 2 * math.pi * f1
    r = s.run(stop=0.2, step=1e-3, record=["Modal.modal.q[1]"])
    t, q = r["time"], r["Modal.modal.q[1]"]
    wd, sig = w * math.sqrt(1 - zeta ** 2), zeta * w
    ref = Q / w ** 2 * (1 - np.exp(-sig * t) * (np.cos(wd * t) + sig / wd * np.sin(wd * t)))
    c.below("max |q − q_ref| / (Q/ω²)", float(np.max(np.abs(q - ref))) * w ** 2 / Q, 1e-9,
            "closed-form step response of the damped oscillator")
    s.set("Modal.static", True)
    rs = s.run(stop=0.01, step=1e-3, record=["Modal.modal.q[1]"])
    c.near("static q", float(rs["Modal.modal.q[1]"][-1]), Q / w ** 2, 1e-12, "K q = Q with K = ω² (Eq. 13)")
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.plot(t, q, label="Modal FMU")
    ax.plot(t[::3], ref[::3], "k.", ms=2, label="closed form")
    ax.axhline(Q / w ** 2, color="g", lw=0.8, label="static Q/ω²")
    ax.set_xlabel("t [s]"); ax.set_ylabel("q₁"); ax.legend(fontsize=7)
    c.figure(fig, "Step response of the rod's first mode.")
    return c


def cases(build):
    def beam(build):
        with tempfile.TemporaryDirectory() as tmp:
            return free_free(build, tmp)

    def modal(build):
        with tempfile.TemporaryDirectory() as tmp:
            return modal_fmu(build, rod_modes(build, tmp)[2])
    return [beam, modal]
