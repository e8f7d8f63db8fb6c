#pragma once
// The problems `crater bench` times, built in code (as deck text, so they pass the same
// validation as any deck).
#include <string>
#include <vector>

#include "setup/problem.hpp"

namespace crater::app {

struct BenchProblem {
  std::string name;
  std::string deck;       // TOML
  long warmup_steps = 3;  // untimed steps first (more where the problem must develop)
};

// ideal_gas_512: CloverLeaf's clover_bm on 512 x 512 (single-material ideal gas, 10 x 10 domain,
// background rho 0.2 e 1.0, box x [0, 5] y [0, 2] with rho 1.0 e 2.5, gamma 1.4, reflective).
// multimaterial_void_256: 256 x 256 axisymmetric, a Mie-Grueneisen steel sphere at 2 km/s
// into a stiffened-gas water layer with void above.
// impact_steel_graphite: the study deck (examples/steel_on_edm3.toml) at 50 um: the library's
// Johnson-Cook steel sphere at 2685 m/s into POREQST EDM3 graphite, RZ, void above, stretched
// outer zones (16 583 cells); 150 untimed steps (t ~ 0.5 us) so the penetration is under way,
// with mixed cells, plastic flow and damage, before the timing.
std::vector<BenchProblem> bench_problems();

Problem build_bench_problem(const BenchProblem& b);

}  // namespace crater::app
