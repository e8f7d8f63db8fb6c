#!/usr/bin/python3
"""The projectile's strain-hardened layer in one run's snapshot (docs/study_tools.md).

The paper (section 3; ../shared/data/materials.md, "What the paper's simulations report")
says that at 2000 m/s "a hardened layer under 40 um thick carries strains above 10 %". This
measures that layer: from the projectile's mass centroid, rays fan out over the front half of
the body (the side facing -z, where the projectile moves), at polar angles theta from the -z
axis. Along each ray the surface is the first point where the projectile's volume fraction
drops below 1/2, and the layer is the stretch inward from there over which the projectile's
equivalent plastic strain stays at or above the threshold. Samples take the value of the cell
they fall in, so a thickness is good to about a cell's diagonal.

    /usr/bin/python3 tools/study/hardened_layer.py RUN_DIR [RUN_DIR ...] [--strain 0.1]
        [--snapshot PATH] [--figure PNG]
"""
import argparse
import glob
import json
import math
import os
import sys
import tomllib

import numpy as np
import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import figures  # noqa: E402


def projectile_materials(run_dir):
    """The deck names of the projectile's materials, from the run's deck.resolved.toml."""
    path = os.path.join(run_dir, "deck.resolved.toml")
    with open(path, "rb") as f:
        deck = tomllib.load(f)
    objects = deck.get("objects", {})
    projectile = objects.get("projectile")
    if projectile is None or "material" not in projectile:
        raise ValueError(f"{path}: no objects.projectile.material")
    return [projectile["material"]]


def last_snapshot(run_dir):
    paths = sorted(glob.glob(os.path.join(run_dir, "snapshots", "snapshot_*.h5")))
    if not paths:
        raise ValueError(f"{run_dir}: no snapshots/snapshot_*.h5")
    return paths[-1]


def read(path, materials):
    """(r nodes, z nodes, projectile vf, vf-weighted plastic strain, density, time)."""
    with h5py.File(path, "r") as f:
        r, z = f["r_nodes"][...], f["z_nodes"][...]
        time = float(f.attrs["time"])
        vf = np.zeros((z.size - 1, r.size - 1))
        strain = np.zeros_like(vf)
        mass = np.zeros_like(vf)
        for m in materials:
            name = figures.hdf5_name(m)
            key = f"volume_fraction_{name}"
            if key not in f or f"plastic_strain_{name}" not in f:
                raise ValueError(f"{path}: no {key} / plastic_strain_{name}")
            v = f[key][...]
            vf += v
            strain += v * f[f"plastic_strain_{name}"][...]
            mass += v * f[f"density_{name}"][...]
    with np.errstate(invalid="ignore", divide="ignore"):
        strain = np.where(vf > 0, strain / np.maximum(vf, 1e-300), 0.0)
    return r, z, vf, strain, mass, time


def cell_volumes(r, z):
    """(nz, nr) RZ cell volumes 2 pi r_c dr dz."""
    rc = 0.5 * (r[1:] + r[:-1])
    return np.outer(np.diff(z), 2.0 * math.pi * rc * np.diff(r))


def centroid_z(r, z, mass):
    """The axial mass centroid of the projectile."""
    zc = 0.5 * (z[1:] + z[:-1])
    m = mass * cell_volumes(r, z)
    if m.sum() <= 0:
        raise ValueError("no projectile mass in the snapshot")
    return float((m.sum(axis=1) * zc).sum() / m.sum())


def ray(r, z, vf, strain, z0, theta, threshold, ds, length):
    """(surface distance, layer thickness, strain at the surface) along the ray from (0, z0)
    at polar angle theta (radians) from -z; None when the ray starts outside the body."""
    s = np.arange(0.0, length, ds)
    pr, pz = s * math.sin(theta), z0 - s * math.cos(theta)
    i = np.searchsorted(r, pr, side="right") - 1
    j = np.searchsorted(z, pz, side="right") - 1
    on_mesh = (i >= 0) & (i < r.size - 1) & (j >= 0) & (j < z.size - 1)
    inside = np.zeros(s.size, dtype=bool)
    eps = np.zeros(s.size)
    inside[on_mesh] = vf[j[on_mesh], i[on_mesh]] >= 0.5
    eps[on_mesh] = strain[j[on_mesh], i[on_mesh]]
    if not inside[0]:
        return None
    outside = np.nonzero(~inside)[0]
    last = (outside[0] if outside.size else s.size) - 1
    surface = s[last] + 0.5 * ds
    k = last
    while k >= 0 and eps[k] >= threshold:
        k -= 1
    thickness = s[last] - s[k] if k >= 0 else surface  # hardened all the way to the centroid
    return surface, thickness, eps[last]


def measure(path, materials, threshold=0.1, angles=19, max_angle=90.0):
    """{time, centroid, rows: [(theta deg, surface m, thickness m, surface strain)], summary}."""
    r, z, vf, strain, mass, time = read(path, materials)
    z0 = centroid_z(r, z, mass)
    h = min(np.diff(r).min(), np.diff(z).min())
    # Rays need reach only past the body: its farthest node from the centroid, and a cell more.
    jj, ii = np.nonzero(vf >= 0.5)
    if ii.size == 0:
        raise ValueError(f"{path}: no cell is at least half projectile")
    length = math.hypot(r[ii.max() + 1], max(abs(z[jj.min()] - z0), abs(z[jj.max() + 1] - z0)))
    length += 2.0 * h
    rows = []
    for theta in np.linspace(0.0, max_angle, angles):
        got = ray(r, z, vf, strain, z0, math.radians(theta), threshold, 0.25 * h, length)
        if got is not None:
            rows.append((float(theta),) + tuple(float(x) for x in got))
    if not rows:
        raise ValueError(f"{path}: the projectile's centroid is not inside the body")
    thickness = np.array([row[2] for row in rows])
    vol = cell_volumes(r, z) * vf
    hardened = vol[strain >= threshold].sum() / vol.sum()
    return {
        "fields": (r, z, vf, strain),
        "snapshot": path, "time_s": time, "threshold": threshold, "cell_m": float(h),
        "centroid_z_m": z0, "rows": rows,
        "nose_thickness_m": rows[0][2] if rows[0][0] == 0.0 else math.nan,
        "median_thickness_m": float(np.median(thickness)),
        "max_thickness_m": float(thickness.max()),
        "hardened_volume_fraction": float(hardened),
        "max_plastic_strain": float(strain[vf >= 0.5].max()) if (vf >= 0.5).any() else 0.0,
    }


def draw(results, labels, threshold, path):
    """One panel per run: the projectile's plastic strain (where its volume fraction is at
    least 1/2), the threshold's contour, and each ray's layer as a segment."""
    fig, axes = plt.subplots(1, len(results), figsize=(3.2 * len(results), 3.6), squeeze=False)
    for ax, result, label in zip(axes[0], results, labels):
        r, z, vf, strain = result["fields"]
        shown = np.ma.masked_where(vf < 0.5, strain)
        jj, ii = np.nonzero(vf >= 0.5)
        mesh = ax.pcolormesh(r * 1e3, z * 1e3, shown, cmap="viridis", vmin=0.0,
                             vmax=max(3.0 * threshold, 1e-12), shading="flat")
        rc, zc = 0.5 * (r[1:] + r[:-1]), 0.5 * (z[1:] + z[:-1])
        inside = np.where(vf >= 0.5, strain, 0.0)
        if inside.max() >= threshold:  # no contour to draw where nothing reaches it
            ax.contour(rc * 1e3, zc * 1e3, inside, levels=[threshold], colors="w",
                       linewidths=0.8)
        z0 = result["centroid_z_m"]
        for theta, surface, thickness, _ in result["rows"]:
            t = math.radians(theta)
            s = np.array([surface - thickness, surface])
            ax.plot(s * math.sin(t) * 1e3, (z0 - s * math.cos(t)) * 1e3, "r-", lw=1.2)
        ax.set_xlim(0.0, (r[ii.max() + 1] + 0.05e-3) * 1e3)
        ax.set_ylim((z[jj.min()] - 0.05e-3) * 1e3, (z[jj.max() + 1] + 0.05e-3) * 1e3)
        ax.set_aspect("equal")
        ax.set_xlabel("r (mm)")
        ax.set_title(f"{label}\nt = {result['time_s'] * 1e6:.2f} us, nose "
                     f"{result['nose_thickness_m'] * 1e6:.0f} um", fontsize=8)
    axes[0][0].set_ylabel("z (mm)")
    fig.colorbar(mesh, ax=axes[0].tolist(), label="plastic strain", shrink=0.8)
    fig.savefig(path, dpi=150)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="+", help="run directories (deck.resolved.toml, snapshots/)")
    p.add_argument("--snapshot", help="this snapshot instead of the run's last (one run only)")
    p.add_argument("--strain", type=float, default=0.1, help="strain threshold (default 0.1)")
    p.add_argument("--angles", type=int, default=19, help="rays over 0-90 deg (default 19)")
    p.add_argument("--figure", help="draw the strain maps, one panel per run, to this PNG")
    p.add_argument("--labels", help="comma-separated panel titles (default: the run directories' "
                   "names)")
    p.add_argument("--json", action="store_true", help="print the results as JSON")
    a = p.parse_args(argv)
    labels = [os.path.basename(os.path.normpath(run)) for run in a.runs]
    if a.labels is not None:
        labels = a.labels.split(",")
        if len(labels) != len(a.runs):
            print(f"hardened_layer.py: --labels has {len(labels)} titles for {len(a.runs)} runs",
                  file=sys.stderr)
            return 2
    if not a.strain > 0 or a.angles < 1:
        print(f"hardened_layer.py: --strain {a.strain} must be > 0 and --angles {a.angles} "
              ">= 1", file=sys.stderr)
        return 2
    if a.snapshot and len(a.runs) > 1:
        print("hardened_layer.py: --snapshot takes one run directory", file=sys.stderr)
        return 2
    results = []
    try:
        for run in a.runs:
            path = a.snapshot or last_snapshot(run)
            results.append(measure(path, projectile_materials(run), a.strain, a.angles))
    except (OSError, ValueError, KeyError) as e:
        print(f"hardened_layer.py: {e}", file=sys.stderr)
        return 1
    if a.figure:
        draw(results, labels, a.strain, a.figure)
    if a.json:
        print(json.dumps([{k: v for k, v in res.items() if k != "fields"} for res in results],
                         indent=1))
        return 0
    um = 1e6
    for result in results:
        print(f"{result['snapshot']}: t = {result['time_s'] * 1e6:.3f} us, cells "
              f"{result['cell_m'] * um:.2f} um, strain >= {a.strain:g}")
        print("theta_deg,surface_um,layer_um,surface_strain")
        for theta, surface, thickness, eps in result["rows"]:
            print(f"{theta:.1f},{surface * um:.1f},{thickness * um:.1f},{eps:.3f}")
        print(f"nose {result['nose_thickness_m'] * um:.1f} um, median "
              f"{result['median_thickness_m'] * um:.1f} um, max "
              f"{result['max_thickness_m'] * um:.1f} um; hardened volume share "
              f"{result['hardened_volume_fraction']:.3f}; peak strain "
              f"{result['max_plastic_strain']:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
