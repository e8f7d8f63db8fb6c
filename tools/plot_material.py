#!/usr/bin/python3
"""The three panels of the paper's figure 3 for a Johnson-Cook steel, from `crater material`.

  (a) flow stress against strain rate (1e-3 .. 1e7 /s, log axis) at plastic strains 0, 0.1, 0.5;
  (b) flow stress against strain at 1e5 /s: the driven pure-shear path (von Mises stress,
      isothermal) and the model's flow curve Y(eps_p);
  (c) flow stress against temperature at 1e5 /s for the same plastic strains.

Usage: tools/plot_material.py [--crater build/crater] [--deck examples/materials/steel_jc.toml]
                              [--material steel] [-o out/figure3] [--no-run]
Writes OUTDIR/figure3.png (and the CSVs it plots). --no-run plots CSVs already in OUTDIR.
Needs only Debian's python3-numpy and python3-matplotlib.
"""
import argparse
import os
import subprocess
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STRAINS = "0,0.1,0.5"


def run(crater, deck, material, outdir):
    base = [crater, "material", deck, "--no-plot", "-o", outdir]
    if material:
        base += ["--material", material]
    for extra in (
        ["--sweep", "rate", "--plastic-strains", STRAINS, "--points", "101"],
        ["--sweep", "temperature", "--rate", "1e5", "--plastic-strains", STRAINS],
        ["--path", "pure_shear", "--rate", "1e5", "--strain", "1.5", "--steps", "1500"],
    ):
        subprocess.run(base + extra, check=True, stdout=subprocess.DEVNULL)


def read(path):
    """{column name: array}; names kept verbatim (numpy's names=True drops the dots)."""
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.atleast_2d(np.loadtxt(path, delimiter=",", skiprows=1))
    return {n: data[:, k] for k, n in enumerate(names)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--crater", default="build/crater")
    ap.add_argument("--deck", default="examples/materials/steel_jc.toml")
    ap.add_argument("--material", default="")
    ap.add_argument("-o", "--outdir", default="out/figure3")
    ap.add_argument("--no-run", action="store_true")
    a = ap.parse_args()
    os.makedirs(a.outdir, exist_ok=True)
    if not a.no_run:
        run(a.crater, a.deck, a.material, a.outdir)

    rate = read(os.path.join(a.outdir, "sweep_rate.csv"))
    temp = read(os.path.join(a.outdir, "sweep_temperature.csv"))
    path = read(os.path.join(a.outdir, "material.csv"))
    curves = [n for n in rate if n.startswith("yield_eps_p_")]

    def label(n):
        return "$\\varepsilon_p$ = " + n[len("yield_eps_p_"):]

    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    for n in curves:
        ax[0].semilogx(rate["rate"], rate[n] / 1e9, label=label(n))
    ax[0].set_xlabel("strain rate (1/s)")
    ax[0].set_ylabel("flow stress (GPa)")
    ax[0].set_title("(a) rate dependence, T = 293 K")
    ax[0].legend()

    ax[1].plot(path["strain"], path["von_mises"] / 1e9, label="pure shear path (von Mises)")
    ax[1].plot(path["eps_p"], path["yield"] / 1e9, "--", label="Y($\\varepsilon_p$)")
    ax[1].set_xlabel("equivalent strain")
    ax[1].set_ylabel("flow stress (GPa)")
    ax[1].set_title("(b) strain dependence, 1e5 /s, isothermal")
    ax[1].legend()

    for n in curves:
        ax[2].plot(temp["temperature"], temp[n] / 1e9, label=label(n))
    ax[2].set_xlabel("temperature (K)")
    ax[2].set_ylabel("flow stress (GPa)")
    ax[2].set_title("(c) temperature dependence, 1e5 /s")
    ax[2].legend()
    for x in ax:
        x.grid(True, alpha=0.3)
    fig.suptitle("Johnson-Cook steel (%s): B, n, C, m, T_m reconstructed, not the paper's table 3"
                 % os.path.basename(a.deck))
    fig.tight_layout()
    out = os.path.join(a.outdir, "figure3.png")
    fig.savefig(out, dpi=110)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
