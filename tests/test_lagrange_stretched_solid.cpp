// A solid stretched far below its density (the study deck's failure at 12.5 um, 3500 m/s,
// 11.26 us; docs/numerics.md "Stretched solids"): steel that the remap had mixed back below
// D = 1/2 in a cell at 6 % of its density carried the Mie-Grueneisen tension there, -3.7e13 Pa,
// which threw a light node at 1.3e6 m/s in one step, turned its cells inside out, and the remap
// turned that into a loss of 6 times the run's energy before the time step collapsed 3000 steps
// later. Two guards, each checked here: a solid with a spall strength keeps no tension beyond its
// capacity (the EOS update fails it, damage::tension_breaks, and the predictor holds its
// pressure at the capacity, damage::limit_tension), and a cell that turns inside out in the
// Lagrange phase stops the run there, naming it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/driver.hpp"
#include "core/simulation.hpp"
#include "lagrange/eos_update.hpp"
#include "materials/eos/eos.hpp"
#include "setup/deck.hpp"
#include "test_io_problem.hpp"

namespace crater {
namespace {

// Steel (the study's EOS) at 466 kg/m^3, 6 % of rho0, filling the lower half of a planar box,
// void above: p_EOS = rho0 c0^2 eta + Gamma0 rho0 (e - c0^2 eta^2 / 2), eta = 1 - rho0 / rho =
// -15.8, is -3.6e13 Pa at e = 0. `extra`: more keys for the steel material.
std::string stretched_steel_deck(const std::string& extra) {
  return R"([problem]
name = "stretched_steel"
[mesh]
x = { lo = 0.0, hi = 1e-4, cells = 8 }
y = { lo = 0.0, hi = 1e-4, cells = 8 }
[time]
end = 1e-6
[output]
snapshot_interval = 0.0
[materials.steel]
eos = "mie_gruneisen"
rho0 = 7830.0
c0 = 4578.0
s = 1.33
gamma0 = 1.67
)" + extra +
         R"(
[objects.block]
shape = "box"
material = "steel"
x = [0.0, 1e-4]
y = [0.0, 0.5e-4]
density = 466.0
sie = 0.0
)";
}

constexpr const char* kStrength = R"([materials.steel.strength]
model = "elastic_plastic"
shear_modulus = 80e9
yield = 3e9
)";

TEST(StretchedSolid, TensionBeyondTheSpallCapacityFailsTheCellAtTheEosUpdate) {
  const Problem p =
      parse_deck(stretched_steel_deck(std::string(kStrength) + "[materials.steel.damage]\n"
                                                               "spall_strength = 6e9\n"));
  Simulation sim(p);
  State& s = sim.state();
  const std::size_t c = p.mesh.cell(3, 1);
  // The setup's EOS update: -3.6e13 Pa is beyond 6 GPa, so the cell fails there (damage 1) and
  // carries no tension, whatever its deviator.
  EXPECT_EQ(s.mat[1].damage[c], 1.0);
  EXPECT_EQ(s.mat[1].p[c], 0.0);
  // The predictor's half-step pressure commits nothing: intact, it is held at -6 GPa, not
  // -3.6e13 Pa; 49 % failed, as the remap leaves a cell of half failed steel, at
  // -(1 - 0.49) 6 GPa.
  std::vector<double> p_half(p.mesh.cell_count(), 0.0);
  s.mat[1].damage[c] = 0.0;
  material_pressure(p.materials[1], s.mat[1], s.mat[1].rho, s.mat[1].sie, p.mesh, p_half);
  EXPECT_DOUBLE_EQ(p_half[c], -6e9);
  s.mat[1].damage[c] = 0.49;
  material_pressure(p.materials[1], s.mat[1], s.mat[1].rho, s.mat[1].sie, p.mesh, p_half);
  EXPECT_DOUBLE_EQ(p_half[c], -0.51 * 6e9);
  s.mat[1].sxx[c] = 1e8;  // the cavitation relaxes the deviator too
  update_material_eos(p.materials, p.mesh, s);
  EXPECT_EQ(s.mat[1].damage[c], 1.0);
  EXPECT_EQ(s.mat[1].p[c], 0.0);
  EXPECT_EQ(s.mat[1].sxx[c], 0.0);
}

TEST(StretchedSolid, TensionWithinTheCapacityStandsAndDoesNotFail) {
  // p_EOS at rho = 7689 kg/m^3 (eta = -0.0183): about -3.0 GPa, within 6 GPa intact and within
  // (1 - 0.49) 6 GPa = 3.06 GPa at D = 0.49.
  const Problem p =
      parse_deck(stretched_steel_deck(std::string(kStrength) + "[materials.steel.damage]\n"
                                                               "spall_strength = 6e9\n"),
                 {"objects.block.density=7689.0"});
  Simulation sim(p);
  State& s = sim.state();
  const std::size_t c = p.mesh.cell(3, 1);
  const double p_eos = eos::evaluate(p.materials[1].eos, 7689.0, 0.0).p;
  ASSERT_LT(p_eos, -2.9e9);
  ASSERT_GT(p_eos, -3.06e9);
  EXPECT_EQ(s.mat[1].damage[c], 0.0);
  EXPECT_DOUBLE_EQ(s.mat[1].p[c], p_eos);
  s.mat[1].damage[c] = 0.49;
  update_material_eos(p.materials, p.mesh, s);
  EXPECT_EQ(s.mat[1].damage[c], 0.49);
  EXPECT_DOUBLE_EQ(s.mat[1].p[c], p_eos);
}

TEST(StretchedSolid, WithoutSpallStrengthTheEosTensionStands) {
  const Simulation sim(parse_deck(stretched_steel_deck(kStrength)));
  const double p = sim.state().mat[1].p[sim.mesh().cell(3, 1)];
  EXPECT_LT(p, -3e13);
  EXPECT_GT(p, -4e13);
}

TEST(StretchedSolid, CellTurnedInsideOutStopsTheRunNamingIt) {
  // No spall strength: the -3.6e13 Pa pull on the free surface's nodes, which carry 466 kg/m^3,
  // outruns the sound-speed time step in the first step, taken at the full CFL step (dt_initial
  // large) as in the study run, where the node was at rest when the step began. (With the
  // automatic first step, a tenth of it, the nodes' speed shrinks the following steps until the
  // time step collapses: also a stop, but not this one.)
  Problem p = parse_deck(stretched_steel_deck(kStrength), {"time.dt_initial=1.0"});
  RunOptions opts;
  opts.outdir = iotest::fresh_dir("stretched_steel");
  opts.progress = false;
  opts.print_result = false;
  const RunReport r = run_problem(p, opts);
  EXPECT_EQ(r.status, "failed");
  EXPECT_EQ(r.steps, 0);  // stopped inside the first step
  EXPECT_NE(r.reason.find("turned inside out in the Lagrange phase of step 0"), std::string::npos)
      << r.reason;
  EXPECT_NE(r.reason.find("cells per step"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace crater
