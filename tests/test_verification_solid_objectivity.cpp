// Objectivity of the deviatoric stress update (issue #3): a pre-stressed elastic disc in rigid
// rotation keeps its stress invariants, and its deviator turns with it.
//
// Set-up (planar XY, void around): a steel-like elastic disc of radius R spins at omega with the
// rigid-rotation node velocities u = -omega y, v = omega x. Its uniform deviator S0 has all three
// in-plane components and S_zz != 0, so J2 = S:S / 2, J3 = det S and the angle of the in-plane
// principal axes phi = atan2(2 S_xy, S_xx - S_yy) / 2 are all non-trivial. A rigid rotation needs
// the centripetal pressure gradient dP/dr = rho omega^2 r: the cells get the energy that gives
// P(r) = rho omega^2 r^2 / 2 at rho0. (Without it the interior stretches isotropically and
// S_zz moves by ~G theta^2 / 3 = 2 GPa here, which has nothing to do with objectivity.)
//
// A uniform deviator is not in equilibrium at a free surface: a release wave runs in from the
// edge at c_L = sqrt((K + 4G/3) / rho). The rim moves at M = omega R / c_L = 0.3, so the disc
// turns by theta = M (1 - r / R) before the release reaches radius r. The run ends at
// theta = 0.175 rad (10 degrees), with the front near 0.42 R (its numerical foot near 0.27 R),
// and the cells inside r < 0.2 R are measured.
//
// Exact answer: J2, J3, von Mises and S_zz unchanged; the in-plane part keeps its size
// q = sqrt(((S_xx - S_yy) / 2)^2 + S_xy^2) and turns with the material, phi = phi0 + theta.
// What the scheme adds, and the tolerances (measured values in docs/verification.md):
//  - the forward-Euler Jaumann step S += (W S - S W) dt turns (S_xx - S_yy, 2 S_xy) by
//    2 omega dt and scales it by sqrt(1 + (2 omega dt)^2): q grows by 2 theta omega dt ~ 2e-4
//    over the run and phi is exact to O((omega dt)^3) per step.
//  - the remapped rotation is not exactly rigid on the mesh: a residual in-plane shear strain,
//    second order in dx and independent of dt, moves q by 1.5e-3 and phi by 0.04 deg at 40 cells
//    per radius (3.3e-4 and 0.009 deg at 80). Tolerances: q 3e-3, phi 0.1 deg.
//  - the Lagrange + remap hydro step does not hold the rotation exactly in balance: the interior
//    converges slightly, a uniform in-plane isotropic strain that leaves q and phi alone but
//    moves S_zz (and the in-plane mean) -- first order in dt: 2.6 %, 1.4 %, 0.7 % of the von
//    Mises stress at CFL 0.5, 0.25, 0.125. The test runs at CFL 0.125 and allows S_zz 1.5 %;
//    with q fixed, J2 = q^2 + 3 m^2 (m the in-plane mean) then moves by at most
//    6 m dm / J2 = 2.4 %, hence J2 and J3 2.5 % and von Mises 1.25 %.
// Without the Jaumann term the components would not turn: phi would miss by theta = 10 degrees.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/simulation.hpp"
#include "setup/deck.hpp"
#include "setup/energy_from_pressure.hpp"

namespace crater {
namespace {

constexpr double kR = 0.01;       // disc radius, m (the deck's)
constexpr double kRho0 = 7830.0;  // kg/m^3 (the deck's)
constexpr double kC0 = 4578.0;    // m/s (the deck's), K = rho0 c0^2
constexpr double kG = 80e9;       // Pa (the deck's)
constexpr double kMach = 0.3;     // rim speed / c_L
constexpr double kTheta = 0.175;  // rad, rotation at the end
constexpr double kMeasure = 0.2;  // measured: r < kMeasure R
constexpr double kDeg = 180.0 / std::numbers::pi;

// 40 cells across the radius; yield far above the stresses (elastic throughout).
const std::string kDeck = R"([mesh]
x = { lo = -0.012, hi = 0.012, cells = 96 }
y = { lo = -0.012, hi = 0.012, cells = 96 }
[time]
end = 1.0
cfl = 0.125
[boundaries]
x_lo = "outflow"
x_hi = "outflow"
y_lo = "outflow"
y_hi = "outflow"
[materials.steel]
eos = "mie_gruneisen"
rho0 = 7830.0
c0 = 4578.0
s = 1.33
gamma0 = 1.67
[materials.steel.strength]
model = "elastic_plastic"
shear_modulus = 80e9
yield = 50e9
[objects.disc]
shape = "sphere"
material = "steel"
center = [0.0, 0.0]
radius = 0.01
sie = 0.0
)";

// The uniform initial deviator (Pa): S_zz = -0.4 GPa, q = 0.5 GPa, von Mises 1.0 GPa.
constexpr double kSxx = 0.6e9, kSyy = -0.2e9, kSxy = 0.3e9;

struct Invariants {
  double j2, j3, vm, szz, q, phi;
};

Invariants invariants(double sxx, double syy, double sxy) {
  const double szz = -(sxx + syy);
  Invariants v{};
  v.j2 = 0.5 * (sxx * sxx + syy * syy + szz * szz + 2.0 * sxy * sxy);
  v.j3 = szz * (sxx * syy - sxy * sxy);
  v.vm = std::sqrt(3.0 * v.j2);
  v.szz = szz;
  v.q = std::hypot(0.5 * (sxx - syy), sxy);
  v.phi = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  return v;
}

TEST(VerificationSolid, RigidRotationOfAPrestressedDiscIsObjective) {
  Problem p = parse_deck(kDeck);
  const Mesh& m = p.mesh;
  const double c_l = std::sqrt((kRho0 * kC0 * kC0 + 4.0 * kG / 3.0) / kRho0);
  const double omega = kMach * c_l / kR;
  p.time.t_end = kTheta / omega;

  MaterialState& ms = p.initial.mat[1];
  ms.enable_strength(m.cell_count());
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      if (ms.vf[c] <= 0.0) continue;
      const double r2 = m.x_cell(i) * m.x_cell(i) + m.y_cell(j) * m.y_cell(j);
      ms.sie[c] = setup::energy_from_pressure(p.materials[1].eos, ms.rho[c],
                                              0.5 * kRho0 * omega * omega * r2);
      ms.sxx[c] = kSxx;
      ms.syy[c] = kSyy;
      ms.sxy[c] = kSxy;
    }
  for (int j = 0; j <= m.ny; ++j)
    for (int i = 0; i <= m.nx; ++i) {
      p.initial.u[m.node(i, j)] = -omega * m.y_node(j);
      p.initial.v[m.node(i, j)] = omega * m.x_node(i);
    }

  Simulation sim(p);
  while (sim.time() < p.time.t_end) sim.step(p.time.t_end);
  const double theta = omega * sim.time();
  ASSERT_NEAR(theta, kTheta, 1e-12);

  const Invariants ref = invariants(kSxx, kSyy, kSxy);
  const State& s = sim.state();
  const MaterialState& out = s.mat[1];
  double dj2 = 0.0, dj3 = 0.0, dvm = 0.0, dszz = 0.0, dq = 0.0, dphi = 0.0, dspin = 0.0;
  int cells = 0;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      if (std::hypot(m.x_cell(i), m.y_cell(j)) >= kMeasure * kR) continue;
      const std::size_t c = m.cell(i, j);
      ASSERT_DOUBLE_EQ(out.vf[c], 1.0) << i << ", " << j;
      const Invariants v = invariants(out.sxx[c], out.syy[c], out.sxy[c]);
      dj2 = std::max(dj2, std::abs(v.j2 / ref.j2 - 1.0));
      dj3 = std::max(dj3, std::abs(v.j3 / ref.j3 - 1.0));
      dvm = std::max(dvm, std::abs(v.vm / ref.vm - 1.0));
      dszz = std::max(dszz, std::abs(v.szz - ref.szz) / ref.vm);
      dq = std::max(dq, std::abs(v.q / ref.q - 1.0));
      dphi = std::max(dphi, std::abs(v.phi - ref.phi - theta));
      // The cell's spin from its corner velocities: still the rigid rotation.
      const double dudy = 0.5 *
                          (s.u[m.node(i, j + 1)] + s.u[m.node(i + 1, j + 1)] - s.u[m.node(i, j)] -
                           s.u[m.node(i + 1, j)]) /
                          m.width_y(j);
      const double dvdx = 0.5 *
                          (s.v[m.node(i + 1, j)] + s.v[m.node(i + 1, j + 1)] - s.v[m.node(i, j)] -
                           s.v[m.node(i, j + 1)]) /
                          m.width_x(i);
      dspin = std::max(dspin, std::abs(0.5 * (dvdx - dudy) / omega - 1.0));
      ++cells;
    }
  std::printf(
      "[verification] rigid rotation of a pre-stressed disc (%d x %d, %ld steps, theta = %.1f "
      "deg, omega dt = %.1e, %d cells r < %.2f R): max |dJ2/J2| %.2e, |dJ3/J3| %.2e, |dvm/vm| "
      "%.2e, |dS_zz|/vm %.2e, |dq/q| %.2e, axis angle error %.3f deg, spin error %.1e\n",
      m.nx, m.ny, sim.steps(), theta * kDeg, theta / static_cast<double>(sim.steps()), cells,
      kMeasure, dj2, dj3, dvm, dszz, dq, dphi * kDeg, dspin);
  ASSERT_GT(cells, 180);
  EXPECT_LT(dq, 3e-3);
  EXPECT_LT(dphi * kDeg, 0.1);
  EXPECT_LT(dszz, 0.015);
  EXPECT_LT(dj2, 0.025);
  EXPECT_LT(dj3, 0.025);
  EXPECT_LT(dvm, 0.0125);
  EXPECT_LT(dspin, 0.01);
}

}  // namespace
}  // namespace crater
