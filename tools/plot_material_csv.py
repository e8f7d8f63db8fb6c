#!/usr/bin/python3
"""Draw the PNG of one `crater material` CSV (run by `crater material` after it writes the CSV).

CSV.csv -> CSV.png next to it:
  material.csv of a strength path (uniaxial strain, pure shear): von Mises stress and yield
      stress against the equivalent strain, and the temperature on a second axis;
  material.csv of a POREQST path (oedometric, tension): pressure and axial stress against
      density, with the compaction surface Sigma_c f and the re-opening curve sigma_o;
  sweep_<rate|temperature|pressure>.csv: the flow stress against the swept quantity, one curve
      per plastic strain (log axis for the rate).
Figure-quality versions of the paper's figures are tools/plot_material.py (figure 3) and
tools/plot_poreqst.py (figures 1 and 5).
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

GPA = 1e-9


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"plot_material_csv.py: {path}: no rows")
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def strength_path(d, ax):
    ax.plot(d["strain"], [x * GPA for x in d["von_mises"]], label="von Mises stress")
    ax.plot(d["strain"], [x * GPA for x in d["yield"]], "--", label="yield stress Y")
    ax.set_xlabel("equivalent strain")
    ax.set_ylabel("stress (GPa)")
    t = ax.twinx()
    t.plot(d["strain"], d["temperature"], ":", color="tab:red", label="temperature")
    t.set_ylabel("temperature (K)", color="tab:red")
    ax.legend(loc="lower right")


def porous_path(d, ax):
    ax.plot(d["rho"], [x * GPA for x in d["axial_stress"]], label="axial stress")
    ax.plot(d["rho"], [x * GPA for x in d["P"]], label="pressure P")
    ax.plot(d["rho"], [x * GPA for x in d["sigma_c"]], "--", label="compaction surface")
    ax.plot(d["rho"], [x * GPA for x in d["sigma_o"]], ":", label="re-opening curve")
    ax.set_xlabel("density (kg/m$^3$)")
    ax.set_ylabel("stress (GPa)")
    ax.legend()


def sweep(d, kind, ax):
    x = d[kind]
    for k, y in d.items():
        if k.startswith("yield_eps_p_"):
            ax.plot(x, [v * GPA for v in y], label=r"$\varepsilon_p$ = " + k[len("yield_eps_p_"):])
    if kind == "rate":
        ax.set_xscale("log")
    units = {"rate": "strain rate (1/s)", "temperature": "temperature (K)",
             "pressure": "pressure (Pa)"}
    ax.set_xlabel(units.get(kind, kind))
    ax.set_ylabel("flow stress Y (GPa)")
    ax.legend()


def main():
    if len(sys.argv) != 2:
        raise SystemExit("usage: plot_material_csv.py FILE.csv")
    path = Path(sys.argv[1])
    d = read(path)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    if path.stem.startswith("sweep_"):
        sweep(d, path.stem[len("sweep_"):], ax)
    elif "axial_stress" in d:
        porous_path(d, ax)
    elif "von_mises" in d:
        strength_path(d, ax)
    else:
        raise SystemExit(f"plot_material_csv.py: {path}: not a crater material CSV")
    ax.set_title(path.name)
    fig.tight_layout()
    out = path.with_suffix(".png")
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
