#!/usr/bin/python3
"""Split a crater run's penetration into its entry and its steady drag, so that two cell sizes
can be compared phase by phase (docs/study.md, "Why R2", session 21).

- Entry: the projectile's velocity when its tip first reaches given depths (in d_p below the
  target surface, z = 0), from history.csv's projectile_tip_z and projectile_velocity_z.
- Steady drag: sigma(v) = -(m / A) dv/dt (A = pi d_p^2 / 4) at given velocities, dv/dt the slope
  of a straight line fitted to v(t) over the part of the run where v is within +-window of the
  velocity (its first pass). Compared at the same velocity rather than the same time or depth,
  two meshes' drags differ only by the scheme, not by how much speed each has lost so far.

    /usr/bin/python3 tools/study/penetration_phases.py RUN_DIR [RUN_DIR ...]
        [--depths 0.25,0.5,1,2] [--velocities 1200,1000,800,600,400] [--window 50]

Prints CSV: run, v_at_<d>dp (m/s; empty where the tip never got that deep) and
sigma_at_<v>_GPa (empty where the run never slowed to that velocity).
"""
import argparse
import math
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from drag_fit import read_run  # noqa: E402  (the same run reader)


def load(run_dir):
    """(mass kg, diameter m, t, depth = -tip_z, v = -velocity_z) of a run directory."""
    summary, rows = read_run(run_dir)
    t = np.array([float(r["time"]) for r in rows])
    depth = np.array([-float(r["projectile_tip_z"]) for r in rows])
    v = np.array([-float(r["projectile_velocity_z"]) for r in rows])
    return summary["projectile_mass_kg"], summary["projectile_diameter_m"], t, depth, v


def velocity_at_depth(depth, v, target):
    """v where depth first reaches `target` (linear between the two rows), or None."""
    reached = np.nonzero(depth >= target)[0]
    if reached.size == 0:
        return None
    i = reached[0]
    if i == 0:
        return float(v[0])
    w = (target - depth[i - 1]) / (depth[i] - depth[i - 1])
    return float(v[i - 1] + w * (v[i] - v[i - 1]))


def drag_at_velocity(t, v, mass, diameter, target, window):
    """sigma = -(m / A) dv/dt at v = target (Pa), or None if the run has no such stretch."""
    entered = np.nonzero(v <= target + window)[0]
    if entered.size == 0:
        return None
    start = entered[0]
    below = np.nonzero(v[start:] < target - window)[0]
    if below.size == 0:
        return None
    stop = start + below[0]
    if stop - start < 3:
        return None
    slope = np.polyfit(t[start:stop + 1], v[start:stop + 1], 1)[0]
    return -slope * mass / (math.pi * diameter**2 / 4.0)


def floats(text):
    return [float(x) for x in text.split(",") if x]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", help="run directories (summary.json + history.csv)")
    ap.add_argument("--depths", type=floats, default=floats("0.25,0.5,1,2"),
                    help="tip depths in d_p, comma-separated (default 0.25,0.5,1,2)")
    ap.add_argument("--velocities", type=floats, default=floats("1200,1000,800,600,400"),
                    help="velocities (m/s) at which to give the drag (default 1200,...,400)")
    ap.add_argument("--window", type=float, default=50.0,
                    help="half-width (m/s) of the velocity band the slope is fitted on")
    args = ap.parse_args(argv)
    header = ["run"] + [f"v_at_{d:g}dp" for d in args.depths]
    header += [f"sigma_at_{v:g}_GPa" for v in args.velocities]
    print(",".join(header))
    for run in args.runs:
        try:
            mass, diameter, t, depth, v = load(run)
        except (OSError, KeyError, ValueError) as e:
            print(f"penetration_phases: {run}: {e}", file=sys.stderr)
            return 1
        cells = [run]
        for d in args.depths:
            vd = velocity_at_depth(depth, v, d * diameter)
            cells.append("" if vd is None else f"{vd:.1f}")
        for target in args.velocities:
            s = drag_at_velocity(t, v, mass, diameter, target, args.window)
            cells.append("" if s is None else f"{s / 1e9:.4f}")
        print(",".join(cells))
    return 0


if __name__ == "__main__":
    sys.exit(main())
