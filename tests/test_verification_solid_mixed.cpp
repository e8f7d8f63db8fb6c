// Solids in mixed cells: a steel sphere into a graphite plate with void above stays finite, keeps
// every deviator inside its yield surface and conserves mass (up to discarded void slivers).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "support/verification_support.hpp"

namespace crater {
namespace {

TEST(VerificationSolid, SphereIntoPlateMixedCellsStayBounded) {
  const Problem p = testing::load_verification_deck("sphere_into_plate.toml");
  Simulation sim(p);
  const ConservedTotals t0 = sim.totals();
  ASSERT_NO_THROW(sim.run_to(p.time.t_end, 20000));
  const ConservedTotals t1 = sim.totals();
  const Mesh& m = sim.mesh();
  const State& s = sim.state();
  double vm_over_limit = 0.0, steel_bottom = 1.0, eps_max = 0.0;
  for (std::size_t k = 1; k < s.mat.size(); ++k) {
    const MaterialState& ms = s.mat[k];
    for (int j = 0; j < m.ny; ++j)
      for (int i = 0; i < m.nx; ++i) {
        const std::size_t c = m.cell(i, j);
        if (ms.vf[c] <= 0.0) continue;
        ASSERT_TRUE(std::isfinite(ms.rho[c]) && std::isfinite(ms.sie[c]) && ms.rho[c] > 0.0)
            << p.materials[k].name << " at (" << i << ", " << j << ")";
        const double zz = -(ms.sxx[c] + ms.syy[c]);
        const double vm = std::sqrt(1.5 * (ms.sxx[c] * ms.sxx[c] + ms.syy[c] * ms.syy[c] + zz * zz +
                                           2.0 * ms.sxy[c] * ms.sxy[c]));
        // Steel yields at 3 GPa; graphite's table tops out at 1.2 GPa.
        const double limit = k == 1 ? 3e9 : 1.2e9;
        vm_over_limit = std::max(vm_over_limit, vm / limit);
        eps_max = std::max(eps_max, ms.eps_p[c]);
        if (k == 1 && ms.vf[c] > 0.5) steel_bottom = std::min(steel_bottom, m.y_cell(j));
      }
  }
  const double mass_err = std::abs(t1.mass - t0.mass) / t0.mass;
  const double energy_err = std::abs(t1.total_energy() - t0.total_energy()) / t0.total_energy();
  std::printf(
      "[verification] sphere_into_plate (%d x %d, %ld steps, t = %.2f us): max von Mises / yield "
      "%.6f, max eps_p %.3f, steel tip at z = %.1f um, mass err %.2e, energy err %.2e\n",
      m.nx, m.ny, sim.steps(), 1e6 * sim.time(), vm_over_limit, eps_max, 1e6 * steel_bottom,
      mass_err, energy_err);
  EXPECT_GE(sim.time(), p.time.t_end * (1.0 - 1e-12));
  // Radial return keeps every deviator on or inside its surface (round-off above it).
  EXPECT_LE(vm_over_limit, 1.0 + 1e-9);
  EXPECT_GT(eps_max, 0.01);  // the impact did deform something plastically
  // The projectile went in: its tip is below the original surface (2000 m/s x 0.3 us ~ 0.6 mm of
  // travel at most; the graphite slows it).
  EXPECT_LT(steel_bottom, 0.0);
  // A closed box: mass and energy change only through discarded void slivers (and the outer
  // wall's mirror, not exactly energy-consistent for the RZ hoop term).
  EXPECT_LT(mass_err, 1e-8);
  EXPECT_LT(energy_err, 1e-6);
}

TEST(VerificationSolid, SphereTranslatingThroughVoidStaysUnstressed) {
  // Nothing acts on the sphere: every node that moves at all moves with it, and the steel keeps
  // its rest state. Bounds: nodes within 1e-9 of 3500 m/s (the remap's round-off); steel
  // pressure and deviator within 50 MPa, 1.7 % of its yield (the painted boundary's mixed
  // cells relax their initial volume share); no damage. Before the momentum remap bounded the
  // velocity of nodes whose mass is round-off, void nodes here reached 1.2e18 m/s (and in the
  // study deck at 3500 m/s a void node's -145 km/s emptied a cell and put steel at -26 GPa).
  const Problem p = testing::load_verification_deck("sphere_in_void_rz.toml");
  Simulation sim(p);
  const std::size_t steel = testing::material_named(p, "steel");
  ASSERT_GT(steel, 0u);
  const Mesh& m = sim.mesh();
  double max_speed = 0.0, max_stress = 0.0, max_damage = 0.0;
  while (sim.time() < p.time.t_end) {
    ASSERT_NO_THROW(sim.step(p.time.t_end));
    const State& s = sim.state();
    for (int j = 0; j <= m.ny; ++j)
      for (int i = 0; i <= m.nx; ++i) {
        const std::size_t n = m.node(i, j);
        max_speed = std::max(max_speed, std::hypot(s.u[n], s.v[n]));
      }
    const MaterialState& ms = s.mat[steel];
    for (int j = 0; j < m.ny; ++j)
      for (int i = 0; i < m.nx; ++i) {
        const std::size_t c = m.cell(i, j);
        if (ms.vf[c] <= 0.0) continue;
        max_stress = std::max({max_stress, std::abs(ms.p[c]), std::abs(ms.sxx[c]),
                               std::abs(ms.syy[c]), std::abs(ms.sxy[c])});
        max_damage = std::max(max_damage, ms.damage[c]);
      }
  }
  std::printf(
      "[verification] sphere in void, %ld steps: max node speed %.9g m/s, max |stress| "
      "in steel %.3e Pa, max damage %.2f\n",
      sim.steps(), max_speed, max_stress, max_damage);
  EXPECT_LE(max_speed, 3500.0 * (1.0 + 1e-9));
  EXPECT_LT(max_stress, 50e6);
  EXPECT_EQ(max_damage, 0.0);
}

}  // namespace
}  // namespace crater
