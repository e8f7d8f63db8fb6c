#!/usr/bin/python3
"""Tests of tools/study/figures.py and run_study.sh on a fake study (no crater run needed):
sweep directories with results.csv, sweep.toml and run directories holding small HDF5
snapshots written here with h5py. Run by CTest (`study_tools`) or directly:

    /usr/bin/python3 tools/study/test_figures.py

KEEP_FAKE_STUDY=1 keeps the fake study and its figures (the path goes to stderr).
"""
import csv
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import figures  # noqa: E402

SPEED = "objects.projectile.speed"
STEEL = "objects.projectile.material"
GRAPHITE = "objects.target.material"
P_L = "materials.edm3_yg1.porosity.P_l"
EPS_G = "materials.edm3_yg1.porosity.eps_g"
VALUES = ["ppd_m", "ppd_over_dp", "crater_diameter_m", "crater_diameter_over_dp",
          "projectile_failed", "projectile_damaged_mass_fraction"]

# A 20 x 30 mesh of 50 um cells: r in [0, 1] mm, z in [-1.2, 0.3] mm.
R_NODES = np.linspace(0.0, 1.0e-3, 21)
Z_NODES = np.linspace(-1.2e-3, 0.3e-3, 31)


def cell_centres():
    rc = 0.5 * (R_NODES[:-1] + R_NODES[1:])
    zc = 0.5 * (Z_NODES[:-1] + Z_NODES[1:])
    return np.meshgrid(rc, zc)  # (ny, nx) each


def write_snapshot(path, time, damaged_below):
    """A steel disc of radius 0.25 mm centred 0.3 mm below the surface, whose cells below
    z = damaged_below are fully damaged; graphite below z = 0 outside it, damaged within
    0.6 mm of the impact point when time > 0; void elsewhere."""
    r, z = cell_centres()
    steel = ((r**2 + (z + 0.3e-3) ** 2) < 0.25e-3**2).astype(float)
    graphite = np.where(z < 0.0, 1.0 - steel, 0.0)
    void = 1.0 - steel - graphite
    damage_steel = np.where(z < damaged_below, 1.0, 0.0) * steel
    damage_graphite = np.where((r**2 + z**2 < 0.6e-3**2) & (time > 0), 1.0, 0.0) * graphite
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with h5py.File(path, "w") as f:
        f.attrs["time"] = time
        f.attrs["geometry"] = "axisymmetric"
        f.attrs["nx"], f.attrs["ny"] = r.shape[1], r.shape[0]
        f["r_nodes"], f["z_nodes"] = R_NODES, Z_NODES
        f["density"] = 7830.0 * steel + 1754.0 * graphite
        f["volume_fraction_steel_52100_jc"] = steel
        f["volume_fraction_edm3_yg1"] = graphite
        f["volume_fraction_void"] = void
        f["damage_steel_52100_jc"] = damage_steel
        f["damage_edm3_yg1"] = damage_graphite
    return steel, graphite, damage_graphite


def write_run_dir(run_dir, snapshot_times, damaged_below=-1.0, resolved_deck=True):
    for k, t in enumerate(snapshot_times):
        write_snapshot(os.path.join(run_dir, "snapshots", f"snapshot_{k:05d}.h5"), t,
                       damaged_below)
    angle = np.linspace(-0.5 * np.pi, 0.5 * np.pi, 9)
    with open(os.path.join(run_dir, "projectile_outline.csv"), "w") as f:
        f.write("contour,r,z\n")
        for a in angle:
            f.write(f"0,{0.25e-3 * np.cos(a)},{-0.3e-3 + 0.25e-3 * np.sin(a)}\n")
    if resolved_deck:
        with open(os.path.join(run_dir, "deck.resolved.toml"), "w") as f:
            f.write("[diagnostics]\nprojectile_materials = [ 'steel_52100_jc' ]\n"
                    "target_materials = [ 'edm3_yg1' ]\n\n[objects.projectile]\n"
                    "material = 'steel_52100_jc'\n\n[objects.target]\nmaterial = 'edm3_yg1'\n")


def write_sweep(root, name, keys, sets, rows, with_definition=True):
    """rows: (run name, {key: value}, status, reason, {column: value})."""
    path = os.path.join(root, name)
    os.makedirs(os.path.join(path, "runs"), exist_ok=True)
    if with_definition:
        with open(os.path.join(path, "sweep.toml"), "w") as f:
            f.write("deck = '/fake/steel_on_edm3.toml'\n"
                    f"set = [ {', '.join(repr(s) for s in sets)} ]\n")
            for key in keys:
                f.write(f"\n[[param]]\nkey = '{key}'\nspec = ''\nvalues = []\n")
    with open(os.path.join(path, "results.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run"] + keys + ["status", "reason"] + VALUES + ["wall_s"])
        for run, params, status, reason, values in rows:
            w.writerow([run] + [params[k] for k in keys] + [status, reason] +
                       [values.get(c, "") for c in VALUES] + ["1.5"])
    return path


def values(ppd, diameter, failed=False, fraction=0.0):
    return {"ppd_m": ppd * 5e-4, "ppd_over_dp": ppd, "crater_diameter_m": diameter * 5e-4,
            "crater_diameter_over_dp": diameter, "projectile_failed": str(failed).lower(),
            "projectile_damaged_mass_fraction": fraction}


def make_fake_study(root):
    # (a) fig7_ppd: JC + Yg1 at 1500 (run dir), 2300 (run dir without a resolved deck), 3000
    # (failed: NaN PPD, damaged), 4000 (completed, no run directory); EPP + Yg1 at 1500 and
    # 3000; one run not run yet.
    keys = [SPEED, STEEL, GRAPHITE]
    rows = []
    for v, steel, status, reason, vals in [
        ("1500", "steel_52100_jc", "completed", "", values(1.25, 2.5)),
        ("2300", "steel_52100_jc", "completed", "", values(1.5, 3.0)),
        ("3000", "steel_52100_jc", "failed", "unphysical state: negative density, cell (3, 4)",
         values(float("nan"), 3.5, True, 0.375)),
        ("4000", "steel_52100_jc", "completed", "", values(1.0, 4.0, True, 1.0)),
        ("1500", "steel_52100_epp", "completed", "", values(1.125, 2.25)),
        ("3000", "steel_52100_epp", "completed", "", values(1.75, 3.25)),
        ("4500", "steel_52100_epp", "not_run", "interrupted", {}),
    ]:
        name = f"run_{len(rows):04d}_speed={v}_material={steel}_material=edm3_yg1"
        rows.append((name, {SPEED: v, STEEL: steel, GRAPHITE: "edm3_yg1"}, status, reason, vals))
    path = write_sweep(root, "fig7_ppd", keys, ["mesh.cell_size=100e-6"], rows)
    write_run_dir(os.path.join(path, "runs", rows[0][0]), [0.0, 1e-6])
    write_run_dir(os.path.join(path, "runs", rows[1][0]), [0.0, 1e-6], resolved_deck=False)
    with open(os.path.join(path, "runs", rows[1][0], "snapshots", "snapshot_00002.h5"), "wb") as f:
        f.write(b"not an HDF5 file")  # the last snapshot unreadable: the outline alone is drawn
    write_run_dir(os.path.join(path, "runs", rows[2][0]), [0.0, 0.5e-6], damaged_below=-0.3e-3)

    # (b) fig8_crater_pl: speed x steel x P_l, completed, no run directories.
    keys = [SPEED, STEEL, P_L]
    rows = [(f"run_{k:04d}", {SPEED: v, STEEL: s, P_L: p}, "completed", "",
             values(1.0, 2.0 + k * 0.125)) for k, (v, s, p) in enumerate(
                 (v, s, p) for v in ("1500", "3000") for s in ("steel_52100_jc", "steel_52100_epp")
                 for p in ("140e6", "200e6"))]
    write_sweep(root, "fig8_crater_pl", keys, [f"{GRAPHITE}=edm3_yg1", f"{EPS_G}=0.1"], rows)

    # (c) fig9_crater_epsg without sweep.toml: keys from the results.csv header.
    keys = [SPEED, EPS_G, P_L]
    rows = [(f"run_{k:04d}", {SPEED: v, EPS_G: e, P_L: "150e6"}, "completed", "",
             values(1.0, 2.0 + k * 0.25)) for k, (v, e) in enumerate(
                 (v, e) for v in ("2000", "3500") for e in ("0.1", "0.5"))]
    write_sweep(root, "fig9_crater_epsg", keys, [], rows, with_definition=False)

    # (d) fig10_damage: two runs with snapshots at 0, 11 and 12 us.
    keys = [EPS_G]
    rows = [(f"run_{k:04d}_eps_g={e}", {EPS_G: e}, "completed", "", values(1.0, 3.0))
            for k, e in enumerate(("0.1", "0.5"))]
    path = write_sweep(root, "fig10_damage", keys,
                       [f"{SPEED}=2685", f"{STEEL}=steel_52100_jc", f"{GRAPHITE}=edm3_yg1"], rows)
    for row in rows:
        write_run_dir(os.path.join(path, "runs", row[0]), [0.0, 11e-6, 12e-6])


PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
FIGURES = ("fig6_shapes.png", "fig7_ppd.png", "fig8_crater_pl.png", "fig9_crater_epsg.png",
           "fig10_damage.png")


class FakeStudy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = tempfile.mkdtemp(prefix="crater_study_")
        make_fake_study(cls.root)
        cls.result = subprocess.run(
            [sys.executable, os.path.join(HERE, "figures.py"), cls.root, "--fig-dir",
             os.path.join(cls.root, "figs"), "--shape-velocities", "1500,2300,3000,4000"],
            capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"), timeout=120)

    @classmethod
    def tearDownClass(cls):
        if os.environ.get("KEEP_FAKE_STUDY"):
            print(f"fake study kept in {cls.root}", file=sys.stderr)
        else:
            shutil.rmtree(cls.root)

    def test_exit_status_zero(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_every_png_written(self):
        for name in FIGURES:
            path = os.path.join(self.root, "figs", name)
            self.assertTrue(os.path.exists(path), name)
            with open(path, "rb") as f:
                self.assertEqual(f.read(8), PNG_MAGIC, name)
            self.assertGreater(os.path.getsize(path), 10000, name)

    def test_table_printed_and_saved(self):
        out = self.result.stdout
        for heading in ("### fig7_ppd", "### fig8_crater_pl", "### fig9_crater_epsg",
                        "### fig10_damage"):
            self.assertIn(heading, out)
        self.assertIn("| JC + Yg1 | 1500 | 1.250 | 2.500 | no | 0.000 | completed |", out)
        self.assertIn("| JC + Yg1 | 3000 | – | 3.500 | yes | 0.375 | failed |", out)
        self.assertIn("| EPP + Yg1, P_l = 200 MPa | 3000 | 1.000 | 2.875 | no | 0.000 |", out)
        self.assertIn("eps_g = 50 %", out)
        with open(os.path.join(self.root, "figs", "study_table.md")) as f:
            self.assertEqual(f.read().strip(), out.strip())

    def test_not_run_rows_are_skipped_with_a_warning(self):
        self.assertNotIn("| 4500 |", self.result.stdout)
        self.assertIn("run_0006_speed=4500", self.result.stderr)
        self.assertIn("not_run: interrupted; skipped", self.result.stderr)

    def test_missing_run_directory_warns(self):
        self.assertIn("fig7_ppd: 3 finished run(s) without a run directory "
                      "(run_0003_speed=4000_material=steel_52100_jc_material=edm3_yg1, ",
                      self.result.stderr)
        self.assertIn("fig8_crater_pl: 8 finished run(s) without a run directory",
                      self.result.stderr)

    def test_unreadable_snapshot_warns(self):
        self.assertIn("snapshot_00002.h5: unreadable snapshot", self.result.stderr)

    def test_figure_10_uses_the_snapshot_at_12_us(self):
        self.assertNotIn("nearest snapshot", self.result.stderr)
        run = figures.Sweep(os.path.join(self.root, "fig10_damage")).runs[0]
        self.assertEqual(figures.nearest_snapshot(run, 12e-6)["time"], 12e-6)
        self.assertEqual(figures.nearest_snapshot(run, 11.4e-6)["time"], 11e-6)

    def test_categories_match_the_written_fields(self):
        run = figures.Sweep(os.path.join(self.root, "fig10_damage")).runs[1]
        path = run.snapshots()[-1]
        steel, graphite, damage = write_snapshot(path, 12e-6, -1.0)  # same fields, rewritten
        cat = figures.categories(run, figures.read_snapshot(path))
        np.testing.assert_array_equal(cat == 3, steel > 0.5)
        np.testing.assert_array_equal(cat == 2, (graphite > 0.5) & (damage >= 0.5))
        np.testing.assert_array_equal(cat == 1, (graphite > 0.5) & (damage < 0.5))
        self.assertTrue((cat == 2).any() and (cat == 1).any() and (cat == 0).any())

    def test_materials_come_from_the_snapshot_without_a_resolved_deck(self):
        sweep = figures.Sweep(os.path.join(self.root, "fig7_ppd"))
        run = sweep.runs[1]  # no deck.resolved.toml: the swept material and the snapshot
        snap = figures.read_snapshot(run.snapshots()[0])
        self.assertEqual(run.classes(snap), (["steel_52100_jc"], ["edm3_yg1"]))

    def test_damage_weighted_by_volume_fraction(self):
        snap = {"density": np.zeros((1, 2)), "volume_fraction_a": np.array([[0.5, 0.0]]),
                "volume_fraction_b": np.array([[0.25, 0.0]]), "damage_a": np.array([[1.0, 1.0]])}
        vf, damage = figures.class_fields(snap, ["a", "b"])
        np.testing.assert_allclose(vf, [[0.75, 0.0]])
        np.testing.assert_allclose(damage, [[0.5 / 0.75, 0.0]])

    def test_variants_and_styles(self):
        labels = [g[0] for g in figures.groups(figures.Sweep(os.path.join(self.root,
                                                                          "fig8_crater_pl")))]
        self.assertEqual(labels, ["JC + Yg1, $P_l$ = 140 MPa", "JC + Yg1, $P_l$ = 200 MPa",
                                  "EPP + Yg1, $P_l$ = 140 MPa", "EPP + Yg1, $P_l$ = 200 MPa"])
        styles = [g[1] for g in figures.groups(figures.Sweep(os.path.join(self.root,
                                                                          "fig8_crater_pl")))]
        self.assertEqual([s["ls"] for s in styles], ["-", "-", "--", "--"])
        self.assertEqual([s["color"] for s in styles], ["C0", "C1", "C0", "C1"])


class MissingStudy(unittest.TestCase):
    def test_empty_root_is_an_error(self):
        with tempfile.TemporaryDirectory() as root:
            r = subprocess.run([sys.executable, os.path.join(HERE, "figures.py"), root],
                               capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 1)
        self.assertIn("no sweep directory", r.stderr)


class RunStudyDryRun(unittest.TestCase):
    """run_study.sh --dry-run: one crater sweep per figure with the study's keys and values."""

    def setUp(self):
        r = subprocess.run(["bash", os.path.join(HERE, "run_study.sh"), "--dry-run",
                            "--crater", "/fake/crater", "--cell-size", "50e-6", "--out", "/o"],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.commands = {}
        for line in r.stdout.splitlines():
            argv = shlex.split(line)
            self.commands[argv[argv.index("-o") + 1]] = argv

    def pairs(self, name, flag):
        argv = self.commands[f"/o/{name}"]
        return dict(argv[k + 1].split("=", 1) for k, a in enumerate(argv) if a == flag)

    def test_four_sweeps(self):
        self.assertEqual(sorted(self.commands), ["/o/fig10_damage", "/o/fig7_ppd",
                                                 "/o/fig8_crater_pl", "/o/fig9_crater_epsg"])
        for argv in self.commands.values():
            self.assertEqual(argv[:2], ["/fake/crater", "sweep"])
            self.assertTrue(argv[2].endswith("examples/steel_on_edm3.toml"))
            self.assertEqual(self.pairs(os.path.basename(argv[-1]), "--set")["mesh.cell_size"],
                             "50e-6")

    def test_figure_7_sweep(self):
        p = self.pairs("fig7_ppd", "--param")
        self.assertEqual(p[SPEED], "1100,1500,1800,2000,2300,2685,3000,3200,3500,4000,4500")
        self.assertEqual(p[STEEL], "steel_52100_epp,steel_52100_jc")
        self.assertEqual(p[GRAPHITE], "edm3_yg1,edm3_yg2")

    def test_figure_8_and_9_sweeps(self):
        self.assertEqual(self.pairs("fig8_crater_pl", "--param")[P_L], "140e6,150e6,200e6")
        self.assertEqual(self.pairs("fig8_crater_pl", "--set")[EPS_G], "0.1")
        p = self.pairs("fig9_crater_epsg", "--param")
        self.assertEqual((p[EPS_G], p[P_L]), ("0.1,0.5", "140e6,150e6"))
        self.assertEqual(self.pairs("fig9_crater_epsg", "--set")[STEEL], "steel_52100_jc")

    def test_figure_10_sweep(self):
        s = self.pairs("fig10_damage", "--set")
        self.assertEqual((s[SPEED], s["time.end"], s[P_L]), ("2685", "12e-6", "150e6"))
        self.assertEqual(self.pairs("fig10_damage", "--param")[EPS_G], "0.1,0.5")

    def test_bad_sweep_name_refused(self):
        r = subprocess.run(["bash", os.path.join(HERE, "run_study.sh"), "--dry-run", "--only",
                            "a,e"], capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 2)
        self.assertIn("unknown sweep 'e'", r.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
