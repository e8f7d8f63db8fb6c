#!/usr/bin/python3
"""Tests of tools/study/hardened_layer.py on a synthetic snapshot: a sphere of radius 250 um on
5 um cells whose front half carries a strain of 0.3 in its outer 40 um. Every ray over the front
half must find the surface at 250 um and the layer at 40 um, each to within a cell's diagonal
(samples take their cell's value); a threshold above 0.3 finds no layer; a run without the
projectile's fields is an error."""
import contextlib
import io
import math
import pathlib
import sys
import tempfile
import unittest

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import hardened_layer  # noqa: E402

H, RADIUS, LAYER = 5e-6, 250e-6, 40e-6
DIAGONAL = math.sqrt(2.0) * H  # a staircase surface is off by at most a cell's diagonal
MATERIAL = "steel x"  # written as steel_x in the snapshot


def write_run(root, with_fields=True):
    (root / "snapshots").mkdir(parents=True)
    (root / "deck.resolved.toml").write_text(
        f'[objects.projectile]\nmaterial = "{MATERIAL}"\n')
    r = np.arange(0.0, 400e-6 + H / 2, H)
    z = np.arange(-400e-6, 400e-6 + H / 2, H)
    rc, zc = np.meshgrid(0.5 * (r[1:] + r[:-1]), 0.5 * (z[1:] + z[:-1]))
    dist = np.hypot(rc, zc)
    vf = (dist < RADIUS).astype(float)
    strain = np.where((dist > RADIUS - LAYER) & (zc < 0) & (vf > 0), 0.3, 0.01)
    with h5py.File(root / "snapshots" / "snapshot_00001.h5", "w") as f:
        f.attrs["time"] = 4.5e-6
        f["r_nodes"], f["z_nodes"] = r, z
        f["density"] = 7830.0 * vf
        if with_fields:
            f["volume_fraction_steel_x"] = vf
            f["density_steel_x"] = 7830.0 * vf
            f["plastic_strain_steel_x"] = strain


class HardenedLayer(unittest.TestCase):
    def test_finds_the_surface_and_the_layer(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = pathlib.Path(tmp) / "run"
            write_run(run)
            got = hardened_layer.measure(hardened_layer.last_snapshot(str(run)),
                                         hardened_layer.projectile_materials(str(run)))
            self.assertAlmostEqual(got["centroid_z_m"], 0.0, delta=1e-9)
            self.assertEqual(len(got["rows"]), 19)
            for theta, surface, thickness, eps in got["rows"][:-1]:  # below the equator
                self.assertAlmostEqual(surface, RADIUS, delta=DIAGONAL, msg=f"theta {theta}")
                self.assertAlmostEqual(thickness, LAYER, delta=DIAGONAL, msg=f"theta {theta}")
                self.assertEqual(eps, 0.3)
            self.assertAlmostEqual(got["nose_thickness_m"], LAYER, delta=H)
            # The front shell's share of the sphere: (1 - (210/250)^3) / 2.
            self.assertAlmostEqual(got["hardened_volume_fraction"],
                                   0.5 * (1 - ((RADIUS - LAYER) / RADIUS) ** 3), delta=0.01)

    def test_a_threshold_above_the_strain_finds_no_layer(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = pathlib.Path(tmp) / "run"
            write_run(run)
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                self.assertEqual(hardened_layer.main([str(run), "--strain", "0.5"]), 0)
            self.assertIn("nose 0.0 um, median 0.0 um, max 0.0 um", out.getvalue())

    def test_draws_one_panel_per_run(self):
        with tempfile.TemporaryDirectory() as tmp:
            runs = [pathlib.Path(tmp) / name for name in ("a", "b")]
            for run in runs:
                write_run(run)
            png = pathlib.Path(tmp) / "layer.png"
            with contextlib.redirect_stdout(io.StringIO()) as out:
                self.assertEqual(hardened_layer.main([str(r) for r in runs] + [
                    "--figure", str(png), "--labels", "one,two", "--json"]), 0)
            self.assertGreater(png.stat().st_size, 10000)
            self.assertEqual(out.getvalue().count('"nose_thickness_m"'), 2)

    def test_missing_fields_are_an_error(self):
        with tempfile.TemporaryDirectory() as tmp:
            run = pathlib.Path(tmp) / "run"
            write_run(run, with_fields=False)
            err = io.StringIO()
            with contextlib.redirect_stderr(err):
                self.assertEqual(hardened_layer.main([str(run)]), 1)
            self.assertIn("volume_fraction_steel_x", err.getvalue())
            with contextlib.redirect_stderr(err):
                self.assertEqual(hardened_layer.main([str(run), "--strain", "-1"]), 2)
            self.assertIn("--strain -1.0 must be > 0", err.getvalue())
            with contextlib.redirect_stderr(err):
                self.assertEqual(hardened_layer.main([str(run), str(run), "--snapshot", "x"]), 2)
            self.assertIn("--snapshot takes one run directory", err.getvalue())
            with contextlib.redirect_stderr(err):
                self.assertEqual(hardened_layer.main([str(run), "--labels", "a,b"]), 2)
            self.assertIn("--labels has 2 titles for 1 runs", err.getvalue())


if __name__ == "__main__":
    unittest.main()
