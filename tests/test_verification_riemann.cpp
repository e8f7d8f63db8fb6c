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

// Water-air run with deck overrides: the star-pressure error (fraction), the lowest pressure of
// either material over the whole run, and where and when it occurred.
struct WaterAirResult {
  int cells = 0;
  long steps = 0;
  double star_error = 0.0, min_p = 1e300, min_x = 0.0, min_t = 0.0;
  double contact_cells = 0.0;  // contact position error in cells
  int used = 0;                // star-region cells averaged
};
WaterAirResult run_water_air(const std::vector<std::string>& overrides) {
  const Problem pb = testing::load_verification_deck("water_air.toml", overrides);
  const std::size_t water = material_index(pb, "water");
  const double t = pb.time.t_end, x0 = 0.7, h = 1.0 / pb.mesh.nx;
  const ExactRiemann exact({1000.0, 0.0, 1e9, 4.4, 6e8}, {50.0, 0.0, 1e5, 1.4, 0.0});
  Simulation sim(pb);
  const Mesh& m = sim.mesh();
  WaterAirResult r;
  r.cells = pb.mesh.nx;
  while (sim.time() < t) {
    sim.step(t);
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, 0);
      for (std::size_t k = 1; k < pb.materials.size(); ++k) {
        const auto& ms = sim.state().mat[k];
        if (ms.vf[c] > 0.0 && ms.p[c] < r.min_p) {
          r.min_p = ms.p[c];
          r.min_x = m.x_cell(i);
          r.min_t = sim.time();
        }
      }
      r.min_p = std::min(r.min_p, sim.state().pressure[c]);
    }
  }
  r.steps = sim.steps();
  const double p_star = testing::star_region_pressure(sim, exact, x0, t, 3, 3, &r.used);
  r.star_error = p_star / exact.p_star() - 1.0;
  r.contact_cells = (testing::fraction_crossing(sim, water) - (x0 + exact.u_star() * t)) / h;
  std::printf(
      "[verification] water_air (%d cells, %ld steps): star p %+.3f %% (%d cells), contact "
      "%+.2f cells, min p %.4e Pa at x = %.5f, t = %.4e s\n",
      r.cells, r.steps, 100.0 * r.star_error, r.used, r.contact_cells, r.min_p, r.min_x, r.min_t);
  return r;
}

// The numbers at the deck's 1000 cells (q_expansion 0.5, q_expansion_interface 2 within
// 2 cells of the contact, docs/numerics.md): star pressure within 3 %, contact within one cell,
// no negative pressure in either material or the mixture at any step. Measured: -2.02 %,
// min p 1e5 Pa (the air ahead of the shock).
TEST(VerificationRiemann, WaterAirStarPressureAndPositivity) {
  const ExactRiemann exact({1000.0, 0.0, 1e9, 4.4, 6e8}, {50.0, 0.0, 1e5, 1.4, 0.0});
  ASSERT_NEAR(exact.p_star(), 14.19e6, 0.01e6);
  ASSERT_NEAR(exact.u_star(), 482.6, 0.1);
  // Every wave still inside [0, 1] at t: the rarefaction head (at -c_water) and the air shock.
  const double c_water = std::sqrt(4.4 * (1e9 + 6e8) / 1000.0), t = 2.2e-4, x0 = 0.7;
  EXPECT_GT(x0 - c_water * t, 0.05);
  EXPECT_EQ(exact.sample((0.98 - x0) / t).p, 1e5);
  const WaterAirResult r = run_water_air({});
  ASSERT_EQ(r.cells, 1000);
  EXPECT_GE(r.used, 40);
  EXPECT_NEAR(r.star_error, 0.0, 0.03);
  EXPECT_LE(std::abs(r.contact_cells), 1.0);
  EXPECT_GE(r.min_p, 0.0);
}

// The star-pressure error is the start-up packet riding the rarefaction's tail, a fixed number of
// cells wide, so it falls as h: measured -4.15 / -2.02 / -0.99 % at 500 / 1000 / 2000 cells
// (orders 1.04, 1.03). Asserted: order >= 0.8 on both pairs and p >= 0 at every resolution.
TEST(VerificationRiemann, WaterAirStarPressureConvergesAtFirstOrder) {
  double err[3];
  const int cells[3] = {500, 1000, 2000};
  for (int k = 0; k < 3; ++k) {
    const WaterAirResult r = run_water_air(strip(cells[k]));
    err[k] = std::abs(r.star_error);
    EXPECT_GE(r.min_p, 0.0) << cells[k] << " cells";
  }
  const double o1 = std::log2(err[0] / err[1]), o2 = std::log2(err[1] / err[2]);
  std::printf("[verification] water_air star p |error| %.4f %.4f %.4f; observed order %.3f, %.3f\n",
              err[0], err[1], err[2], o1, o2);
  EXPECT_GE(o1, 0.8);
  EXPECT_GE(o2, 0.8);
}

// The interface band is what keeps the pressure positive (the option is not decoration).
// Measured at 1000 cells: c_e 0.5 everywhere but no band: star p -1.75 %, min p -5.1 MPa (the
// water beside the contact at t = 2.8 us); neither term (the scheme's defaults): -2.45 %,
// -77.5 MPa. Asserted: both go negative without the band, the defaults by more than 10 MPa.
TEST(VerificationRiemann, WaterAirNeedsTheInterfaceExpansionViscosity) {
  const WaterAirResult no_band = run_water_air({"numerics.q_expansion_interface=0"});
  const WaterAirResult none =
      run_water_air({"numerics.q_expansion_interface=0", "numerics.q_expansion=0"});
  EXPECT_LT(no_band.min_p, 0.0);
  EXPECT_LT(none.min_p, -1e7);
}

// numerics.q_expansion_limiter = "oscillation" (the expansion term acts only where neighbouring
// velocity jumps have opposite signs): with the time step now bounding the linear term's
// diffusion it runs at the deck's cfl 0.5 with c_e = 4 (before, only at cfl 0.06). Asserted: star
// pressure within the 3 %, and it runs without the time step collapsing.
TEST(VerificationRiemann, WaterAirOscillationLimitedExpansionViscosity) {
  const WaterAirResult r =
      run_water_air({"numerics.q_expansion=4", "numerics.q_expansion_interface=0",
                     "numerics.q_expansion_limiter=\"oscillation\""});
  EXPECT_LT(std::abs(r.star_error), 0.03);
}

}  // namespace
}  // namespace crater
