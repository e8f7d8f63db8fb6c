// POREQST in uniaxial strain (issue #4): porous EDM3 moving at -200 m/s onto a wall
// (examples/verification/edm3_piston.toml). An elastic precursor to the onset of compaction, then
// a compaction shock to rest, against the Rankine-Hugoniot solution computed here from the
// model's elastic law and compaction curve Sigma_c.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "support/verification_support.hpp"

namespace crater {
namespace {

// Root of g on [a, b] (g(a), g(b) of opposite signs) by bisection.
double bisect(const std::function<double(double)>& g, double a, double b) {
  double ga = g(a);
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (a + b), gm = g(m);
    if ((gm < 0.0) == (ga < 0.0)) {
      a = m;
      ga = gm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

TEST(VerificationPoreqst, Edm3PistonTwoWaveStructure) {
  const Problem p = testing::load_verification_deck("edm3_piston.toml");
  const porosity::Poreqst& pm = *p.materials[1].porosity;
  const double rho0 = pm.rho0, u0 = 200.0;  // impact speed onto the wall
  const double e_melt = pm.e_melt;
  auto f = [&](double e) { return std::max(0.0, 1.0 - e / e_melt); };

  // Elastic law of the virgin material in uniaxial strain, as the model integrates it:
  // P = K0 (rho T_f / rho0 - 1) (eq. 2.5 at rho_i = rho0, K_i = K0 f), and the hypo-elastic
  // deviator S_xx = -(4/3) G0 f ln(rho / rho0); axial stress sigma = P - S_xx (compression > 0).
  auto sigma_elastic = [&](double rho, double e) {
    const double tf = 1.0 + pm.gamma * pm.rho_s * e / pm.K_s;
    return pm.K0 * f(e) * (rho * tf / rho0 - 1.0) + 4.0 / 3.0 * pm.G0 * f(e) * std::log(rho / rho0);
  };
  // Precursor end state: where the elastic law meets the compaction surface, sigma = Sigma_c f;
  // its (tiny) Hugoniot energy e1 = sigma1 (1/rho0 - 1/rho1) / 2 by fixed-point iteration.
  double e1 = 0.0, rho1 = rho0;
  for (int it = 0; it < 20; ++it) {
    rho1 = bisect([&](double r) { return sigma_elastic(r, e1) - pm.compaction_stress(r) * f(e1); },
                  rho0 * 1.0001, 1850.0);
    e1 = 0.5 * sigma_elastic(rho1, e1) * (1.0 / rho0 - 1.0 / rho1);
  }
  const double sigma1 = sigma_elastic(rho1, e1);
  // Rankine-Hugoniot across the precursor (Lagrangian speed U relative to the material ahead):
  // mass rho0 U = rho1 (U - du), momentum sigma1 = rho0 U du.
  const double U1 = std::sqrt(sigma1 * rho1 / (rho0 * (rho1 - rho0)));
  const double du1 = sigma1 / (rho0 * U1);
  const double u1 = -u0 + du1;         // particle velocity between the fronts (wall frame)
  const double c_precursor = U1 - u0;  // wall-frame front speed
  // Compaction shock from (rho1, sigma1, u1) to rest at the wall on the compaction surface:
  // mass rho2 D = rho1 (D - u1), momentum sigma2 - sigma1 = rho1 (D - u1)(0 - u1), energy
  // e2 = e1 + (sigma1 + sigma2)(1/rho1 - 1/rho2) / 2, and sigma2 = Sigma_c(rho2) f(e2).
  auto shock = [&](double rho2, double* e2_out) {
    const double D = rho1 * (-u1) / (rho2 - rho1);
    const double sigma2 = sigma1 + rho1 * (D - u1) * (-u1);
    const double e2 = e1 + 0.5 * (sigma1 + sigma2) * (1.0 / rho1 - 1.0 / rho2);
    if (e2_out) *e2_out = e2;
    return sigma2 - pm.compaction_stress(rho2) * f(e2);
  };
  const double rho2 = bisect([&](double r) { return shock(r, nullptr); }, rho1 + 1.0, 2265.0);
  const double D2 = rho1 * (-u1) / (rho2 - rho1);
  const double sigma2 = sigma1 + rho1 * (D2 - u1) * (-u1);

  const auto sim = testing::run_to_end(p);
  const double t = sim->time();
  const double xe = testing::velocity_front(*sim, 0.5 * (-u0 + u1)),
               xc = testing::velocity_front(*sim, 0.5 * u1);
  const Mesh& m = sim->mesh();
  const MaterialState& g = sim->state().mat[1];
  auto axial = [&](std::size_t c) { return g.p[c] - g.sxx[c]; };
  const std::size_t c1 = testing::strip_cell_at(m, 0.5 * (xe + xc)),
                    c2 = testing::strip_cell_at(m, 0.5 * xc);
  const double ce = xe / t, cc = xc / t;
  std::printf(
      "[verification] edm3_piston: precursor %.1f m/s vs %.1f (%+.2f %%), sigma %.4f vs %.4f GPa "
      "(%+.2f %%), rho %.2f vs %.2f; compaction %.1f m/s vs %.1f (%+.2f %%), sigma %.4f vs %.4f "
      "GPa (%+.2f %%), rho %.2f vs %.2f (%+.2f %%)\n",
      ce, c_precursor, 100.0 * (ce / c_precursor - 1.0), axial(c1) / 1e9, sigma1 / 1e9,
      100.0 * (axial(c1) / sigma1 - 1.0), g.rho[c1], rho1, cc, D2, 100.0 * (cc / D2 - 1.0),
      axial(c2) / 1e9, sigma2 / 1e9, 100.0 * (axial(c2) / sigma2 - 1.0), g.rho[c2], rho2,
      100.0 * (g.rho[c2] / rho2 - 1.0));
  // Issue #4: precursor within 2 %, compaction within 3 % (speeds and end states).
  EXPECT_NEAR(ce / c_precursor, 1.0, 0.02);
  EXPECT_NEAR(axial(c1) / sigma1, 1.0, 0.02);
  EXPECT_NEAR(g.rho[c1] / rho1, 1.0, 0.02);
  // Particle velocity between the fronts (node at the left edge of the plateau cell c1),
  // relative to the impact speed.
  int i1 = 0;
  while (i1 + 1 < m.nx && m.x_node(i1 + 1) < 0.5 * (xe + xc)) ++i1;
  EXPECT_NEAR((sim->state().u[m.node(i1, 0)] - u1) / u0, 0.0, 0.02);
  EXPECT_NEAR(cc / D2, 1.0, 0.03);
  EXPECT_NEAR(axial(c2) / sigma2, 1.0, 0.03);
  EXPECT_NEAR(g.rho[c2] / rho2, 1.0, 0.03);
}

}  // namespace
}  // namespace crater
