"""scripts/cfd_table.py's table and convergence commands on a sweep written here
with known coefficients: the table carries the sweep's fit (CN2, Cm2 included), takes Cld from the
roll moment at alpha = 0 over the cant and interpolates the strip table's Cmq and Clp in Mach; the
convergence summary gives each point's last-100-iteration load range relative to the loads at
the Mach number's smallest nonzero alpha."""
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                      "cfd_table.py")


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def read_csv(path):
    rows = [line.strip().split(",") for line in open(path) if line.strip() and line[0] != "#"]
    return [dict(zip(rows[0], map(float, r))) for r in rows[1:]]


class CfdTableScript(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        p = os.path.join(self.dir, "sweep")
        write(p + "_coefficients.csv",
              "# fit\n# FAILED, not in the table: Mach 3.1, alpha 10 deg (diverged)\nmach,CX0,CX2,CNa,Cma,CN2,Cm2,Cmq,Clp,Cld,CNpa,Cmpa,xcp\n"
              "2.8,0.27,3.1,8.9,-13.0,12.0,-4.0,0,0,0,0,0,0\n"
              "3.1,0.25,2.9,8.5,-12.5,11.0,-3.0,0,0,0,0,0,0\n")
        head = "mach,alpha_deg,iterations,orders,converged,CD,CL,CFx,CFy,CFz,CMx,CMy,CMz\n"
        # (Mach, alpha, CX, CN, Cm, CMx)
        rows = [(2.8, 0, 0.27, 0.0, 0.0, -0.1), (2.8, 2, 0.271, 0.31, -0.45, -0.1),
                (2.8, 5, 0.275, 0.8, -1.1, -0.1), (3.1, 0, 0.25, 0.0, 0.0, -0.2),
                (3.1, 2, 0.251, 0.30, -0.44, -0.2), (3.1, 5, 0.255, 0.76, -1.08, -0.2)]
        write(p + "_sweep.csv", head + "".join(
            f"{m},{a},1500,5.5,0,0,0,{cx},0,{cn},{cl},{cm},0\n" for m, a, cx, cn, cm, cl in rows))
        hist_head = "iteration,relative,CFx,CFz,CMy\n"
        for m, a, cx, cn, cm, cl in rows:
            # 150 iterations; over the last 100 CN moves by 1e-4 at (2.8, 0), nothing elsewhere
            lines = []
            for i in range(150):
                dn = 1e-4 * (i - 50) / 99 if (m, a) == (2.8, 0) and i >= 50 else 0.0
                lines.append(f"{i + 1},1e-5,{cx},{cn + dn},{cm}\n")
            write(f"{p}_M{m:g}_a{a:g}_history.csv", hist_head + "".join(lines))
        write(os.path.join(self.dir, "strip.csv"),
              "mach,CX0,CNa,Cma,Cmq,Clp\n2.5,0.3,7,-9,-100,-7.0\n3.5,0.3,6,-8,-120,-6.0\n")

    def tearDown(self):
        self.tmp.cleanup()

    def run_script(self, *args):
        r = subprocess.run([sys.executable, SCRIPT, *args], cwd=self.dir, capture_output=True,
                           text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r.stdout

    def test_table_merges_fit_roll_moment_and_strip_rates(self):
        self.run_script("table", "sweep", "strip.csv", "0.02", "table.csv")
        rows = read_csv(os.path.join(self.dir, "table.csv"))
        with open(os.path.join(self.dir, "table.csv")) as f:  # the sweep's failures carry over
            self.assertIn("# FAILED, not in the table: Mach 3.1, alpha 10 deg", f.read())
        self.assertEqual([r["mach"] for r in rows], [2.8, 3.1])
        r = rows[0]
        for k, v in (("CX0", 0.27), ("CX2", 3.1), ("CNa", 8.9), ("Cma", -13.0), ("CN2", 12.0),
                     ("Cm2", -4.0)):
            self.assertAlmostEqual(r[k], v, places=12, msg=k)
        self.assertAlmostEqual(r["Cld"], 0.1 / 0.02, places=12)  # Cl = -CMx at alpha = 0
        self.assertAlmostEqual(rows[1]["Cld"], 0.2 / 0.02, places=12)
        # the strip table's rates, linear in Mach between 2.5 and 3.5
        self.assertAlmostEqual(r["Cmq"], -100 - 20 * 0.3, places=10)
        self.assertAlmostEqual(rows[1]["Clp"], -7.0 + 0.6, places=10)

    def test_convergence_is_relative_to_the_smallest_nonzero_alpha(self):
        out = self.run_script("convergence", "sweep").splitlines()
        self.assertEqual(out[0], "mach,alpha_deg,iterations,orders,steady_CX,steady_CN,"
                                 "steady_Cm,steady")
        rows = {(r[0], r[1]): r for r in (line.split(",") for line in out[1:])}
        self.assertEqual(len(rows), 6)
        # CN moved by 1e-4 over the last 100 iterations; the scale is CN at 2 deg, 0.31
        self.assertAlmostEqual(float(rows[("2.8", "0")][5]), 1e-4 / 0.31, delta=2e-6)
        self.assertAlmostEqual(float(rows[("2.8", "0")][7]), 1e-4 / 0.31, delta=2e-6)
        self.assertEqual(float(rows[("3.1", "5")][7]), 0.0)


if __name__ == "__main__":
    unittest.main()
