// Copper Taylor bar (examples/verification/taylor_copper.toml; Wilkins & Guinan geometry, the
// numerical benchmark of Simo 1992 in /work/shared/data/verification.md): 32.4 mm x 3.2 mm rod
// at 227 m/s onto a rigid frictionless wall, 80 us, Y = 400 MPa + 100 MPa eps_p. Reference final
// impact-face radius 7.11-7.22 mm (Zienkiewicz 7.11, Simo 7.12, Foulk 7.22); asserted within 5 %
// of Simo's 7.12 mm, which also covers the spread of the references. The final length is printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/verification_support.hpp"

namespace crater {
namespace {

constexpr std::size_t kCopper = 1;  // materials[0] is void
// CFL dt at 0.25 mm is ~2.7e-8 s; a step below 1e-13 s means the run has stalled.
constexpr double kStallDt = 1e-13;

// Outermost r in row j where the copper fraction falls through 0.5 going outward, linear
// between cell centres; NaN if the row holds no such crossing.
double row_radius(const Simulation& sim, int j) {
  const Mesh& m = sim.mesh();
  const auto& vf = sim.state().mat[kCopper].vf;
  for (int i = m.nx - 2; i >= 0; --i) {
    const double a = vf[m.cell(i, j)], b = vf[m.cell(i + 1, j)];
    if (a >= 0.5 && b < 0.5)
      return m.x_cell(i) + (a - 0.5) / (a - b) * (m.x_cell(i + 1) - m.x_cell(i));
  }
  return std::nan("");
}

// Highest z on the axis column (i = 0) where the copper fraction falls through 0.5 going up.
double axis_length(const Simulation& sim) {
  const Mesh& m = sim.mesh();
  const auto& vf = sim.state().mat[kCopper].vf;
  for (int j = m.ny - 2; j >= 0; --j) {
    const double a = vf[m.cell(0, j)], b = vf[m.cell(0, j + 1)];
    if (a >= 0.5 && b < 0.5)
      return m.y_cell(j) + (a - 0.5) / (a - b) * (m.y_cell(j + 1) - m.y_cell(j));
  }
  return std::nan("");
}

struct TaylorResult {
  double face_radius, length, max_radius, max_eps_p, mass_error, t_reached;
};

TaylorResult run_taylor(const std::vector<std::string>& overrides) {
  const Problem pb = testing::load_verification_deck("taylor_copper.toml", overrides);
  auto sim = std::make_unique<Simulation>(pb);
  const double mass0 = sim->totals().mass;
  // Step by step, stopping on a stalled time step (a solver failure, not a finish).
  while (sim->time() < pb.time.t_end && sim->steps() < pb.time.max_steps)
    if (sim->step(pb.time.t_end) < kStallDt) break;
  const Mesh& m = sim->mesh();
  TaylorResult r{};
  r.t_reached = sim->time();
  r.face_radius = row_radius(*sim, 0);
  r.length = axis_length(*sim);
  r.max_radius = 0.0;
  for (int j = 0; j < m.ny; ++j) {
    const double rj = row_radius(*sim, j);
    if (std::isfinite(rj)) r.max_radius = std::max(r.max_radius, rj);
  }
  const auto& ms = sim->state().mat[kCopper];
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i)
      if (ms.vf[m.cell(i, j)] > 0.5) r.max_eps_p = std::max(r.max_eps_p, ms.eps_p[m.cell(i, j)]);
  r.mass_error = sim->totals().mass / mass0 - 1.0;
  std::printf(
      "[verification] taylor_copper (%d x %d, h = %.3f mm, %ld steps, t = %.2f us): impact-face "
      "radius %.3f mm vs 7.12 (%+.2f %%), max radius %.3f mm, length on the axis %.3f mm "
      "(initial 32.4), max eps_p (vf > 0.5) %.3f, mass error %.1e\n",
      m.nx, m.ny, 1e3 * m.width_x(0), sim->steps(), 1e6 * sim->time(), 1e3 * r.face_radius,
      100.0 * (r.face_radius / 7.12e-3 - 1.0), 1e3 * r.max_radius, 1e3 * r.length, r.max_eps_p,
      r.mass_error);
  return r;
}

// The face once ran out along the wall in a detached one-cell film (+60 %): with void in a cell,
// the void took every expansion, so copper in hoop tension opened void instead of stretching.
// Mixed cells now share an opening between the void and the material not under compression
// (lagrange_step.cpp, share_volume); measured 7.072 mm (-0.7 %) at 0.25 mm, 7.026 mm at 0.4 mm.
TEST(VerificationSolid, TaylorCopper) {
  const TaylorResult r = run_taylor({});
  ASSERT_GE(r.t_reached, 80.0e-6) << "the run stalled (dt < 1e-13 s) at t = " << r.t_reached;
  EXPECT_NEAR(r.face_radius / 7.12e-3, 1.0, 0.05);
  // The rod only shortens: it must still be a bar well above the wall, below its initial length.
  EXPECT_LT(r.length, 32.4e-3);
  // Void outflow sides are never reached: mass is conserved to round-off.
  EXPECT_LE(std::abs(r.mass_error), 1e-10);
}

// Second resolution for the convergence statement of docs/verification.md (printed only).
TEST(VerificationSolid, DISABLED_TaylorCopperCoarse) {
  run_taylor({"mesh.cell_size=0.4e-3"});
}

}  // namespace
}  // namespace crater
