#include "lagrange/eos_update.hpp"

#include <algorithm>
#include <cmath>

#include "lagrange/crack_opening.hpp"
#include "lagrange/material_response.hpp"
#include "materials/damage/spall.hpp"

namespace crater {

namespace {

// POREQST materials: the figure-4 tests, keeping the new intermediate surface and, on tension
// beyond the re-opening curve, the failure (cavitation: pressure and deviator to zero, damage 1).
void update_porous(const Material& mat, MaterialState& ms, long n) {
#pragma omp parallel for schedule(static)
  for (long c = 0; c < n; ++c) {
    if (ms.vf[c] <= 0.0) continue;
    const porosity::Result r =
        porous_response(mat, ms, static_cast<std::size_t>(c), ms.rho[c], ms.sie[c]);
    ms.p[c] = r.p;
    ms.c2[c] = r.c2;
    ms.rho_i[c] = r.rho_i;
    if (r.branch == porosity::Branch::failed) {
      ms.damage[c] = 1.0;
      ms.sxx[c] = ms.syy[c] = ms.sxy[c] = 0.0;
    }
  }
}

// A failed solid (no tension) that has expanded below a quarter of its zero-pressure density
// (crack_opening.hpp) is loose debris: zero pressure, and a deviator the stress update zeroes
// while its pressure is zero. Nothing one step does can bring it back into contact: in a mixed
// cell a material's share of a closing is at most half its volume (volume_share.hpp,
// limit_compression), and every cell's volume changes by at most 0.2 per step (the divergence
// bound of timestep.cpp, which holds whatever the sound speed), so its density at most doubles.
// Its bulk and shear moduli then act on no node this step and do not limit it. Without this, failed
// graphite on the crater wall, expanded to 5-8 kg/m^3 from 1754, set the time step of the study
// deck at eps_g = 50 % through 4 G / (3 rho) (1.5e-10 s against 6.7e-10 s at eps_g = 10 %, 12.5 um,
// 2685 m/s, 11 us).
constexpr double kLooseDebrisDensityRatio = 0.25;

bool loose_debris(const Material& mat, const MaterialState& ms, std::size_t c) {
  if (!ms.has_strength() || !is_failed(ms.damage[c]) || ms.p[c] > 0.0) return false;
  const double rho = ms.rho[c];
  // Non-porous solids: the root is searched only where even the reference density is far off
  // (the zero-pressure density of a hot solid lies below its reference density).
  if (!mat.porosity && !(rho < kLooseDebrisDensityRatio * eos::reference_density(mat.eos)))
    return false;
  return rho < kLooseDebrisDensityRatio * zero_pressure_density(mat, ms, c, rho);
}

}  // namespace

void update_material_eos(const std::vector<Material>& materials, const Mesh& mesh, State& s) {
  const auto n = static_cast<long>(mesh.cell_count());
  for (std::size_t m = 1; m < materials.size(); ++m) {
    MaterialState& ms = s.mat[m];
    if (materials[m].porosity && ms.has_strength()) {
      update_porous(materials[m], ms, n);
      continue;
    }
    const bool damaged = ms.has_strength();
    const double spall = materials[m].spall_strength;
    std::visit(
        [&](const auto& eos) {
#pragma omp parallel for schedule(static)
          for (long c = 0; c < n; ++c) {
            if (ms.vf[c] <= 0.0) continue;
            const eos::Point pt = eos.eval(ms.rho[c], ms.sie[c]);
            // A mean tension beyond the tensile capacity puts the first principal stress beyond
            // it whatever the deviator (its largest principal value is never negative): the
            // cell fails here, and the paper's cavitation relaxes its pressure and deviator to
            // zero (as update_porous does). Leaving it to the stress update, which sees the
            // pressure after the limit below, -capacity, let a cell with no deviator (hot steel
            // above T_melt, Y = 0) sit at exactly the capacity and never fail: a steel sliver
            // at half its density held -6 GPa (study deck, 25 um, free slip, 3500 m/s, 3.4 us).
            if (damaged && damage::tension_breaks(pt.p, spall, ms.damage[c])) {
              ms.damage[c] = 1.0;
              ms.sxx[c] = ms.syy[c] = ms.sxy[c] = 0.0;
            }
            // Failed material carries no tension (the paper's cavitation algorithm), intact
            // material none beyond its tensile capacity (damage/spall.hpp limit_tension).
            ms.p[c] = damaged ? damage::limit_tension(pt.p, spall, ms.damage[c]) : pt.p;
            ms.c2[c] = pt.c2;
          }
        },
        materials[m].eos);
  }
}

void material_pressure(const Material& mat, const MaterialState& ms, const std::vector<double>& rho,
                       const std::vector<double>& sie, const Mesh& mesh,
                       std::vector<double>& p_out) {
  const auto& vf = ms.vf;
  const auto n = static_cast<long>(mesh.cell_count());
  if (mat.porosity && ms.has_strength()) {
#pragma omp parallel for schedule(static)
    for (long c = 0; c < n; ++c) {
      if (vf[c] <= 0.0) continue;
      p_out[c] = porous_response(mat, ms, static_cast<std::size_t>(c), rho[c], sie[c]).p;
    }
    return;
  }
  const bool damaged = ms.has_strength();
  std::visit(
      [&](const auto& eos) {
#pragma omp parallel for schedule(static)
        for (long c = 0; c < n; ++c) {
          if (vf[c] <= 0.0) continue;
          const double p = eos.eval(rho[c], sie[c]).p;
          p_out[c] = damaged ? damage::limit_tension(p, mat.spall_strength, ms.damage[c]) : p;
        }
      },
      mat.eos);
}

void update_mixture(const std::vector<Material>& materials, const Mesh& mesh, State& s) {
  const auto n = static_cast<long>(mesh.cell_count());
  const std::size_t nmat = materials.size();
#pragma omp parallel for schedule(static)
  for (long c = 0; c < n; ++c) {
    double rho = 0.0, p = 0.0, c2 = 0.0;
    for (std::size_t m = 1; m < nmat; ++m) {
      const MaterialState& ms = s.mat[m];
      const double f = ms.vf[c];
      if (f <= 0.0) continue;
      rho += f * ms.rho[c];
      p += f * ms.p[c];
    }
    for (std::size_t m = 1; m < nmat; ++m) {
      const MaterialState& ms = s.mat[m];
      if (ms.vf[c] <= 0.0 || loose_debris(materials[m], ms, static_cast<std::size_t>(c))) continue;
      // Solids: the longitudinal sound speed, c^2 + 4 G / (3 rho) (DESIGN §3 time step), with rho
      // no lower than the cell's: a solid lighter than the cell pushes nodes that carry the
      // cell's mass, so its shear stiffness per unit of that mass is at most G / rho_cell. (With
      // its own density, a failed graphite sliver that had opened to 0.005 kg/m^3 in a steel
      // cell set c = 1.3e6 m/s and collapsed the study's time step: 12.5 um, 2685 m/s, 0.52 us.)
      // A pure cell keeps c^2 + 4 G / (3 rho) exactly. The bulk term likewise: a material lighter
      // than its cell stiffens it by its bulk modulus rho_k c_k^2 per unit of the cell's mass,
      // rho_k c_k^2 / rho_cell. (With c_k^2 alone, a failed graphite sliver of 1e-35 kg in a steel
      // cell, 3e-14 kg/m^3 with 5e24 J/kg of round-off energy, set c = 4.7e11 m/s and stopped the
      // 25 um EPP run at 3500 m/s at 0.21 us.)
      double cl2 = ms.rho[c] < rho ? ms.c2[c] * (ms.rho[c] / rho) : ms.c2[c];
      if (materials[m].strength && ms.rho[c] > 0.0) {
        const double G = material_shear_modulus(materials[m], ms, static_cast<std::size_t>(c));
        cl2 += 4.0 * G / (3.0 * std::max(ms.rho[c], rho));
      }
      c2 = std::max(c2, cl2);
    }
    s.density[c] = rho;
    s.pressure[c] = p;
    s.soundspeed[c] = std::sqrt(c2);
  }
}

}  // namespace crater
