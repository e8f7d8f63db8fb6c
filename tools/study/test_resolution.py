#!/usr/bin/python3
"""Tests of tools/study/resolution.py on fake speed sweeps at three cell sizes whose values
follow f(v, h) = g(v) + c(v) h^p exactly, so the observed order must come back as p. Run by
CTest (`study_resolution`) or directly: /usr/bin/python3 tools/study/test_resolution.py
"""
import io
import math
import os
import sys
import tempfile
import unittest
from contextlib import redirect_stderr, redirect_stdout

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import resolution  # noqa: E402
import test_figures  # noqa: E402

SPEEDS = [1500, 2000, 2685, 3500]
# g(v): a maximum at 2000 m/s. c(v) > 0 and larger at the lower speeds, so coarser meshes give
# less there and move the maximum up (to 2685 m/s at 50 um), as the study's R1 drag does.
LIMIT = {1500: 5.0, 2000: 6.0, 2685: 5.5, 3500: 4.0}
ORDER = 0.6


def fake(h, v):
    return LIMIT[v] - (0.5 + (3500.0 - v) * 4e-4) * (h / 12.5e-6) ** ORDER


def write(root, h, set_cell_size=True, failed=()):
    rows = []
    for n, v in enumerate(SPEEDS):
        status = "failed" if v in failed else "completed"
        vals = test_figures.values(fake(h, v), 5.0)
        rows.append((f"run_{n:04d}", {resolution.figures.SPEED: str(v)}, status, "", vals))
    sets = [f"mesh.cell_size={h:g}"] if set_cell_size else []
    path = test_figures.write_sweep(root, f"h{h:g}", [resolution.figures.SPEED], sets, rows)
    if not set_cell_size:
        run_dir = os.path.join(path, "runs", "run_0000")
        os.makedirs(run_dir, exist_ok=True)
        with open(os.path.join(run_dir, "deck.resolved.toml"), "w") as f:
            f.write(f"[mesh]\ncell_size = {h!r}\n")
    return path


def run(argv):
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            rc = resolution.main(argv)
        except SystemExit as e:
            rc = e.code
    return rc, out.getvalue(), err.getvalue()


class Resolution(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def test_order_peak_and_fall(self):
        # Given in fine-to-coarse order: the table sorts coarse to fine. The middle sweep names
        # its cell size only in its resolved deck.
        paths = [write(self.root, 12.5e-6), write(self.root, 25e-6, set_cell_size=False),
                 write(self.root, 50e-6)]
        fig = os.path.join(self.root, "res.png")
        tab = os.path.join(self.root, "res.md")
        rc, out, err = run(paths + ["--figure", fig, "--table", tab])
        self.assertEqual(rc, 0, err)
        self.assertGreater(os.path.getsize(fig), 10_000)
        with open(tab) as f:
            self.assertEqual(f.read(), out)
        lines = out.splitlines()
        self.assertIn("ppd_over_dp, 50 µm | ppd_over_dp, 25 µm | ppd_over_dp, 12.5 µm", lines[0])
        # Finest mesh: maximum at 2000 (inside 1700-2700), 3500 at exactly fake/fake.
        fall = fake(12.5e-6, 3500) / fake(12.5e-6, 2000)
        self.assertIn(f"| 12.5 µm | 2000 | yes | 3500 | {fall:.3f} | yes |", lines)
        # The order table's rows: the last occurrence of each speed's row.
        for v in SPEEDS:
            self.assertEqual([l for l in lines if l.startswith(f"| {v} |")][-1],
                             f"| {v} | {ORDER:.2f} |")

    def test_peak_outside_band_and_missing_fall_speed(self):
        path = write(self.root, 50e-6)
        rc, out, _ = run([path, "--peak-band", "1700,2000", "--fall-speed", "2500"])
        self.assertEqual(rc, 0)
        # At 50 um the maximum is at 2685 (not in 1700-2000); the largest speed <= 2500 is 2000.
        fall = fake(50e-6, 2000) / fake(50e-6, 2685)
        self.assertIn(f"| 50 µm | 2685 | no | 2000 | {fall:.3f} | no |", out)
        self.assertNotIn("Observed order", out)

    def test_failed_run_is_left_out(self):
        path = write(self.root, 50e-6, failed=(2000,))
        rc, out, _ = run([path])
        self.assertEqual(rc, 0)
        self.assertIn("| 2000 | – |", out)

    def test_bad_input_names_what_is_wrong(self):
        path = write(self.root, 50e-6)
        rc, _, err = run([path, "--column", "no_such_column"])
        self.assertEqual(rc, 2)
        self.assertIn("--column 'no_such_column'", err)
        rc, _, err = run([path, "--peak-band", "2700,1700"])
        self.assertEqual(rc, 2)
        self.assertIn("--peak-band '2700,1700'", err)
        rc, _, err = run([os.path.join(self.root, "nothing")])
        self.assertEqual(rc, 2)
        self.assertIn("no results.csv", err)
        bare = write(self.root, 25e-6, set_cell_size=False)
        os.remove(os.path.join(bare, "runs", "run_0000", "deck.resolved.toml"))
        rc, _, err = run([bare])
        self.assertEqual(rc, 2)
        self.assertIn("mesh.cell_size is unknown", err)


if __name__ == "__main__":
    unittest.main()
