#include "app/bench_problems.hpp"

#include "setup/deck.hpp"

namespace crater::app {

std::vector<BenchProblem> bench_problems() {
  return {
      {"ideal_gas_512", R"(
[problem]
name = "ideal_gas_512"
[mesh]
x = { lo = 0.0, hi = 10.0, cells = 512 }
y = { lo = 0.0, hi = 10.0, cells = 512 }
[time]
end = 15.5
cfl = 0.7
[materials.gas]
eos = "ideal_gas"
gamma = 1.4
[objects.background]
shape = "box"
material = "gas"
x = [0.0, 10.0]
y = [0.0, 10.0]
density = 0.2
sie = 1.0
[objects.box]
shape = "box"
material = "gas"
x = [0.0, 5.0]
y = [0.0, 2.0]
density = 1.0
sie = 2.5
)"},
      {"multimaterial_void_256", R"(
[problem]
name = "multimaterial_void_256"
geometry = "axisymmetric"
[mesh]
x = { lo = 0.0, hi = 4.0e-3, cells = 256 }
y = { lo = -4.0e-3, hi = 2.0e-3, cells = 256 }
[time]
end = 2.0e-6
[boundaries]
x_lo = "axis"
x_hi = "outflow"
y_lo = "outflow"
y_hi = "outflow"
[materials.steel]
eos = "mie_gruneisen"
[materials.water]
eos = "stiffened_gas"
[objects.target]
shape = "layer"
material = "water"
y = [-4.0e-3, 0.0]
[objects.projectile]
shape = "sphere"
material = "steel"
center = [0.0, 0.6e-3]
radius = 0.5e-3
speed = 2000.0
)"},
      {"impact_steel_graphite", R"(
[problem]
name = "impact_steel_graphite"
geometry = "axisymmetric"
[mesh]
cell_size = 50.0e-6
x = { lo = 0.0, hi = 2.5e-3, extend_hi = 12.5e-3, ratio = 1.05, max_cell_size = 0.5e-3 }
y = { lo = -4.0e-3, hi = 0.75e-3, extend_lo = 11.0e-3, extend_hi = 1.25e-3, ratio = 1.05, max_cell_size = 0.5e-3 }
[time]
end = 15.0e-6
[boundaries]
x_lo = "axis"
x_hi = "outflow"
y_lo = "outflow"
y_hi = "outflow"
[objects.target]
shape = "box"
material = "edm3_yg1"
x = [0.0, 15.0e-3]
y = [-15.0e-3, 0.0]
sie = 0.0
[objects.projectile]
shape = "sphere"
material = "steel_52100_jc"
center = [0.0, 0.25e-3]
radius = 0.25e-3
sie = 0.0
speed = 2685.0
direction = [0.0, -1.0]
)",
       150},
  };
}

Problem build_bench_problem(const BenchProblem& b) {
  return parse_deck(b.deck, {}, b.name + ".toml");
}

}  // namespace crater::app
