// Deck-driven spherical Noh and Sedov in axisymmetric (r, z) geometry
// (examples/verification/{noh_spherical_rz,sedov_spherical_rz}.toml). Exact answers
// (docs/verification.md): Noh plateau rho = 64 behind a shock at R = t/3; Sedov shock at R = 1
// at t = 1 for E0 = 0.851072. Tolerances: plateau within 10 %, shock radii within 3 %.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/verification_support.hpp"

namespace crater {
namespace {

using testing::Ray;

const char* ray_name(Ray r) {
  return r == Ray::along_x ? "along r" : r == Ray::along_y ? "along z (axis)" : "diagonal";
}

// Runs the Noh deck (with overrides) and prints, and with `check` asserts, the plateau and
// shock radii.
void run_noh(const std::vector<std::string>& overrides, bool check) {
  Problem pb = testing::load_verification_deck("noh_spherical_rz.toml", overrides);
  // The deck cannot express a radial velocity field (objects carry one velocity): set the
  // node velocities to -(r, z)/|(r, z)| here, 0 at the origin. On the axis this gives u = 0 and
  // on z = 0 v = 0, as the boundary conditions there require.
  const Mesh& m = pb.mesh;
  for (int j = -NG; j <= m.ny + NG; ++j)
    for (int i = -NG; i <= m.nx + NG; ++i) {
      const double r = m.x_node(i), z = m.y_node(j), R = std::hypot(r, z);
      const std::size_t n = m.node(i, j);
      pb.initial.u[n] = R > 0.0 ? -r / R : 0.0;
      pb.initial.v[n] = R > 0.0 ? -z / R : 0.0;
    }
  const auto sim = testing::run_to_end(pb);
  const double t = pb.time.t_end, R_shock = t / 3.0, h = 1.0 / m.nx;
  ASSERT_DOUBLE_EQ(t, 0.6);

  // Plateau: mean over all cells with 0.05 < R < 0.15 (away from the origin's wall heating and
  // from the smeared shock), and along the axis and along r separately.
  double sum = 0.0;
  int n = 0;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const double R = std::hypot(m.x_cell(i), m.y_cell(j));
      if (R > 0.05 && R < 0.15) sum += sim->state().density[m.cell(i, j)], ++n;
    }
  const double plateau = sum / n;
  std::printf(
      "[verification] noh_spherical_rz (%d x %d, %ld steps): plateau rho (0.05 < R < "
      "0.15, %d cells) %.3f vs 64 (%+.2f %%)\n",
      m.nx, m.ny, sim->steps(), n, plateau, 100.0 * (plateau / 64.0 - 1.0));
  if (check) {
    EXPECT_NEAR(plateau / 64.0, 1.0, 0.10);
  }

  for (Ray ray : {Ray::along_y, Ray::along_x, Ray::diagonal}) {
    const auto d = testing::density_ray(*sim, ray);
    const double mean = testing::mean_density(d, 0.05, 0.15);
    // The shock where the density falls through the middle of the exact jump, from the
    // post-shock 64 to the pre-shock (1 + t/R)^2 = 16.
    const double rs = testing::outermost_crossing(d, 0.5 * (64.0 + 16.0));
    std::printf(
        "[verification]   %s: plateau %.3f (%+.2f %%), shock R %.4f vs %.4f (%+.2f %%, "
        "%+.2f cells)\n",
        ray_name(ray), mean, 100.0 * (mean / 64.0 - 1.0), rs, R_shock, 100.0 * (rs / R_shock - 1.0),
        (rs - R_shock) / h);
    if (!check) continue;
    EXPECT_NEAR(rs / R_shock, 1.0, 0.03) << ray_name(ray);
    if (ray != Ray::diagonal) {
      EXPECT_NEAR(mean / 64.0, 1.0, 0.10) << ray_name(ray);
    }
  }
}

// The deck's 200 x 200 is asserted; 100 x 100 is printed to show the trend. The deck sets the
// numerics that pass (heat conduction, c_q = 1 with no linear q, area-weighted RZ forces; its
// comment and docs/verification.md say why): plateau 62.0 (-3.1 %), shock +1.4 % on the axis,
// +2.1 % along r, -0.1 % on the diagonal. With the default numerics it fails (57.2, +5.3 %).
TEST(VerificationNohSedov, NohSphericalRZ) {
  run_noh({"mesh.x.cells=100", "mesh.y.cells=100"}, false);
  run_noh({}, true);
}

TEST(VerificationNohSedov, SedovSphericalRZ) {
  const double E0 = 0.851072;  // full sphere; the z >= 0 domain holds E0 / 2
  // Total internal energy is linear in the hot sphere's sie: load at sie 0 and 1 to find the
  // painted hot mass, then choose sie so the total is E0 / 2 exactly.
  auto internal_energy = [](const Problem& p) { return Simulation(p).totals().internal_energy; };
  const double e0 = internal_energy(
      testing::load_verification_deck("sedov_spherical_rz.toml", {"objects.hot.sie=0.0"}));
  const double e1 = internal_energy(
      testing::load_verification_deck("sedov_spherical_rz.toml", {"objects.hot.sie=1.0"}));
  const double sie_hot = (0.5 * E0 - e0) / (e1 - e0);
  const Problem pb = testing::load_verification_deck(
      "sedov_spherical_rz.toml", {fmt::format("objects.hot.sie={:.17g}", sie_hot)});
  auto sim = std::make_unique<Simulation>(pb);
  const ConservedTotals t0 = sim->totals();
  std::printf(
      "[verification] sedov_spherical_rz: hot sie %.6f (deck %.2f), initial energy %.15f "
      "(E0/2 = %.6f)\n",
      sie_hot, pb.resolved["objects"]["hot"]["sie"].value_or(0.0), t0.total_energy(), 0.5 * E0);
  ASSERT_NEAR(t0.total_energy() / (0.5 * E0), 1.0, 1e-12);
  sim->run_to(pb.time.t_end, pb.time.max_steps);
  const ConservedTotals t1 = sim->totals();
  const Mesh& m = sim->mesh();
  const double h = m.width_x(0);
  // A closed box (axis and reflective walls): mass and total energy to the suite's 1e-10.
  const double dm = std::abs(t1.mass / t0.mass - 1.0);
  const double de = std::abs(t1.total_energy() / t0.total_energy() - 1.0);
  std::printf(
      "[verification] sedov_spherical_rz (%d x %d, %ld steps): mass error %.2e, energy "
      "error %.2e\n",
      m.nx, m.ny, sim->steps(), dm, de);
  EXPECT_LE(dm, 1e-10);
  EXPECT_LE(de, 1e-10);
  for (Ray ray : {Ray::along_y, Ray::along_x, Ray::diagonal}) {
    const auto d = testing::density_ray(*sim, ray);
    const double r_peak = testing::peak_radius(d);
    const double r2 = testing::outermost_crossing(d, 2.0);
    double peak = 0.0;
    for (const auto& p : d) peak = std::max(peak, p.rho);
    std::printf(
        "[verification]   %s: peak rho %.3f (exact 6) at R %.4f (%+.2f %%); rho > 2 out "
        "to R %.4f (%+.2f %%, %+.2f cells)\n",
        ray_name(ray), peak, r_peak, 100.0 * (r_peak - 1.0), r2, 100.0 * (r2 - 1.0),
        (r2 - 1.0) / h);
    EXPECT_NEAR(r_peak, 1.0, 0.03) << ray_name(ray);
    EXPECT_NEAR(r2, 1.0, 0.03) << ray_name(ray);
  }
}

}  // namespace
}  // namespace crater
