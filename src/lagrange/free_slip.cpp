#include "lagrange/free_slip.hpp"

#include <algorithm>
#include <cmath>

#include "lagrange/deviatoric.hpp"
#include "state/slip_velocity.hpp"

namespace crater {

namespace {

bool interior_node(const Mesh& m, int i, int j) {
  return i > 0 && i < m.nx && j > 0 && j < m.ny;
}

// The projectile side's share of cell c: its volume fraction and its partial stresses (the
// predictor's half-step pressure and deviator of each of its materials times the material's
// volume fraction).
struct SidePartial {
  double phi = 0.0, p = 0.0;
  Deviator dev{0.0, 0.0, 0.0};
};

SidePartial side_partial(const State& s, const Workspace& ws, std::size_t c) {
  SidePartial sp;
  for (std::size_t k = 1; k < s.mat.size(); ++k) {
    const double f = s.mat[k].vf[c];
    if (!ws.slip_side[k] || f <= 0.0) continue;
    sp.phi += f;
    sp.p += f * ws.mat[k].p_half[c];
    if (ws.mat[k].sxx_half.empty()) continue;
    sp.dev.xx += f * ws.mat[k].sxx_half[c];
    sp.dev.yy += f * ws.mat[k].syy_half[c];
    sp.dev.xy += f * ws.mat[k].sxy_half[c];
  }
  return sp;
}

// Whether the sides at interior node (i, j) touch: its four cells hold less than kMaxVoidShare
// of void by volume. Where void fills the cells around a node (a free surface, the rim of a
// flattening projectile), the two sides there are slivers in no real contact, and sliding
// charges their relative motion's work to masses too small to pay it (docs/numerics.md, "Free
// slip", session 22).
bool in_contact(const Mesh& m, const State& s, int i, int j) {
  double vol = 0.0, empty = 0.0;
  for (int b = -1; b <= 0; ++b)
    for (int a = -1; a <= 0; ++a) {
      const std::size_t c = m.cell(i + a, j + b);
      vol += m.volume[c];
      empty += m.volume[c] * s.mat[0].vf[c];
    }
  return empty < kMaxVoidShare * vol;
}

}  // namespace

void free_slip_shares(const Problem& pb, const State& s, Workspace& ws) {
  const Mesh& m = pb.mesh;
  // Each cell's side fraction, for the interface normal (the remap refills cell_fraction_p
  // after its sweeps), and its side masses (0 in ghost cells), which the Lagrange phase keeps.
#pragma omp parallel for schedule(static)
  for (int j = -1; j <= m.ny; ++j)
    for (int i = -1; i <= m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      double phi = 0.0;
      for (std::size_t k = 1; k < s.mat.size(); ++k)
        if (ws.slip_side[k] && s.mat[k].vf[c] > 0.0) phi += s.mat[k].vf[c];
      ws.cell_fraction_p[c] = phi;
      double total, proj;
      cell_side_masses(m, s, ws.slip_side, i, j, total, proj);
      ws.slip_cell_mass_p[c] = proj;
      ws.slip_cell_mass_t[c] = total - proj;
    }
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= m.ny; ++j)
    for (int i = 0; i <= m.nx; ++i) {
      const std::size_t n = m.node(i, j);
      double sp = 0.0, st = 0.0;
      for (int b = -1; b <= 0; ++b)
        for (int a = -1; a <= 0; ++a) {
          const std::size_t c = m.cell(i + a, j + b);
          sp += ws.slip_cell_mass_p[c];
          st += ws.slip_cell_mass_t[c];
        }
      ws.slip_mass_p[n] = sp;
      ws.slip_mass_t[n] = st;
      ws.slip_du0[n] = s.slip_u[n];
      ws.slip_dv0[n] = s.slip_v[n];
      ws.slip_wp[n] = ws.slip_wt[n] = 0.0;
      ws.slip_work_p[n] = ws.slip_work_t[n] = 0.0;
      const double chi = sp + st > 0.0 ? sp / (sp + st) : 0.0;
      double nx, ny;
      if (!interior_node(m, i, j) || chi < kMinSideShare || 1.0 - chi < kMinSideShare ||
          !side_normal(m, ws.cell_fraction_p, i, j, nx, ny) || !in_contact(m, s, i, j))
        continue;
      // Sliding node: each side's solids are strained with their own velocity, and
      // free_slip_accelerate slides them along the tangent of this normal.
      ws.slip_wp[n] = 1.0 - chi;
      ws.slip_wt[n] = -chi;
      ws.slip_nx[n] = nx;
      ws.slip_ny[n] = ny;
    }
}

void free_slip_accelerate(const Problem& pb, State& s, double dt, Workspace& ws) {
  const Mesh& m = pb.mesh;
  // Each side's force at the sliding nodes.
#pragma omp parallel for schedule(static)
  for (int j = 1; j < m.ny; ++j)
    for (int i = 1; i < m.nx; ++i) {
      const std::size_t n = m.node(i, j);
      if (ws.slip_wp[n] == 0.0) continue;
      const double mass = ws.node_mass[n];
      // The node's whole force, from the velocity accelerate gave it (u1 = u + dt F / m).
      const double fx = mass * (ws.u1[n] - s.u[n]) / dt, fy = mass * (ws.v1[n] - s.v[n]) / dt;
      // The projectile side's: the same corner forces (accelerate) of its partial stresses.
      const int ci[4] = {i - 1, i, i - 1, i}, cj[4] = {j - 1, j - 1, j, j};
      const int ca[4] = {1, 0, 1, 0}, cb[4] = {1, 1, 0, 0};
      double px[4], py[4];
      double fpx = 0.0, fpy = 0.0;
      for (int q = 0; q < 4; ++q) {
        const std::size_t c = m.cell(ci[q], cj[q]);
        const SidePartial sp = side_partial(s, ws, c);
        px[q] = sp.p + sp.phi * ws.q_x[c];
        py[q] = sp.p + sp.phi * ws.q_y[c];
        if (!ws.has_strength) continue;
        double dfx, dfy;
        deviatoric_corner_force(sp.dev, corner_geometry(m, ci[q], cj[q]), ca[q], cb[q], dfx, dfy);
        fpx += dfx;
        fpy += dfy;
      }
      fpx += 0.5 * (m.area_x[m.node(i, j - 1)] * (px[0] - px[1]) +
                    m.area_x[m.node(i, j)] * (px[2] - px[3]));
      fpy += 0.5 * (m.area_y[m.node(i - 1, j)] * (py[0] - py[2]) +
                    m.area_y[m.node(i, j)] * (py[1] - py[3]));
      ws.slip_fpx[n] = fpx;
      ws.slip_fpy[n] = fpy;
      ws.slip_ftx[n] = fx - fpx;
      ws.slip_fty[n] = fy - fpy;
    }
    // The tangential update, from the forces of this node and its sliding neighbours.
#pragma omp parallel for schedule(static)
  for (int j = 1; j < m.ny; ++j)
    for (int i = 1; i < m.nx; ++i) {
      const std::size_t n = m.node(i, j);
      if (ws.slip_wp[n] == 0.0) continue;
      const double chi = -ws.slip_wt[n];
      const double mass = ws.node_mass[n];
      const double mp = chi * mass, mt = mass - mp;
      const double fpx = ws.slip_fpx[n], fpy = ws.slip_fpy[n];
      const double fx = fpx + ws.slip_ftx[n], fy = fpy + ws.slip_fty[n];
      const double nx = ws.slip_nx[n], ny = ws.slip_ny[n];
      const double tx = -ny, ty = nx;
      // Each side's tangential force. The side with the smaller share of the node (the
      // minority) takes its force per mass over the sliding nodes of the 3 x 3 block instead of
      // its own: its own is the gradient of its partial stresses over the few cells it holds,
      // into which the large pressure gradient across the interface leaks, divided by a small
      // mass. At 12.5 um that drove a 20 % graphite sliver beside the equator of a rigid
      // sphere to -1480 m/s against the steel's -790, reversed its sliding within 0.05 us, and
      // sheared the sphere (docs/numerics.md, "Free slip", session 25). The majority side keeps
      // its own force: averaging it too shears the rigid sphere at 25 um.
      double fp_t = fpx * tx + fpy * ty, ft_t = ws.slip_ftx[n] * tx + ws.slip_fty[n] * ty;
      if (chi != 0.5) {
        const bool projectile_minor = chi < 0.5;
        double force = 0.0, side_mass = 0.0;
        for (int b = -1; b <= 1; ++b)
          for (int a = -1; a <= 1; ++a) {
            const std::size_t k = m.node(i + a, j + b);
            if (ws.slip_wp[k] == 0.0) continue;
            const double share = projectile_minor ? -ws.slip_wt[k] : ws.slip_wp[k];
            force += projectile_minor ? ws.slip_fpx[k] * tx + ws.slip_fpy[k] * ty
                                      : ws.slip_ftx[k] * tx + ws.slip_fty[k] * ty;
            side_mass += share * ws.node_mass[k];
          }
        if (projectile_minor)
          fp_t = mp * force / side_mass;
        else
          ft_t = mt * force / side_mass;
      }
      const double d0 = s.slip_u[n] * tx + s.slip_v[n] * ty;
      const double d0n = s.slip_u[n] * nx + s.slip_v[n] * ny;
      const double d_free = d0 + dt * (fp_t / mp - ft_t / mt);
      // Coulomb friction (numerics.slip_friction = mu): the sides press on each other with the
      // normal force N = chi F.n - F_p.n (> 0 in compression), and friction takes at most
      // mu N dt of impulse from the sliding, never reversing it (at rest it sticks).
      const double mu_red = chi * (1.0 - chi) * mass;
      double d1 = d_free;
      if (pb.numerics.slip_friction > 0.0) {
        const double normal = chi * (fx * nx + fy * ny) - (fpx * nx + fpy * ny);
        const double dmax = pb.numerics.slip_friction * std::max(normal, 0.0) * dt / mu_red;
        d1 = std::abs(d_free) <= dmax ? 0.0 : d_free - std::copysign(dmax, d_free);
      }
      const double dmid = 0.5 * (d0 + d1);
      const double friction_work = mu_red * dmid * (d1 - d_free);  // <= 0: heat
      ws.slip_du0[n] = d0 * tx;
      ws.slip_dv0[n] = d0 * ty;
      s.slip_u[n] = d1 * tx;
      s.slip_v[n] = d1 * ty;
      // The work of each side on the relative motion; the normal part the tangent drops (what
      // the remap left of it, a round-off) becomes heat on both sides by mass.
      const double dropped = 0.5 * chi * (1.0 - chi) * mass * d0n * d0n;
      ws.slip_work_p[n] = dt * (1.0 - chi) * dmid * fp_t + chi * (friction_work - dropped);
      ws.slip_work_t[n] = -dt * chi * dmid * ft_t + (1.0 - chi) * (friction_work - dropped);
    }
}

void free_slip_work(const Problem& pb, State& s, const Workspace& ws) {
  const Mesh& m = pb.mesh;
  const std::size_t nmat = s.mat.size();
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      const double proj = ws.slip_cell_mass_p[c], rest = ws.slip_cell_mass_t[c];
      double ep = 0.0, et = 0.0;
      for (int b = 0; b < 2; ++b)
        for (int a = 0; a < 2; ++a) {
          const std::size_t n = m.node(i + a, j + b);
          if (ws.slip_work_p[n] != 0.0 && ws.slip_mass_p[n] > 0.0)
            ep += ws.slip_work_p[n] * proj / ws.slip_mass_p[n];
          if (ws.slip_work_t[n] != 0.0 && ws.slip_mass_t[n] > 0.0)
            et += ws.slip_work_t[n] * rest / ws.slip_mass_t[n];
        }
      if (ep == 0.0 && et == 0.0) continue;
      for (std::size_t k = 1; k < nmat; ++k) {
        MaterialState& ms = s.mat[k];
        if (ms.vf[c] <= 0.0) continue;
        if (ws.slip_side[k] && proj > 0.0) ms.sie[c] -= ep / proj;
        if (!ws.slip_side[k] && rest > 0.0) ms.sie[c] -= et / rest;
      }
    }
}

}  // namespace crater
