"""The flexible-missile findings of the paper (examples/flexible_missile)
through the module: (1) elasticity lengthens the pitch oscillation period,
(2) rigid_bw (centroid moved back) lies closer to the flexible period than
the rigid one, (3) the steady states agree, (4) elastic deformation moves
the aerodynamic centre forward (quasi-static, K q = Q)."""
import math
import os
import shutil
import tempfile
import xml.etree.ElementTree as ET

import numpy as np

import flexflight
from report import Case, plt

NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}


def period_and_steady(r):
    """Mean interval of the upward zero crossings of alpha - alpha_steady over
    the first 2 s (alpha_steady: the mean over the last 0.45 s)."""
    t, a = r["time"], r["body.alpha"]
    steady = a[t >= t[-1] - 0.45].mean()
    x = a - steady
    i = np.nonzero((x[:-1] < 0) & (x[1:] >= 0) & (t[1:] <= 2.0))[0]
    cross = t[i] + (t[i + 1] - t[i]) * (-x[i]) / (x[i + 1] - x[i])
    if len(cross) < 3:
        raise RuntimeError("fewer than 3 angle-of-attack crossings")
    return (cross[-1] - cross[0]) / (len(cross) - 1), len(cross)


def findings(build):
    c = Case("Flexible missile: the paper's dynamic findings",
             "examples/flexible_missile rigid, flexible (16 modes, dynamic) and rigid_bw (centroid 2.00 m) "
             "through the module, Mach 3 at sea level, 3 s, steps of 0.2 ms. Pitch period: the mean interval "
             "of the upward zero crossings of α − α_steady over the first 2 s. References: the paper's "
             "findings (orderings), and for the steady state the rigid run (α within 2 % of the initial α, "
             "speed within 0.1 %).")
    root = os.path.join(build, "examples", "flexible_missile")
    runs = {}
    for name in ("rigid", "flexible", "rigid_bw"):
        s = flexflight.System(os.path.join(root, f"{name}.ssp"))
        runs[name] = s.run(every=5, record=["body.alpha", "body.v_B[1]", "body.omega_B[2]"])
    T = {k: period_and_steady(v)[0] for k, v in runs.items()}
    c.greater("pitch period, flexible", T["flexible"], T["rigid"],
              "paper: elastic deformation lengthens the period (rigid run's period)", "s", "(rigid)")
    c.greater("|T_rigid − T_flexible| − |T_bw − T_flexible|",
              abs(T["rigid"] - T["flexible"]), abs(T["rigid_bw"] - T["flexible"]),
              "paper: rigid_bw's period lies closer to the flexible one", "s", "|T_bw − T_flex|")
    tail = runs["rigid"]["time"][-1] - 2 * T["rigid"]
    mean = lambda r, n: float(r[n][r["time"] >= tail].mean())
    a0 = abs(runs["rigid"]["body.alpha"][0])
    c.near("steady α, flexible", mean(runs["flexible"], "body.alpha"), mean(runs["rigid"], "body.alpha"),
           0.02 * a0, "rigid run's steady α (tolerance 2 % of the initial α)", "rad", relative=False)
    u = mean(runs["rigid"], "body.v_B[1]")
    for k in ("flexible", "rigid_bw"):
        c.near(f"steady speed u, {k}", mean(runs[k], "body.v_B[1]"), u, 1e-3, "rigid run's steady u", "m/s")
    c.notes.append("Periods: " + ", ".join(f"{k} {v:.6f} s" for k, v in T.items()) +
                   f"; flexible/rigid − 1 = {100 * (T['flexible'] / T['rigid'] - 1):+.2f} %.")
    fig, ax = plt.subplots(figsize=(7, 3))
    for k, r in runs.items():
        sel = r["time"] <= 1.0
        ax.plot(r["time"][sel], np.degrees(r["body.alpha"][sel]), lw=0.8, label=f"{k} (T = {T[k]:.4f} s)")
    ax.set_xlabel("t [s]"); ax.set_ylabel("α [deg]"); ax.legend(fontsize=7)
    c.figure(fig, "Angle of attack of the three systems over the first second.")
    return c


def static_system(build, tmp):
    """flexible.ssd without RigidBody: Flow (strip, 16 modes) and Modal
    (static) in a loop, Flow's motion inputs free (start values)."""
    src = os.path.join(build, "examples", "flexible_missile", "flexible")
    tree = ET.parse(os.path.join(src, "SystemStructure.ssd"))
    system = tree.getroot().find("ssd:System", NS)
    elements = system.find("ssd:Elements", NS)
    for comp in list(elements):
        if comp.get("name") == "body":
            elements.remove(comp)
        else:
            comp.set("source", os.path.join(src, comp.get("source")))
    conns = system.find("ssd:Connections", NS)
    for con in list(conns):
        if "body" in (con.get("startElement"), con.get("endElement")):
            conns.remove(con)
    shutil.copy(os.path.join(src, "flexible.ssv"), tmp)
    path = os.path.join(tmp, "static.ssd")
    tree.write(path, xml_declaration=True, encoding="UTF-8")
    return path


def aerodynamic_centre(build):
    c = Case("Flexible missile: aerodynamic centre, rigid and elastic (quasi-static)",
             "Flow (strip model) + Modal (static: K q = Q, 16 modes) of the flexible system through the module, "
             "without RigidBody: the body held at α = ±0.5° at Mach 3, sea level. x_ac = x_cg + ΔM_y/ΔF_z from "
             "the two incidences; rigid: n_modes = 0. Reference: the paper's finding (the aerodynamic centre "
             "moves forward, the static margin shrinks).")
    with tempfile.TemporaryDirectory() as tmp:
        path = static_system(build, tmp)
        V = 3.0 * math.sqrt(1.4 * 287.05287 * 288.15)
        x_ac = {}
        for label, n in (("rigid", 0), ("elastic", 16)):
            s = flexflight.System(path)
            x_cg = s["flow.x_cg"]
            s.set({"modal.static": True, "flow.n_modes": n, "modal.n_modes": max(n, 1)})
            F, M = [], []
            for alpha in (math.radians(-0.5), math.radians(0.5)):
                s.set({"flow.v_B[1]": V * math.cos(alpha), "flow.v_B[2]": 0.0, "flow.v_B[3]": V * math.sin(alpha),
                       "flow.quat[1]": 1.0, "flow.quat[2]": 0.0, "flow.quat[3]": 0.0, "flow.quat[4]": 0.0})
                r = s.run(stop=1e-3, step=1e-3, record=["flow.F_B[3]", "flow.M_B[2]"])
                F.append(r["flow.F_B[3]"][-1]); M.append(r["flow.M_B[2]"][-1])
            x_ac[label] = x_cg + (M[1] - M[0]) / (F[1] - F[0])
    c.greater("x_ac rigid − x_ac elastic (forward shift)", x_ac["rigid"], x_ac["elastic"],
              "paper: elastic deformation moves the aerodynamic centre forward", "m", "(elastic x_ac)")
    c.notes.append(f"x_ac from the nose: rigid {x_ac['rigid']:.5f} m, elastic {x_ac['elastic']:.5f} m "
                   f"({1e3 * (x_ac['rigid'] - x_ac['elastic']):.1f} mm forward); x_cg {x_cg:.4f} m.")
    return c


def cases(build):
    return [findings, aerodynamic_centre]
