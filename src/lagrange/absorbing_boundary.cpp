#include "lagrange/absorbing_boundary.hpp"

#include <algorithm>
#include <cmath>

#include "lagrange/material_response.hpp"

namespace crater {

AbsorbingSides absorbing_sides(const Mesh& mesh, const Boundaries& bc) {
  AbsorbingSides a;
  a.nx = mesh.nx;
  a.ny = mesh.ny;
  for (int s = 0; s < 4; ++s) {
    a.side[s] = bc[static_cast<std::size_t>(s)].kind == BoundaryKind::absorbing;
    a.any = a.any || a.side[s];
  }
  return a;
}

namespace {

// Z_p = rho c_p and Z_s = sqrt(rho G) of interior cell (i, j); G the volume-fraction average of
// its solids' shear moduli.
void cell_impedance(const Problem& pb, const State& s, Workspace& ws, int i, int j) {
  const std::size_t c = pb.mesh.cell(i, j);
  const double rho = s.density[c];
  double G = 0.0;
  for (std::size_t k = 1; k < pb.materials.size(); ++k) {
    const MaterialState& ms = s.mat[k];
    if (ms.vf[c] <= 0.0 || !pb.materials[k].strength || ms.rho[c] <= 0.0) continue;
    G += ms.vf[c] * material_shear_modulus(pb.materials[k], ms, c);
  }
  ws.impedance_p[c] = rho * s.soundspeed[c];
  ws.impedance_s[c] = rho > 0.0 && G > 0.0 ? std::sqrt(rho * G) : 0.0;
}

}  // namespace

void boundary_impedances(const Problem& pb, const State& s, Workspace& ws) {
  const Mesh& m = pb.mesh;
  const AbsorbingSides a = absorbing_sides(m, pb.boundaries);
  if (!a.any) return;
  for (int j = 0; j < m.ny; ++j) {
    if (a.side[x_lo]) cell_impedance(pb, s, ws, 0, j);
    if (a.side[x_hi]) cell_impedance(pb, s, ws, m.nx - 1, j);
  }
  for (int i = 0; i < m.nx; ++i) {
    if (a.side[y_lo]) cell_impedance(pb, s, ws, i, 0);
    if (a.side[y_hi]) cell_impedance(pb, s, ws, i, m.ny - 1);
  }
}

NodeDashpot node_dashpot(const Mesh& m, const AbsorbingSides& a, const Workspace& ws, int i, int j,
                         bool area_weighted, bool ghost_faces) {
  NodeDashpot d;
  const bool on_x = (a.side[x_lo] && i == 0) || (a.side[x_hi] && i == m.nx);
  const bool on_y = (a.side[y_lo] && j == 0) || (a.side[y_hi] && j == m.ny);
  // A face beside a ghost cell counts where the node's mass counts that cell (a mirror across a
  // wall or the axis: the node carries the image's mass, so it takes the image's dashpot too);
  // the impedance is the interior image's.
  if (on_x) {  // faces x_node(i) of rows j - 1 and j; normal x
    const int ic = i == 0 ? 0 : m.nx - 1;
    for (const int jj : {j - 1, j}) {
      const bool ghost = jj < 0 || jj >= m.ny;
      if (ghost && (!ghost_faces || a.beyond(ic, jj))) continue;
      const double half = 0.5 * (area_weighted ? m.width_y(jj) : m.area_x[m.node(i, jj)]);
      const std::size_t c = m.cell(ic, std::clamp(jj, 0, m.ny - 1));
      d.cx += half * ws.impedance_p[c];
      d.cy += half * ws.impedance_s[c];
    }
  }
  if (on_y) {  // faces y_node(j) of columns i - 1 and i; normal y
    const int jc = j == 0 ? 0 : m.ny - 1;
    for (const int ii : {i - 1, i}) {
      const bool ghost = ii < 0 || ii >= m.nx;
      if (ghost && (!ghost_faces || a.beyond(ii, jc))) continue;
      const double half = 0.5 * (area_weighted ? m.width_x(ii) : m.area_y[m.node(ii, j)]);
      const std::size_t c = m.cell(std::clamp(ii, 0, m.nx - 1), jc);
      d.cy += half * ws.impedance_p[c];
      d.cx += half * ws.impedance_s[c];
    }
  }
  return d;
}

}  // namespace crater
