#include "lagrange/pressure_relaxation.hpp"

#include <algorithm>
#include <array>

#include "lagrange/material_response.hpp"

namespace crater {

namespace {

// A cell holding void (a free surface): void is a material at zero pressure that gives way, so
// each material under positive pressure expands into it toward p = 0 (linearised: dV = V p / K,
// at most `cap` of its volume per step and together no more than the void there). Free
// expansion does no work, so the internal energies stay; without this the void takes all the
// cell's expansion, the material in it never depressurises and keeps pushing its nodes.
void expand_into_void(const Problem& pb, State& s, std::size_t c, double V, double cap) {
  const std::size_t nmat = pb.materials.size();
  constexpr std::size_t kMax = 32;
  std::array<double, kMax> dv{};
  double want = 0.0;
  for (std::size_t k = 1; k < nmat; ++k) {
    const MaterialState& ms = s.mat[k];
    if (ms.vf[c] <= 0.0) continue;
    const eos::Point pt = material_response(pb.materials[k], ms, c, ms.rho[c], ms.sie[c]);
    if (pt.p <= 0.0) continue;
    const double vm = ms.vf[c] * V;
    dv[k] = std::min(vm * pt.p / std::max(ms.rho[c] * pt.c2, 1e-30), cap * vm);
    want += dv[k];
  }
  const double have = s.mat[0].vf[c] * V;
  if (want <= 0.0 || have <= 0.0) return;
  const double scale = std::min(1.0, have / want);
  double given = 0.0;
  for (std::size_t k = 1; k < nmat; ++k) {
    if (dv[k] <= 0.0) continue;
    MaterialState& ms = s.mat[k];
    const double d = dv[k] * scale, vm = ms.vf[c] * V;
    ms.rho[c] *= vm / (vm + d);
    ms.vf[c] = (vm + d) / V;
    given += d;
  }
  s.mat[0].vf[c] = std::max(0.0, (have - given) / V);
}

}  // namespace

void relax_pressures(const Problem& pb, State& s, const Workspace& ws) {
  const Mesh& m = pb.mesh;
  const std::size_t nmat = pb.materials.size();
  constexpr std::size_t kMax = 32;
  constexpr double kMaxChange = 0.2;  // at most 20 % of a material's volume per step
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j) {
    std::array<double, kMax> p{}, K{}, dv{};
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      if (s.mat[0].vf[c] > 0.0) {
        expand_into_void(pb, s, c, ws.vol_pre[c], kMaxChange);
        continue;
      }
      int count = 0;
      for (std::size_t k = 1; k < nmat; ++k) count += s.mat[k].vf[c] > 0.0 ? 1 : 0;
      if (count < 2) continue;
      double sw = 0.0, swp = 0.0;
      for (std::size_t k = 1; k < nmat; ++k) {
        MaterialState& ms = s.mat[k];
        if (ms.vf[c] <= 0.0) continue;
        const eos::Point pt = material_response(pb.materials[k], ms, c, ms.rho[c], ms.sie[c]);
        p[k] = pt.p;
        K[k] = std::max(ms.rho[c] * pt.c2, 1e-30);
        sw += ms.vf[c] / K[k];
        swp += ms.vf[c] * pt.p / K[k];
      }
      const double peq = swp / sw;
      const double V = ws.vol_pre[c];
      double pos = 0.0, neg = 0.0;
      for (std::size_t k = 1; k < nmat; ++k) {
        const MaterialState& ms = s.mat[k];
        dv[k] = 0.0;
        if (ms.vf[c] <= 0.0) continue;
        const double vm = ms.vf[c] * V;
        dv[k] = std::clamp(vm * (p[k] - peq) / K[k], -kMaxChange * vm, kMaxChange * vm);
        (dv[k] > 0.0 ? pos : neg) += dv[k];
      }
      // Keep the total volume: scale the larger side down to the smaller.
      if (pos <= 0.0 || neg >= 0.0) continue;
      const double sp = std::min(1.0, -neg / pos), sn = std::min(1.0, pos / -neg);
      for (std::size_t k = 1; k < nmat; ++k) {
        MaterialState& ms = s.mat[k];
        if (ms.vf[c] <= 0.0) continue;
        const double d = dv[k] * (dv[k] > 0.0 ? sp : sn);
        const double vm = ms.vf[c] * V, mass = vm * ms.rho[c];
        ms.sie[c] -= peq * d / mass;
        ms.rho[c] = mass / (vm + d);
        ms.vf[c] = (vm + d) / V;
      }
    }
  }
}

}  // namespace crater
