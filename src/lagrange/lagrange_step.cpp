#include "lagrange/lagrange_step.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "lagrange/absorbing_boundary.hpp"
#include "lagrange/cell_kinematics.hpp"
#include "lagrange/deviatoric.hpp"
#include "lagrange/deviatoric_rate.hpp"
#include "lagrange/eos_update.hpp"
#include "lagrange/strain_partition.hpp"
#include "lagrange/volume_share.hpp"

namespace crater {

namespace {

// Hoop part of the relative volume change of cell (i, j) over dt with the mean of velocity sets a
// and b, where positive (RZ: u dt / r at the cell centre; 0 in XY). See volume_share.hpp, rule 2.
inline double hoop_stretch(const Mesh& m, const std::vector<double>& ua,
                           const std::vector<double>& ub, int i, int j, double dt) {
  if (!m.axisymmetric()) return 0.0;
  double u = 0.0;
  for (const std::size_t n :
       {m.node(i, j), m.node(i + 1, j), m.node(i, j + 1), m.node(i + 1, j + 1)})
    u += 0.125 * (ua[n] + ub[n]);
  return std::max(0.0, u * dt / m.x_cell(i));
}

// Driving pressure of a cell: the volume-fraction average of its material pressures (DESIGN §3;
// void counts zero).
template <class P>
inline double driving_pressure(const State& s, std::size_t c, std::size_t nmat, P p_of) {
  double p = 0.0;
  for (std::size_t m = 1; m < nmat; ++m) {
    const double f = s.mat[m].vf[c];
    if (f > 0.0) p += f * p_of(m);
  }
  return p;
}

// Internal-energy change of each material: its own p dV, its compressibility share of the
// viscous work, and a mass share of the difference between the nodes' work (p dV) and the
// materials' (sum p_m dV_m), which vanishes without void. Returns in dE (energy, not specific).
template <class P>
inline void share_work(const CellShare& cs, const State& s, std::size_t c, std::size_t nmat,
                       double V, double node_pressure_work, double q_work,
                       const std::array<double, kMaxMaterials>& dvm, P p_of,
                       std::array<double, kMaxMaterials>& dE) {
  double pw = 0.0, mass = 0.0;
  for (std::size_t m = 1; m < nmat; ++m) {
    dE[m] = 0.0;
    const double f = s.mat[m].vf[c];
    if (f <= 0.0) continue;
    const double w = p_of(m) * dvm[m];
    dE[m] = -w - cs.phi[m] * q_work;
    pw += w;
    mass += f * s.mat[m].rho[c] * V;
  }
  const double mismatch = node_pressure_work - pw;
  if (mismatch != 0.0 && mass > 0.0)
    for (std::size_t m = 1; m < nmat; ++m)
      if (s.mat[m].vf[c] > 0.0) dE[m] -= mismatch * (s.mat[m].vf[c] * s.mat[m].rho[c] * V) / mass;
}

}  // namespace

void compute_node_mass(const Mesh& m, const Boundaries& bc, const State& s, bool area_weighted,
                       Workspace& ws) {
  const AbsorbingSides absorbing = absorbing_sides(m, bc);
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= m.ny; ++j) {
    for (int i = 0; i <= m.nx; ++i) {
      // Ghosts beyond an absorbing side hold no mass: the node's kinetic energy is then the one
      // the totals count, so the dashpot's work is all that crosses the side.
      auto rho = [&](int ci, int cj) {
        return absorbing.beyond(ci, cj) ? 0.0 : s.density[m.cell(ci, cj)];
      };
      const double ra = rho(i - 1, j - 1), rb = rho(i, j - 1), rc = rho(i - 1, j), rd = rho(i, j);
      const std::size_t a = m.cell(i - 1, j - 1), b = m.cell(i, j - 1), c = m.cell(i - 1, j),
                        d = m.cell(i, j);
      const std::size_t n = m.node(i, j);
      ws.node_mass[n] =
          0.25 * (ra * m.volume[a] + rb * m.volume[b] + rc * m.volume[c] + rd * m.volume[d]);
      if (!area_weighted) {
        ws.node_weight[n] = 1.0;
        continue;
      }
      auto area = [&](int ci, int cj) { return m.width_x(ci) * m.width_y(cj); };
      ws.node_area_mass[n] = 0.25 * (ra * area(i - 1, j - 1) + rb * area(i, j - 1) +
                                     rc * area(i - 1, j) + rd * area(i, j));
      ws.node_weight[n] = ws.node_area_mass[n] > 0.0 ? ws.node_mass[n] / ws.node_area_mass[n] : 0.0;
    }
  }
}

void compute_face_fluxes(const Mesh& m, double dt, const std::vector<double>& ua,
                         const std::vector<double>& va, const std::vector<double>& ub,
                         const std::vector<double>& vb, Workspace& ws) {
  const double w = 0.25 * dt;
#pragma omp parallel for schedule(static)
  for (int j = -NG; j < m.ny + NG; ++j) {
    for (int i = -NG; i <= m.nx + NG; ++i) {
      const std::size_t n0 = m.node(i, j), n1 = m.node(i, j + 1);
      ws.vol_flux_x[n0] = w * m.area_x[n0] * (ua[n0] + ua[n1] + ub[n0] + ub[n1]);
    }
  }
#pragma omp parallel for schedule(static)
  for (int j = -NG; j <= m.ny + NG; ++j) {
    for (int i = -NG; i < m.nx + NG; ++i) {
      const std::size_t n0 = m.node(i, j), n1 = m.node(i + 1, j);
      ws.vol_flux_y[n0] = w * m.area_y[n0] * (va[n0] + va[n1] + vb[n0] + vb[n1]);
    }
  }
}

void lagrange_predict(const std::vector<Material>& materials, const Mesh& m, const State& s,
                      double dt_half, Workspace& ws) {
  const std::size_t nmat = materials.size();
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j) {
    std::array<double, kMaxMaterials> dvm, dE;
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      const CellShare cs = cell_share(s, c, nmat);
      if (cs.empty) continue;
      const double V = m.volume[c];
      const VolumeChange dv = cell_volume_change(m, ws, i, j);
      const double dV = dv.total();
      auto p_n = [&](std::size_t k) { return s.mat[k].p[c]; };
      // The hoop stretch matters only with void in the cell (rule 2): skip it elsewhere.
      const double stretch = cs.has_void ? hoop_stretch(m, s.u, s.u, i, j, dt_half) : 0.0;
      share_volume(cs, s, c, nmat, V, dV, stretch, dvm, p_n);
      const double p_cell = driving_pressure(s, c, nmat, p_n);
      share_work(cs, s, c, nmat, V, p_cell * dV, ws.q_x[c] * dv.x + ws.q_y[c] * dv.y, dvm, p_n, dE);
      for (std::size_t k = 1; k < nmat; ++k) {
        const MaterialState& ms = s.mat[k];
        if (ms.vf[c] <= 0.0) continue;
        const double mass = ms.vf[c] * ms.rho[c] * V;
        ws.mat[k].rho_half[c] = mass / (ms.vf[c] * V + dvm[k]);
        ws.mat[k].sie_half[c] = ms.sie[c] + dE[k] / mass;
      }
    }
  }
  for (std::size_t k = 1; k < nmat; ++k)
    material_pressure(materials[k], s.mat[k], ws.mat[k].rho_half, ws.mat[k].sie_half, m,
                      ws.mat[k].p_half);
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j) {
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      ws.p_force[c] =
          driving_pressure(s, c, nmat, [&](std::size_t k) { return ws.mat[k].p_half[c]; });
    }
  }
}

void accelerate(const Mesh& m, const Boundaries& bc, const State& s, double dt, bool area_weighted,
                Workspace& ws) {
  const auto& pf = ws.p_force;
  const auto& qx = ws.q_x;
  const auto& qy = ws.q_y;
  // Area-weighted: planar face lengths and the planar-area nodal mass (a = -grad p / rho with no
  // radius weighting, which keeps spherical flows spherical); otherwise the true RZ areas.
  auto ax = [&](int i, int j) { return area_weighted ? m.width_y(j) : m.area_x[m.node(i, j)]; };
  auto ay = [&](int i, int j) { return area_weighted ? m.width_x(i) : m.area_y[m.node(i, j)]; };
  const std::vector<double>& node_mass = area_weighted ? ws.node_area_mass : ws.node_mass;
  const AbsorbingSides absorbing = absorbing_sides(m, bc);
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= m.ny; ++j) {
    for (int i = 0; i <= m.nx; ++i) {
      const std::size_t n = m.node(i, j);
      const double mass = node_mass[n];
      if (mass <= 0.0) {
        ws.u1[n] = s.u[n];
        ws.v1[n] = s.v[n];
        continue;
      }
      // Cells sw, se, nw, ne; the node is corner (a, b) of cell (i - 1 + a', ...): (1,1) of
      // sw, (0,1) of se, ...
      const int ci[4] = {i - 1, i, i - 1, i}, cj[4] = {j - 1, j - 1, j, j};
      const std::size_t cell[4] = {m.cell(i - 1, j - 1), m.cell(i, j - 1), m.cell(i - 1, j),
                                   m.cell(i, j)};
      double px[4], py[4];  // p + q driving the x and y forces
      bool stressed[4] = {true, true, true, true};
      for (int k = 0; k < 4; ++k) {
        px[k] = pf[cell[k]] + qx[cell[k]];
        py[k] = pf[cell[k]] + qy[cell[k]];
      }
      const bool absorbing_node = absorbing.any && absorbing.node_on(i, j);
      if (absorbing_node)  // ghosts beyond the side: the far field's pressure, no deviator
        for (int k = 0; k < 4; ++k)
          if (absorbing.beyond(ci[k], cj[k])) {
            px[k] = py[k] = ws.far_pressure[cell[k]];
            stressed[k] = false;
          }
      double fx = 0.5 * (ax(i, j - 1) * (px[0] - px[1]) + ax(i, j) * (px[2] - px[3]));
      double fy = 0.5 * (ay(i - 1, j) * (py[0] - py[2]) + ay(i, j) * (py[1] - py[3]));
      if (ws.has_strength) {
        const int ca[4] = {1, 0, 1, 0}, cb[4] = {1, 1, 0, 0};
        for (int q = 0; q < 4; ++q) {
          if (!stressed[q]) continue;
          const std::size_t c = cell[q];
          const Deviator dev{ws.dev_xx[c], ws.dev_yy[c], ws.dev_xy[c]};
          double dfx, dfy;
          deviatoric_corner_force(dev, corner_geometry(m, ci[q], cj[q]), ca[q], cb[q], dfx, dfy);
          fx += dfx;
          fy += dfy;
        }
      }
      if (absorbing_node) {  // the dashpot, time-centred: m (u1 - u) = dt (f - c (u + u1) / 2)
        const NodeDashpot d = node_dashpot(m, absorbing, ws, i, j, area_weighted, true);
        const double hx = 0.5 * dt * d.cx, hy = 0.5 * dt * d.cy;
        ws.u1[n] = ((mass - hx) * s.u[n] + dt * fx) / (mass + hx);
        ws.v1[n] = ((mass - hy) * s.v[n] + dt * fy) / (mass + hy);
        continue;
      }
      ws.u1[n] = s.u[n] + dt * fx / mass;
      ws.v1[n] = s.v[n] + dt * fy / mass;
    }
  }
  apply_node_boundaries(m, bc, ws.u1, ws.v1);
}

void compute_work_fluxes(const Mesh& m, double dt, const std::vector<double>& ua,
                         const std::vector<double>& va, const std::vector<double>& ub,
                         const std::vector<double>& vb, bool area_weighted, Workspace& ws) {
  if (!area_weighted) return;  // the corrector uses the volume fluxes
  const auto& w = ws.node_weight;
  const double h = 0.25 * dt;
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i <= m.nx; ++i) {
      const std::size_t n0 = m.node(i, j), n1 = m.node(i, j + 1);
      ws.work_flux_x[n0] =
          h * m.width_y(j) * (w[n0] * (ua[n0] + ub[n0]) + w[n1] * (ua[n1] + ub[n1]));
    }
#pragma omp parallel for schedule(static)
  for (int j = 0; j <= m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t n0 = m.node(i, j), n1 = m.node(i + 1, j);
      ws.work_flux_y[n0] =
          h * m.width_x(i) * (w[n0] * (va[n0] + vb[n0]) + w[n1] * (va[n1] + vb[n1]));
    }
}

namespace {

// "laminate": the cell's shear rate across its solids' interface, D'_nt, time-centred.
double laminate_shear_rate(const Mesh& m, int i, int j, const double (&ub)[2][2],
                           const double (&vb)[2][2], const Workspace& ws, std::size_t c) {
  return normal_shear_rate(kinematics(m, i, j, ub, vb), ws.shear_nx[c], ws.shear_ny[c]);
}

// What a solid's own rate D'_k = D' + (f - 1) D'_nt N adds to the work of D' on it:
// S : (f - 1) D'_nt N = 2 (f - 1) D'_nt S_nt (N = n (x) t + t (x) n), times `volume_dt`, its
// volume (fraction x the time-centred cell volume) times dt; work[k] is the nodes' power x dt.
double laminate_extra_work(const Workspace& ws, std::size_t c, const Deviator& dev, double f,
                           double d_nt, double volume_dt) {
  const double s_nt = normal_shear(dev.xx, dev.yy, dev.xy, ws.shear_nx[c], ws.shear_ny[c]);
  return volume_dt * 2.0 * (f - 1.0) * d_nt * s_nt;
}

}  // namespace

long lagrange_correct(const std::vector<Material>& materials, const Mesh& m, bool area_weighted,
                      double dt, State& s, Workspace& ws) {
  const std::size_t nmat = materials.size();
  const std::vector<double>& work_x = area_weighted ? ws.work_flux_x : ws.vol_flux_x;
  const std::vector<double>& work_y = area_weighted ? ws.work_flux_y : ws.vol_flux_y;
  long inverted = std::numeric_limits<long>::max();
#pragma omp parallel for schedule(static) reduction(min : inverted)
  for (int j = 0; j < m.ny; ++j) {
    std::array<double, kMaxMaterials> dvm, dE;
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      const double V = m.volume[c];
      const VolumeChange dv = cell_volume_change(m, ws, i, j);
      const double dV = dv.total();
      const double VL = V + dV;
      ws.vol_pre[c] = VL;
      const CellShare cs = cell_share(s, c, nmat);
      auto p_h = [&](std::size_t k) { return ws.mat[k].p_half[c]; };
      const double stretch = cs.has_void ? hoop_stretch(m, s.u, ws.u1, i, j, dt) : 0.0;
      share_volume(cs, s, c, nmat, V, dV, stretch, dvm, p_h);
      if (!cs.empty) {
        // The work the cell did on the nodes, with the same weights the forces had.
        const double wx = work_x[m.node(i + 1, j)] - work_x[m.node(i, j)];
        const double wy = work_y[m.node(i, j + 1)] - work_y[m.node(i, j)];
        share_work(cs, s, c, nmat, V, ws.p_force[c] * (wx + wy), ws.q_x[c] * wx + ws.q_y[c] * wy,
                   dvm, p_h, dE);
      }
      if (ws.has_strength && !cs.empty) {
        // Each solid's share of the deviatoric work on the nodes, with the forces' coefficients.
        const CornerGeometry g = corner_geometry(m, i, j);
        double ub[2][2], vb[2][2];
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b) {
            const std::size_t n = m.node(i + a, j + b);
            ub[a][b] = 0.5 * (s.u[n] + ws.u1[n]);
            vb[a][b] = 0.5 * (s.v[n] + ws.v1[n]);
          }
        std::array<double, kMaxMaterials> work{};  // phi_k S_k : D' dt of each solid
        double total = 0.0, shared_total = 0.0;
        double slip_weight = 0.0;  // sum of phi_k (f_k - 1) over the solids with f_k > 1
        // "laminate": each solid's own work phi_k S_k : D'_k dt and their sum (below).
        std::array<double, kMaxMaterials> own{};
        double own_total = 0.0;
        const double d_nt = ws.strain_laminate ? laminate_shear_rate(m, i, j, ub, vb, ws, c) : 0.0;
        for (std::size_t k = 1; k < nmat; ++k) {
          const MaterialState& ms = s.mat[k];
          if (!ms.has_strength() || ms.vf[c] <= 0.0) continue;
          const auto& w = ws.mat[k];
          const Deviator dev{w.sxx_half[c], w.syy_half[c], w.sxy_half[c]};
          work[k] = ms.vf[c] * dt * deviatoric_power(dev, g, ub, vb);
          const double f = strain_share(ws, k, c);
          total += work[k];
          shared_total += f * work[k];
          slip_weight += ms.vf[c] * std::max(f - 1.0, 0.0);
          if (ws.strain_laminate) {
            own[k] =
                work[k] + laminate_extra_work(ws, c, dev, f, d_nt, ms.vf[c] * (V + 0.5 * dV) * dt);
            own_total += own[k];
          }
        }
        // Mixed-strain partition: each solid does the work of its own strain rate, f_k S_k : D'
        // ("compliance") or S_k : D'_k ("laminate"). With unequal stresses these do not add up
        // to the nodes' work; the rest is the work of the slip between the solids (a stress jump
        // across the interface times the strain the stiff solid does not take), and it heats the
        // solids that take more than the cell's strain (f_k > 1), in proportion to that excess:
        // the slip runs through them. (Rescaling every solid's work to the total instead heated
        // the steel of the study by ~400 K per microsecond at 3500 m/s beyond its plastic work.)
        // The compliance loop keeps the exact expressions it had before "laminate" existed, so
        // its floating-point contraction, and its results, are unchanged.
        if (ws.strain_laminate) {
          const double slip_work = total - own_total;
          for (std::size_t k = 1; k < nmat; ++k) {
            if (!s.mat[k].has_strength() || s.mat[k].vf[c] <= 0.0) continue;
            const double f = strain_share(ws, k, c);
            dE[k] -= slip_weight > 0.0 ? own[k] + slip_work * s.mat[k].vf[c] *
                                                      std::max(f - 1.0, 0.0) / slip_weight
                                       : work[k];
          }
        } else {
          const double slip_work = total - shared_total;
          for (std::size_t k = 1; k < nmat; ++k) {
            if (!s.mat[k].has_strength() || s.mat[k].vf[c] <= 0.0) continue;
            const double f = strain_share(ws, k, c);
            dE[k] -= slip_weight > 0.0 ? f * work[k] + slip_work * s.mat[k].vf[c] *
                                                           std::max(f - 1.0, 0.0) / slip_weight
                                       : work[k];
          }
        }
      }
      // All-void cells are not checked: the time step does not look at them, so nothing bounds
      // their closing, and they hold nothing a negative volume could corrupt. (NaN is left to
      // the end-of-step check, which names it as non-finite.)
      if (!cs.empty && VL <= 0.0) inverted = std::min(inverted, static_cast<long>(c));
      for (std::size_t k = 0; k < nmat; ++k) {
        MaterialState& ms = s.mat[k];
        if (ms.vf[c] <= 0.0) continue;
        const double vm = ms.vf[c] * V + dvm[k];
        if (k > 0 && vm <= 0.0) inverted = std::min(inverted, static_cast<long>(c));
        if (k > 0) {
          const double mass = ms.vf[c] * ms.rho[c] * V;
          ms.sie[c] += dE[k] / mass;
          ms.rho[c] = mass / vm;
        }
        ms.vf[c] = vm / VL;
      }
    }
  }
  return inverted == std::numeric_limits<long>::max() ? -1 : inverted;
}

}  // namespace crater
