// Absorbing (Lysmer–Kuhlemeyer) sides (lagrange/absorbing_boundary.hpp): plane waves leave
// without reflecting, a far field at its initial pressure stays at rest, and the dashpot's work
// is what the boundary-flow accounting counts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/driver.hpp"
#include "setup/boundary_advice.hpp"
#include "support/verification_support.hpp"

namespace crater {
namespace {

struct Leftover {
  double energy_left;  // energy still in the mesh / initial energy
  double net_energy;   // the balance with the boundary flow added back (relative)
  double max_speed;    // largest node speed at the end, m/s
};

Leftover run_pulse(const char* deck, const std::vector<std::string>& overrides) {
  const testing::FinishedRun run = testing::run_verification_deck(deck, overrides);
  const ConservedTotals &a = run.initial, &b = run.final;
  double vmax = 0.0;
  const Mesh& m = run.sim->mesh();
  const State& s = run.sim->state();
  for (int j = 0; j <= m.ny; ++j)
    for (int i = 0; i <= m.nx; ++i) {
      const std::size_t n = m.node(i, j);
      vmax = std::max(vmax, std::hypot(s.u[n], s.v[n]));
    }
  const Leftover r{b.total_energy() / a.total_energy(), net_energy_error(b, a), vmax};
  std::printf("[absorbing] %s: energy left %.3e of E0, net balance %.2e, max speed %.3e m/s\n",
              deck, r.energy_left, r.net_energy, r.max_speed);
  return r;
}

// The aluminium bar of ep_piston.toml at rest, 400 cells of 50 um, with a 2 mm strip in its
// middle moving at u0 = 10 m/s along the bar: it splits into two elastic waves of u0 / 2 (90 MPa,
// below the 0.54 GPa HEL) that run to the two ends at c_L = 6518 m/s and are gone by 1.85 us.
// Continuum: nothing reflects from an impedance-matched end. Here the square pulse's fronts ring
// over a few cells and the dashpot sits half a cell from the cells it takes Z from, so a little
// reflects: at 2.5 us the largest speed left is 0.0117 m/s, 0.23 % of u0 / 2 (bound 1 %). The
// energy left, 3.2 % of E0, is the viscosity's heat at the fronts, not waves. The balance is
// the dashpot's work plus the remap's face fluxes, whose kinetic energy is approximate (core/
// boundary_flow.hpp): measured 2.9e-7 of E0, bound 1e-5. An outflow end reflects the pulse whole
// (a free end: the reflected wave is 5.75 m/s), walls too.
const std::vector<std::string> kBar = {"objects.bar.velocity=[0.0, 0.0]",
                                       "objects.pulse.shape=\"box\"",
                                       "objects.pulse.material=\"al2024\"",
                                       "objects.pulse.x=[0.009, 0.011]",
                                       "objects.pulse.y=[0.0, 1.0]",
                                       "objects.pulse.density=2790.0",
                                       "objects.pulse.sie=0.0",
                                       "boundaries.x_lo=absorbing",
                                       "boundaries.x_hi=absorbing"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

TEST(AbsorbingBoundary, LongitudinalPulseLeavesTheBar) {
  const std::vector<std::string> pulse =
      with(kBar, {"objects.pulse.velocity=[10.0, 0.0]", "time.end=2.5e-6"});
  const Leftover r = run_pulse("ep_piston.toml", pulse);
  EXPECT_LT(r.max_speed, 0.01 * 5.0);
  EXPECT_LT(std::abs(r.net_energy), 1e-5);
  // The same bar with outflow ends: the pulse comes back.
  const Leftover open = run_pulse(
      "ep_piston.toml", with(pulse, {"boundaries.x_lo=outflow", "boundaries.x_hi=outflow"}));
  EXPECT_GT(open.max_speed, 0.5 * 5.0);
}

// A transverse pulse (v0 = 10 m/s across the bar; y sides open so its nodes may move along y)
// runs out at c_S = sqrt(G / rho) = 3202 m/s; the dashpot's Z_s = sqrt(rho G) takes it. Its
// ringing tail (no viscosity acts on shear) takes longer to pass: at 8 us 4.2e-4 of E0 is left
// (bound 1e-3; outflow ends keep all of it), and nothing crosses the ends but the dashpot's
// work, so the balance closes to round-off (measured 1.4e-15, bound 1e-12).
TEST(AbsorbingBoundary, ShearPulseLeavesTheBar) {
  const Leftover r = run_pulse(
      "ep_piston.toml",
      with(kBar, {"objects.pulse.velocity=[0.0, 10.0]", "time.end=8e-6", "boundaries.y_lo=outflow",
                  "boundaries.y_hi=outflow", "mesh.y.cells=2"}));
  EXPECT_LT(r.energy_left, 1e-3);
  EXPECT_LT(std::abs(r.net_energy), 1e-12);
}

// A gas at 1 bar against two absorbing sides: the far field holds the same pressure, so nothing
// moves (with the far field at zero pressure the gas would stream out at 10^2 m/s).
TEST(AbsorbingBoundary, FarFieldHoldsTheInitialPressure) {
  const Leftover r = run_pulse(
      "sod.toml", {"boundaries.x_lo=absorbing", "boundaries.x_hi=absorbing",
                   "objects.right.pressure=1.0", "objects.left.pressure=1.0", "time.end=0.2"});
  EXPECT_LT(r.max_speed, 1e-12);
  EXPECT_LT(std::abs(r.net_energy), 1e-12);
}

// `crater run` and `crater check` advise against outflow sides along a solid, and only there.
TEST(AbsorbingBoundary, OutflowAlongASolidIsAdvisedAgainst) {
  const auto outflow = boundary_advice(
      testing::load_verification_deck("ep_piston.toml", {"boundaries.x_lo=outflow"}));
  ASSERT_EQ(outflow.size(), 1u);
  EXPECT_NE(outflow[0].find("boundaries.x_lo = \"outflow\" touches the solid 'al2024'"),
            std::string::npos)
      << outflow[0];
  EXPECT_NE(outflow[0].find("\"absorbing\""), std::string::npos);
  EXPECT_TRUE(boundary_advice(
                  testing::load_verification_deck("ep_piston.toml", {"boundaries.x_lo=absorbing"}))
                  .empty());
  // A gas streaming out is what outflow sides are for.
  EXPECT_TRUE(
      boundary_advice(testing::load_verification_deck(
                          "sod.toml", {"boundaries.x_lo=outflow", "boundaries.x_hi=outflow"}))
          .empty());
}

}  // namespace
}  // namespace crater
