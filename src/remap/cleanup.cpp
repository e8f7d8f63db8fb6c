#include "remap/cleanup.hpp"

#include <array>

#include "lagrange/volume_share.hpp"

namespace crater {

namespace {

// The material of cell c, other than k, with the largest volume fraction; `nonvoid` leaves the
// void out. Returns k when there is none.
std::size_t largest_other(const State& s, std::size_t c, std::size_t k, std::size_t nmat,
                          bool nonvoid) {
  std::size_t dom = k;
  double fdom = 0.0;
  for (std::size_t q = nonvoid ? 1 : 0; q < nmat; ++q)
    if (q != k && s.mat[q].vf[c] > fdom) {
      fdom = s.mat[q].vf[c];
      dom = q;
    }
  return dom;
}

// Material k of cell c leaves it: its volume to `to_volume`, its mass and energy to `to_mass`
// (a non-void material: its density follows from the mass and volume it then has), or
// discarded when to_mass is the void.
void move_out(State& s, std::size_t c, std::size_t k, std::size_t to_volume, std::size_t to_mass) {
  MaterialState& a = s.mat[k];
  const double fk = a.vf[c];
  if (to_mass > 0) {
    MaterialState& b = s.mat[to_mass];
    const double fb = b.vf[c] + (to_volume == to_mass ? fk : 0.0);
    const double mb = b.vf[c] * b.rho[c], ma = k > 0 ? fk * a.rho[c] : 0.0;
    const double eb = mb * b.sie[c] + (k > 0 ? ma * a.sie[c] : 0.0);
    b.rho[c] = (mb + ma) / fb;
    b.sie[c] = eb / (mb + ma);
  }
  s.mat[to_volume].vf[c] += fk;
  a.vf[c] = 0.0;
  if (k > 0) {
    a.rho[c] = 0.0;
    a.sie[c] = 0.0;
  }
}

}  // namespace

void clean_small_fractions(const Problem& pb, State& s) {
  const Mesh& m = pb.mesh;
  const std::size_t nmat = pb.materials.size();
  const double fmin = pb.numerics.vf_min;
  // Dust densities of the solids; 0 (never) for the void, fluids (a gas expanding behind a
  // blast is no dust: the Sedov centre tends to zero density) and materials without a
  // reference density.
  std::array<double, kMaxMaterials> rho_dust{};
  for (std::size_t k = 1; k < nmat; ++k)
    if (s.mat[k].has_strength())
      rho_dust[k] = pb.numerics.rho_min_fraction * pb.materials[k].default_density();
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j) {
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      for (std::size_t k = 0; k < nmat; ++k) {
        const double fk = s.mat[k].vf[c];
        if (fk <= 0.0) continue;
        if (fk < fmin) {
          const std::size_t dom = largest_other(s, c, k, nmat, false);
          if (dom == k) continue;
          // In a cell otherwise void the sliver is discarded (its share of the cell's work
          // would be divided by a vanishing mass); else volume, mass and energy to `dom`.
          move_out(s, c, k, dom, dom);
        } else if (s.mat[k].rho[c] < rho_dust[k] && is_failed(s.mat[k].damage[c])) {
          const std::size_t dom = largest_other(s, c, k, nmat, true);
          move_out(s, c, k, 0, dom == k ? 0 : dom);
        }
      }
    }
  }
}

}  // namespace crater
