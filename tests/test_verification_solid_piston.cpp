// Solid mechanics verification in uniaxial strain: the longitudinal elastic wave speed and the
// elastic-plastic piston (two-wave structure) of ../shared/data/verification.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/verification_support.hpp"

namespace crater {
namespace {

TEST(VerificationSolid, ElasticWaveSpeedInUniaxialStrain) {
  // 1 m/s onto the wall and a yield stress it never reaches: one elastic wave at
  // c_L = sqrt((K + 4G/3) / rho), K = rho0 c0^2 (the Mie-Grueneisen bulk modulus at rest).
  const Problem p = testing::load_verification_deck(
      "ep_piston.toml", {"materials.al2024.strength.yield=1e12", "objects.bar.velocity=[-1.0,0.0]",
                         "boundaries.x_hi={kind=\"fixed_velocity\",u=-1.0,v=0.0}"});
  const auto sim = testing::run_to_end(p);
  const double rho = 2790.0, K = rho * 5330.0 * 5330.0, G = 28.6e9;
  const double cl = std::sqrt((K + 4.0 * G / 3.0) / rho);
  const double speed = testing::velocity_front(*sim, -0.5) / sim->time() + 1.0;  // material frame
  std::printf(
      "[verification] elastic wave: %.1f m/s vs sqrt((K + 4G/3)/rho) = %.1f m/s (%+.2f %%)\n",
      speed, cl, 100.0 * (speed / cl - 1.0));
  EXPECT_NEAR(speed / cl, 1.0, 0.01);
}

TEST(VerificationSolid, ElasticPlasticPiston) {
  const Problem p = testing::load_verification_deck("ep_piston.toml");
  const auto sim = testing::run_to_end(p);
  const double t = sim->time();
  // Exact (ExactPack): HEL particle velocity jump 29.629 m/s, so u = -70.371 m/s between the
  // fronts and 0 behind the plastic wave; fronts taken at the mid levels of each jump.
  const double u_hel = -100.0 + 29.629;
  const double xe = testing::velocity_front(*sim, 0.5 * (-100.0 + u_hel)),
               xp = testing::velocity_front(*sim, 0.5 * u_hel);
  const double ce = xe / t, cp = xp / t;
  const Mesh& m = sim->mesh();
  const MaterialState& al = sim->state().mat[1];
  const std::size_t c = testing::strip_cell_at(m, 0.5 * (xe + xp));
  const double sigma_x = -al.p[c] + al.sxx[c];
  std::printf(
      "[verification] ep_piston: elastic front %.1f m/s vs 6418 (%+.2f %%), plastic front %.1f "
      "m/s vs 5406 (%+.2f %%), HEL sigma_x %.4f GPa vs 0.539 (%+.2f %%)\n",
      ce, 100.0 * (ce / 6418.0 - 1.0), cp, 100.0 * (cp / 5406.0 - 1.0), -sigma_x / 1e9,
      100.0 * (-sigma_x / 0.539e9 - 1.0));
  EXPECT_NEAR(ce / 6418.0, 1.0, 0.02);
  EXPECT_NEAR(cp / 5406.0, 1.0, 0.02);
  EXPECT_NEAR(-sigma_x / 0.539e9, 1.0, 0.03);
}

}  // namespace
}  // namespace crater
