#include "lagrange/heat_conduction.hpp"

#include <algorithm>
#include <cmath>

#include "lagrange/cell_kinematics.hpp"

namespace crater {

namespace {

// The material that fills cell c alone (vf within 1e-12 of 1, no other material), or -1.
int single_material(const State& s, std::size_t c) {
  for (std::size_t k = 1; k < s.mat.size(); ++k)
    if (s.mat[k].vf[c] >= 1.0 - 1e-12) return static_cast<int>(k);
  return -1;
}

}  // namespace

void conduct_heat(const Mesh& m, const Numerics& num, double dt, State& s, Workspace& ws) {
  const double c1 = num.heat_linear, c2 = num.heat_quadratic;
  if (c1 <= 0.0 && c2 <= 0.0) return;
  const auto& u = s.u;
  const auto& v = s.v;
  // Conductivity of cell (i, j) across x (dir 0) or y (dir 1) faces, 0 where there is no single
  // material: rho h (c_h1 c + c_h2 |du|) with du the compressive jump in that direction.
  auto kappa = [&](int i, int j, int dir, int& mat) {
    const std::size_t c = m.cell(i, j);
    mat = single_material(s, c);
    if (mat < 0) return 0.0;
    const double jump = dir == 0 ? velocity_jump_x(m, u, i, j) : velocity_jump_y(m, v, i, j);
    const double h = dir == 0 ? m.width_x(i) : m.width_y(j);
    const auto& ms = s.mat[static_cast<std::size_t>(mat)];
    return ms.rho[c] * h * (c1 * std::sqrt(ms.c2[c]) + c2 * std::max(0.0, -jump));
  };
  auto shocked = [&](std::size_t c) { return ws.q_x[c] > 0.0 || ws.q_y[c] > 0.0; };
  // Energy moved across each interior face, from the lower cell to the upper (node-indexed like
  // the volume fluxes: face x_node(i) of row j at node(i, j)).
  auto face_transfer = [&](int il, int jl, int ir, int jr, int dir, double area) {
    const std::size_t a = m.cell(il, jl), b = m.cell(ir, jr);
    if (!shocked(a) && !shocked(b)) return 0.0;
    int ma = -1, mb = -1;
    const double ka = kappa(il, jl, dir, ma), kb = kappa(ir, jr, dir, mb);
    if (ma < 0 || ma != mb) return 0.0;
    const auto& ms = s.mat[static_cast<std::size_t>(ma)];
    const double de = ms.sie[a] - ms.sie[b];
    const double dist = dir == 0 ? m.x_cell(ir) - m.x_cell(il) : m.y_cell(jr) - m.y_cell(jl);
    const double flux = dt * 0.5 * (ka + kb) * area * de / dist;
    const double mass_a = ms.rho[a] * m.volume[a], mass_b = ms.rho[b] * m.volume[b];
    const double cap = 0.25 * std::abs(de) * mass_a * mass_b / (mass_a + mass_b);
    return std::clamp(flux, -cap, cap);
  };
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i <= m.nx; ++i) {
      const std::size_t n = m.node(i, j);
      ws.heat_flux_x[n] =
          (i == 0 || i == m.nx) ? 0.0 : face_transfer(i - 1, j, i, j, 0, m.area_x[n]);
    }
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t n = m.node(i, j);
      ws.heat_flux_y[n] =
          (j == 0 || j == m.ny) ? 0.0 : face_transfer(i, j - 1, i, j, 1, m.area_y[n]);
    }
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const double gain = ws.heat_flux_x[m.node(i, j)] - ws.heat_flux_x[m.node(i + 1, j)] +
                          ws.heat_flux_y[m.node(i, j)] - ws.heat_flux_y[m.node(i, j + 1)];
      if (gain == 0.0) continue;
      const std::size_t c = m.cell(i, j);
      auto& ms = s.mat[static_cast<std::size_t>(single_material(s, c))];
      ms.sie[c] += gain / (ms.vf[c] * ms.rho[c] * m.volume[c]);
    }
}

}  // namespace crater
