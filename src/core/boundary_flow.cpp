#include "core/boundary_flow.hpp"

#include <cstdint>

namespace crater {

namespace {

bool open_side(const Problem& pb, Side side) {
  return pb.boundaries[side].kind != BoundaryKind::reflective;
}

}  // namespace

void add_boundary_work(const Problem& pb, const Workspace& ws, State& s) {
  const Mesh& m = pb.mesh;
  const bool dev = ws.has_strength;
  double work = 0.0;  // done by the mesh's material on what is outside it
  // x faces: node(i, j) is the face at x_node(i) of row j; outward volume +flux at x_hi.
  for (const Side side : {x_lo, x_hi}) {
    if (!open_side(pb, side)) continue;
    const int i = side == x_lo ? 0 : m.nx, ic = side == x_lo ? 0 : m.nx - 1;
    const double out = side == x_lo ? -1.0 : 1.0;
    for (int j = 0; j < m.ny; ++j) {
      const std::size_t c = m.cell(ic, j);
      const double snn = dev ? ws.dev_xx[c] : 0.0;
      work += (ws.p_force[c] + ws.q_x[c] - snn) * out * ws.vol_flux_x[m.node(i, j)];
    }
  }
  for (const Side side : {y_lo, y_hi}) {
    if (!open_side(pb, side)) continue;
    const int j = side == y_lo ? 0 : m.ny, jc = side == y_lo ? 0 : m.ny - 1;
    const double out = side == y_lo ? -1.0 : 1.0;
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, jc);
      const double snn = dev ? ws.dev_yy[c] : 0.0;
      work += (ws.p_force[c] + ws.q_y[c] - snn) * out * ws.vol_flux_y[m.node(i, j)];
    }
  }
  s.energy_out += work;
}

void add_boundary_remap_flow(Direction dir, const Problem& pb, const Workspace& ws, State& s) {
  const Mesh& m = pb.mesh;
  const std::size_t nmat = pb.materials.size();
  const bool is_x = dir == Direction::x;
  const Side lo_side = is_x ? x_lo : y_lo, hi_side = is_x ? x_hi : y_hi;
  const int n_across = is_x ? m.ny : m.nx, at_hi = is_x ? m.nx : m.ny;
  double mass = 0.0, energy = 0.0;
  for (const Side side : {lo_side, hi_side}) {
    if (!open_side(pb, side)) continue;
    const int b = side == lo_side ? 0 : at_hi;
    const double out = side == lo_side ? -1.0 : 1.0;
    for (int a = 0; a < n_across; ++a) {
      const std::size_t f = is_x ? m.node(b, a) : m.node(a, b);
      const std::size_t n0 = f, n1 = is_x ? m.node(b, a + 1) : m.node(a + 1, b);
      const std::uint32_t present = ws.face_materials[f];
      double fm = 0.0, fe = 0.0;
      for (std::size_t k = 1; k < nmat; ++k) {
        if (((present >> k) & 1U) == 0) continue;
        fm += ws.mat[k].f_mass[f];
        fe += ws.mat[k].f_energy[f];
      }
      const double u = 0.5 * (s.u[n0] + s.u[n1]), v = 0.5 * (s.v[n0] + s.v[n1]);
      mass += out * fm;
      energy += out * (fe + 0.5 * (u * u + v * v) * fm);
    }
  }
  s.mass_out += mass;
  s.energy_out += energy;
}

}  // namespace crater
