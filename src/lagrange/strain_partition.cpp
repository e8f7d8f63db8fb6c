#include "lagrange/strain_partition.hpp"

#include <algorithm>
#include <array>

#include "lagrange/material_response.hpp"
#include "lagrange/volume_share.hpp"  // kMaxMaterials

namespace crater {

void compute_strain_shares(const Problem& pb, const State& s, Workspace& ws) {
  ws.strain_partition = pb.numerics.mixed_strain == MixedStrain::compliance && ws.has_strength;
  if (!ws.strain_partition) return;
  const Mesh& m = pb.mesh;
  const std::size_t nmat = pb.materials.size();
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j) {
    std::array<double, kMaxMaterials> compliance{};
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      double phi_sum = 0.0, compliance_sum = 0.0;
      int solids = 0;
      for (std::size_t k = 1; k < nmat; ++k) {
        const double phi = s.mat[k].vf[c];
        if (!pb.materials[k].strength || phi <= 0.0) continue;
        // The floor keeps a fully softened (melted) solid from taking an unbounded share.
        const double G = std::max(material_shear_modulus(pb.materials[k], s.mat[k], c), 1e6);
        compliance[k] = 1.0 / G;
        phi_sum += phi;
        compliance_sum += phi / G;
        ++solids;
      }
      for (std::size_t k = 1; k < nmat; ++k) {
        if (!pb.materials[k].strength || s.mat[k].vf[c] <= 0.0) continue;
        ws.mat[k].strain_share[c] = solids < 2 ? 1.0 : phi_sum * compliance[k] / compliance_sum;
      }
    }
  }
}

}  // namespace crater
