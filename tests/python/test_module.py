"""The flexflight Python module against the flexflight command and the
master's error reporting (FF_BINARY_DIR, FF_FMU_DIR from CTest)."""
import csv
import os
import subprocess
import tempfile
import threading
import unittest

import numpy as np

import flexflight

BUILD = os.environ.get("FF_BINARY_DIR", "build")
FMUS = os.environ.get("FF_FMU_DIR", os.path.join(BUILD, "fmus"))
ARL = os.path.join(BUILD, "examples", "arl_finner", "arl_finner.ssp")
CLI = os.path.join(BUILD, "master", "flexflight")
FAULTY = os.path.join(FMUS, "Faulty.fmu")


def read_cli_csv(path):
    """Header and columns of the command's CSV, each value parsed exactly
    (the CSV holds shortest round-trip decimals)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return header, data


class DefaultCase(unittest.TestCase):
    def test_python_equals_the_command_bit_for_bit(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "cli.csv")
            subprocess.run([CLI, "run", ARL, "-o", out, "--no-progress"], check=True,
                           stderr=subprocess.DEVNULL)
            header, data = read_cli_csv(out)
        r = flexflight.System(ARL).run()
        self.assertEqual(list(r.keys()), header)
        self.assertEqual(len(r["time"]), data.shape[0])
        for j, name in enumerate(header):
            a = np.asarray(r[name], dtype=float)
            # Bit for bit: the same doubles (NaN-free outputs), compared as integers.
            self.assertTrue(np.array_equal(a.view(np.int64), data[:, j].view(np.int64)),
                            f"{name} differs: max |diff| {np.max(np.abs(a - data[:, j]))}")

    def test_lists_parameters_and_start_values_as_the_files_give_them(self):
        s = flexflight.System(ARL)
        self.assertEqual(s.components, ["body", "flow"])
        mass = s.variables("body.mass")[0]
        self.assertEqual(mass["value"], 4.84e-2)
        self.assertEqual(mass["unit"], "kg")
        self.assertIn("arl_finner.ssv:", mass["origin"])
        self.assertEqual(s.parameters()["flow.model"], "coefficients")
        s["body.omega_B0[1]"] = 2400.0
        self.assertEqual(s["body.omega_B0[1]"], 2400.0)
        self.assertEqual(s.variables("body.omega_B0[1]")[0]["origin"], "set")

    def test_a_setting_changes_the_run_and_persists(self):
        s = flexflight.System(ARL)
        base = s.run(stop=0.01, record=["body.omega_B[1]"])
        s.set({"body.omega_B0[1]": 2000.0})
        slow = s.run(stop=0.01, record=["body.omega_B[1]"])
        again = s.run(stop=0.01, record=["body.omega_B[1]"])
        self.assertAlmostEqual(slow["body.omega_B[1]"][0], 2000.0)
        self.assertNotEqual(base["body.omega_B[1]"][-1], slow["body.omega_B[1]"][-1])
        self.assertTrue(np.array_equal(slow["body.omega_B[1]"], again["body.omega_B[1]"]))

    def test_progress_callback_is_called_and_can_stop_the_run(self):
        s = flexflight.System(ARL)
        seen = []
        r = s.run(progress=lambda t, stop: seen.append((t, stop)), record=["body.r_I[1]"])
        self.assertTrue(seen)
        self.assertAlmostEqual(seen[-1][0], r["time"][-1])
        stopped = s.run(stop=10.0, progress=lambda t, stop: t < 0.05, record=["body.r_I[1]"])
        self.assertLess(stopped["time"][-1], 10.0)


class Errors(unittest.TestCase):
    def test_unknown_variable(self):
        s = flexflight.System(ARL)
        with self.assertRaises(flexflight.Error) as e:
            s.set("body.no_such_thing", 1.0)
        self.assertIn("has no variable 'no_such_thing'", str(e.exception))
        self.assertEqual(e.exception.exit_code, 2)
        self.assertEqual(e.exception.reason, "bad usage")
        with self.assertRaises(flexflight.Error) as e:
            s.set("nobody.mass", 1.0)
        self.assertIn("nobody", str(e.exception))
        with self.assertRaises(flexflight.Error) as e:
            s.run(record=["body.no_such_*"])
        self.assertIn("matches no variable", str(e.exception))

    def test_bad_value(self):
        s = flexflight.System(ARL)
        with self.assertRaises(flexflight.Error) as e:
            s.set("body.mass", "heavy")
        self.assertIn("body.mass", str(e.exception))
        self.assertIn("heavy", str(e.exception))
        self.assertEqual(e.exception.exit_code, 2)
        with self.assertRaises(flexflight.Error) as e:
            s.set("flow.model", "no_such_model")
        self.assertIn("no_such_model", str(e.exception))
        # A value the FMU refuses (Faulty's input level lies in [0, 5]).
        f = flexflight.System(FAULTY)
        with self.assertRaises(flexflight.Error) as e:
            f.set("Faulty.level", 7)
        self.assertIn("Faulty.level", str(e.exception))
        self.assertIn("refused", str(e.exception))
        # Nothing of a refused setting is kept.
        self.assertEqual(f.settings, {})

    def test_failing_fmu(self):
        f = flexflight.System(FAULTY)
        f.set({"Faulty.fault": 1, "Faulty.t_fault": 0.3})
        with self.assertRaises(flexflight.Error) as e:
            f.run(stop=1.0, step=0.1)
        err = e.exception
        self.assertEqual(err.exit_code, 5)
        self.assertEqual(err.reason, "run failed")
        self.assertIn("fmi2DoStep of 'Faulty' returned Error", str(err))
        self.assertIn("injected step failure", str(err))
        self.assertIn("from t = 0.3 s to 0.4 s", str(err))
        self.assertAlmostEqual(err.results["time"][-1], 0.3)
        f.set("Faulty.fault", 3)
        with self.assertRaises(flexflight.Error) as e:
            f.run(stop=1.0, step=0.1)
        self.assertIn("injected initialization failure", str(e.exception))

    def test_missing_and_bad_files(self):
        with self.assertRaises(flexflight.Error) as e:
            flexflight.System("/nonexistent/system.ssp")
        self.assertIn("/nonexistent/system.ssp", str(e.exception))
        with tempfile.NamedTemporaryFile(suffix=".ssd", mode="w") as bad:
            bad.write("<not-an-ssd/>\n")
            bad.flush()
            with self.assertRaises(flexflight.Error) as e:
                flexflight.System(bad.name)
            self.assertEqual(e.exception.exit_code, 3)
            self.assertIn(bad.name, str(e.exception))


class SeveralSystems(unittest.TestCase):
    def test_two_systems_in_one_process(self):
        rec = ["body.r_I[*]", "body.omega_B[1]"]
        a, b = flexflight.System(ARL), flexflight.System(ARL)
        spin_a = a["body.omega_B0[1]"]  # the case's own initial spin, whatever it is
        b["body.omega_B0[1]"] = 0.8 * spin_a
        alone_a = flexflight.System(ARL).run(stop=0.02, record=rec)
        results = {}
        threads = [threading.Thread(target=lambda k=k, s=s: results.update({k: s.run(stop=0.02, record=rec)}))
                   for k, s in (("a", a), ("b", b))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for name in alone_a:
            self.assertTrue(np.array_equal(results["a"][name], alone_a[name]), name)
        self.assertAlmostEqual(results["b"]["body.omega_B[1]"][0], 0.8 * spin_a)
        self.assertAlmostEqual(results["a"]["body.omega_B[1]"][0], spin_a)
        # The settings of one never reach the other.
        self.assertEqual(a.settings, {})

    def test_a_single_fmu_and_a_system_side_by_side(self):
        f = flexflight.System(FAULTY)
        s = flexflight.System(ARL)
        f["Faulty.u"] = 2.0
        rf = f.run(stop=1.0, step=0.25)
        rs = s.run(stop=0.001, record=["body.r_I[1]"])
        np.testing.assert_array_equal(rf["time"], [0.0, 0.25, 0.5, 0.75, 1.0])
        np.testing.assert_allclose(rf["Faulty.y"], 2.0 + rf["time"], rtol=0, atol=1e-15)
        np.testing.assert_array_equal(rf["Faulty.count"], [0, 1, 2, 3, 4])
        self.assertGreater(rs["body.r_I[1]"][-1], 0.9)


if __name__ == "__main__":
    unittest.main()
