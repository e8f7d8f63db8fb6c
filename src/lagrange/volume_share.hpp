#pragma once
// How a mixed cell shares its Lagrangian volume change between its materials (DESIGN §3, the
// mixed-cell closure): by compressibility f_m / (rho_m c_m^2) between materials (equal pressure
// increments), and, with void present, by the rules of share_volume below. Used by the predictor
// and the corrector of lagrange_step.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "state/state.hpp"

namespace crater {

constexpr std::size_t kMaxMaterials = 32;  // see Simulation's constructor
constexpr double kModulusFloor = 1e-30;

// How one cell shares a volume change dV between its materials.
struct CellShare {
  // Compressibility weights of non-void materials; only [0, nmat) is set (no zero fill: this
  // runs three times per cell per step).
  std::array<double, kMaxMaterials> phi;
  double weight_sum = 0.0;  // sum of the raw weights f_m / K_m
  bool has_void = false;
  bool empty = true;  // all void
};

inline CellShare cell_share(const State& s, std::size_t c, std::size_t nmat) {
  CellShare cs;
  double sum = 0.0;
  cs.phi[0] = 0.0;
  for (std::size_t m = 1; m < nmat; ++m) {
    const MaterialState& ms = s.mat[m];
    const double f = ms.vf[c];
    cs.phi[m] = 0.0;
    if (f <= 0.0) continue;
    const double w = f / std::max(ms.rho[c] * ms.c2[c], kModulusFloor);
    cs.phi[m] = w;
    sum += w;
  }
  cs.has_void = s.mat[0].vf[c] > 0.0;
  if (sum <= 0.0) return cs;
  cs.empty = false;
  cs.weight_sum = sum;
  for (std::size_t m = 1; m < nmat; ++m) cs.phi[m] /= sum;
  return cs;
}

// No material loses more than kMaxCompression of its volume in one share: a sliver whose
// compressibility share of a closing cell exceeds its own volume (a failed, expanded graphite
// sliver of fraction 5e-5 in a steel cell took 3.3 times its volume at 3500 m/s, EPP, 25 um)
// would get a negative volume and vanish with its mass and energy (the run lost 2e-5 of its
// energy in that step). What it cannot take goes to the others by their compressibility.
// Applied where the compressibility part of the share closes the cell; a no-op unless a
// material would pass the limit.
constexpr double kMaxCompression = 0.5;

inline void limit_compression(const CellShare& cs, const State& s, std::size_t c, std::size_t nmat,
                              double V, std::array<double, kMaxMaterials>& dvm) {
  std::array<bool, kMaxMaterials> capped{};
  bool any = false;
  for (std::size_t m = 1; m < nmat; ++m)
    if (cs.phi[m] > 0.0 && dvm[m] < -kMaxCompression * s.mat[m].vf[c] * V) any = true;
  if (!any) return;
  const std::array<double, kMaxMaterials> unlimited = dvm;
  // Each pass caps the materials past the limit and shares what they leave among the rest; a
  // material capped stays capped, so at most nmat passes.
  for (std::size_t pass = 1; pass < nmat; ++pass) {
    double excess = 0.0, free_phi = 0.0;
    for (std::size_t m = 1; m < nmat; ++m) {
      if (cs.phi[m] <= 0.0) continue;
      const double floor = -kMaxCompression * s.mat[m].vf[c] * V;
      if (!capped[m] && dvm[m] < floor) {
        capped[m] = true;
        excess += dvm[m] - floor;
        dvm[m] = floor;
      }
    }
    for (std::size_t m = 1; m < nmat; ++m)
      if (cs.phi[m] > 0.0 && !capped[m]) free_phi += cs.phi[m];
    if (excess == 0.0) return;
    if (free_phi <= 0.0) {  // every material at its limit: a compression no step can take
      dvm = unlimited;
      return;
    }
    for (std::size_t m = 1; m < nmat; ++m)
      if (cs.phi[m] > 0.0 && !capped[m]) dvm[m] += excess * cs.phi[m] / free_phi;
  }
}

// Rule 1 below relieves a compressed material as the cell opens by at most its own volume: the
// linearised relief V_m p / K exceeds that only where p > K, which no physical state the study
// meets has (steel at 113 GPa on its Hugoniot: p / K < 0.4; an ideal gas: 1 / gamma).
constexpr double kMaxRelief = 1.0;

// Volume change dvm[m] of each material (index 0 = void) for a cell volume change dV, given the
// materials' pressures p_of(m). Without void: by compressibility. With void:
//  1. a material whose pressure works with the change (compressed as the cell opens, in tension
//     as it closes) takes it first, up to the change that brings it to zero pressure (linearised:
//     V_m |p_m| / K_m, closing at most kMaxCompression V_m, opening at most kMaxRelief V_m); so
//     it does the p dV work its nodes receive. (Left to the void, that work came out of its
//     internal energy at constant density: a sliver in tension next to closing void cooled into
//     ever more tension until it failed.)
//  2. of what is left of an opening, each material in tension (p < 0) takes its volume times
//     `stretch`, the cell's relative volume change along the interface (in RZ the hoop part
//     u dt / r, which no interface orientation can give to the void; 0 in XY), so a stretched
//     ring keeps resisting; the void takes the rest. (Left to the void, any trace of void let a
//     ring of solid in hoop tension open a gap at no cost: the Taylor bar's lip tore off and ran
//     out along the wall. Sharing the whole opening by volume instead stretched slivers in
//     mostly void cells into failure and stalled the study deck.)
//  3. what is left of a closing closes the void, no further than its volume; the rest is shared
//     by compressibility.
template <class P>
inline void share_volume(const CellShare& cs, const State& s, std::size_t c, std::size_t nmat,
                         double V, double dV, double stretch,
                         std::array<double, kMaxMaterials>& dvm, P p_of) {
  dvm[0] = 0.0;
  for (std::size_t m = 1; m < nmat; ++m) dvm[m] = 0.0;
  if (cs.empty) {
    dvm[0] = dV;
    return;
  }
  double rest = dV;
  if (cs.has_void) {
    double want = 0.0;
    for (std::size_t m = 1; m < nmat; ++m) {
      if (cs.phi[m] <= 0.0) continue;
      const double pm = p_of(m);
      if (pm * dV > 0.0) {
        dvm[m] = V * cs.phi[m] * cs.weight_sum * std::abs(pm);  // |relaxing volume change|
        // Closing, no more than kMaxCompression of its volume (as limit_compression): where
        // |p| approaches the modulus the linearisation has no meaning, and a steel sliver at half
        // its density, c^2 = 2.1e3 m^2/s^2 at -6 GPa, asked for 700 times its volume and turned
        // inside out (study deck, 25 um, free slip, 3500 m/s, 3.4 us).
        if (dV < 0.0) dvm[m] = std::min(dvm[m], kMaxCompression * s.mat[m].vf[c] * V);
        // Opening, no more than kMaxRelief of its volume: a graphite trace (fraction 3e-9) in a
        // steel and void cell, at a half-step pressure of 2e13 Pa with a modulus 2e6 times below
        // it, took the whole opening, 2e6 times its volume, and its p dV of work, handed to the
        // steel by the work mismatch (share_work), gave the steel 1.1 GJ/kg in one step, which
        // tore the projectile's rear (study deck, 12.5 um, free slip, 2000 m/s, 0.49 us).
        if (dV > 0.0) dvm[m] = std::min(dvm[m], kMaxRelief * s.mat[m].vf[c] * V);
        want += dvm[m];
      }
    }
    const double take = std::min(std::abs(dV), want);
    const double sign = dV >= 0.0 ? 1.0 : -1.0;
    for (std::size_t m = 1; m < nmat; ++m)
      if (dvm[m] != 0.0) dvm[m] = sign * take * dvm[m] / want;
    rest = dV - sign * take;
    if (rest > 0.0) {
      // Opening further: materials in tension stretch by their share of the cell's tangential
      // (hoop) stretching, at most the rest; the void takes what is left.
      double stretch_want = 0.0;
      for (std::size_t m = 1; m < nmat; ++m)
        if (cs.phi[m] > 0.0 && p_of(m) < 0.0) stretch_want += s.mat[m].vf[c] * V * stretch;
      const double scale = stretch_want > rest ? rest / stretch_want : 1.0;
      if (stretch_want > 0.0)
        for (std::size_t m = 1; m < nmat; ++m)
          if (cs.phi[m] > 0.0 && p_of(m) < 0.0) dvm[m] += scale * s.mat[m].vf[c] * V * stretch;
      dvm[0] = rest - scale * stretch_want;
      return;
    }
    dvm[0] = std::max(rest, -s.mat[0].vf[c] * V * (1.0 - 1e-12));
    rest -= dvm[0];
  }
  for (std::size_t m = 1; m < nmat; ++m) dvm[m] += cs.phi[m] * rest;
  if (rest < 0.0) limit_compression(cs, s, c, nmat, V, dvm);
}

}  // namespace crater
