#!/usr/bin/python3
"""One diagnostic against the impact speed at several mesh resolutions, from speed sweeps.

Usage: tools/study/resolution.py SWEEP [SWEEP ...] [--column ppd_over_dp] [--figure PATH]
                                 [--table PATH] [--peak-band 1700,2700] [--fall-speed 3500]

Each SWEEP is a `crater sweep` directory that swept objects.projectile.speed and nothing else
(results.csv, sweep.toml, runs/). Its cell size is the `mesh.cell_size` of its --set list, else
that of its first run's deck.resolved.toml. Prints (and with --table writes) a markdown table:
one row per speed, one column per cell size, then per cell size where the maximum lies and the
value at --fall-speed as a fraction of it (issue #5's criterion: a maximum inside --peak-band,
below 75 % of it by 3500 m/s), and, where three cell sizes halve in turn, the observed order of
convergence at each speed, p = log2((f_h4 - f_h2) / (f_h2 - f_h)). With --figure, draws the
lines (the paper's regimes shaded, figures.py). docs/study_tools.md.
"""
import argparse
import math
import os
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figures  # noqa: E402

CELL_SIZE = "mesh.cell_size"
LABELS = {"ppd_over_dp": "PPD / $d_p$", "crater_diameter_over_dp": "crater diameter / $d_p$",
          "crater_volume_over_vp": "crater volume / $v_p$"}
# Issue #5's acceptance: the maximum falls below this fraction of itself by the fall speed.
FALL_FRACTION = 0.75


def cell_size(sweep):
    """The sweep's mesh.cell_size (m): its --set value, else its first run's resolved deck;
    NaN when neither says."""
    if CELL_SIZE in sweep.set_values:
        return figures.number(sweep.set_values[CELL_SIZE])
    for run in sweep.runs:
        path = os.path.join(run.dir, "deck.resolved.toml")
        if os.path.exists(path):
            with open(path, "rb") as f:
                return float(tomllib.load(f).get("mesh", {}).get("cell_size", math.nan))
    return math.nan


def series(sweep, column):
    """{speed: value}: NaN for a run that did not complete."""
    others = [k for k in sweep.keys if k != figures.SPEED]
    if others:
        figures.warn(f"{sweep.name}: also sweeps {', '.join(others)}; its runs are pooled by "
                     "speed, the last one of each speed kept")
    return {r.speed: r.value(column) if r.status == "completed" else math.nan
            for r in sweep.runs}


def peak_and_fall(values, fall_speed):
    """(speed of the maximum, the largest speed <= fall_speed, its value / the maximum); NaNs
    where there is nothing to compare."""
    finite = {v: f for v, f in values.items() if math.isfinite(f)}
    if not finite:
        return math.nan, math.nan, math.nan
    v_peak = max(finite, key=lambda v: finite[v])
    before = [v for v in finite if v <= fall_speed]
    if not before or finite[v_peak] == 0.0:
        return v_peak, math.nan, math.nan
    return v_peak, max(before), finite[max(before)] / finite[v_peak]


def observed_order(coarse, medium, fine):
    """p from three values on meshes halving in turn; NaN when the differences change sign or
    the finest two agree exactly."""
    d1, d2 = coarse - medium, medium - fine
    if not (math.isfinite(d1) and math.isfinite(d2)) or d2 == 0.0 or d1 / d2 <= 0.0:
        return math.nan
    return math.log2(d1 / d2)


def halving_triples(sizes):
    """Indices (i, j, k) into `sizes` (sorted coarse to fine) with h_i = 2 h_j = 4 h_k, to 1 %."""
    out = []
    for i, hi in enumerate(sizes):
        for j, hj in enumerate(sizes):
            for k, hk in enumerate(sizes):
                if abs(hi - 2 * hj) <= 0.01 * hi and abs(hj - 2 * hk) <= 0.01 * hj:
                    out.append((i, j, k))
    return out


def fmt(x, spec="{:.3f}"):
    return spec.format(x) if math.isfinite(x) else "–"


def um(h):
    return f"{h * 1e6:g} µm"


def table(sizes, data, column, band, fall_speed):
    speeds = sorted({v for d in data for v in d})
    lines = [f"| speed (m/s) | " + " | ".join(f"{column}, {um(h)}" for h in sizes) + " |",
             "|---" * (len(sizes) + 1) + "|"]
    for v in speeds:
        lines.append(f"| {v:g} | " + " | ".join(fmt(d.get(v, math.nan)) for d in data) + " |")
    lines += ["", f"| cell size | maximum at (m/s) | inside {band[0]:g}–{band[1]:g} | "
              f"fall read at (m/s, <= {fall_speed:g}) | value there / maximum | "
              f"below {FALL_FRACTION:g} |", "|---|---|---|---|---|---|"]
    for h, d in zip(sizes, data):
        v_peak, v_fall, fall = peak_and_fall(d, fall_speed)
        inside = "yes" if band[0] <= v_peak <= band[1] else "no"
        below = "yes" if math.isfinite(fall) and fall < FALL_FRACTION else "no"
        lines.append(f"| {um(h)} | {fmt(v_peak, '{:g}')} | {inside} | {fmt(v_fall, '{:g}')} | "
                     f"{fmt(fall)} | {below} |")
    for i, j, k in halving_triples(sizes):
        lines += ["", f"Observed order of convergence from {um(sizes[i])}, {um(sizes[j])}, "
                  f"{um(sizes[k])}:", "", "| speed (m/s) | p |", "|---|---|"]
        for v in speeds:
            p = observed_order(data[i].get(v, math.nan), data[j].get(v, math.nan),
                               data[k].get(v, math.nan))
            lines.append(f"| {v:g} | {fmt(p, '{:.2f}')} |")
    return "\n".join(lines) + "\n"


def figure(sizes, data, column, title, path):
    fig, ax = plt.subplots(figsize=(8.5, 4.8))
    speeds = [v for d in data for v in d]
    lo, hi = min(speeds), max(speeds)
    pad = 0.04 * (hi - lo) if hi > lo else 100.0
    figures.shade_regimes(ax, lo - pad, hi + pad)
    for n, (h, d) in enumerate(zip(sizes, data)):
        v = sorted(s for s in d if math.isfinite(d[s]))
        ax.plot(v, [d[s] for s in v], marker="osD^v"[n % 5], ms=4, color=f"C{n % 10}",
                label=f"{um(h)} cells")
    ax.set_xlabel("impact velocity (m/s)")
    ax.set_ylabel(LABELS.get(column, column))
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweeps", nargs="+", help="crater sweep directories (speed swept)")
    ap.add_argument("--column", default="ppd_over_dp", help="a results.csv column")
    ap.add_argument("--figure", help="write the PNG here")
    ap.add_argument("--table", help="write the markdown table here")
    ap.add_argument("--peak-band", default="1700,2700", help="lo,hi (m/s) for the maximum")
    ap.add_argument("--fall-speed", type=float, default=3500.0, help="m/s")
    a = ap.parse_args(argv)
    try:
        band = tuple(float(x) for x in a.peak_band.split(","))
        if len(band) != 2 or band[0] > band[1]:
            raise ValueError
    except ValueError:
        ap.error(f"--peak-band {a.peak_band!r}: expected lo,hi with lo <= hi (m/s)")
    sweeps = []
    for path in a.sweeps:
        if not os.path.exists(os.path.join(path, "results.csv")):
            ap.error(f"{path}: no results.csv (not a crater sweep directory)")
        sweeps.append(figures.Sweep(path))
    if a.column not in (sweeps[0].runs[0].row if sweeps[0].runs else {}):
        ap.error(f"--column {a.column!r}: not a column of {a.sweeps[0]}/results.csv")
    sized = sorted(((cell_size(s), s) for s in sweeps), key=lambda hs: -hs[0])
    sizes = [h for h, _ in sized]
    if any(not math.isfinite(h) for h in sizes):
        ap.error("a sweep's mesh.cell_size is unknown (neither --set nor deck.resolved.toml)")
    data = [series(s, a.column) for _, s in sized]
    text = table(sizes, data, a.column, band, a.fall_speed)
    print(text, end="")
    if a.table:
        with open(a.table, "w") as f:
            f.write(text)
    if a.figure:
        if not any(math.isfinite(x) for d in data for x in d.values()):
            figures.warn("no completed run; no figure")
        else:
            first = next((r for _, sw in sized for r in sw.runs), None)
            title = figures.variant_label(first, []) if first else ""
            figure(sizes, data, a.column, title, a.figure)
    return 0


if __name__ == "__main__":
    sys.exit(main())
