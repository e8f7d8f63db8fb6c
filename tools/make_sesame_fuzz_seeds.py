#!/usr/bin/python3
"""Writes the SESAME seed corpus of the fuzz target (fuzz/corpus/sesame/, docs/fuzzing.md).

Small files in each layout the reader accepts, so mutations start from inputs that reach the
table-301 checks: an ideal gas on 4 x 3 points with text and 201 records (E22.15), the
Mie-Grueneisen steel of make_sesame_mie_gruneisen.py on 5 x 3 points, the same steel in 15-wide
E15.8 cards with a 5-character tag, and a two-material file with Fortran D exponents.
Usage: tools/make_sesame_fuzz_seeds.py [output directory]
"""
import sys
from pathlib import Path

import numpy as np

from make_sesame_ideal_gas import CV, GAMMA, header, numeric_record, table_301, text_record
from make_sesame_mie_gruneisen import CV as MG_CV
from make_sesame_mie_gruneisen import RHO0, T0, pressure


def ideal_gas(nr, nt):
    rho, T = np.logspace(-3, 1, nr), np.logspace(1, 4, nt)
    R, TT = np.meshgrid(rho, T)
    E = CV * TT
    return table_301(rho, T, (GAMMA - 1.0) * R * E, E)


def steel(nr, nt):
    rho, T = np.linspace(0.9 * RHO0, 1.5 * RHO0, nr), np.linspace(0.0, 3000.0, nt)
    R, TT = np.meshgrid(rho, T)
    E = MG_CV * (TT - T0)
    return table_301(rho, T, pressure(R, E), E)


def e15_record(flag, matid, table, words):
    """Old-style cards: five E15.8 fields (75 columns) and a 5-character tag in 76-80."""
    lines = [header(flag, matid, table, len(words))]
    for k in range(0, len(words), 5):
        lines.append("".join(f"{w:15.8E}" for w in words[k:k + 5]).ljust(75) +
                     f"{k // 5 + 1:5d}\n")
    return "".join(lines)


def main():
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else \
        Path(__file__).resolve().parent.parent / "fuzz/corpus/sesame"
    out.mkdir(parents=True, exist_ok=True)
    rho0_201 = [26.0, 55.8, RHO0 / 1000.0, 164.0, 0.0]
    files = {
        "ideal_gas_4x3.ses": text_record(0, 9001, 101, "ideal gas seed") +
        numeric_record(1, 9001, 201, [1.0, 28.97, 1.2e-3, 1.42e-4, 0.0]) +
        numeric_record(1, 9001, 301, ideal_gas(4, 3)) + " 2\n",
        "steel_5x3.ses": numeric_record(0, 9005, 201, rho0_201) +
        numeric_record(1, 9005, 301, steel(5, 3)),
        "steel_e15.ses": e15_record(0, 9005, 301, steel(5, 3)),
        "two_materials.ses": numeric_record(0, 5, 301, ideal_gas(3, 2)) +
        numeric_record(0, 9005, 301, steel(3, 2)).replace("E+", "D+") + " 2\n",
    }
    for name, text in files.items():
        (out / name).write_text(text)
        print(f"wrote {out / name}")


if __name__ == "__main__":
    main()
