#include "state/slip_velocity.hpp"

#include <algorithm>
#include <cmath>

namespace crater {

void apply_slip_boundaries(const Mesh& m, const Boundaries& bc, std::vector<double>& du,
                           std::vector<double>& dv) {
  // Walls and the axis as for velocities (no normal component, mirrored ghosts), outflow and
  // absorbing sides zero gradient; a fixed-velocity side holds no relative motion.
  Boundaries slip = bc;
  for (Boundary& b : slip)
    if (b.kind == BoundaryKind::absorbing)
      b.kind = BoundaryKind::outflow;
    else if (b.kind == BoundaryKind::fixed_velocity) {
      b.u = 0.0;
      b.v = 0.0;
    }
  apply_node_boundaries(m, slip, du, dv);
}

namespace {

// The gradient of a cell field at node (i, j) from its four cells (the 2 x 2 difference).
void node_gradient(const Mesh& m, const std::vector<double>& f, int i, int j, double& gx,
                   double& gy) {
  const double sw = f[m.cell(i - 1, j - 1)], se = f[m.cell(i, j - 1)], nw = f[m.cell(i - 1, j)],
               ne = f[m.cell(i, j)];
  gx = ((se + ne) - (sw + nw)) / (m.width_x(i - 1) + m.width_x(i));
  gy = ((nw + ne) - (sw + se)) / (m.width_y(j - 1) + m.width_y(j));
}

}  // namespace

bool side_normal(const Mesh& m, const std::vector<double>& fraction, int i, int j, double& nx,
                 double& ny) {
  double gx, gy;
  node_gradient(m, fraction, i, j, gx, gy);
  if (!(std::hypot(gx, gy) > 0.0)) return false;
  // The direction from the node's gradient and its eight neighbours', weighted 4 / 2 / 1 (the
  // 4 x 4 cells around the node). The node's own 2 x 2 gradient alone points along a diagonal
  // wherever a single one of its cells holds the side, as at the edge of a sliver, whatever the
  // surface's orientation: the tangent free slip slides along and the normal part the remap
  // removes were off by up to 45 degrees there (docs/numerics.md, "Free slip", session 22).
  // A neighbour beyond the mesh's edge is the mirror image of the one inside, so that on the
  // axis the normal stays along it.
  double sx = 0.0, sy = 0.0;
  for (int b = -1; b <= 1; ++b)
    for (int a = -1; a <= 1; ++a) {
      int ii = i + a, jj = j + b;
      double fx = 1.0, fy = 1.0;
      if (ii < 0 || ii > m.nx) {
        ii = ii < 0 ? -ii : 2 * m.nx - ii;
        fx = -1.0;
      }
      if (jj < 0 || jj > m.ny) {
        jj = jj < 0 ? -jj : 2 * m.ny - jj;
        fy = -1.0;
      }
      const double w = (a == 0 ? 2.0 : 1.0) * (b == 0 ? 2.0 : 1.0);
      node_gradient(m, fraction, ii, jj, gx, gy);
      sx += w * fx * gx;
      sy += w * fy * gy;
    }
  const double g = std::hypot(sx, sy);
  if (!(g > 0.0)) return false;
  nx = sx / g;
  ny = sy / g;
  return true;
}

void initial_slip_velocities(const Mesh& m, const Boundaries& bc, const std::vector<double>& mom_x,
                             const std::vector<double>& mom_y, SideMoments& sides, State& s) {
  s.slip_u.assign(s.u.size(), 0.0);
  s.slip_v.assign(s.u.size(), 0.0);
  fill_cell_ghosts(m, bc, sides.fraction);
  constexpr double kSideMin = 1e-6;  // as the remap's
  for (int j = 0; j <= m.ny; ++j)
    for (int i = 0; i <= m.nx; ++i) {
      double mp = 0.0, mt = 0.0, pxp = 0.0, pyp = 0.0, pxt = 0.0, pyt = 0.0;
      for (int cj = j - 1; cj <= j; ++cj)
        for (int ci = i - 1; ci <= i; ++ci) {
          if (ci < 0 || ci >= m.nx || cj < 0 || cj >= m.ny) continue;
          const std::size_t c = m.cell(ci, cj);
          const double vol = m.volume[c];
          mp += vol * sides.mass[c];
          pxp += vol * sides.mom_x[c];
          pyp += vol * sides.mom_y[c];
          mt += vol * (s.density[c] - sides.mass[c]);
          pxt += vol * (mom_x[c] - sides.mom_x[c]);
          pyt += vol * (mom_y[c] - sides.mom_y[c]);
        }
      const double mass = mp + mt;
      if (!(mp > kSideMin * mass && mt > kSideMin * mass)) continue;
      double nx = 0.0, ny = 0.0;
      if (!side_normal(m, sides.fraction, i, j, nx, ny)) continue;
      double du = pxp / mp - pxt / mt, dv = pyp / mp - pyt / mt;
      const double dn = du * nx + dv * ny;
      du -= dn * nx;
      dv -= dn * ny;
      const std::size_t n = m.node(i, j);
      s.slip_u[n] = du;
      s.slip_v[n] = dv;
    }
}

std::vector<char> projectile_side(const Problem& pb) {
  std::vector<char> side(pb.materials.size(), 0);
  for (const int k : pb.diagnostics.projectile_materials) side[static_cast<std::size_t>(k)] = 1;
  return side;
}

void cell_side_masses(const Mesh& m, const State& s, const std::vector<char>& side, int i, int j,
                      double& total, double& projectile) {
  total = projectile = 0.0;
  if (i < 0 || j < 0 || i >= m.nx || j >= m.ny) return;
  const std::size_t c = m.cell(i, j);
  for (std::size_t k = 1; k < s.mat.size(); ++k) {
    const MaterialState& ms = s.mat[k];
    if (ms.vf[c] <= 0.0) continue;
    const double mk = ms.vf[c] * ms.rho[c] * m.volume[c];
    total += mk;
    if (side[k]) projectile += mk;
  }
}

namespace {

// Node (i, j)'s mass and its projectile side's, a quarter of each of its four cells' (the
// nodal masses the remap uses).
void node_side_masses(const Mesh& m, const State& s, const std::vector<char>& side, int i, int j,
                      double& total, double& projectile) {
  total = projectile = 0.0;
  for (int b = -1; b <= 0; ++b)
    for (int a = -1; a <= 0; ++a) {
      double ct, cp;
      cell_side_masses(m, s, side, i + a, j + b, ct, cp);
      total += 0.25 * ct;
      projectile += 0.25 * cp;
    }
}

}  // namespace

void side_cell_masses(const Mesh& m, const std::vector<char>& side, const State& s,
                      std::vector<double>& total, std::vector<double>& projectile) {
  std::fill(total.begin(), total.end(), 0.0);
  std::fill(projectile.begin(), projectile.end(), 0.0);
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      cell_side_masses(m, s, side, i, j, total[c], projectile[c]);
    }
}

void merge_side_mass_changes(const Mesh& m, const std::vector<char>& side,
                             const std::vector<double>& total_before,
                             const std::vector<double>& projectile_before,
                             std::vector<double>& node_heat, State& s) {
  bool any = false;
#pragma omp parallel for schedule(static) reduction(|| : any)
  for (int j = 0; j <= m.ny; ++j)
    for (int i = 0; i <= m.nx; ++i) {
      const std::size_t n = m.node(i, j);
      node_heat[n] = 0.0;
      const double du = s.slip_u[n], dv = s.slip_v[n];
      if (du == 0.0 && dv == 0.0) continue;
      double m0 = 0.0, p0 = 0.0, m1, p1;
      node_side_masses(m, s, side, i, j, m1, p1);
      for (int b = -1; b <= 0; ++b)
        for (int a = -1; a <= 0; ++a) {
          if (i + a < 0 || j + b < 0 || i + a >= m.nx || j + b >= m.ny) continue;
          const std::size_t c = m.cell(i + a, j + b);
          m0 += 0.25 * total_before[c];
          p0 += 0.25 * projectile_before[c];
        }
      if (p0 == p1 || !(m0 > 0.0) || !(m1 > 0.0)) continue;
      const double chi0 = p0 / m0, chi1 = p1 / m1;
      // Side velocities relative to the mean, before: the projectile's (1 - chi0) du, the rest's
      // -chi0 du. The side that gained mass takes it at the other side's velocity.
      double f = 0.0;  // new du = f du
      if (p1 > p0 && p1 > 0.0 && m1 - p1 > 0.0)
        f = p0 / p1;  // the projectile side gained: (p0 u_p + (p1 - p0) u_t) / p1 - u_t
      else if (p1 < p0 && m1 - p1 > 0.0 && p1 > 0.0)
        f = (m0 - p0) / (m1 - p1);  // the rest gained: u_p - (t0 u_t + (t1 - t0) u_p) / t1
      const double d2 = du * du + dv * dv;
      const double ke0 = 0.5 * chi0 * (1.0 - chi0) * m0 * d2;
      const double ke1 = 0.5 * chi1 * (1.0 - chi1) * m1 * f * f * d2;
      s.slip_u[n] = f * du;
      s.slip_v[n] = f * dv;
      node_heat[n] = (ke0 - ke1) / m1;  // per unit of the node's mass (a quarter of each cell's)
      any = true;
    }
  if (!any) return;
    // Each node's heat to its interior cells in proportion to their mass, as the remap's KE defect:
    // a cell holds a quarter of its mass in each of its nodes.
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      const double per_mass =
          0.25 * (node_heat[m.node(i, j)] + node_heat[m.node(i + 1, j)] +
                  node_heat[m.node(i, j + 1)] + node_heat[m.node(i + 1, j + 1)]);
      if (per_mass == 0.0) continue;
      for (std::size_t k = 1; k < s.mat.size(); ++k)
        if (s.mat[k].vf[c] > 0.0) s.mat[k].sie[c] += per_mass;
    }
}

double slip_kinetic_energy(const Mesh& m, const std::vector<char>& side, const State& s) {
  if (s.slip_u.empty()) return 0.0;
  double ke = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : ke)
  for (int j = 0; j <= m.ny; ++j)
    for (int i = 0; i <= m.nx; ++i) {
      const std::size_t n = m.node(i, j);
      const double d2 = s.slip_u[n] * s.slip_u[n] + s.slip_v[n] * s.slip_v[n];
      if (d2 == 0.0) continue;
      double total, mp;
      node_side_masses(m, s, side, i, j, total, mp);
      const double mt = total - mp;
      if (mp > 0.0 && mt > 0.0) ke += 0.5 * mp * mt / total * d2;
    }
  return ke;
}

}  // namespace crater
