#!/usr/bin/python3
"""Tests of tools/study/penetration_phases.py on a synthetic run that follows the drag law
m dv/dt = -A (R_t + k v^2) exactly: v(t) = a tan(phi), phi = atan(v0 / a) - (A / m) sqrt(R_t k) t,
a = sqrt(R_t / k), and the tip's depth x(t) = (a / rate) ln(cos phi / cos phi_0). The drag at a
velocity must come back as R_t + k v^2 (a straight line fitted over +-50 m/s of a curve whose
slope changes by a few per cent there: better than 0.5 %), and the velocity at a depth as the
inverse of x(t) (4000 rows: better than 0.1 %)."""
import contextlib
import io
import json
import math
import pathlib
import sys
import tempfile
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import penetration_phases as pp  # noqa: E402

M, D = 5.127e-7, 0.5e-3  # the study's sphere
A = math.pi * D**2 / 4.0
R_T, K, V0 = 0.65e9, 300.0, 1500.0
A_V = math.sqrt(R_T / K)
RATE = A / M * math.sqrt(R_T * K)
PHI0 = math.atan(V0 / A_V)


def depth_of(t):
    return A_V / RATE * math.log(math.cos(PHI0 - RATE * t) / math.cos(PHI0))


def velocity_at(x):
    return A_V * math.tan(math.acos(math.cos(PHI0) * math.exp(x * RATE / A_V)))


def write_run(root, n=4000):
    root.mkdir(parents=True, exist_ok=True)
    (root / "summary.json").write_text(
        json.dumps({"projectile_mass_kg": M, "projectile_diameter_m": D}))
    t_stop = PHI0 / RATE
    lines = ["step,time,projectile_tip_z,projectile_velocity_z"]
    for i in range(n + 1):
        t = 0.999 * t_stop * i / n
        v = A_V * math.tan(PHI0 - RATE * t)
        lines.append(f"{i},{t:.17g},{-depth_of(t):.17g},{-v:.17g}")
    (root / "history.csv").write_text("\n".join(lines) + "\n")


class PenetrationPhases(unittest.TestCase):
    def test_drag_and_entry_velocity_come_back(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = pathlib.Path(tmp) / "run"
            write_run(run)
            mass, diameter, t, depth, v = pp.load(run)
            for target in (1200.0, 800.0, 400.0):
                sigma = pp.drag_at_velocity(t, v, mass, diameter, target, 50.0)
                self.assertAlmostEqual(sigma / (R_T + K * target**2), 1.0, delta=0.005)
            for d in (0.25, 1.0, 2.0):
                vd = pp.velocity_at_depth(depth, v, d * D)
                self.assertAlmostEqual(vd / velocity_at(d * D), 1.0, delta=0.001)

    def test_unreached_depth_and_velocity_are_empty(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = pathlib.Path(tmp) / "run"
            write_run(run)
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                self.assertEqual(
                    pp.main([str(run), "--depths", "1,100", "--velocities", "800,2000"]), 0)
            header, row = out.getvalue().strip().split("\n")
            self.assertEqual(header, "run,v_at_1dp,v_at_100dp,sigma_at_800_GPa,sigma_at_2000_GPa")
            cells = row.split(",")
            self.assertNotEqual(cells[1], "")
            self.assertEqual(cells[2], "")  # the run stops far shallower than 100 d_p
            self.assertNotEqual(cells[3], "")
            self.assertEqual(cells[4], "")  # it never moves at 2000 m/s

    def test_missing_run_is_an_error(self):
        err = io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            self.assertEqual(pp.main(["/nonexistent/run"]), 1)
        self.assertIn("penetration_phases: /nonexistent/run", err.getvalue())


if __name__ == "__main__":
    unittest.main()
