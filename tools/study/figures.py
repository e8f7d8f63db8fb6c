#!/usr/bin/python3
"""The founding study's figures 6-10 from the sweeps of tools/study/run_study.sh.

Usage: tools/study/figures.py STUDY_ROOT [--fig-dir DIR] [--shape-velocities 1500,2300,3000,4000]
                              [--fig10-time 12e-6]

STUDY_ROOT holds the sweep directories fig7_ppd, fig8_crater_pl, fig9_crater_epsg, fig10_damage
(each a `crater sweep` directory: results.csv, sweep.toml, runs/<run>/). Writes into DIR
(default STUDY_ROOT/figures): fig6_shapes.png, fig7_ppd.png, fig8_crater_pl.png,
fig9_crater_epsg.png, fig10_damage.png and study_table.md, and prints that markdown table of the
main numbers. A missing sweep or run is skipped with a warning on stderr; runs that did not
complete are drawn as crosses, apart from the lines. Needs only Debian's python3-numpy,
python3-matplotlib and python3-h5py. docs/study_tools.md.
"""
import argparse
import csv
import glob
import math
import os
import re
import sys
import tomllib

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import BoundaryNorm, ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.transforms import blended_transform_factory  # noqa: E402

import h5py  # noqa: E402

SPEED = "objects.projectile.speed"
STEEL = "objects.projectile.material"
GRAPHITE = "objects.target.material"
# The paper's regimes (section 3, /work/shared/data/materials.md): R1 below 2000 m/s, R2 2000-3200,
# R3 above 3200.
REGIMES = (("R1", None, 2000.0, "#dbe9f6"), ("R2", 2000.0, 3200.0, "#fdf0d5"),
           ("R3", 3200.0, None, "#f6dbdb"))
SHORT_NAMES = {"steel_52100_epp": "EPP", "steel_52100_jc": "JC", "edm3_yg1": "Yg1",
               "edm3_yg2": "Yg2"}
# A material (or class) counts as present in a cell at this volume fraction, and damaged at this
# damage: the diagnostics' defaults (docs/diagnostics.md).
PRESENT = 0.5
DAMAGED = 0.5


def warn(message):
    print(f"figures.py: warning: {message}", file=sys.stderr)


def number(text):
    """A results.csv field as a float: NaN when empty or not a number; true/false as 1/0."""
    if text in ("true", "false"):
        return 1.0 if text == "true" else 0.0
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def key_suffix(params, suffix):
    """The value of the parameter whose dotted key ends with `suffix` (e.g. '.porosity.P_l')."""
    for key, value in params.items():
        if key.endswith(suffix):
            return value
    return None


def hdf5_name(material):
    """A material's name as the snapshot datasets spell it (docs/output.md)."""
    return re.sub(r"[^A-Za-z0-9_-]", "_", material)


class Run:
    """One row of a sweep's results.csv, with its parameters (the sweep's --set overrides,
    then the swept values) and its run directory."""

    def __init__(self, sweep, row):
        self.name = row["run"]
        self.status = row.get("status", "")
        self.reason = row.get("reason", "")
        self.row = row
        self.dir = os.path.join(sweep.path, "runs", self.name)
        self.params = dict(sweep.set_values)
        for key in sweep.keys:
            self.params[key] = row.get(key, "")
        self._deck = None

    def value(self, column):
        return number(self.row.get(column, ""))

    @property
    def speed(self):
        return number(self.params.get(SPEED, ""))

    @property
    def ran(self):
        return self.status in ("completed", "failed")

    def deck(self):
        """The run's deck.resolved.toml, {} when it has none."""
        if self._deck is None:
            self._deck = {}
            path = os.path.join(self.dir, "deck.resolved.toml")
            if os.path.exists(path):
                with open(path, "rb") as f:
                    self._deck = tomllib.load(f)
        return self._deck

    def material(self, key):
        """objects.projectile.material / objects.target.material: swept or set, else the run's
        resolved deck."""
        if self.params.get(key):
            return self.params[key]
        obj = key.split(".")[1]
        return self.deck().get("objects", {}).get(obj, {}).get("material", "?")

    def classes(self, snapshot):
        """(projectile materials, target materials) of the run: the resolved deck's diagnostics
        section, else the projectile/target objects' materials, else every non-void material in
        the snapshot that is not the projectile's."""
        diag = self.deck().get("diagnostics", {})
        if diag.get("projectile_materials"):
            return diag["projectile_materials"], diag.get("target_materials", [])
        steel = self.material(STEEL)
        present = [k[len("volume_fraction_"):] for k in snapshot
                   if k.startswith("volume_fraction_") and k != "volume_fraction_void"]
        steel = [steel] if hdf5_name(steel) in present else []
        return steel, [m for m in present if m not in map(hdf5_name, steel)]

    def snapshots(self):
        return sorted(glob.glob(os.path.join(self.dir, "snapshots", "snapshot_*.h5")))


class Sweep:
    """A crater sweep directory: results.csv, the --set and --param lists of sweep.toml."""

    def __init__(self, path):
        self.path = path
        self.name = os.path.basename(os.path.normpath(path))
        self.set_values = {}
        self.keys = []
        definition = os.path.join(path, "sweep.toml")
        if os.path.exists(definition):
            with open(definition, "rb") as f:
                toml = tomllib.load(f)
            for assignment in toml.get("set", []):
                key, _, value = assignment.partition("=")
                self.set_values[key] = value.strip().strip("'\"")
            self.keys = [p["key"] for p in toml.get("param", [])]
        with open(os.path.join(path, "results.csv"), newline="") as f:
            reader = csv.DictReader(f)
            if not self.keys:  # no sweep.toml: the swept keys sit between run and status
                fields = reader.fieldnames or []
                self.keys = fields[1:fields.index("status")] if "status" in fields else []
            self.runs = [Run(self, row) for row in reader]
        for run in self.runs:
            if not run.ran:
                warn(f"{self.name}/{run.name}: {run.status or 'no status'}"
                     f"{': ' + run.reason if run.reason else ''}; skipped")
        lost = [r.name for r in self.usable() if not os.path.isdir(r.dir)]
        if lost:
            more = f" and {len(lost) - 3} more" if len(lost) > 3 else ""
            warn(f"{self.name}: {len(lost)} finished run(s) without a run directory "
                 f"({', '.join(lost[:3])}{more}): only their results.csv row is used")

    def usable(self):
        return [r for r in self.runs if r.ran]


def load_sweep(root, name):
    path = os.path.join(root, name)
    if not os.path.exists(os.path.join(path, "results.csv")):
        warn(f"{path}: no results.csv; its figure is skipped")
        return None
    return Sweep(path)


# ---- labels ---------------------------------------------------------------------------------


def megapascal(text):
    return f"{number(text) / 1e6:g} MPa"


def percent(text):
    return f"{number(text) * 100:g} %"


def variant_label(run, group_keys):
    """'JC + Yg1, P_l = 150 MPa, eps_g = 10 %': the models, then each other swept key."""
    parts = [f"{SHORT_NAMES.get(run.material(STEEL), run.material(STEEL))} + "
             f"{SHORT_NAMES.get(run.material(GRAPHITE), run.material(GRAPHITE))}"]
    for key in group_keys:
        if key in (STEEL, GRAPHITE):
            continue
        value = run.params.get(key, "")
        if key.endswith(".P_l"):
            parts.append(f"$P_l$ = {megapascal(value)}")
        elif key.endswith(".eps_g"):
            parts.append(f"$\\varepsilon_g$ = {percent(value)}")
        else:
            parts.append(f"{key.split('.')[-1]} = {value}")
    return ", ".join(parts)


def groups(sweep):
    """The sweep's usable runs by variant (every swept key but the speed), in product order,
    each sorted by speed: [(label, style, [runs])]. The style: a line style and marker per value
    of the first such key, a colour per combination of the others (one key: colours only)."""
    group_keys = [k for k in sweep.keys if k != SPEED]
    by_variant = {}
    for run in sweep.usable():
        by_variant.setdefault(tuple(run.params.get(k, "") for k in group_keys), []).append(run)
    firsts, rests = [], []
    for variant in by_variant:
        if len(variant) > 1 and variant[0] not in firsts:
            firsts.append(variant[0])
        rest = variant[1:] if len(variant) > 1 else variant
        if rest not in rests:
            rests.append(rest)
    out = []
    for variant, runs in by_variant.items():
        k = firsts.index(variant[0]) if len(variant) > 1 else 0
        rest = variant[1:] if len(variant) > 1 else variant
        style = dict(ls=("-", "--", ":", "-.")[k % 4], marker="osD^v"[k % 5],
                     color=f"C{rests.index(rest) % 10}")
        out.append((variant_label(runs[0], group_keys), style,
                    sorted(runs, key=lambda r: r.speed)))
    return out


# ---- figures 7-9: a quantity against the impact speed ----------------------------------------


def shade_regimes(ax, lo, hi):
    for name, a, b, colour in REGIMES:
        a = lo if a is None else max(a, lo)
        b = hi if b is None else min(b, hi)
        if a >= b:
            continue
        ax.axvspan(a, b, color=colour, zorder=0, lw=0)
        ax.text(0.5 * (a + b), 0.98, name, transform=blended_transform_factory(ax.transData,
                ax.transAxes), ha="center", va="top", fontsize=10, color="0.35")
    ax.set_xlim(lo, hi)


def speed_plot(sweep, column, ylabel, title, path):
    """One line per variant of `column` against the speed; runs that failed as crosses (at the
    bottom of the axes when their value is NaN)."""
    variants = groups(sweep)
    if not variants:
        warn(f"{sweep.name}: no run has finished; {os.path.basename(path)} skipped")
        return None
    fig, ax = plt.subplots(figsize=(9.5, 4.8))
    speeds = [r.speed for _, _, runs in variants for r in runs]
    lo, hi = min(speeds), max(speeds)
    pad = 0.04 * (hi - lo) if hi > lo else 100.0
    shade_regimes(ax, lo - pad, hi + pad)
    bottom = blended_transform_factory(ax.transData, ax.transAxes)
    marked = False
    for label, style, runs in variants:
        colour = style["color"]
        done = [r for r in runs if r.status == "completed"]
        ax.plot([r.speed for r in done], [r.value(column) for r in done], ms=4, label=label,
                **style)
        for r in runs:
            if r.status == "completed":
                continue
            marked = True
            y = r.value(column)
            if math.isfinite(y):
                ax.plot(r.speed, y, "x", color=colour, ms=8, mew=2)
            else:
                ax.plot(r.speed, 0.02, "x", color=colour, ms=8, mew=2, transform=bottom,
                        clip_on=False)
    if marked:
        ax.plot([], [], "x", color="0.3", ms=8, mew=2,
                label="run failed (its value at the stop;\non the axis when NaN)")
    ax.set_xlabel("impact velocity (m/s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path


# ---- snapshots ------------------------------------------------------------------------------


def read_snapshot(path):
    """{dataset: array} of one snapshot plus its time, in a dict; None, with a warning, when
    the file cannot be read or lacks the mesh (r_nodes, z_nodes, density) or its time."""
    try:
        with h5py.File(path, "r") as f:
            data = {k: f[k][...] for k in f}
            data["time"] = float(f.attrs["time"])
        for key in ("r_nodes", "z_nodes", "density"):
            if key not in data:
                raise KeyError(f"no dataset '{key}'")
    except (OSError, KeyError) as e:
        warn(f"{path}: unreadable snapshot ({e}); skipped")
        return None
    return data


def class_fields(snap, materials):
    """(volume fraction, vf-weighted damage) summed over `materials`; zero damage where a
    material has no damage field (no strength)."""
    vf = np.zeros_like(snap["density"])
    damage = np.zeros_like(vf)
    for m in materials:
        f = snap.get(f"volume_fraction_{hdf5_name(m)}")
        if f is None:
            continue
        vf += f
        damage += f * snap.get(f"damage_{hdf5_name(m)}", np.zeros_like(f))
    with np.errstate(invalid="ignore", divide="ignore"):
        return vf, np.where(vf > 0, damage / np.maximum(vf, 1e-300), 0.0)


def node_coords(snap):
    return snap["r_nodes"], snap["z_nodes"]


def read_outline(run):
    """[(r, z) arrays per polyline] from projectile_outline.csv; [] when absent."""
    path = os.path.join(run.dir, "projectile_outline.csv")
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        rows = [(int(c), float(r), float(z)) for c, r, z in
                ([row["contour"], row["r"], row["z"]] for row in csv.DictReader(f))]
    lines = []
    for c in sorted({row[0] for row in rows}):
        pts = np.array([(r, z) for cc, r, z in rows if cc == c])
        lines.append((pts[:, 0], pts[:, 1]))
    return lines


def box_of(mask, r, z):
    """(r0, r1, z0, z1) of the cells where mask holds; None if none."""
    jj, ii = np.nonzero(mask)
    if ii.size == 0:
        return None
    return r[ii.min()], r[ii.max() + 1], z[jj.min()], z[jj.max() + 1]


def padded(box, pad, minimum):
    r0, r1, z0, z1 = box
    dr, dz = max(r1 - r0, minimum), max(z1 - z0, minimum)
    return 0.0, r0 + dr + pad * dr, 0.5 * (z0 + z1) - (0.5 + pad) * dz, 0.5 * (z0 + z1) + (
        0.5 + pad) * dz


# ---- figure 6: projectile shapes ------------------------------------------------------------


def shapes_figure(sweep, velocities, path):
    """The final projectile of JC + Yg1 at each velocity: damage of the steel where its volume
    fraction > 0.5 (blue intact .. red failed) and the fraction-0.5 outline. Every panel spans
    the same r and z lengths, so the shapes compare at one scale."""
    panels = []
    for v in velocities:
        runs = [r for r in sweep.usable() if r.speed == v and r.material(STEEL) ==
                "steel_52100_jc" and r.material(GRAPHITE) == "edm3_yg1"]
        if not runs:
            warn(f"{sweep.name}: no JC + Yg1 run at {v:g} m/s; left out of "
                 f"{os.path.basename(path)}")
            continue
        run = runs[0]
        outline, field, boxes = read_outline(run), None, []
        snaps = run.snapshots()
        snap = read_snapshot(snaps[-1]) if snaps else None
        if snap is not None:
            vf, damage = class_fields(snap, run.classes(snap)[0])
            r, z = node_coords(snap)
            if box_of(vf > PRESENT, r, z) is not None:
                field = (r, z, np.ma.masked_where(~(vf > PRESENT), damage))
                boxes.append(box_of(vf > PRESENT, r, z))
        for lr, lz in outline:
            boxes.append((lr.min(), lr.max(), lz.min(), lz.max()))
        if not boxes:
            warn(f"{sweep.name}/{run.name}: no projectile in its last snapshot and no "
                 f"projectile_outline.csv; left out of {os.path.basename(path)}")
            continue
        box = (0.0, max(b[1] for b in boxes), min(b[2] for b in boxes), max(b[3] for b in boxes))
        panels.append((run, outline, field, box))
    if not panels:
        warn(f"{sweep.name}: no run for {os.path.basename(path)}; skipped")
        return None
    span_r = 1.15 * max(max(b[1] for _, _, _, b in panels), 0.3e-3)
    span_z = 1.15 * max(max(b[3] - b[2] for _, _, _, b in panels), 0.3e-3)
    fig, axes = plt.subplots(1, len(panels), figsize=(2.6 * len(panels) + 1.2, 4.2),
                             squeeze=False, layout="constrained")
    mappable = None
    for ax, (run, outline, field, box) in zip(axes[0], panels):
        if field is not None:
            mappable = ax.pcolormesh(field[0] * 1e3, field[1] * 1e3, field[2], cmap="coolwarm",
                                     vmin=0.0, vmax=1.0)
        for lr, lz in outline:
            ax.plot(lr * 1e3, lz * 1e3, "k-", lw=1.0)
        middle = 0.5 * (box[2] + box[3])
        ax.set_xlim(0.0, span_r * 1e3)
        ax.set_ylim((middle - 0.5 * span_z) * 1e3, (middle + 0.5 * span_z) * 1e3)
        ax.axhline(0.0, color="0.5", lw=0.6, ls="--")
        ax.set_aspect("equal")
        failed = "" if run.status == "completed" else " (run failed)"
        ax.set_title(f"{run.speed:g} m/s{failed}", fontsize=10)
        fraction = run.value("projectile_damaged_mass_fraction")
        ax.set_xlabel(f"r (mm)\ndamaged {cell(fraction * 100, '{:.0f}')} % of the mass\n"
                      f"PPD/$d_p$ = {cell(run.value('ppd_over_dp'), '{:.2f}')}", fontsize=9)
    axes[0][0].set_ylabel("z (mm)")
    if mappable is not None:
        fig.colorbar(mappable, ax=axes[0].tolist(), label="steel damage", shrink=0.8)
    fig.suptitle("Final projectile shape, JC steel into Yg1 graphite", fontsize=11)
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path


# ---- figure 10: damaged and intact target ----------------------------------------------------

CATEGORY_COLOURS = ("white", "#2f6fd0", "#d0302f", "0.55")  # void/mixed, intact, damaged, steel
CATEGORY_NAMES = ("void or mixed", "intact graphite", "damaged graphite", "projectile")


def categories(run, snap):
    """Per cell 0 void/mixed, 1 intact target, 2 damaged target (damage >= 0.5), 3 projectile,
    each class taken where its volume fraction > 0.5."""
    steel, target = run.classes(snap)
    vf_p, _ = class_fields(snap, steel)
    vf_t, damage_t = class_fields(snap, target)
    cat = np.zeros(vf_p.shape, dtype=int)
    cat[(vf_t > PRESENT) & (damage_t < DAMAGED)] = 1
    cat[(vf_t > PRESENT) & (damage_t >= DAMAGED)] = 2
    cat[vf_p > PRESENT] = 3
    return cat


def nearest_snapshot(run, time):
    """The snapshot closest in time to `time`, read whole; None if the run has none."""
    best = None
    for path in run.snapshots():
        try:
            with h5py.File(path, "r") as f:
                t = float(f.attrs["time"])
        except (OSError, KeyError) as e:
            warn(f"{path}: unreadable snapshot ({e}); skipped")
            continue
        if best is None or abs(t - time) < abs(best[0] - time):
            best = (t, path)
    return None if best is None else read_snapshot(best[1])


def damage_figure(sweep, time, path):
    panels = []
    for run in sorted(sweep.usable(), key=lambda r: number(key_suffix(r.params, ".eps_g"))):
        snap = nearest_snapshot(run, time)
        if snap is None:
            warn(f"{sweep.name}/{run.name}: no snapshot; left out of {os.path.basename(path)}")
            continue
        if abs(snap["time"] - time) > 0.05 * time:
            warn(f"{sweep.name}/{run.name}: nearest snapshot at t = {snap['time'] * 1e6:.3g} us,"
                 f" not {time * 1e6:.3g} us")
        panels.append((run, snap, categories(run, snap)))
    if not panels:
        warn(f"{sweep.name}: no run for {os.path.basename(path)}; skipped")
        return None
    # One zoom for all panels: the damaged zone, the projectile and the crater (void below the
    # surface), with a margin.
    boxes = []
    for run, snap, cat in panels:
        r, z = node_coords(snap)
        zc = 0.5 * (z[:-1] + z[1:])[:, None]
        box = box_of((cat >= 2) | ((cat == 0) & (zc < 0.0)), r, z)
        if box is not None:
            boxes.append(box)
    if boxes:
        box = (0.0, max(b[1] for b in boxes), min(b[2] for b in boxes), max(b[3] for b in boxes))
        r0, r1, z0, z1 = padded(box, 0.3, 1.0e-3)
    else:
        r, z = node_coords(panels[0][1])
        r0, r1, z0, z1 = r[0], r[-1], z[0], z[-1]
    cmap = ListedColormap(CATEGORY_COLOURS)
    norm = BoundaryNorm([-0.5, 0.5, 1.5, 2.5, 3.5], cmap.N)
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 5.0), squeeze=False,
                             sharey=True)
    for ax, (run, snap, cat) in zip(axes[0], panels):
        r, z = node_coords(snap)
        ax.pcolormesh(r * 1e3, z * 1e3, cat, cmap=cmap, norm=norm)
        ax.set_xlim(r0 * 1e3, min(r1, r[-1]) * 1e3)
        ax.set_ylim(max(z0, z[0]) * 1e3, min(z1, z[-1]) * 1e3)
        ax.set_aspect("equal")
        eps = key_suffix(run.params, ".eps_g")
        failed = "" if run.status == "completed" else ", run failed"
        ax.set_title(f"$\\varepsilon_g$ = {percent(eps)}, t = {snap['time'] * 1e6:.3g} µs{failed}",
                     fontsize=10)
        ax.set_xlabel("r (mm)")
    axes[0][0].set_ylabel("z (mm)")
    fig.legend(handles=[Patch(fc=c, ec="0.3", label=n) for c, n in
                        zip(CATEGORY_COLOURS, CATEGORY_NAMES)], loc="lower center", ncol=4,
               fontsize=8, frameon=False)
    speed = panels[0][0].speed
    fig.suptitle(f"Damaged and intact graphite, {speed:g} m/s", fontsize=11)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path


# ---- the table ------------------------------------------------------------------------------


def cell(x, fmt="{:.3f}"):
    return fmt.format(x) if math.isfinite(x) else "–"


def table(sweeps):
    """Markdown: per sweep, one row per finished run."""
    lines = []
    for sweep in sweeps:
        lines += [f"### {sweep.name}", "",
                  "| variant | v (m/s) | PPD/d_p | crater D/d_p | projectile failed | "
                  "damaged mass fraction | status |", "|---|---|---|---|---|---|---|"]
        for label, _, runs in groups(sweep):
            label = label.replace("$P_l$", "P_l").replace("$\\varepsilon_g$", "eps_g")
            for r in runs:
                failed = r.value("projectile_failed")
                lines.append(
                    f"| {label} | {cell(r.speed, '{:g}')} | {cell(r.value('ppd_over_dp'))} | "
                    f"{cell(r.value('crater_diameter_over_dp'))} | "
                    f"{'–' if math.isnan(failed) else ('yes' if failed else 'no')} | "
                    f"{cell(r.value('projectile_damaged_mass_fraction'))} | {r.status} |")
        lines.append("")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("root", help="the study's output root (run_study.sh --out)")
    ap.add_argument("--fig-dir", help="where the PNGs go (default ROOT/figures)")
    ap.add_argument("--shape-velocities", default="1500,2300,3000,4000",
                    help="impact speeds of figure 6, m/s")
    ap.add_argument("--fig10-time", type=float, default=12e-6,
                    help="time of the figure 10 snapshot, s (default 12e-6)")
    a = ap.parse_args(argv)
    try:
        velocities = [float(v) for v in a.shape_velocities.split(",")]
    except ValueError:
        ap.error(f"--shape-velocities {a.shape_velocities}: not a comma-separated list of numbers")
    fig_dir = a.fig_dir or os.path.join(a.root, "figures")
    os.makedirs(fig_dir, exist_ok=True)

    sweeps = {n: load_sweep(a.root, n) for n in
              ("fig7_ppd", "fig8_crater_pl", "fig9_crater_epsg", "fig10_damage")}
    if not any(sweeps.values()):
        print(f"figures.py: error: no sweep directory with a results.csv under {a.root}",
              file=sys.stderr)
        return 1
    made = []  # (path, whether it was written)
    if sweeps["fig7_ppd"]:
        made.append(speed_plot(sweeps["fig7_ppd"], "ppd_over_dp", "penetration depth PPD / $d_p$",
                               "Projectile penetration depth (figure 7)",
                               os.path.join(fig_dir, "fig7_ppd.png")))
        made.append(shapes_figure(sweeps["fig7_ppd"], velocities,
                                  os.path.join(fig_dir, "fig6_shapes.png")))
    if sweeps["fig8_crater_pl"]:
        made.append(speed_plot(sweeps["fig8_crater_pl"], "crater_diameter_over_dp",
                               "crater diameter D / $d_p$",
                               "Crater diameter, $\\varepsilon_g$ = 10 % (figure 8)",
                               os.path.join(fig_dir, "fig8_crater_pl.png")))
    if sweeps["fig9_crater_epsg"]:
        made.append(speed_plot(sweeps["fig9_crater_epsg"], "crater_diameter_over_dp",
                               "crater diameter D / $d_p$", "Crater diameter, Yg1 (figure 9)",
                               os.path.join(fig_dir, "fig9_crater_epsg.png")))
    if sweeps["fig10_damage"]:
        made.append(damage_figure(sweeps["fig10_damage"], a.fig10_time,
                                  os.path.join(fig_dir, "fig10_damage.png")))

    text = table([s for s in sweeps.values() if s])
    with open(os.path.join(fig_dir, "study_table.md"), "w") as f:
        f.write(text)
    print(text)
    for path in made:
        if path:
            print(f"figures.py: wrote {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
