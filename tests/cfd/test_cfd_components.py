#!/usr/bin/env python3
"""scripts/cfd_components.py against loads integrated by hand on a synthetic surface.

The surface: a cone (apex at the origin, length 1, base radius 0.25), a cylinder to x = 2, a flat
base there, and one flat fin plate on the cylinder (y = 0, z from 0.25 to 0.5, x from 1.5 to 2),
triangulated with the normals out of the fluid (into the body) as flexflight-cfd writes them.
Pressure p = p_inf (1 + a cos(phi)) with phi = atan2(y, -z) on the cone and the cylinder, a
uniform p_b on the base, p_f on the fin's +y face and p_inf on its -y face. Exact for these
piecewise-linear faces at the faces' centroids: the cone's and the cylinder's CN follow from the
sum over faces, computed here independently, and the base gives CX = (p_b - p_inf) A / (q S).
Checks: each part's CX, CN, Cm to 1e-9, the parts' sum equals the whole wall, CN_alpha with a
zero-alpha surface subtracted, and bad input exits 2 with the file named.

Run: python3 tests/cfd/test_cfd_components.py (exit 77, "skipped", without numpy).
"""

import math
import os
import subprocess
import sys
import tempfile
import unittest

try:
    import numpy as np
except ImportError:
    print("SKIPPED: numpy is not installed for", sys.executable, "(apt-get install python3-numpy)")
    sys.exit(77)

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(os.environ.get("FF_SOURCE_DIR", os.path.join(HERE, "..", "..")),
                      "scripts", "cfd_components.py")
P_INF, MACH, GAMMA = 101325.0, 3.0, 1.4
Q = 0.5 * GAMMA * P_INF * MACH ** 2
R, LN, L = 0.25, 1.0, 2.0


def body_triangles(n_phi=48, n_x=12):
    """Triangles (3x3 vertex arrays) of the cone, the cylinder and the base, and a part tag."""
    tris = []
    phis = np.linspace(0.0, 2.0 * math.pi, n_phi + 1)

    def ring(x, r, phi):
        return np.array([x, r * math.sin(phi), -r * math.cos(phi)])  # phi from -z towards +y

    def quad_strip(x0, r0, x1, r1, tag):
        for k in range(n_phi):
            a, b = phis[k], phis[k + 1]
            p00, p01, p10, p11 = ring(x0, r0, a), ring(x0, r0, b), ring(x1, r1, a), ring(x1, r1, b)
            # winding chosen so the normal points into the body (towards the axis)
            if r0 > 0:
                tris.append((np.array([p00, p01, p11]), tag))
            tris.append((np.array([p00, p11, p10]), tag))

    xs = np.linspace(0.0, LN, n_x + 1)
    for x0, x1 in zip(xs[:-1], xs[1:]):
        quad_strip(x0, R * x0 / LN, x1, R * x1 / LN, "cone")
    xs = np.linspace(LN, L, n_x + 1)
    for x0, x1 in zip(xs[:-1], xs[1:]):
        quad_strip(x0, R, x1, R, "cylinder")
    centre = np.array([L, 0.0, 0.0])
    for k in range(n_phi):  # base disc, normal -x (into the body)
        tris.append((np.array([centre, ring(L, R, phis[k + 1]), ring(L, R, phis[k])]), "base"))
    return tris


def fin_triangles():
    """A plate in y = 0 on the cylinder's top: +y face (normal -y), -y face (normal +y)."""
    a, b, c, d = (np.array(v) for v in ([1.5, 0, R], [2.0, 0, R], [2.0, 0, 2 * R], [1.5, 0, 2 * R]))
    plus = [np.array([a, b, c]), np.array([a, c, d])]
    minus = [np.array([a, c, b]), np.array([a, d, c])]
    return [(t, "fin+") for t in plus] + [(t, "fin-") for t in minus]


def orient_into_body(tri, tag):
    """Flips a body triangle whose normal points away from the axis (or, on the base, aft)."""
    n = np.cross(tri[1] - tri[0], tri[2] - tri[0])
    c = tri.mean(axis=0)
    if tag == "base":
        return tri if n[0] < 0 else tri[[0, 2, 1]]
    if tag in ("cone", "cylinder"):
        radial = np.array([0.0, c[1], c[2]])
        if tag == "cone":
            radial = radial - np.array([R / LN * np.linalg.norm(radial), 0, 0])
        return tri if np.dot(n, radial) < 0 else tri[[0, 2, 1]]
    return tri


def pressure(centroid, tag, a, p_base, p_fin):
    if tag in ("cone", "cylinder"):
        phi = math.atan2(centroid[1], -centroid[2])
        return P_INF * (1.0 + a * math.cos(phi))
    return {"base": p_base, "fin+": p_fin, "fin-": P_INF}[tag]


def write_vtp(path, tris, pressures, patches):
    points = np.concatenate([t for t in tris])
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1">\n<PolyData>\n')
        f.write(f'<Piece NumberOfPoints="{len(points)}" NumberOfPolys="{len(tris)}">\n')
        f.write('<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">\n')
        f.write(" ".join(f"{v:.17g}" for v in points.ravel()) + "\n</DataArray></Points>\n<Polys>\n")
        f.write('<DataArray type="Int64" Name="connectivity" format="ascii">\n')
        f.write(" ".join(str(i) for i in range(len(points))) + "\n</DataArray>\n")
        f.write('<DataArray type="Int64" Name="offsets" format="ascii">\n')
        f.write(" ".join(str(3 * (k + 1)) for k in range(len(tris))) + "\n</DataArray>\n</Polys>\n")
        f.write('<CellData><DataArray type="Float64" Name="pressure" format="ascii">\n')
        f.write(" ".join(f"{p:.17g}" for p in pressures) + "\n</DataArray>\n")
        f.write('<DataArray type="Int32" Name="patch" format="ascii">\n')
        f.write(" ".join(str(p) for p in patches) + "\n</DataArray></CellData>\n")
        f.write("</Piece>\n</PolyData>\n</VTKFile>\n")


class CfdComponents(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        d = self.tmp.name
        self.profile = os.path.join(d, "body.csv")
        with open(self.profile, "w") as f:
            f.write("# synthetic cone-cylinder\nx,r\n0,0\n1,0.25\n2,0.25\n")
        self.case = os.path.join(d, "case.cfg")
        with open(self.case, "w") as f:
            f.write(f"mach = {MACH}\nref_area = {math.pi * R * R}\nref_length = {2 * R}\n"
                    "moment_center = 0 0 0\n")
        tris = [(orient_into_body(t, g), g) for t, g in body_triangles()] + fin_triangles()
        self.tris = tris
        # a far-field face (patch 1) that must not count
        far = (np.array([[5.0, 3, 3], [5.0, 4, 3], [5.0, 3, 4]]), "far")
        self.all = tris + [far]

    def tearDown(self):
        self.tmp.cleanup()

    def surface(self, name, a, p_base, p_fin):
        ps = [pressure(t.mean(axis=0), g, a, p_base, p_fin) if g != "far" else 2 * P_INF
              for t, g in self.all]
        path = os.path.join(self.tmp.name, name)
        write_vtp(path, [t for t, _ in self.all], ps, [1 if g == "far" else 0 for _, g in self.all])
        return path, ps

    def expected(self, ps, fin_split=None):
        """Per part (CX, CN, Cm about the origin): the same sums, written out independently;
        fin_split = x: the fin faces ahead of x are "fore", the others "aft"."""
        out = {}
        for (t, g), p in zip(self.all, ps):
            if g == "far":
                continue
            part = {"fin+": "fins", "fin-": "fins"}.get(g, g)
            if part == "fins" and fin_split is not None:
                part = "fore" if t.mean(axis=0)[0] < fin_split else "aft"
            s = 0.5 * np.cross(t[1] - t[0], t[2] - t[0])
            force = (p - P_INF) * s
            moment = np.cross(t.mean(axis=0), force)
            v = out.setdefault(part, np.zeros(3))
            v += [force[0] / (Q * math.pi * R * R), force[2] / (Q * math.pi * R * R),
                  moment[1] / (Q * math.pi * R * R * 2 * R)]
        return out

    def test_fin_cuts_split_the_fins_by_x(self):
        # the plate's two triangles a side have centroids at x = 1.667 and 1.833
        path, ps = self.surface("a2.vtp", a=-0.3, p_base=0.4 * P_INF, p_fin=1.2 * P_INF)
        got = self.table(self.run_script(path, "--fin-cuts", "fore=1.75,aft=inf"))
        want = self.expected(ps, fin_split=1.75)
        self.assertNotIn("fins", got)
        for part in ("fore", "aft", "base"):
            for k, key in enumerate(("CX", "CN", "Cm")):
                self.assertAlmostEqual(got[part][key], want[part][k], delta=1e-9,
                                       msg=f"{part} {key}")
        # the faces each part got (the fin's loads are along y, so the sums above cannot tell)
        sys.path.insert(0, os.path.dirname(SCRIPT))
        import cfd_components
        centroid = np.array([[1.6, 0, 0.4], [1.9, 0, 0.4], [1.9, 0.25, 0.0], [L, 0.1, 0.0]])
        normal = np.array([[0, 1.0, 0], [0, -1.0, 0], [0, 1.0, 0], [1.0, 0, 0]])
        x_prof, r_prof = np.array([0.0, 1.0, 2.0]), np.array([0.0, R, R])
        parts = cfd_components.parts_of(centroid, normal, x_prof, r_prof,
                                        [("cone", 1.0), ("cylinder", math.inf)], 0.02,
                                        [("fore", 1.75), ("aft", math.inf)])
        self.assertEqual(parts.tolist(), [2, 3, 1, 4])  # fore, aft, cylinder, base

    def run_script(self, *args):
        return subprocess.run([sys.executable, SCRIPT, *args, "--case", self.case, "--profile",
                               self.profile, "--cuts", "cone=1,cylinder=inf", "--format", "csv"],
                              capture_output=True, text=True)

    def table(self, result):
        self.assertEqual(result.returncode, 0, result.stderr)
        lines = result.stdout.strip().splitlines()
        keys = lines[0].split(",")
        return {row.split(",")[0]: dict(zip(keys[1:], map(float, row.split(",")[1:])))
                for row in lines[1:]}

    def test_parts_match_the_hand_sums(self):
        path, ps = self.surface("a2.vtp", a=-0.3, p_base=0.4 * P_INF, p_fin=1.2 * P_INF)
        got = self.table(self.run_script(path))
        want = self.expected(ps)
        # the hand sums against calculus: p = p_inf (1 + a cos phi) on the cylinder r = R of
        # length 1 gives CN = a p_inf pi R / (q pi R^2) (the faceted sum: within O(1/n^2))
        cn_cyl = -0.3 * P_INF * math.pi * R * 1.0 / (Q * math.pi * R * R)
        self.assertAlmostEqual(want["cylinder"][1] / cn_cyl, 1.0, delta=0.01)
        n = 48  # the base polygon's area is (n / 2 pi) sin(2 pi / n) of the disc's
        cx_base = 0.6 * P_INF / Q * n / (2 * math.pi) * math.sin(2 * math.pi / n)
        self.assertAlmostEqual(want["base"][0], cx_base, delta=1e-12)
        for part in ("cone", "cylinder", "fins", "base"):
            for k, key in enumerate(("CX", "CN", "Cm")):
                self.assertAlmostEqual(got[part][key], want[part][k], delta=1e-9,
                                       msg=f"{part} {key}")
        for key in ("CX", "CN", "Cm"):
            self.assertAlmostEqual(got["sum of the parts"][key], got["whole wall"][key], delta=1e-12)
            total = sum(v[("CX", "CN", "Cm").index(key)] for v in want.values())
            self.assertAlmostEqual(got["whole wall"][key], total, delta=1e-9)

    def test_slopes_subtract_the_zero_alpha_surface(self):
        path, ps = self.surface("a2.vtp", a=-0.3, p_base=0.4 * P_INF, p_fin=1.2 * P_INF)
        zero, ps0 = self.surface("a0.vtp", a=-0.1, p_base=0.4 * P_INF, p_fin=1.1 * P_INF)
        got = self.table(self.run_script(path, "--alpha", "2", "--zero", zero))
        want, want0 = self.expected(ps), self.expected(ps0)
        s = math.sin(math.radians(2.0))
        for part in ("cone", "cylinder", "fins"):
            self.assertAlmostEqual(got[part]["CN_alpha"], (want[part][1] - want0[part][1]) / s,
                                   delta=1e-8, msg=part)
            self.assertAlmostEqual(got[part]["Cm_alpha"], (want[part][2] - want0[part][2]) / s,
                                   delta=1e-8, msg=part)

    def test_bad_input_names_the_file(self):
        bad = os.path.join(self.tmp.name, "bad.vtp")
        with open(bad, "w") as f:
            f.write("<VTKFile><PolyData>")
        result = self.run_script(bad)
        self.assertEqual(result.returncode, 2)
        self.assertIn("bad.vtp", result.stderr)
        result = subprocess.run([sys.executable, SCRIPT, bad, "--case", self.case, "--profile",
                                 self.profile, "--cuts", "cone=2,cylinder=1"],
                                capture_output=True, text=True)
        self.assertEqual(result.returncode, 2)
        self.assertIn("--cuts", result.stderr)


if __name__ == "__main__":
    unittest.main()
