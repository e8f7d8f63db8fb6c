// Nodal momentum remap of a sweep (CloverLeaf advec_mom): nodal mass fluxes are averages of the
// four surrounding cell mass fluxes, nodal masses before/after follow from the cell masses, and
// both velocity components are advected with a limited donor value. Momentum is conserved in
// flux form. The kinetic energy this loses (the remap is dissipative) is measured node by node
// against the flux-form KE balance and given back to the cells as heat when
// numerics.kinetic_energy_fix is on, so total energy is conserved to round-off.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "remap/sweep.hpp"

namespace crater {

namespace {

// CloverLeaf's limited velocity correction (advec_mom).
inline double velocity_correction(double up, double donor, double down, double sigma, double width,
                                  double width_dif) {
  const double duw = donor - up, ddw = down - donor;
  if (duw * ddw <= 0.0) return 0.0;
  const double a = std::abs(duw), b = std::abs(ddw);
  const double wind = ddw > 0.0 ? 1.0 : -1.0;
  return (1.0 - sigma) * wind *
         std::min(
             {width * ((2.0 - sigma) * b / width + (1.0 + sigma) * a / width_dif) / 6.0, a, b});
}

}  // namespace

void remap_momentum(Direction dir, const Problem& pb, State& s, Workspace& ws) {
  const Mesh& m = pb.mesh;
  const std::size_t nmat = pb.materials.size();
  const bool is_x = dir == Direction::x;
  const int di = is_x ? 1 : 0, dj = is_x ? 0 : 1;

  // Total mass flux through each face of the sweep.
  std::vector<double>& G = ws.face_mass_flux;
  const int gi0 = is_x ? -2 : -1, gj0 = is_x ? -1 : -2;
  const int gi1 = is_x ? m.nx + 2 : m.nx, gj1 = is_x ? m.ny : m.ny + 2;
#pragma omp parallel for schedule(static)
  for (int j = gj0; j <= gj1; ++j)
    for (int i = gi0; i <= gi1; ++i) {
      const std::size_t f = m.node(i, j);
      // Only materials flagged at the face have fluxes there (remap_cells clears no arrays).
      const std::uint32_t at = ws.face_materials[f];
      double g = 0.0;
      for (std::size_t k = 1; k < nmat; ++k) g += (at >> k) & 1U ? ws.mat[k].f_mass[f] : 0.0;
      G[f] = g;
    }

  // The nodal masses before the sweep are rebuilt from these fluxes (mpost - net node flux),
  // and must equal those of the cells' masses, whose ghosts are copies of the first interior
  // row or column for every boundary kind (fill_cell_ghosts). The ghost cells' own interface
  // reconstruction need not reproduce that (in mixed cells it does not), so the ghost fluxes
  // are set from the interior ones: across the sweep, the ghost row (column) carries a copy of
  // the first interior one's; along it, at a reflective wall (zero flux through it), the ghost
  // faces carry the mirror of the interior ones with the sign reversed. (With the ghosts' own
  // fluxes, the boundary nodes' momentum update and KE balance were off wherever a mixed cell
  // touched a wall: sphere_into_plate.toml, with mixed cells on the axis, lost 1.6e-8 of its
  // energy in 0.3 us, now 3.4e-11; with cracks opened as void (branch crack-void) the
  // one-cell-high planar spall plate drifted by 3.3e-3, now 8.5e-11.)
  const auto& bcs = pb.boundaries;
  const bool mirror_lo = bcs[is_x ? x_lo : y_lo].kind == BoundaryKind::reflective;
  const bool mirror_hi = bcs[is_x ? x_hi : y_hi].kind == BoundaryKind::reflective;
  const int n_along = is_x ? m.nx : m.ny;
  auto face = [&](int along, int across) {
    return is_x ? m.node(along, across) : m.node(across, along);
  };
  const int a0 = is_x ? gi0 : gj0, a1 = is_x ? gi1 : gj1;  // along the sweep
  const int n_across = is_x ? m.ny : m.nx;
#pragma omp parallel for schedule(static)
  for (int a = a0; a <= a1; ++a) {
    G[face(a, -1)] = G[face(a, 0)];
    G[face(a, n_across)] = G[face(a, n_across - 1)];
  }
#pragma omp parallel for schedule(static)
  for (int c = -1; c <= n_across; ++c)
    for (int g = 1; g <= 2; ++g) {
      if (mirror_lo) G[face(-g, c)] = -G[face(g, c)];
      if (mirror_hi) G[face(n_along + g, c)] = -G[face(n_along - g, c)];
    }

  // Post-sweep cell masses, ghosts from the boundary conditions.
  const auto ncell = static_cast<long>(m.cell_count());
  std::vector<double>& post = ws.cell_mass_post;
#pragma omp parallel for schedule(static)
  for (long c = 0; c < ncell; ++c) {
    double mass = 0.0;
    for (std::size_t k = 1; k < nmat; ++k) mass += s.mat[k].vf[c] * s.mat[k].rho[c];
    post[c] = mass * ws.vol_pre[c];
  }
  fill_cell_ghosts(m, pb.boundaries, post);

  // Node ranges along the sweep: nodal fluxes from two nodes before the boundary node to one
  // after, so nodal masses before the sweep are exact on the first ghost node, which donors at
  // the boundary read (mirror-exact fluxes keep the KE balance telescoping at walls).
  const int fi0 = is_x ? -1 : 0, fj0 = is_x ? 0 : -1;
#pragma omp parallel for schedule(static)
  for (int j = is_x ? 0 : -2; j <= m.ny + dj; ++j)
    for (int i = is_x ? -2 : 0; i <= m.nx + di; ++i) {
      const std::size_t n = m.node(i, j);
      if (is_x) {
        ws.node_flux[n] = 0.25 * (G[m.node(i, j - 1)] + G[m.node(i, j)] + G[m.node(i + 1, j - 1)] +
                                  G[m.node(i + 1, j)]);
      } else {
        ws.node_flux[n] = 0.25 * (G[m.node(i - 1, j)] + G[m.node(i, j)] + G[m.node(i - 1, j + 1)] +
                                  G[m.node(i, j + 1)]);
      }
    }
#pragma omp parallel for schedule(static)
  for (int j = fj0; j <= m.ny + dj; ++j)
    for (int i = fi0; i <= m.nx + di; ++i) {
      const std::size_t n = m.node(i, j);
      const double mpost = 0.25 * (post[m.cell(i - 1, j - 1)] + post[m.cell(i, j - 1)] +
                                   post[m.cell(i - 1, j)] + post[m.cell(i, j)]);
      ws.node_mass_post[n] = mpost;
      ws.node_mass_pre[n] = mpost - ws.node_flux[m.node(i - di, j - dj)] + ws.node_flux[n];
    }

  // Momentum and KE fluxes between node pairs.
  auto width = [&](int i, int j) { return is_x ? m.width_x(i) : m.width_y(j); };
#pragma omp parallel for schedule(static)
  for (int j = fj0; j <= m.ny; ++j)
    for (int i = fi0; i <= m.nx; ++i) {
      const std::size_t n = m.node(i, j);
      const double nf = ws.node_flux[n];
      int id, iu, iw, jd, ju, jw;
      if (nf < 0.0) {
        id = i + di, jd = j + dj, iu = i + 2 * di, ju = j + 2 * dj, iw = i, jw = j;
      } else {
        id = i, jd = j, iu = i - di, ju = j - dj, iw = i + di, jw = j + dj;
      }
      const std::size_t D = m.node(id, jd), U = m.node(iu, ju), W = m.node(iw, jw);
      const double mpre = ws.node_mass_pre[D];
      const double sigma = mpre > 0.0 ? std::min(std::abs(nf) / mpre, 1.0) : 1.0;
      const double w = width(i, j);
      const double wdif = nf < 0.0 ? width(id, jd) : width(iu, ju);
      const double us = s.u[D] + velocity_correction(s.u[U], s.u[D], s.u[W], sigma, w, wdif);
      const double vs = s.v[D] + velocity_correction(s.v[U], s.v[D], s.v[W], sigma, w, wdif);
      ws.mom_flux_u[n] = us * nf;
      ws.mom_flux_v[n] = vs * nf;
      ws.ke_flux[n] = 0.5 * (us * us + vs * vs) * nf;
    }

  // The update below writes s.u, s.v in place and bounds each node by its neighbours' old
  // velocities: a copy of them in the Lagrange phase's u1, v1, free during the remap.
  const auto nnode = static_cast<long>(s.u.size());
#pragma omp parallel for schedule(static)
  for (long n = 0; n < nnode; ++n) {
    ws.u1[n] = s.u[n];
    ws.v1[n] = s.v[n];
  }
  const std::vector<double>& u_old = ws.u1;
  const std::vector<double>& v_old = ws.v1;

  const bool fix = pb.numerics.kinetic_energy_fix;
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= m.ny; ++j)
    for (int i = 0; i <= m.nx; ++i) {
      const std::size_t n = m.node(i, j), b = m.node(i - di, j - dj);
      const double mpre = ws.node_mass_pre[n], mpost = ws.node_mass_post[n];
      ws.ke_defect[n] = 0.0;
      if (mpost <= 0.0) continue;
      const double u0 = s.u[n], v0 = s.v[n];
      // The limited update keeps a node's velocity within its and its neighbours' old
      // velocities along the sweep. Clamped to that range: in smooth flow the clamp moves a
      // velocity by round-off only (largest momentum change measured 1e-20 kg m/s on the study
      // deck), but where a node's mass is itself round-off (its cells hold slivers a flux left
      // behind) the quotient is noise. Unclamped, void nodes above a sphere moving through void
      // reached 1e18 m/s; in the study deck a void node got -145 km/s, its void cell closed to a
      // negative volume, the remap emptied it and took the volume from the steel beside it
      // (-26 GPa: the 12.5 um 3500 m/s projectile "failed" at 0.013 us). A massless node keeps
      // its velocity (accelerate), so the noise stayed. The KE defect below is taken after the
      // clamp, so total energy stays conserved.
      const std::size_t na = m.node(i + di, j + dj);  // b is the node before
      const double u1 =
          std::clamp((u0 * mpre + ws.mom_flux_u[b] - ws.mom_flux_u[n]) / mpost,
                     std::min({u_old[b], u0, u_old[na]}), std::max({u_old[b], u0, u_old[na]}));
      const double v1 =
          std::clamp((v0 * mpre + ws.mom_flux_v[b] - ws.mom_flux_v[n]) / mpost,
                     std::min({v_old[b], v0, v_old[na]}), std::max({v_old[b], v0, v_old[na]}));
      if (fix) {
        const double ke_target = 0.5 * mpre * (u0 * u0 + v0 * v0) + ws.ke_flux[b] - ws.ke_flux[n];
        ws.ke_defect[n] = ke_target - 0.5 * mpost * (u1 * u1 + v1 * v1);
      }
      s.u[n] = u1;
      s.v[n] = v1;
    }
  apply_node_boundaries(m, pb.boundaries, s.u, s.v);

  if (!fix) return;
    // Each node's lost KE goes to its four cells in proportion to their mass, then to the
    // materials of a cell in proportion to theirs.
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      const double mc = post[c];
      if (mc <= 0.0) continue;
      double heat = 0.0;
      for (const std::size_t n :
           {m.node(i, j), m.node(i + 1, j), m.node(i, j + 1), m.node(i + 1, j + 1)}) {
        const double mn = ws.node_mass_post[n];
        if (mn > 0.0) heat += ws.ke_defect[n] * 0.25 * mc / mn;
      }
      if (heat == 0.0) continue;
      // specific energy increase, the same for every material (mass-proportional shares)
      const double de = heat / mc;
      for (std::size_t k = 1; k < nmat; ++k)
        if (s.mat[k].vf[c] > 0.0) s.mat[k].sie[c] += de;
    }
}

}  // namespace crater
