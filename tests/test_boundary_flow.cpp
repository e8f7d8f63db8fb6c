// The boundary-flow accounting (core/boundary_flow.hpp): mass and energy that leave through
// open sides, so that a run's conservation error can be told from its outflow.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/driver.hpp"
#include "support/verification_support.hpp"

namespace crater {
namespace {

struct Balance {
  double gross_mass, net_mass, gross_energy, net_energy, mass_out, energy_out;
};

Balance run_balance(const char* deck, const std::vector<std::string>& overrides) {
  const testing::FinishedRun run = testing::run_verification_deck(deck, overrides);
  const ConservedTotals &a = run.initial, &b = run.final;
  const Balance r{relative_change(b.mass, a.mass),
                  net_mass_error(b, a),
                  relative_change(b.total_energy(), a.total_energy()),
                  net_energy_error(b, a),
                  b.mass_out,
                  b.energy_out};
  std::printf(
      "[boundary flow] %s: mass change %.3e (net of outflow %.2e), energy change %.3e (net "
      "%.2e); out: %.4g kg, %.4g J\n",
      deck, r.gross_mass, r.net_mass, r.gross_energy, r.net_energy, r.mass_out, r.energy_out);
  return r;
}

// The planar blast with its x_hi and y_hi sides open, to t = 0.5: about 70 % of the mass and
// 83 % of the energy leave. The mass through the sides is the cell update's own fluxes, so the
// balance closes to round-off. The energy is the continuum flux through the face (internal and
// kinetic energy carried, plus the (p + q) dV work of the boundary cell), not the scheme's
// discrete boundary terms: at the end it is off by 7.8e-5 of E0 (0.01 % of the 0.83 that left),
// and by up to 1.7e-3 while the shock crosses the sides (the driver's maximum over the run), so
// the bound on the final balance is 0.1 % of what left.
TEST(BoundaryFlow, BlastThroughTwoOpenSides) {
  const Balance r = run_balance(
      "blast_disc_xy.toml", {"boundaries.x_hi=outflow", "boundaries.y_hi=outflow", "time.end=0.5"});
  EXPECT_GT(r.gross_mass, 0.5);
  EXPECT_LE(r.net_mass, 1e-12);
  EXPECT_GT(r.gross_energy, 0.5);
  EXPECT_LE(r.net_energy, 1e-3 * r.gross_energy);
  EXPECT_GT(r.energy_out, 0.0);
}

// The same blast in its closed box: nothing crosses a wall, and nothing is counted.
TEST(BoundaryFlow, ClosedBoxCountsNothing) {
  const Balance r = run_balance("blast_disc_xy.toml", {});
  EXPECT_EQ(r.mass_out, 0.0);
  EXPECT_EQ(r.energy_out, 0.0);
  EXPECT_LE(r.gross_energy, 1e-10);
}

// Uniform inflow through a fixed-velocity side (ep_piston.toml: the x_hi side moves at -100 m/s
// into the elastic-plastic plate, whose ghost cells carry its own state in): mass and energy come
// in with the uniform state, for which the face fluxes are exact (measured 2e-15, 5e-15).
TEST(BoundaryFlow, UniformInflowThroughAMovingSideIsExact) {
  const Balance r = run_balance("ep_piston.toml", {});
  EXPECT_GT(r.gross_mass, 1e-3);
  EXPECT_LT(r.mass_out, 0.0);  // it came in
  EXPECT_LE(r.net_mass, 1e-12);
  EXPECT_LE(r.net_energy, 1e-12);
}

// The same plate sheared by its x_hi side (fixed velocity u = 0, v = 20 m/s; y sides open so the
// nodes may move along y): no mass crosses, the side does work through its shear traction
// only, -s_xy v A dt. 1.9 % of E0 comes in (an elastic shear wave, then yielding); the balance
// closes to 3.5e-8 of E0 (measured), bound 1e-6.
TEST(BoundaryFlow, ShearingSideWorksThroughItsTraction) {
  const Balance r =
      run_balance("ep_piston.toml", {"boundaries.x_hi={kind=\"fixed_velocity\",u=0.0,v=20.0}",
                                     "boundaries.y_lo=outflow", "boundaries.y_hi=outflow"});
  EXPECT_LE(r.gross_mass, 1e-13);
  EXPECT_GT(r.gross_energy, 1e-2);
  EXPECT_LT(r.energy_out, 0.0);  // work done on the plate
  EXPECT_LE(r.net_energy, 1e-6);
}

}  // namespace
}  // namespace crater
