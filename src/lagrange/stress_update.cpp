#include "lagrange/stress_update.hpp"

#include <algorithm>
#include <cmath>

#include "lagrange/deviatoric_rate.hpp"
#include "lagrange/material_response.hpp"
#include "lagrange/strain_partition.hpp"
#include "materials/damage/spall.hpp"
#include "materials/strength/radial_return.hpp"
#include "state/boundary.hpp"

namespace crater {

namespace {

// Hypo-elastic trial step over dt with the Jaumann rotation, then radial return to Y
// (materials/strength/radial_return.hpp, shared with `crater material`).
inline strength::ReturnResult trial_and_return(double G, double Y, const Kinematics& k, double dt,
                                               strength::StressDeviator& dev) {
  strength::jaumann_rotate(dev, k.w * dt);
  return strength::radial_return(dev, {k.dxx * dt, k.dyy * dt, k.dzz * dt, k.dxy * dt}, G, Y);
}

template <class F>
void for_solid_cells(const Problem& pb, State& s, F&& body) {
  const Mesh& m = pb.mesh;
  for (std::size_t k = 1; k < pb.materials.size(); ++k) {
    if (!pb.materials[k].strength) continue;
#pragma omp parallel for schedule(static)
    for (int j = 0; j < m.ny; ++j)
      for (int i = 0; i < m.nx; ++i)
        if (s.mat[k].vf[m.cell(i, j)] > 0.0) body(k, i, j);
  }
}

// The rate solid k takes in cell c (strain_partition.hpp). The partition is a template
// argument so that the "equal" and "compliance" loops carry no laminate code: with it in the
// same loop g++ contracted their arithmetic differently (FMA) and their results moved at
// round-off, which the study deck amplifies.
template <bool kLaminate>
Kinematics solid_rate(const Workspace& ws, std::size_t k, std::size_t c, const Kinematics& kin) {
  if constexpr (kLaminate)
    return laminate_shared(kin, ws.mat[k].strain_share[c], ws.shear_nx[c], ws.shear_ny[c]);
  else
    return scaled(kin, strain_share(ws, k, c));
}

template <bool kLaminate>
void update_stresses_with(const Problem& pb, State& s, const Workspace& ws, double dt) {
  const Mesh& m = pb.mesh;
  for_solid_cells(pb, s, [&](std::size_t k, int i, int j) {
    const Material& mat = pb.materials[k];
    MaterialState& ms = s.mat[k];
    const std::size_t c = m.cell(i, j);
    double u[2][2], v[2][2];  // time-centred node velocities
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const std::size_t n = m.node(i + a, j + b);
        u[a][b] = 0.5 * (s.u[n] + ws.u1[n]);
        v[a][b] = 0.5 * (s.v[n] + ws.v1[n]);
        if (ws.free_slip) {  // the side's own velocity, time-centred (lagrange/free_slip.hpp)
          const double w = ws.slip_side[k] ? ws.slip_wp[n] : ws.slip_wt[n];
          u[a][b] += w * 0.5 * (ws.slip_du0[n] + s.slip_u[n]);
          v[a][b] += w * 0.5 * (ws.slip_dv0[n] + s.slip_v[n]);
        }
      }
    const Kinematics kin = solid_rate<kLaminate>(ws, k, c, kinematics(m, i, j, u, v));
    const Moduli md = material_moduli(mat, ms, c, kin.rate);
    strength::StressDeviator dev{ms.sxx[c], ms.syy[c], ms.sxy[c]};
    ms.eps_p[c] += trial_and_return(md.G, md.Y, kin, dt, dev).deps_p;
    ms.eps_rate[c] = kin.rate;
    // Damage: failure above the cell's tensile capacity (materials/damage/spall.hpp); failed
    // material keeps no tension.
    const bool tension_failure = damage::spall_fails(strength::first_principal_stress(dev, ms.p[c]),
                                                     mat.spall_strength, ms.damage[c]);
    if (tension_failure) ms.damage[c] = 1.0;
    if (is_failed(ms.damage[c]) && (tension_failure || ms.p[c] <= 0.0)) dev = {};
    ms.sxx[c] = dev.xx;
    ms.syy[c] = dev.yy;
    ms.sxy[c] = dev.xy;
  });
}

// Predictor: each solid's deviator half a step on with u^n (elastic trial and return), as the
// pressure is predicted, so the coupled update is second order and stable at the hydro CFL.
template <bool kLaminate>
void predict_deviators_with(const Problem& pb, State& s, Workspace& ws, double dt) {
  const Mesh& m = pb.mesh;
  for_solid_cells(pb, s, [&](std::size_t k, int i, int j) {
    const Material& mat = pb.materials[k];
    const MaterialState& ms = s.mat[k];
    const std::size_t c = m.cell(i, j);
    double u[2][2], v[2][2];
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        const std::size_t n = m.node(i + a, j + b);
        u[a][b] = s.u[n];
        v[a][b] = s.v[n];
        if (ws.free_slip) {
          const double w = ws.slip_side[k] ? ws.slip_wp[n] : ws.slip_wt[n];
          u[a][b] += w * s.slip_u[n];
          v[a][b] += w * s.slip_v[n];
        }
      }
    const Kinematics kin = solid_rate<kLaminate>(ws, k, c, kinematics(m, i, j, u, v));
    const Moduli md = material_moduli(mat, ms, c, kin.rate);
    strength::StressDeviator dev{ms.sxx[c], ms.syy[c], ms.sxy[c]};
    trial_and_return(md.G, md.Y, kin, 0.5 * dt, dev);
    if (is_failed(ms.damage[c]) && ms.p[c] <= 0.0) dev = {};
    ws.mat[k].sxx_half[c] = dev.xx;
    ws.mat[k].syy_half[c] = dev.yy;
    ws.mat[k].sxy_half[c] = dev.xy;
  });
}

}  // namespace

void update_stresses(const Problem& pb, State& s, const Workspace& ws, double dt) {
  if (ws.strain_laminate)
    update_stresses_with<true>(pb, s, ws, dt);
  else
    update_stresses_with<false>(pb, s, ws, dt);
}

void cell_deviators(const Problem& pb, State& s, Workspace& ws, double dt) {
  const Mesh& m = pb.mesh;
  if (ws.strain_laminate)
    predict_deviators_with<true>(pb, s, ws, dt);
  else
    predict_deviators_with<false>(pb, s, ws, dt);
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      double xx = 0.0, yy = 0.0, xy = 0.0;
      for (std::size_t k = 1; k < pb.materials.size(); ++k) {
        if (!pb.materials[k].strength || s.mat[k].vf[c] <= 0.0) continue;
        const double f = s.mat[k].vf[c];
        xx += f * ws.mat[k].sxx_half[c];
        yy += f * ws.mat[k].syy_half[c];
        xy += f * ws.mat[k].sxy_half[c];
      }
      ws.dev_xx[c] = xx;
      ws.dev_yy[c] = yy;
      ws.dev_xy[c] = xy;
    }
  fill_cell_ghosts(m, pb.boundaries, ws.dev_xx);
  fill_cell_ghosts(m, pb.boundaries, ws.dev_yy);
  fill_cell_ghosts(m, pb.boundaries, ws.dev_xy, true, true);
}

}  // namespace crater
