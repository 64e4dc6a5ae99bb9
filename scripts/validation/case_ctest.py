"""The validation tests that live below the FMI level (libraries driven by
C++ GoogleTest programs, their references computed in the tests, see each
file's header), run here through CTest so that the report holds every
validation case: one row per test case, with the figures they print."""
import os
import re
import subprocess
import tempfile
import xml.etree.ElementTree as ET

from report import Case

# CTest name: (source, what it checks against what)
LIBRARY_TESTS = {
    "rigidbody_validation": ("tests/rigidbody/", "6-DOF library: torque-free top, Dzhanibekov, ballistic parabola, attitude kinematics at tight tolerances"),
    "flow_linear_theory": ("tests/flow/test_linear_theory.cpp", "the 6-DOF equations with the coefficient model against McCoy's linear theory (RK4 in arc length), with Magnus terms"),
    "modal_validation": ("tests/modal/", "beam finite elements: Euler–Bernoulli and Timoshenko frequencies, cantilever static deflection, modal summation against the static FE answer, the AIM-7 beam"),
    "aeroelastic_divergence": ("tests/aeroelastic/test_divergence.cpp", "torsional divergence of a clamped wing by the modal approach against q_D = GJ/(e c a) (π/2ℓ)²"),
    "aeroelastic_missile_static": ("tests/aeroelastic/test_missile_static.cpp", "AIM-7 static aeroelastic slopes: the aerodynamic centre moves forward, K → ∞ recovers the rigid slopes"),
    "cfd_order": ("tests/cfd/test_order.cpp", "supersonic vortex (exact solution) on three meshes: observed order of accuracy"),
    "cfd_bdf2": ("tests/cfd/test_bdf2.cpp", "BDF2 dual time stepping: a convected density pulse, observed order in time"),
    "cfd_ale_gcl": ("tests/cfd/test_ale_gcl.cpp", "moving and deforming mesh: free-stream preservation (discrete GCL) to round-off"),
    "cfd_ale_translation": ("tests/cfd/test_ale_translation.cpp", "a translating mesh keeps the fixed-mesh steady wedge solution"),
    "cfd_surface_loads": ("tests/cfd/test_surface_loads.cpp", "wall loads: closed body under uniform pressure, Q_i against swept volumes"),
    "motion_modal_deformation": ("tests/motion/test_modal_deformation.cpp", "modal surface displacement reproduces Σ Φ_i q_i at the beam nodes"),
    "flow_cfd": ("tests/flow/test_flow_cfd.cpp", "Flow FMU with model = cfd: steady loads equal the CFD solver's own"),
    "flow_cfd_pitch": ("tests/flow/test_flow_cfd_pitch.cpp", "Flow FMU with model = cfd: pitch damping of a cone-cylinder"),
    "flow_arl_case": ("tests/flow/test_arl_case.cpp", "the default case end to end: initial alignment, epicyclic figures"),
}

FIGURE = re.compile(r"\d")


def run_ctest(build):
    with tempfile.TemporaryDirectory() as tmp:
        junit = os.path.join(tmp, "ctest.xml")
        names = "|".join(LIBRARY_TESTS)
        subprocess.run(["ctest", "--test-dir", build, "-R", f"^({names})$", "-j", str(os.cpu_count() or 2),
                        "--output-junit", junit, "--timeout", "600",
                        "--test-output-size-passed", "1000000", "--test-output-size-failed", "1000000"], capture_output=True, text=True)
        if not os.path.exists(junit):
            raise RuntimeError("ctest wrote no results (is the build complete?)")
        return {tc.get("name"): tc for tc in ET.parse(junit).getroot().iter("testcase")}


def cases(build):
    results = {}

    def one(name):
        def run(build):
            if not results:
                results.update(run_ctest(build))
            src, what = LIBRARY_TESTS[name]
            c = Case(f"C++ validation test {name}",
                     f"{what}. References computed in {src} (see its header); run by CTest.")
            tc = results.get(name)
            if tc is None:
                c.failure = f"ctest did not run {name} (not built?)"
                return c
            out = tc.findtext("system-out") or ""
            c.seconds = float(tc.get("time", 0))
            for m in re.finditer(r"^\[\s+(OK|FAILED|SKIPPED)\s+\] (\S+) \((\d+) ms\)", out, re.M):
                status, test = m.group(1), m.group(2)
                c.checks.append(_row(test, status, src))
            if not c.checks:  # not a GoogleTest program: the test's own verdict
                c.checks.append(_row(name, "OK" if tc.get("status") == "run" else "FAILED", src))
            figures = [l.strip() for l in out.splitlines()
                       if l.strip() and (not l.startswith("[") or l.startswith("[measured]")) and FIGURE.search(l)
                       and len(l) < 400 and not l.startswith("Running main")]
            c.notes.extend(figures[:30])
            return c
        run.__name__ = name
        return run
    return [one(n) for n in LIBRARY_TESTS]


def _row(test, status, src):
    from report import Check
    words = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", " ", test.split(".")[-1]).lower()
    return Check(f"{test.split('.')[0]}: {words}", f"assertions of {src}", "all pass", status.lower(), "–",
                 "as in the test", status in ("OK", "SKIPPED"))
