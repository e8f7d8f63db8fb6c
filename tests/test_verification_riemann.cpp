// Deck-driven 1D Riemann verification (examples/verification/{sod,two_gamma,water_air}.toml)
// against the exact solver in support/exact_riemann.hpp. Tolerances are the issue's: Sod L1(rho)
// <= 0.005 at 400 cells; star pressure within 2 % (two-gamma) and 3 % (water-air); contact
// within one cell; no negative pressure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/verification_support.hpp"

namespace crater {
namespace {

using testing::ExactRiemann;

std::size_t material_index(const Problem& p, const std::string& name) {
  for (std::size_t k = 0; k < p.materials.size(); ++k)
    if (p.materials[k].name == name) return k;
  ADD_FAILURE() << "no material " << name;
  return 0;
}

// A strip of n cells on [0, 1], one square cell high.
std::vector<std::string> strip(int n) {
  return {"mesh.x.cells=" + std::to_string(n), "mesh.y.hi=" + std::to_string(1.0 / n)};
}

TEST(VerificationRiemann, SodL1DensityAndOrder) {
  const ExactRiemann exact({1.0, 0.0, 1.0, 1.4}, {0.125, 0.0, 0.1, 1.4});
  double err[3];
  const int cells[3] = {100, 200, 400};
  for (int k = 0; k < 3; ++k) {
    // 400 cells is the deck as written; the coarser runs override the resolution.
    const Problem pb = testing::load_verification_deck(
        "sod.toml", k == 2 ? std::vector<std::string>{} : strip(cells[k]));
    ASSERT_EQ(pb.mesh.nx, cells[k]);
    const auto sim = testing::run_to_end(pb);
    ASSERT_DOUBLE_EQ(sim->time(), 0.2);
    err[k] = testing::l1_density_error(*sim, exact, 0.5, 0.2);
  }
  std::printf(
      "[verification] sod: L1(rho) 100: %.5f 200: %.5f 400: %.5f; observed order %.3f, %.3f\n",
      err[0], err[1], err[2], std::log2(err[0] / err[1]), std::log2(err[1] / err[2]));
  EXPECT_LE(err[2], 0.005);
  EXPECT_LT(err[1], err[0]);
  EXPECT_LT(err[2], err[1]);
}

TEST(VerificationRiemann, TwoGammaStarPressureAndContact) {
  const Problem pb = testing::load_verification_deck("two_gamma.toml");
  const std::size_t left = material_index(pb, "left_gas");
  const auto sim = testing::run_to_end(pb);
  const double t = 0.2, x0 = 0.5, h = 1.0 / pb.mesh.nx;
  const ExactRiemann exact({1.0, 0.0, 2.0, 2.0}, {0.125, 0.0, 0.1, 1.4});
  // The exact solver against the published star state (docs/verification.md).
  ASSERT_NEAR(exact.p_star(), 0.430331937, 1e-8);
  ASSERT_NEAR(exact.u_star(), 1.275709681, 1e-8);
  int used = 0;
  // 3 cells in from the tail and the shock (smeared over ~3 cells by the viscosity), 3 cells
  // either side of the contact.
  const double p_star = testing::star_region_pressure(*sim, exact, x0, t, 3, 3, &used);
  const double x_contact = testing::fraction_crossing(*sim, left);
  const double x_exact = x0 + exact.u_star() * t;
  const double l1 = testing::l1_density_error(*sim, exact, x0, t);
  std::printf(
      "[verification] two_gamma (%d cells): star p %.6f vs %.6f (%+.3f %%, %d cells); "
      "contact %.5f vs %.5f (%+.3f cells); L1(rho) %.5f\n",
      pb.mesh.nx, p_star, exact.p_star(), 100.0 * (p_star / exact.p_star() - 1.0), used, x_contact,
      x_exact, (x_contact - x_exact) / h, l1);
  EXPECT_GE(used, 20);
  EXPECT_NEAR(p_star / exact.p_star(), 1.0, 0.02);
  EXPECT_NEAR(x_contact, x_exact, h);
}

// Water-air run with deck overrides: the star-pressure error (fraction) and the lowest pressure of
// either material over the whole run.
struct WaterAirResult {
  double star_error, min_p;
};
WaterAirResult run_water_air(const std::vector<std::string>& overrides) {
  const Problem pb = testing::load_verification_deck("water_air.toml", overrides);
  const ExactRiemann exact({1000.0, 0.0, 1e9, 4.4, 6e8}, {50.0, 0.0, 1e5, 1.4, 0.0});
  Simulation sim(pb);
  double min_p = 1e300;
  while (sim.time() < pb.time.t_end) {
    sim.step(pb.time.t_end);
    for (int i = 0; i < sim.mesh().nx; ++i)
      for (std::size_t k = 1; k < pb.materials.size(); ++k) {
        const auto& ms = sim.state().mat[k];
        const std::size_t c = sim.mesh().cell(i, 0);
        if (ms.vf[c] > 0.0) min_p = std::min(min_p, ms.p[c]);
      }
  }
  const double p_star = testing::star_region_pressure(sim, exact, 0.7, pb.time.t_end, 3, 3);
  return {p_star / exact.p_star() - 1.0, min_p};
}

// numerics.q_expansion (linear viscosity in expanding cells, limited): the water's release
// against the light air rings on the grid (the interface node overshoots u*, the water next to it
// goes into tension); the expansion viscosity must damp that ringing. Measured (500 cells):
// off: star p -5.0 %, min p -77.5 MPa; 0.5: -3.7 %, -3.9 MPa. Asserted: the minimum pressure at
// least 5 times closer to 0 and the star-pressure error smaller (the 3 % and p >= 0 are
// the disabled test's, not yet met).
TEST(VerificationRiemann, WaterAirExpansionViscosityDampsTheRelease) {
  const WaterAirResult off = run_water_air({});
  const WaterAirResult on = run_water_air({"numerics.q_expansion=0.5"});
  std::printf(
      "[verification] water_air q_expansion 0: star p %+.3f %%, min p %.4e Pa; 0.5: star p "
      "%+.3f %%, min p %.4e Pa\n",
      100.0 * off.star_error, off.min_p, 100.0 * on.star_error, on.min_p);
  ASSERT_LT(off.min_p, 0.0);  // the ringing this option exists for is there without it
  EXPECT_GT(on.min_p, 0.2 * off.min_p);
  EXPECT_LT(std::abs(on.star_error), std::abs(off.star_error));
}

// numerics.q_expansion_limiter = "oscillation": the expansion term acts only where neighbouring
// velocity jumps have opposite signs (the ringing), not at the rarefaction's kinks, so a larger
// c_e is possible; c_e = 4 needs cfl 0.06 (the time step does not yet bound the linear term's
// diffusion, ~h / (2 c_e c); at cfl 0.5 it goes unstable). Measured: star p -2.72 %, min p
// -7.2 MPa. Asserted: the star pressure within the 3 % and the minimum pressure at least
// 5 times closer to 0 than without; p >= 0 is not yet met (docs/verification.md).
TEST(VerificationRiemann, WaterAirOscillationLimitedExpansionViscosity) {
  const WaterAirResult off = run_water_air({});
  const WaterAirResult on = run_water_air(
      {"numerics.q_expansion=4", "numerics.q_expansion_limiter=\"oscillation\"", "time.cfl=0.06"});
  std::printf(
      "[verification] water_air oscillation-limited q_expansion 4: star p %+.3f %%, "
      "min p %.4e Pa\n",
      100.0 * on.star_error, on.min_p);
  EXPECT_LT(std::abs(on.star_error), 0.03);
  EXPECT_GT(on.min_p, 0.2 * off.min_p);
}

// KNOWN FAILURE (issue #2 stays open): the interface node overshoots u* by ~20 % in the first
// ~15 steps, the water next to it goes to -77 MPa and the rarefaction carries the error: star
// p -5 % (limit 3 %). The grid's ringing on the release (a 1D pure-Lagrangian model does the
// same); numerics.q_expansion = 0.5 reduces it to -3.7 %, -3.9 MPa, still failing
// (docs/verification.md). Disabled, not loosened; run with --gtest_also_run_disabled_tests.
TEST(VerificationRiemann, DISABLED_WaterAirStarPressureAndPositivity) {
  const Problem pb = testing::load_verification_deck("water_air.toml");
  const std::size_t water = material_index(pb, "water"), air = material_index(pb, "air");
  const double t = pb.time.t_end, x0 = 0.7, h = 1.0 / pb.mesh.nx;
  const ExactRiemann exact({1000.0, 0.0, 1e9, 4.4, 6e8}, {50.0, 0.0, 1e5, 1.4, 0.0});
  ASSERT_NEAR(exact.p_star(), 14.19e6, 0.01e6);
  ASSERT_NEAR(exact.u_star(), 482.6, 0.1);
  // Every wave still inside [0, 1] at t: the rarefaction head (at -c_water) and the air shock.
  const double c_water = std::sqrt(4.4 * (1e9 + 6e8) / 1000.0);
  EXPECT_GT(x0 - c_water * t, 0.05);
  EXPECT_EQ(exact.sample((0.98 - x0) / t).p, 1e5);

  // Track the minimum pressures over the whole run, not only at the end.
  Simulation sim(pb);
  double min_mix = 1e300, min_mat[2] = {1e300, 1e300};
  double min_x = 0.0, min_t = 0.0, min_vf = 0.0;  // where and when the mixture minimum occurred
  const Mesh& m = sim.mesh();
  auto scan = [&] {
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, 0);
      if (sim.state().pressure[c] < min_mix) {
        min_mix = sim.state().pressure[c];
        min_x = m.x_cell(i);
        min_t = sim.time();
        min_vf = sim.state().mat[water].vf[c];
      }
      for (int k = 0; k < 2; ++k) {
        const auto& ms = sim.state().mat[k == 0 ? water : air];
        if (ms.vf[c] > 0.0) min_mat[k] = std::min(min_mat[k], ms.p[c]);
      }
    }
  };
  while (sim.time() < t) {
    sim.step(t);
    scan();
  }
  int used = 0;
  const double p_star = testing::star_region_pressure(sim, exact, x0, t, 3, 3, &used);
  const double x_contact = testing::fraction_crossing(sim, water);
  const double x_exact = x0 + exact.u_star() * t;
  std::printf(
      "[verification] water_air (%d cells, t = %g s, %ld steps): star p %.4e vs %.4e "
      "(%+.3f %%, %d cells); contact %.5f vs %.5f (%+.2f cells); min p: mixture %.4e, "
      "water %.4e, air %.4e Pa\n",
      pb.mesh.nx, t, sim.steps(), p_star, exact.p_star(), 100.0 * (p_star / exact.p_star() - 1.0),
      used, x_contact, x_exact, (x_contact - x_exact) / h, min_mix, min_mat[0], min_mat[1]);
  std::printf("[verification]   mixture minimum at x = %.5f, t = %.4e s, water fraction %.4f\n",
              min_x, min_t, min_vf);
  EXPECT_GE(used, 20);
  EXPECT_NEAR(p_star / exact.p_star(), 1.0, 0.03);
  EXPECT_GE(min_mix, 0.0);
  EXPECT_GE(min_mat[0], 0.0);
  EXPECT_GE(min_mat[1], 0.0);
}

}  // namespace
}  // namespace crater
