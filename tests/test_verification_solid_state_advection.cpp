// Transport of a solid's state by the remap (examples/verification/advect_solid_state.toml): an
// unstressed steel bar moving at a uniform 1000 m/s, into which a smooth plastic-strain bump and
// a damage step are painted. Nothing acts on the bar, so the exact answer at t is the painted
// profiles moved by u t = 4 mm. numerics.solid_state_remap = "limited" (the default) carries
// the plastic strain (and rho_i) per unit mass with the van Leer correction that mass and energy
// get (DESIGN.md §3); "donor" is the first-order transport crater had before. Damage (and the
// deviator) stay donor values in both (remap/remap_cells.cpp says why). A first-order upwind
// scheme spreads a front over about sqrt(h L (1 - sigma)) after a transport over L (sigma the
// Courant number, 0.09 here): 8 cells of standard deviation at 200 cells, which is what the
// donor values do (the damage front shows it) and the limited plastic strain must not.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "support/verification_support.hpp"

namespace crater {
namespace {

constexpr double kShift = 4.0e-3;  // u t, m
constexpr double kBumpAt = 1.0e-3, kBumpWidth = 2.0e-3, kBumpPeak = 0.3, kBackground = 0.01;
constexpr double kStepAt = 2.5e-3;  // damage 1 upstream of it, 0 downstream

double bump(double x) {
  const double s = (x - kBumpAt) / kBumpWidth;
  if (s <= 0.0 || s >= 1.0) return kBackground;
  const double w = std::sin(std::numbers::pi * s);
  return kBackground + kBumpPeak * w * w;
}
double step(double x) {
  return x < kStepAt ? 1.0 : 0.0;
}

struct Transported {
  double bump_l1 = 0.0;     // sum |eps - exact| dx / (peak x width)
  double bump_peak = 0.0;   // largest eps_p after the transport
  double eps_min = 0.0;     // smallest eps_p (the background is a lower bound)
  double damage_min = 1.0;  // damage stays in [0, 1]
  double damage_max = 0.0;
  int front_cells = 0;        // cells with 0.05 < damage < 0.95
  double moment_error = 0.0;  // relative change of sum rho eps V (the bump is interior)
};

Transported transport(int nx, const char* mode) {
  const Problem pb = testing::load_verification_deck(
      "advect_solid_state.toml",
      {fmt::format("mesh.x.cells={}", nx), fmt::format("numerics.solid_state_remap=\"{}\"", mode)});
  const std::size_t k = testing::material_named(pb, "steel");
  Simulation sim(pb);
  const Mesh& m = pb.mesh;
  MaterialState& ms = sim.state().mat[k];
  double moment0 = 0.0;
  for (int i = 0; i < m.nx; ++i) {
    const std::size_t c = m.cell(i, 0);
    ms.eps_p[c] = bump(m.x_cell(i));
    ms.damage[c] = step(m.x_cell(i));
    moment0 += ms.rho[c] * ms.eps_p[c] * m.volume[c];
  }
  sim.run_to(pb.time.t_end, pb.time.max_steps);
  EXPECT_NEAR(sim.time(), pb.time.t_end, 1e-15);
  Transported out;
  out.eps_min = 1.0;
  double moment1 = 0.0;
  const MaterialState& after = sim.state().mat[k];
  for (int i = 0; i < m.nx; ++i) {
    const std::size_t c = m.cell(i, 0);
    const double x = m.x_cell(i), eps = after.eps_p[c], d = after.damage[c];
    out.bump_l1 += std::abs(eps - bump(x - kShift)) * m.width_x(i);
    out.bump_peak = std::max(out.bump_peak, eps);
    out.eps_min = std::min(out.eps_min, eps);
    out.damage_min = std::min(out.damage_min, d);
    out.damage_max = std::max(out.damage_max, d);
    if (d > 0.05 && d < 0.95) ++out.front_cells;
    moment1 += after.rho[c] * eps * m.volume[c];
  }
  out.bump_l1 /= kBumpPeak * kBumpWidth;
  // The background's inflow and outflow cancel: the same value enters and leaves.
  out.moment_error = std::abs(moment1 / moment0 - 1.0);
  std::printf(
      "[verification] advect_solid_state %s, %d cells (%ld steps): bump L1 / area %.4e, peak "
      "%.4f (exact %.2f), eps_p min %.4f; damage in [%.3g, %.3g], front %d cells; moment "
      "error %.1e\n",
      mode, nx, sim.steps(), out.bump_l1, out.bump_peak, kBackground + kBumpPeak, out.eps_min,
      out.damage_min, out.damage_max, out.front_cells, out.moment_error);
  return out;
}

TEST(VerificationSolidStateAdvection, LimitedPlasticStrainIsSecondOrderAndBounded) {
  const int sizes[3] = {50, 100, 200};
  Transported lim[3], don[3];
  for (int q = 0; q < 3; ++q) {
    lim[q] = transport(sizes[q], "limited");
    don[q] = transport(sizes[q], "donor");
  }
  const double order_lim = std::log2(lim[1].bump_l1 / lim[2].bump_l1);
  const double order_don = std::log2(don[1].bump_l1 / don[2].bump_l1);
  std::printf(
      "[verification] advect_solid_state: observed L1 orders (100 -> 200 cells) limited "
      "%.2f, donor %.2f\n",
      order_lim, order_don);
  // van Leer-limited transport of a smooth profile: second order away from the clipped
  // extremum, so at least 1.5 overall; donor cells are first order at best.
  EXPECT_GE(order_lim, 1.5);
  EXPECT_LE(order_don, 1.1);
  for (int q = 0; q < 3; ++q) {
    EXPECT_LT(lim[q].bump_l1, 0.3 * don[q].bump_l1) << sizes[q];
    // Both are monotone schemes: no new extrema, so eps_p stays within [background, peak]
    // and damage within [0, 1] (round-off aside).
    for (const Transported* t : {&lim[q], &don[q]}) {
      EXPECT_GE(t->eps_min, kBackground - 1e-12) << sizes[q];
      EXPECT_LE(t->bump_peak, kBackground + kBumpPeak + 1e-12) << sizes[q];
      EXPECT_GE(t->damage_min, 0.0) << sizes[q];
      EXPECT_LE(t->damage_max, 1.0) << sizes[q];
    }
    // The mass-weighted strain is conserved while the bump stays inside (the donor bump's
    // downstream tail reaches the outflow side at 50 and 100 cells: 4e-5 and 3e-8 of it leave).
    EXPECT_LT(lim[q].moment_error, 1e-12) << sizes[q];
  }
  // Damage moves as donor values in both modes: the same front, spread as sqrt(h L), about
  // 3.3 standard deviations = 28 cells at 200 cells.
  for (int q = 0; q < 3; ++q) EXPECT_EQ(lim[q].front_cells, don[q].front_cells) << sizes[q];
  EXPECT_GE(don[2].front_cells, 20);
  // The bump's peak keeps most of its height at 100 cells (20 cells across the bump).
  EXPECT_GE(lim[1].bump_peak, kBackground + 0.85 * kBumpPeak);
}

}  // namespace
}  // namespace crater
