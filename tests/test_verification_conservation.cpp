// Deck-driven conservation and determinism (examples/verification/blast_{disc_xy,sphere_rz}.toml):
// a high-pressure gas region in a closed reflective box of another gas, planar and RZ; and solids
// with void in mixed cells at the axis (sphere_into_plate.toml). Mass and
// total energy must hold to 1e-10 relative (round-off accumulated over the steps), and the
// fields must be bitwise identical with 1 and 2 OpenMP threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "support/verification_support.hpp"

namespace crater {
namespace {

// Returns the final energies of material 1.
std::vector<double> check_conservation(const char* deck,
                                       const std::vector<std::string>& overrides = {}) {
  const testing::FinishedRun run = testing::run_verification_deck(deck, overrides);
  const Problem& pb = run.problem;
  const Simulation& sim = *run.sim;
  const ConservedTotals &a = run.initial, &b = run.final;
  const double dm = std::abs(b.mass / a.mass - 1.0);
  const double de = std::abs(b.total_energy() / a.total_energy() - 1.0);
  std::printf(
      "[verification] %s (%d x %d, %ld steps, t = %g): mass error %.2e, total energy "
      "error %.2e (KE/E at end %.3f)\n",
      deck, pb.mesh.nx, pb.mesh.ny, sim.steps(), sim.time(), dm, de,
      b.kinetic_energy / b.total_energy());
  EXPECT_DOUBLE_EQ(sim.time(), pb.time.t_end);
  EXPECT_GT(b.kinetic_energy, 0.01 * b.total_energy());  // something did move
  EXPECT_LE(dm, 1e-10);
  EXPECT_LE(de, 1e-10);
  return sim.state().mat[1].sie;
}

// The largest difference between two runs' energies, cell by cell: an option that changes
// nothing leaves it at 0.
double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t c = 0; c < a.size(); ++c) d = std::max(d, std::abs(a[c] - b[c]));
  return d;
}

// Artificial heat conduction (numerics.heat_*) moves energy between cells face by face: the
// totals stay exact. The blasts are two gases, so it also runs beside (not across) an interface.
const std::vector<std::string> kHeatConduction = {"numerics.heat_linear=1.0",
                                                  "numerics.heat_quadratic=1.0"};

TEST(VerificationConservation, BlastDiscPlanar) {
  check_conservation("blast_disc_xy.toml");
}
TEST(VerificationConservation, BlastSphereRZ) {
  check_conservation("blast_sphere_rz.toml");
}
// Solids in mixed cells on the axis: the steel sphere into the graphite plate, void above
// (sphere_into_plate.toml, 0.3 us). The nodal masses the momentum remap rebuilds at a wall must
// match the cells'; while the ghost cells' own fluxes set them, the axis's mixed cells put the
// total energy off by 1.6e-8 here (3.4e-11 with the fluxes set from the interior ones,
// remap_momentum.cpp; the mass error is the same 3.4e-11).
TEST(VerificationConservation, SolidsInMixedCellsOnTheAxisRZ) {
  check_conservation("sphere_into_plate.toml");
}

// numerics.projectile_slip: the relative motion's KE is part of the total
// (state/slip_velocity.hpp).
const std::vector<std::string> kSlip = {"numerics.projectile_slip=true"};

TEST(VerificationConservation, SphereIntoPlateWithProjectileSlip) {
  const std::vector<double> off = check_conservation("sphere_into_plate.toml");
  const std::vector<double> on = check_conservation("sphere_into_plate.toml", kSlip);
  EXPECT_GT(largest_difference(on, off), 0.0);  // it did act
}

// numerics.slip_acceleration = "free" (lagrange/free_slip.hpp): each side's work on the relative
// motion comes out of its own internal energy, so the total (the relative KE included) stays
// exact; it acts (the energies differ from shared slip).
const std::vector<std::string> kFreeSlip = {"numerics.projectile_slip=true",
                                            "numerics.slip_acceleration=\"free\""};

TEST(VerificationConservation, SphereIntoPlateWithFreeSlip) {
  const std::vector<double> shared = check_conservation("sphere_into_plate.toml", kSlip);
  const std::vector<double> free = check_conservation("sphere_into_plate.toml", kFreeSlip);
  EXPECT_GT(largest_difference(free, shared), 0.0);
  // Coulomb friction on the sliding (numerics.slip_friction): its work becomes heat, so the
  // total stays exact (measured 3.7e-11), and it acts.
  std::vector<std::string> friction = kFreeSlip;
  friction.emplace_back("numerics.slip_friction=0.2");
  const std::vector<double> rubbed = check_conservation("sphere_into_plate.toml", friction);
  EXPECT_GT(largest_difference(rubbed, free), 0.0);
}

TEST(VerificationConservation, BlastSphereRZWithHeatConduction) {
  const std::vector<double> off = check_conservation("blast_sphere_rz.toml");
  const std::vector<double> on = check_conservation("blast_sphere_rz.toml", kHeatConduction);
  // It did act: the energies differ from the run without it.
  EXPECT_GT(largest_difference(on, off), 0.0);
}

// Bitwise equality of two arrays (NaN-safe, -0 vs +0 distinguished). Returns the mismatches.
std::size_t mismatches(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return a.size() + b.size();
  std::size_t n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) n += std::memcmp(&a[k], &b[k], sizeof(double)) != 0;
  return n;
}

State run_with_threads(const char* deck, int threads, long steps,
                       const std::vector<std::string>& overrides) {
  omp_set_num_threads(threads);
  const Problem pb = testing::load_verification_deck(deck, overrides);
  Simulation sim(pb);
  sim.run_to(pb.time.t_end, steps);
  return sim.state();
}

void check_determinism(const char* deck, const std::vector<std::string>& overrides = {}) {
  const int saved = omp_get_max_threads();
  const long steps = 150;
  const State s1 = run_with_threads(deck, 1, steps, overrides);
  const State s2 = run_with_threads(deck, 2, steps, overrides);
  omp_set_num_threads(saved);
  EXPECT_EQ(s1.step, s2.step);
  EXPECT_EQ(std::memcmp(&s1.time, &s2.time, sizeof(double)), 0);
  std::size_t total = 0, arrays = 0;
  auto cmp = [&](const std::vector<double>& a, const std::vector<double>& b,
                 const std::string& what) {
    const std::size_t n = mismatches(a, b);
    ++arrays;
    total += n;
    EXPECT_EQ(n, 0u) << deck << ": " << what << " differs in " << n << " entries";
  };
  ASSERT_EQ(s1.mat.size(), s2.mat.size());
  for (std::size_t k = 0; k < s1.mat.size(); ++k) {
    const std::string m = "mat[" + std::to_string(k) + "].";
    cmp(s1.mat[k].vf, s2.mat[k].vf, m + "vf");
    cmp(s1.mat[k].rho, s2.mat[k].rho, m + "rho");
    cmp(s1.mat[k].sie, s2.mat[k].sie, m + "sie");
    cmp(s1.mat[k].p, s2.mat[k].p, m + "p");
    cmp(s1.mat[k].c2, s2.mat[k].c2, m + "c2");
  }
  cmp(s1.density, s2.density, "density");
  cmp(s1.pressure, s2.pressure, "pressure");
  cmp(s1.viscosity, s2.viscosity, "viscosity");
  cmp(s1.soundspeed, s2.soundspeed, "soundspeed");
  cmp(s1.u, s2.u, "u");
  cmp(s1.v, s2.v, "v");
  cmp(s1.slip_u, s2.slip_u, "slip_u");  // empty unless numerics.projectile_slip
  cmp(s1.slip_v, s2.slip_v, "slip_v");
  std::printf(
      "[verification] determinism %s: %ld steps, %zu arrays compared, %zu entries differ "
      "between 1 and 2 threads\n",
      deck, s1.step, arrays, total);
}

TEST(VerificationDeterminism, OneVersusTwoThreadsPlanar) {
  check_determinism("blast_disc_xy.toml");
}
TEST(VerificationDeterminism, OneVersusTwoThreadsRZ) {
  check_determinism("blast_sphere_rz.toml");
}
TEST(VerificationDeterminism, OneVersusTwoThreadsRZWithProjectileSlip) {
  check_determinism("sphere_into_plate.toml", kSlip);
}
TEST(VerificationDeterminism, OneVersusTwoThreadsRZWithFreeSlip) {
  check_determinism("sphere_into_plate.toml", kFreeSlip);
}
TEST(VerificationDeterminism, OneVersusTwoThreadsRZWithHeatConduction) {
  check_determinism("blast_sphere_rz.toml", kHeatConduction);
}

}  // namespace
}  // namespace crater
