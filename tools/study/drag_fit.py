#!/usr/bin/python3
"""Fit the projectile's deceleration in a crater run to the drag law of a penetrating sphere,

    sigma(v) = -(m / A) dv/dt = R_t + k v^2        (A = pi d_p^2 / 4, the sphere's cross-section)

R_t the target's resistance (strength term), k = C rho_t / 2 the inertial coefficient. The mass
m and d_p are the run's (summary.json: projectile_mass_kg, projectile_diameter_m); v(t) is the
projectile's mass-averaged velocity (history.csv: projectile_velocity_z). Comparing the fit at
two cell sizes shows how the mesh changes the drag (docs/study_history.md, session 8).

    /usr/bin/python3 tools/study/drag_fit.py RUN_DIR [RUN_DIR ...] [--t0 0.3e-6] [--v-min 200]
"""
import argparse
import csv
import json
import math
import pathlib
import sys

import numpy as np


def read_run(run_dir):
    """A run directory's summary.json (a dict) and history.csv (a list of row dicts)."""
    run = pathlib.Path(run_dir)
    summary = json.loads((run / "summary.json").read_text())
    with open(run / "history.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return summary, rows


def load(run_dir):
    summary, rows = read_run(run_dir)
    t = np.array([float(r["time"]) for r in rows])
    v = np.array([-float(r["projectile_velocity_z"]) for r in rows])
    return summary, t, v


def fit(t, v, mass, diameter, t0, v_min, samples=100):
    """Least-squares (R_t, k) of sigma = R_t + k v^2 on `samples` points from t0 to where v falls
    below v_min; the derivative by central differences of v resampled on that grid (the two end
    points, one-sided, are left out)."""
    area = math.pi * diameter**2 / 4.0
    if not np.interp(t0, t, v) > v_min:
        raise ValueError(f"no deceleration phase after t0 = {t0:g} s (v < {v_min:g} m/s already)")
    below = np.nonzero((t > t0) & (v < v_min))[0]
    t1 = t[below[0]] if below.size else t[-1]
    grid = np.linspace(t0, t1, samples)
    vs = np.interp(grid, t, v)
    sigma = (-np.gradient(vs, grid) * mass / area)[1:-1]
    vs = vs[1:-1]
    design = np.vstack([np.ones_like(vs), vs**2]).T
    (r_t, k), *_ = np.linalg.lstsq(design, sigma, rcond=None)
    resid = sigma - design @ np.array([r_t, k])
    return r_t, k, float(np.sqrt(np.mean(resid**2))), (t0, t1)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", help="run directories (summary.json + history.csv)")
    ap.add_argument("--t0", type=float, default=0.3e-6,
                    help="start of the fit (s): after the impact shock (default 0.3e-6)")
    ap.add_argument("--v-min", type=float, default=200.0,
                    help="end of the fit: where the projectile has slowed below this (m/s)")
    args = ap.parse_args(argv)
    print("run,R_t_GPa,k_kg_per_m3,C_rho_kg_per_m3,rms_GPa,t0_s,t1_s")
    for run in args.runs:
        try:
            summary, t, v = load(run)
            r_t, k, rms, (t0, t1) = fit(t, v, summary["projectile_mass_kg"],
                                        summary["projectile_diameter_m"], args.t0, args.v_min)
        except (OSError, KeyError, ValueError) as e:
            print(f"drag_fit: {run}: {e}", file=sys.stderr)
            return 1
        print(f"{run},{r_t / 1e9:.4f},{k:.1f},{2 * k:.1f},{rms / 1e9:.4f},{t0:.3e},{t1:.3e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
