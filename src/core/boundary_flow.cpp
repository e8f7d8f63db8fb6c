#include "core/boundary_flow.hpp"

#include <cstdint>

#include "lagrange/absorbing_boundary.hpp"

namespace crater {

namespace {

bool open_side(const Problem& pb, Side side) {
  return pb.boundaries[side].kind != BoundaryKind::reflective;
}

// What the dashpots of the absorbing sides took from the nodes over the step: the node's
// kinetic energy changes by dt f . (u^n + u^{n+1}) / 2 exactly, and the dashpot's part of f is
// -(cx, cy) times that same time-centred velocity (lagrange/absorbing_boundary.hpp). Each
// perimeter node once.
double dashpot_work(const Problem& pb, const Workspace& ws, double dt, const State& s) {
  const Mesh& m = pb.mesh;
  const AbsorbingSides a = absorbing_sides(m, pb.boundaries);
  if (!a.any) return 0.0;
  const bool area_weighted = m.axisymmetric() && pb.numerics.rz_area_weighted;
  double work = 0.0;
  auto add = [&](int i, int j) {
    if (!a.node_on(i, j)) return;
    const std::size_t n = m.node(i, j);
    const NodeDashpot d = node_dashpot(m, a, ws, i, j, area_weighted, false);
    const double u = 0.5 * (s.u[n] + ws.u1[n]), v = 0.5 * (s.v[n] + ws.v1[n]);
    work += dt * (d.cx * u * u + d.cy * v * v);
  };
  for (int i = 0; i <= m.nx; ++i) {
    add(i, 0);
    add(i, m.ny);
  }
  for (int j = 1; j < m.ny; ++j) {
    add(0, j);
    add(m.nx, j);
  }
  return work;
}

}  // namespace

void add_boundary_work(const Problem& pb, const Workspace& ws, double dt, State& s) {
  const Mesh& m = pb.mesh;
  double work = 0.0;  // done by the mesh's material on what is outside it
  // The faces normal to x (node(i, j): the face at x_node(i) of row j) or to y; the outward
  // volume is +flux on the high side.
  for (const bool is_x : {true, false}) {
    const std::vector<double>& q = is_x ? ws.q_x : ws.q_y;
    const std::vector<double>& snn = is_x ? ws.dev_xx : ws.dev_yy;  // empty without strength
    const std::vector<double>& flux = is_x ? ws.vol_flux_x : ws.vol_flux_y;
    const int n_across = is_x ? m.ny : m.nx, at_hi = is_x ? m.nx : m.ny;
    for (const bool high : {false, true}) {
      const Side side = is_x ? (high ? x_hi : x_lo) : (high ? y_hi : y_lo);
      if (!open_side(pb, side)) continue;
      const int b = high ? at_hi : 0, bc = high ? at_hi - 1 : 0;
      const double out = high ? 1.0 : -1.0;
      if (pb.boundaries[side].kind == BoundaryKind::absorbing) {
        // The far field's pressure on the face (exact where it is uniform along the side); the
        // dashpot's work is added below, node by node.
        const int g = high ? at_hi : -1;
        for (int a = 0; a < n_across; ++a) {
          const std::size_t f = is_x ? m.node(b, a) : m.node(a, b);
          work += ws.far_pressure[is_x ? m.cell(g, a) : m.cell(a, g)] * out * flux[f];
        }
        continue;
      }
      for (int a = 0; a < n_across; ++a) {
        const std::size_t c = is_x ? m.cell(bc, a) : m.cell(a, bc);
        const std::size_t f = is_x ? m.node(b, a) : m.node(a, b);
        const double s_nn = ws.has_strength ? snn[c] : 0.0;
        work += (ws.p_force[c] + q[c] - s_nn) * out * flux[f];
        if (!ws.has_strength) continue;
        // The shear traction's work on the tangential velocity, time-centred at the face.
        const std::size_t f1 = is_x ? m.node(b, a + 1) : m.node(a + 1, b);
        const std::vector<double>& ut0 = is_x ? s.v : s.u;
        const std::vector<double>& ut1 = is_x ? ws.v1 : ws.u1;
        const double ut = 0.25 * (ut0[f] + ut0[f1] + ut1[f] + ut1[f1]);
        const double area = is_x ? m.area_x[f] : m.area_y[f];
        work -= out * ws.dev_xy[c] * ut * area * dt;
      }
    }
  }
  s.energy_out += work + dashpot_work(pb, ws, dt, s);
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
