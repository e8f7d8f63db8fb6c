#!/usr/bin/python3
"""The paper's figures 1 and 5 for a POREQST material (porous EDM3 graphite), from `crater material`.

  (a) figure 1: axial stress against density of a confined (oedometric) loading and unloading,
      with the compaction curve Sigma_c(rho) (dashed);
  (b) figure 5: pressure against density of a loading-unloading-tension path at e = 0 (the path
      itself carries the little energy its work gives), with the virgin elastic line, the
      compaction surface as a pressure (P = Sigma_c + S_min, S_min of the confined loading),
      intermediate surfaces (eq. 2.5), the re-opening curve sigma_o (eq. 2.8) and the dense
      curve P_s (eq. 2.2).

Usage: tools/plot_poreqst.py [--crater build/crater] [--deck examples/materials/edm3.toml]
                             [--material edm3] [--load-density 2400] [--path-density 2000]
                             [-o out/poreqst] [--no-run]
Writes OUTDIR/poreqst.png from OUTDIR/oedometric/ and OUTDIR/path/ (material.csv, surfaces.csv);
--no-run plots CSVs already there. Needs only Debian's python3-numpy and python3-matplotlib.
"""
import argparse
import os
import subprocess
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BRANCH_COMPACTION = 2
BRANCH_FAILED = 4
LEG_NAMES = {0: "loading", 1: "unloading", 2: "tension"}


def run(a):
    base = [a.crater, "material", a.deck, "--no-plot"]
    if a.material:
        base += ["--material", a.material]
    for extra in (
        ["--path", "oedometric", "--density", str(a.load_density), "--unload",
         "-o", os.path.join(a.outdir, "oedometric")],
        ["--path", "tension", "--density", str(a.path_density),
         "-o", os.path.join(a.outdir, "path")],
    ):
        subprocess.run(base + extra, check=True, stdout=subprocess.DEVNULL)


def read(path):
    """{column name: array}; names kept verbatim."""
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.atleast_2d(np.genfromtxt(path, delimiter=",", skip_header=1))
    return {n: data[:, k] for k, n in enumerate(names)}


def gpa(x):
    return np.asarray(x) / 1e9


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--crater", default="build/crater")
    ap.add_argument("--deck", default="examples/materials/edm3.toml")
    ap.add_argument("--material", default="edm3")
    ap.add_argument("--load-density", type=float, default=2400.0,
                    help="density of the figure-1 confined loading (kg/m^3)")
    ap.add_argument("--path-density", type=float, default=2000.0,
                    help="density the figure-5 path is loaded to before unloading and tension")
    ap.add_argument("-o", "--outdir", default="out/poreqst")
    ap.add_argument("--no-run", action="store_true")
    a = ap.parse_args()
    os.makedirs(a.outdir, exist_ok=True)
    if not a.no_run:
        run(a)

    oed = read(os.path.join(a.outdir, "oedometric", "material.csv"))
    oed_s = read(os.path.join(a.outdir, "oedometric", "surfaces.csv"))
    path = read(os.path.join(a.outdir, "path", "material.csv"))
    surf = read(os.path.join(a.outdir, "path", "surfaces.csv"))

    fig, ax = plt.subplots(1, 2, figsize=(13, 5.2))

    # (a) figure 1: axial stress on confined loading and unloading, Sigma_c dashed.
    for leg, style in ((0, "-"), (1, "-")):
        sel = oed["leg"] == leg
        ax[0].plot(oed["rho"][sel], gpa(oed["axial_stress"][sel]), style,
                   label="confined " + LEG_NAMES[leg] + " (axial stress P - S_xx)")
    virgin = oed_s["rho"] >= oed["rho"][0]  # Sigma_c below rho0 is extrapolation only
    ax[0].plot(oed_s["rho"][virgin], gpa(oed_s["compaction_stress"][virgin]), "k--",
               label="compaction curve $\\Sigma_c(\\rho)$")
    ax[0].set_xlim(oed_s["rho"].min(), max(oed["rho"].max() * 1.02, 2300.0))
    ax[0].set_ylim(0.0, gpa(oed["axial_stress"].max()) * 1.1)
    ax[0].set_xlabel("density (kg/m$^3$)")
    ax[0].set_ylabel("axial stress (GPa)")
    ax[0].set_title("(a) figure 1: oedometric loading / unloading")
    ax[0].legend(loc="upper left", fontsize=8)

    # (b) figure 5: the surfaces (e = 0) and the path in the (rho, P) plane.
    rho = surf["rho"]
    # The compaction surface as a pressure, P = Sigma_c + S_min with S_min of the confined
    # loading where it compacts (branch 2); the intermediate surfaces end on it.
    load = (oed["leg"] == 0) & (oed["branch"] == BRANCH_COMPACTION)
    s_min = np.interp(rho, oed["rho"][load], oed["S_min"][load])
    p_c = surf["compaction_stress"] + s_min
    inside = (rho >= oed["rho"][load].min()) & (rho <= oed["rho"][load].max())
    ax[1].plot(rho, gpa(surf["dense"]), color="tab:red", label="dense $P_s$ (eq. 2.2)")
    ax[1].plot(rho, gpa(surf["reopening"]), color="tab:purple",
               label="re-opening $\\sigma_o$ (eq. 2.8)")
    first = True
    for name in surf:
        if name == "elastic" or name.startswith("intermediate_"):
            p_i = np.where(surf[name] <= p_c, surf[name], np.nan)
            if name == "elastic":
                ax[1].plot(rho, gpa(p_i), color="tab:green",
                           label="elastic (virgin, $\\rho_i = \\rho_0$)")
                continue
            ax[1].plot(rho, gpa(p_i), color="0.6", lw=0.9,
                       label="intermediate surfaces (eq. 2.5)" if first else None)
            first = False
    ax[1].plot(rho[inside], gpa(p_c[inside]), "k--",
               label="compaction $P = \\Sigma_c + S_{min}$ (confined)")
    ok = path["branch"] != BRANCH_FAILED
    ax[1].plot(path["rho"][ok], gpa(path["P"][ok]), color="tab:blue", lw=2.2,
               label="path: loading, unloading, tension")
    tension = ok & (path["leg"] == 2)
    ax[1].plot(path["rho"][tension], gpa(path["sigma_o"][tension] + path["S_max"][tension]),
               ":", color="tab:purple", lw=1.5,
               label="re-opening $P = \\sigma_o + S_{max}$ (path)")
    if (~ok).any():
        k = np.argmax(~ok)
        ax[1].plot(path["rho"][k - 1], gpa(path["P"][k - 1]), "x", color="tab:blue", ms=10,
                   mew=2, label="tensile failure")
    ax[1].set_xlim(rho.min(), 2450.0)
    ax[1].set_ylim(-0.3, max(2.0, 1.3 * gpa(path["P"].max())))
    ax[1].axhline(0.0, color="k", lw=0.5)
    ax[1].set_xlabel("density (kg/m$^3$)")
    ax[1].set_ylabel("pressure (GPa)")
    ax[1].set_title("(b) figure 5: POREQST surfaces, e = 0")
    ax[1].legend(loc="upper left", fontsize=8)
    for x in ax:
        x.grid(True, alpha=0.3)
    fig.suptitle("POREQST %s (%s): compaction curve, G_g, Y_g reconstructed, not the paper's"
                 % (a.material, os.path.basename(a.deck)))
    fig.tight_layout()
    out = os.path.join(a.outdir, "poreqst.png")
    fig.savefig(out, dpi=110)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
