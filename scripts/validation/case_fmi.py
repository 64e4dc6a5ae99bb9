"""Reference-FMU-style checks of our test FMUs (as the Modelica Reference
FMUs are checked): every FMU's modelDescription.xml against the FMI 2.0
schema, a run as shipped (its DefaultExperiment, through the module), and
the outputs against a closed-form solution computed here."""
import math
import os
import subprocess
import tempfile
import zipfile

import numpy as np

import flexflight
from report import Case, plt

PHYSICS = ["RigidBody", "Flow", "Modal"]
TEST_FMUS = ["Oscillator", "Lag", "Gain", "Mass", "Faulty"]


def schema_checks(build, shared):
    c = Case("FMI: modelDescription.xml of every FMU against the FMI 2.0 schema",
             "xmllint --schema fmi2ModelDescription.xsd (../shared/schemas/fmi2) on the modelDescription.xml "
             "inside each built .fmu; then each FMU run as shipped (DefaultExperiment) through the module.")
    xsd = os.path.join(shared, "schemas", "fmi2", "fmi2ModelDescription.xsd")
    names = PHYSICS + TEST_FMUS
    if not os.path.exists(xsd):
        c.notes.append(f"schema check skipped: {xsd} is absent (../shared not checked out)")
    with tempfile.TemporaryDirectory() as tmp:
        for n in names:
            fmu = os.path.join(build, "fmus", f"{n}.fmu")
            if os.path.exists(xsd):
                md = os.path.join(tmp, f"{n}.xml")
                with zipfile.ZipFile(fmu) as z, open(md, "wb") as f:
                    f.write(z.read("modelDescription.xml"))
                p = subprocess.run(["xmllint", "--noout", "--schema", xsd, md], capture_output=True, text=True)
                c.below(f"{n}: schema violations", 0 if p.returncode == 0 else 1, 0,
                        "FMI 2.0 XSD (xmllint exit code)")
            s = flexflight.System(fmu)
            r = s.run()
            finite = all(np.all(np.isfinite(v)) for k, v in r.items() if isinstance(v, np.ndarray) and v.dtype.kind == "f")
            c.below(f"{n}: run as shipped, non-finite outputs", 0 if finite else 1, 0,
                    f"DefaultExperiment to t = {r['time'][-1]:g} s, {len(r['time'])} points")
    return c


def closed_forms(build):
    c = Case("FMI: test FMUs against closed-form solutions",
             "Each test FMU alone through the module, inputs held at start values. References: "
             "Oscillator m x″ + c x′ + k x = 0 (underdamped closed form, its RK4 at 10 substeps); "
             "Lag x′ = (g u − x)/τ (exact exponential); Gain y = k u + b, n_out = n_in + 1; "
             "Mass m x″ = −k x + k_c (x_in − x) (harmonic closed form).")
    fmus = os.path.join(build, "fmus")
    # Oscillator with its shipped parameters (read, not assumed).
    s = flexflight.System(os.path.join(fmus, "Oscillator.fmu"))
    m, cc, k, x0, v0 = (s[f"Oscillator.{n}"] for n in ("m", "c", "k", "x0", "v0"))
    r = s.run(stop=10.0, step=0.01, record=["Oscillator.x", "Oscillator.v"])
    t = r["time"]
    w0, z = math.sqrt(k / m), cc / (2 * math.sqrt(k * m))
    wd, sg = w0 * math.sqrt(1 - z * z), z * w0
    x_ref = np.exp(-sg * t) * (x0 * np.cos(wd * t) + (v0 + sg * x0) / wd * np.sin(wd * t))
    c.below("Oscillator: max |x − x_ref| / |x0|", float(np.max(np.abs(r["Oscillator.x"] - x_ref)) / abs(x0)), 1e-7,
            "closed form of the damped oscillator")
    fig, ax = plt.subplots(figsize=(6, 3))
    ax.plot(t, r["Oscillator.x"], label="Oscillator FMU")
    ax.plot(t[::15], x_ref[::15], "k.", ms=3, label="closed form")
    ax.set_xlabel("t [s]"); ax.set_ylabel("x [m]"); ax.legend(fontsize=7)
    c.figure(fig, "The export layer's test FMU against the closed form.")
    # Lag: exact for a held input, at any step.
    s = flexflight.System(os.path.join(fmus, "Lag.fmu"))
    s.set({"Lag.tau": 0.2, "Lag.g": 2.0, "Lag.x0": -1.0, "Lag.u": 1.5})
    for h in (0.01, 0.125):
        r = s.run(stop=1.0, step=h, record=["Lag.x"])
        ref = 3.0 + (-1.0 - 3.0) * np.exp(-r["time"] / 0.2)
        c.below(f"Lag (step {h} s): max |x − x_ref|", float(np.max(np.abs(r["Lag.x"] - ref))), 1e-12,
                "exact exponential g u + (x0 − g u) e^(−t/τ)")
    s = flexflight.System(os.path.join(fmus, "Gain.fmu"))
    s.set({"Gain.k": 2.5, "Gain.b": 0.25, "Gain.u": 3.0, "Gain.n_in": 4})
    r = s.run(stop=0.1, step=0.01)
    c.near("Gain: y", float(r["Gain.y"][-1]), 2.5 * 3.0 + 0.25, 1e-15, "y = k u + b", "mm")
    c.near("Gain: n_out", float(r["Gain.n_out"][-1]), 5.0, 0.0, "n_in + 1", relative=False)
    s = flexflight.System(os.path.join(fmus, "Mass.fmu"))
    mm, kw, kc, xin = 2.0, 30.0, 10.0, 0.1
    s.set({"Mass.m": mm, "Mass.k": kw, "Mass.kc": kc, "Mass.x0": 0.0, "Mass.v0": 0.5, "Mass.x_in": xin})
    r = s.run(stop=2.0, step=0.01, record=["Mass.x"])
    w = math.sqrt((kw + kc) / mm)
    xe = kc * xin / (kw + kc)
    ref = xe + (0.0 - xe) * np.cos(w * r["time"]) + 0.5 / w * np.sin(w * r["time"])
    c.below("Mass: max |x − x_ref|", float(np.max(np.abs(r["Mass.x"] - ref))), 1e-8,
            "harmonic closed form about x_e = k_c x_in/(k + k_c)", "m")
    return c


def cases(build):
    shared = os.environ.get("FF_SHARED_DIR") or os.path.join(
        os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))), "shared")
    return [lambda b: schema_checks(b, shared), closed_forms]
