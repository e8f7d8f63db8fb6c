#pragma once
// The spall criterion of a solid: failure (damage = 1) when the first principal stress of
// -P I + S exceeds the material's tensile capacity (the paper's Sigma_st, DESIGN §4).
//
// A cell's damage is the mass fraction of its material that has failed: failure sets it to 1,
// and the remap averages it by mass with the neighbours' (remap_cells.cpp). Where that fraction
// D is below one half the cell counts as intact (is_failed, state.hpp), but only its intact
// fraction 1 - D carries the tension, so the cell's capacity is (1 - D) Sigma_st: with iso-strain
// parts, a cell stress sigma puts sigma / (1 - D) on the intact part. Without the factor, failed
// steel mixed by the remap into intact cells below D = 1/2 regained the full 6 GPa and healed:
// the study's 3500 m/s projectile, 4.9 % of its mass failed at the peak, ended with none
// (25 um). Failed cells (D >= 1/2) carry no tension at all and keep the material's own value
// here, so the criterion there is the one of an intact cell (it only re-sets D = 1).

#include <algorithm>

#include "state/state.hpp"

namespace crater::damage {

// Tensile capacity (Pa) of a cell of damage `d` whose material has spall strength `sigma`
// (infinite: no criterion, and infinite here too).
inline double tensile_capacity(double sigma, double d) {
  return is_failed(d) ? sigma : (1.0 - d) * sigma;
}

// The EOS pressure `p` a solid of spall strength `sigma` and damage `d` carries: a failed cell
// none below zero (the paper's cavitation), an intact one none below -tensile_capacity (a mean
// tension beyond it breaks the cell, tension_breaks below: the end-of-step EOS update fails it
// there, and the predictor's half-step pressure, which commits nothing, is held at the capacity).
// Without it, steel that the remap had mixed back below D = 1/2 in a cell stretched to 6 % of its
// density pulled with the EOS's -3.7e13 Pa on a light node, which moved 1e6 m/s in one step (study
// deck, 12.5 um, 3500 m/s, 11.26 us; docs/numerics.md). A NaN pressure stays NaN, as before the
// limit, for the end-of-step check to report.
inline double limit_tension(double p, double sigma, double d) {
  return std::max(p, is_failed(d) ? 0.0 : -tensile_capacity(sigma, d));
}

// True when the first principal stress `s1` (tension positive) breaks the cell.
inline bool spall_fails(double s1, double sigma, double d) {
  return s1 > tensile_capacity(sigma, d);
}

// True when an intact cell's mean tension -p alone exceeds its capacity (then so does its first
// principal stress, -p plus the deviator's largest principal value, which is never negative).
// False for a failed cell and for a NaN pressure.
inline bool tension_breaks(double p, double sigma, double d) {
  return !is_failed(d) && spall_fails(-p, sigma, d);
}

}  // namespace crater::damage
