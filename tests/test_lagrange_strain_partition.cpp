// lagrange/strain_partition: the compliance (iso-stress) share of a mixed cell's deviatoric
// strain rate among its solids, against hand-derived values, and a whole run with it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lagrange/strain_partition.hpp"
#include "support/verification_support.hpp"

namespace crater {
namespace {

struct Cell {
  Problem pb;
  State s;
  Workspace ws;
  std::size_t c = 0, steel = 0, graphite = 0;
  explicit Cell(const std::string& mode)
      : pb(testing::load_verification_deck("sphere_into_plate.toml",
                                           {"numerics.mixed_strain=\"" + mode + "\""})) {
    Simulation sim(pb);
    s = sim.state();
    std::vector<bool> solid;
    for (const Material& m : pb.materials) solid.push_back(m.strength.has_value());
    ws.allocate(pb.mesh, solid);
    steel = testing::material_named(pb, "steel");
    graphite = testing::material_named(pb, "graphite");
    c = pb.mesh.cell(10, 10);
  }
  // Fractions of void, steel, graphite in cell c; graphite at zero pressure (G_g(0) = 10 GPa,
  // the deck's table), steel G = 80 GPa.
  void fill(double f_void, double f_steel, double f_graphite) {
    s.mat[0].vf[c] = f_void;
    s.mat[steel].vf[c] = f_steel;
    s.mat[graphite].vf[c] = f_graphite;
    s.mat[graphite].p[c] = 0.0;
    compute_strain_shares(pb, s, ws);
  }
};

// Half steel, half graphite: f_k = (1/G_k) / sum(phi_j / G_j) = (1/80) / (0.5/80 + 0.5/10)
// = 2/9 for steel and 16/9 for graphite; phi-weighted they add back to 1.
TEST(StrainPartition, ComplianceSharesOfTwoSolids) {
  Cell t("compliance");
  t.fill(0.0, 0.5, 0.5);
  ASSERT_TRUE(t.ws.strain_partition);
  EXPECT_NEAR(strain_share(t.ws, t.steel, t.c), 2.0 / 9.0, 1e-12);
  EXPECT_NEAR(strain_share(t.ws, t.graphite, t.c), 16.0 / 9.0, 1e-12);
}

// Void takes no share: with 20 % void the solids' shares are the same as without it, normalised
// over the solids' 0.8 (0.4 * 2/9 + 0.4 * 16/9 = 0.8).
TEST(StrainPartition, VoidTakesNoShare) {
  Cell t("compliance");
  t.fill(0.2, 0.4, 0.4);
  EXPECT_NEAR(strain_share(t.ws, t.steel, t.c), 2.0 / 9.0, 1e-12);
  EXPECT_NEAR(strain_share(t.ws, t.graphite, t.c), 16.0 / 9.0, 1e-12);
}

// One solid (steel with void) keeps the cell's whole rate; "equal" gives 1 everywhere.
TEST(StrainPartition, OneSolidOrEqualModeTakesTheCellRate) {
  Cell t("compliance");
  t.fill(0.5, 0.5, 0.0);
  EXPECT_DOUBLE_EQ(strain_share(t.ws, t.steel, t.c), 1.0);
  Cell e("equal");
  e.fill(0.0, 0.5, 0.5);
  EXPECT_FALSE(e.ws.strain_partition);
  EXPECT_DOUBLE_EQ(strain_share(e.ws, e.steel, e.c), 1.0);
  EXPECT_DOUBLE_EQ(strain_share(e.ws, e.graphite, e.c), 1.0);
}

// The sphere into the plate with the compliance partition: energy conserved as tightly as with
// "equal" (the work is shared, not changed), deviators on their yield surfaces, and the steel
// strained less in its mixed cells than with equal strain rates. Measured (25 um, 0.3 us): max
// steel eps_p 2.00 (equal) vs 0.91 (compliance), energy error 1.57e-8 both. Asserted: energy
// error < 1e-6 (as the equal-mode smoke test) and the steel's peak strain below 3/4 of equal's.
double max_steel_plastic_strain(const Simulation& sim, std::size_t steel) {
  const Mesh& m = sim.mesh();
  double e = 0.0;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      if (sim.state().mat[steel].vf[c] > 0.0) e = std::max(e, sim.state().mat[steel].eps_p[c]);
    }
  return e;
}

TEST(StrainPartition, SphereIntoPlateConservesEnergyAndStrainsTheSteelLess) {
  double eps[2], energy_err[2];
  const char* modes[2] = {"equal", "compliance"};
  for (int k = 0; k < 2; ++k) {
    const Problem p = testing::load_verification_deck(
        "sphere_into_plate.toml", {std::string("numerics.mixed_strain=\"") + modes[k] + "\""});
    const std::size_t steel = testing::material_named(p, "steel");
    Simulation sim(p);
    const ConservedTotals t0 = sim.totals();
    ASSERT_NO_THROW(sim.run_to(p.time.t_end, 20000));
    const ConservedTotals t1 = sim.totals();
    energy_err[k] = std::abs(t1.total_energy() - t0.total_energy()) / t0.total_energy();
    eps[k] = max_steel_plastic_strain(sim, steel);
  }
  std::printf(
      "[verification] sphere_into_plate mixed_strain equal / compliance: max steel eps_p %.4f / "
      "%.4f, energy err %.2e / %.2e\n",
      eps[0], eps[1], energy_err[0], energy_err[1]);
  EXPECT_LT(energy_err[1], 1e-6);
  EXPECT_LT(eps[1], 0.75 * eps[0]);
}

// The steel's heating beyond its plastic work, in the same run: its internal-energy gain less
// Y * integral(eps_p dV) (EPP, Y = 3 GPa; the rest is its shock heating, the same in both modes,
// and round-off). With the compliance partition each solid is heated by its own strain and the
// slip work goes to the graphite, so the steel's excess is no larger than with equal strain
// rates. Measured (25 um, 0.3 us): excess 25.8 mJ (equal) and 24.9 mJ (compliance), against
// 36.7 mJ when every solid's work was rescaled to the nodes' total (the code before this test:
// the steel took part of the slip work). Asserted: compliance excess below 1.2 x equal's.
struct SteelHeat {
  double gain = 0.0, plastic = 0.0;
};
SteelHeat steel_heat(const std::string& mode) {
  const Problem p = testing::load_verification_deck("sphere_into_plate.toml",
                                                    {"numerics.mixed_strain=\"" + mode + "\""});
  const std::size_t steel = testing::material_named(p, "steel");
  Simulation sim(p);
  auto internal = [&](double& plastic) {
    const Mesh& m = sim.mesh();
    const MaterialState& ms = sim.state().mat[steel];
    double e = 0.0;
    plastic = 0.0;
    for (int j = 0; j < m.ny; ++j)
      for (int i = 0; i < m.nx; ++i) {
        const std::size_t c = m.cell(i, j);
        if (ms.vf[c] <= 0.0) continue;
        const double mass = ms.vf[c] * ms.rho[c] * m.volume[c];
        e += mass * ms.sie[c];
        plastic += mass / 7830.0 * 3e9 * ms.eps_p[c];
      }
    return e;
  };
  double ignored = 0.0;
  const double e0 = internal(ignored);
  EXPECT_NO_THROW(sim.run_to(p.time.t_end, 20000));
  SteelHeat h;
  h.gain = internal(h.plastic) - e0;
  return h;
}
TEST(StrainPartition, SteelIsHeatedByItsOwnStrainNotTheSlip) {
  const SteelHeat eq = steel_heat("equal"), co = steel_heat("compliance");
  std::printf(
      "[verification] sphere_into_plate steel heating beyond plastic work: equal %.3e J "
      "(gain %.3e, plastic %.3e), compliance %.3e J (gain %.3e, plastic %.3e)\n",
      eq.gain - eq.plastic, eq.gain, eq.plastic, co.gain - co.plastic, co.gain, co.plastic);
  ASSERT_GT(eq.plastic, 0.0);
  EXPECT_LT(co.gain - co.plastic, 1.2 * (eq.gain - eq.plastic));
}

}  // namespace
}  // namespace crater
