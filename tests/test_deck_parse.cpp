// Deck parsing: every key reaches the Problem, defaults, --set overrides, the resolved echo.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "setup/deck.hpp"

namespace {

using crater::parse_deck;
using crater::Problem;

// A small valid deck; tests append or --set on top of it.
const std::string kBase = R"(
[mesh]
x = { lo = 0.0, hi = 1.0, cells = 10 }
y = { lo = 0.0, hi = 0.5, cells = 5 }
[time]
end = 0.1
[materials.gas]
eos = "ideal_gas"
[objects.all]
shape = "box"
material = "gas"
x = [0.0, 1.0]
y = [0.0, 0.5]
sie = 2.5
)";

TEST(DeckParse, EveryScalarKey) {
  const std::string deck = R"(
[problem]
name = "every_key"
geometry = "planar"
[mesh]
x = { lo = -1.0, hi = 1.0, cells = 20 }
y = { lo = 0.0, hi = 0.5, cell_size = 0.1 }
[time]
end = 0.25
cfl = 0.3
dt_initial = 1e-6
dt_max = 1e-3
dt_growth = 1.2
max_steps = 1234
[numerics]
q_quadratic = 1.5
q_linear = 0.2
vf_min = 1e-8
pressure_relaxation = false
kinetic_energy_fix = false
heat_linear = 0.25
heat_quadratic = 1.5
[boundaries]
x_lo = "wall"
x_hi = "outflow"
y_lo = { kind = "fixed_velocity", u = 1.5, v = -100.0 }
[output]
snapshot_interval = 0.05
history_interval = 0.01
snapshots = false
[materials.gas]
eos = "ideal_gas"
gamma = 1.67
cv = 300.0
rho_ref = 2.0
[materials.water]
eos = "stiffened_gas"
gamma = 4.0
p_inf = 1e8
cv = 4000.0
rho_ref = 998.0
[objects.a]
shape = "layer"
material = "water"
y = [0.0, 0.25]
)";
  const Problem p = parse_deck(deck);
  EXPECT_EQ(p.name, "every_key");
  EXPECT_EQ(p.mesh.geometry, crater::Geometry::planar);
  EXPECT_EQ(p.mesh.nx, 20);
  EXPECT_EQ(p.mesh.ny, 5);
  EXPECT_DOUBLE_EQ(p.mesh.x_node(0), -1.0);
  EXPECT_DOUBLE_EQ(p.mesh.x_node(20), 1.0);
  EXPECT_DOUBLE_EQ(p.mesh.width_y(0), 0.1);
  EXPECT_DOUBLE_EQ(p.time.t_end, 0.25);
  EXPECT_DOUBLE_EQ(p.time.cfl, 0.3);
  EXPECT_DOUBLE_EQ(p.time.dt_initial, 1e-6);
  EXPECT_DOUBLE_EQ(p.time.dt_max, 1e-3);
  EXPECT_DOUBLE_EQ(p.time.dt_growth, 1.2);
  EXPECT_EQ(p.time.max_steps, 1234);
  EXPECT_DOUBLE_EQ(p.numerics.q_quadratic, 1.5);
  EXPECT_DOUBLE_EQ(p.numerics.q_linear, 0.2);
  EXPECT_DOUBLE_EQ(p.numerics.vf_min, 1e-8);
  EXPECT_FALSE(p.numerics.pressure_relaxation);
  EXPECT_FALSE(p.numerics.kinetic_energy_fix);
  EXPECT_DOUBLE_EQ(p.numerics.heat_linear, 0.25);
  EXPECT_DOUBLE_EQ(p.numerics.heat_quadratic, 1.5);
  EXPECT_EQ(p.boundaries[crater::x_lo].kind, crater::BoundaryKind::reflective);
  EXPECT_EQ(p.boundaries[crater::x_hi].kind, crater::BoundaryKind::outflow);
  EXPECT_EQ(p.boundaries[crater::y_lo].kind, crater::BoundaryKind::fixed_velocity);
  EXPECT_DOUBLE_EQ(p.boundaries[crater::y_lo].u, 1.5);
  EXPECT_DOUBLE_EQ(p.boundaries[crater::y_lo].v, -100.0);
  EXPECT_EQ(p.boundaries[crater::y_hi].kind, crater::BoundaryKind::reflective);  // default
  EXPECT_DOUBLE_EQ(p.output.snapshot_interval, 0.05);
  EXPECT_DOUBLE_EQ(p.output.history_interval, 0.01);
  EXPECT_FALSE(p.output.snapshots);
  ASSERT_EQ(p.materials.size(), 3u);
  EXPECT_TRUE(p.materials[0].is_void);
  // Material indices follow the deck text, not the (sorted) TOML table.
  EXPECT_EQ(p.materials[1].name, "gas");
  EXPECT_EQ(p.materials[2].name, "water");
  const auto& g = std::get<crater::eos::IdealGas>(p.materials[1].eos);
  EXPECT_DOUBLE_EQ(g.gamma, 1.67);
  EXPECT_DOUBLE_EQ(g.cv, 300.0);
  EXPECT_DOUBLE_EQ(g.rho_ref, 2.0);
  const auto& w = std::get<crater::eos::StiffenedGas>(p.materials[2].eos);
  EXPECT_DOUBLE_EQ(w.gamma, 4.0);
  EXPECT_DOUBLE_EQ(w.p_inf, 1e8);
  EXPECT_DOUBLE_EQ(w.cv, 4000.0);
  EXPECT_DOUBLE_EQ(w.rho_ref, 998.0);
  // Layer defaults: EOS reference density, sie 0 -> p = -gamma p_inf for stiffened gas.
  const auto k = p.mesh.cell(0, 0);
  EXPECT_DOUBLE_EQ(p.initial.mat[2].vf[k], 1.0);
  EXPECT_DOUBLE_EQ(p.initial.mat[2].rho[k], 998.0);
  EXPECT_DOUBLE_EQ(p.initial.mat[2].p[k], -4.0 * 1e8);
  EXPECT_DOUBLE_EQ(p.initial.mat[0].vf[p.mesh.cell(0, 4)], 1.0);  // above the layer: void
}

TEST(DeckParse, SolidEosParameters) {
  const std::string deck = R"(
[mesh]
x = { lo = 0.0, hi = 1.0, cells = 2 }
y = { lo = 0.0, hi = 1.0, cells = 2 }
[time]
end = 1.0
[materials.steel]
eos = "mie_gruneisen"
rho0 = 7800.0
c0 = 4500.0
s = 1.5
gamma0 = 2.0
cv = 450.0
T0 = 300.0
[materials.graphite]
eos = "linear_mie_gruneisen"
rho_s = 2200.0
K_s = 30e9
gamma = 0.3
cv = 700.0
T0 = 290.0
[materials.rock]
eos = "tillotson"
rho0 = 2650.0
A = 18e9
B = 18e9
a = 0.5
b = 1.3
alpha = 5.0
beta = 5.0
E0 = 3.5e6
E_iv = 1.8e6
E_cv = 1.8e7
cv = 800.0
T0 = 280.0
)";
  const Problem p = parse_deck(deck);
  ASSERT_EQ(p.materials.size(), 4u);
  const auto& mg = std::get<crater::eos::MieGruneisen>(p.materials[1].eos);
  EXPECT_DOUBLE_EQ(mg.rho0, 7800.0);
  EXPECT_DOUBLE_EQ(mg.c0, 4500.0);
  EXPECT_DOUBLE_EQ(mg.s, 1.5);
  EXPECT_DOUBLE_EQ(mg.gamma0, 2.0);
  EXPECT_DOUBLE_EQ(mg.cv, 450.0);
  EXPECT_DOUBLE_EQ(mg.T0, 300.0);
  const auto& lm = std::get<crater::eos::LinearMieGruneisen>(p.materials[2].eos);
  EXPECT_DOUBLE_EQ(lm.rho_s, 2200.0);
  EXPECT_DOUBLE_EQ(lm.K_s, 30e9);
  EXPECT_DOUBLE_EQ(lm.gamma, 0.3);
  EXPECT_DOUBLE_EQ(lm.cv, 700.0);
  EXPECT_DOUBLE_EQ(lm.T0, 290.0);
  const auto& t = std::get<crater::eos::Tillotson>(p.materials[3].eos);
  EXPECT_DOUBLE_EQ(t.rho0, 2650.0);
  EXPECT_DOUBLE_EQ(t.A, 18e9);
  EXPECT_DOUBLE_EQ(t.B, 18e9);
  EXPECT_DOUBLE_EQ(t.a, 0.5);
  EXPECT_DOUBLE_EQ(t.b, 1.3);
  EXPECT_DOUBLE_EQ(t.alpha, 5.0);
  EXPECT_DOUBLE_EQ(t.beta, 5.0);
  EXPECT_DOUBLE_EQ(t.E0, 3.5e6);
  EXPECT_DOUBLE_EQ(t.E_iv, 1.8e6);
  EXPECT_DOUBLE_EQ(t.E_cv, 1.8e7);
  EXPECT_DOUBLE_EQ(t.cv, 800.0);
  EXPECT_DOUBLE_EQ(t.T0, 280.0);
  // No objects: everything is void.
  EXPECT_DOUBLE_EQ(p.initial.mat[0].vf[p.mesh.cell(1, 1)], 1.0);
  EXPECT_DOUBLE_EQ(p.initial.density[p.mesh.cell(1, 1)], 0.0);
}

TEST(DeckParse, DefaultsAndName) {
  const Problem p = parse_deck(kBase, {}, "/some/dir/my_case.toml");
  EXPECT_EQ(p.name, "my_case");  // deck file stem
  const crater::TimeControls t;
  EXPECT_DOUBLE_EQ(p.time.cfl, t.cfl);
  EXPECT_DOUBLE_EQ(p.time.dt_growth, t.dt_growth);
  EXPECT_EQ(p.time.max_steps, t.max_steps);
  EXPECT_EQ(p.mesh.geometry, crater::Geometry::planar);
  for (const auto& b : p.boundaries) EXPECT_EQ(b.kind, crater::BoundaryKind::reflective);
  const auto& g = std::get<crater::eos::IdealGas>(p.materials[1].eos);
  EXPECT_DOUBLE_EQ(g.gamma, crater::eos::IdealGas{}.gamma);
  // Resolved deck: defaults are filled in.
  EXPECT_DOUBLE_EQ(p.resolved["time"]["cfl"].value_or(-1.0), 0.5);
  EXPECT_EQ(p.resolved["problem"]["name"].value_or(std::string()), "my_case");
  EXPECT_EQ(p.resolved["boundaries"]["y_hi"].value_or(std::string()), "reflective");
  EXPECT_DOUBLE_EQ(p.resolved["numerics"]["q_quadratic"].value_or(-1.0), 2.0);
  EXPECT_DOUBLE_EQ(p.resolved["materials"]["gas"]["gamma"].value_or(-1.0), 1.4);
  // Object density defaults to the EOS reference density (1.0 for the default ideal gas).
  EXPECT_DOUBLE_EQ(p.resolved["objects"]["all"]["density"].value_or(-1.0), 1.0);
  // p = (gamma - 1) rho e = 0.4 * 1 * 2.5.
  EXPECT_NEAR(p.initial.pressure[p.mesh.cell(3, 2)], 1.0, 1e-15);
}

TEST(DeckParse, StretchedAxisAndGlobalCellSize) {
  const std::string deck = R"(
[mesh]
x = { lo = 0.0, hi = 1e-3, cell_size = 12.5e-6, extend_hi = 14e-3, ratio = 1.05, max_cell_size = 1e-3 }
y = { lo = -1e-3, hi = 0.0, cells = 10, extend_lo = 5e-3 }
[time]
end = 1e-6
[materials.gas]
eos = "ideal_gas"
)";
  const Problem p = parse_deck(deck);
  crater::AxisSpec sx;
  sx.lo = 0.0, sx.hi = 1e-3, sx.cell_size = 12.5e-6, sx.extend_hi = 14e-3, sx.ratio = 1.05,
  sx.max_cell_size = 1e-3;
  crater::AxisSpec sy;
  sy.lo = -1e-3, sy.hi = 0.0, sy.cell_size = 1e-4, sy.extend_lo = 5e-3;  // ratio default 1.05
  EXPECT_EQ(p.mesh.nx + 1, static_cast<int>(crater::build_axis(sx).size()));
  EXPECT_EQ(p.mesh.ny + 1, static_cast<int>(crater::build_axis(sy).size()));
  EXPECT_NEAR(p.mesh.x_node(p.mesh.nx), 15e-3, 1e-15);
  EXPECT_NEAR(p.mesh.y_node(0), -6e-3, 1e-15);
  EXPECT_NEAR(p.mesh.width_x(0), 12.5e-6, 1e-18);

  // mesh.cell_size overrides both axes' own fine-zone sizes: 1e-3 / 5e-5 = 20 fine cells in x.
  const Problem q = parse_deck(deck, {"mesh.cell_size=5e-5"});
  EXPECT_NEAR(q.mesh.width_x(0), 5e-5, 1e-18);
  EXPECT_NEAR(q.mesh.width_y(q.mesh.ny - 1), 5e-5, 1e-18);
  sy.cell_size = 5e-5;
  EXPECT_EQ(q.mesh.ny + 1, static_cast<int>(crater::build_axis(sy).size()));
}

TEST(DeckParse, SetOverridesEveryKind) {
  const Problem p = parse_deck(
      kBase, {"time.end=0.5", "problem.name=renamed", "numerics.pressure_relaxation=false",
              "mesh.x={ lo = 0.0, hi = 2.0, cells = 40 }", "objects.all.velocity=[3.0, -4.0]",
              "boundaries.x_hi=outflow", "problem.geometry=\"planar\""});
  EXPECT_DOUBLE_EQ(p.time.t_end, 0.5);
  EXPECT_EQ(p.name, "renamed");  // bare string
  EXPECT_FALSE(p.numerics.pressure_relaxation);
  EXPECT_EQ(p.mesh.nx, 40);
  EXPECT_DOUBLE_EQ(p.mesh.x_node(40), 2.0);
  EXPECT_EQ(p.boundaries[crater::x_hi].kind, crater::BoundaryKind::outflow);
  const Problem a = parse_deck(kBase, {"boundaries.y_lo=absorbing"});
  EXPECT_EQ(a.boundaries[crater::y_lo].kind, crater::BoundaryKind::absorbing);
  // Interior node: both components of the object's velocity.
  const auto n = p.mesh.node(10, 2);
  EXPECT_DOUBLE_EQ(p.initial.u[n], 3.0);
  EXPECT_DOUBLE_EQ(p.initial.v[n], -4.0);
  EXPECT_DOUBLE_EQ(p.resolved["time"]["end"].value_or(0.0), 0.5);
}

TEST(DeckParse, PaintOrderIsDeckOrderAndSetObjectsGoLast) {
  // "zeta" (first in the text) covers everything, "alpha" (second) covers the left half: alpha
  // must win on the left although it sorts first by name.
  const std::string deck = R"(
[mesh]
x = { lo = 0.0, hi = 1.0, cells = 4 }
y = { lo = 0.0, hi = 1.0, cells = 1 }
[time]
end = 1.0
[materials.gas]
eos = "ideal_gas"
[objects.zeta]
shape = "box"
material = "gas"
x = [0.0, 1.0]
y = [0.0, 1.0]
density = 1.0
[objects.alpha]
shape = "box"
material = "gas"
x = [0.0, 0.5]
y = [0.0, 1.0]
density = 2.0
)";
  const Problem p = parse_deck(deck);
  EXPECT_DOUBLE_EQ(p.initial.density[p.mesh.cell(0, 0)], 2.0);
  EXPECT_DOUBLE_EQ(p.initial.density[p.mesh.cell(3, 0)], 1.0);
  // An object made only by --set is painted last (on top), even though "aaa" sorts first.
  const Problem q = parse_deck(deck, {"objects.aaa.shape=box", "objects.aaa.material=void",
                                      "objects.aaa.x=[0.75, 1.0]", "objects.aaa.y=[0.0, 1.0]"});
  EXPECT_DOUBLE_EQ(q.initial.mat[0].vf[q.mesh.cell(3, 0)], 1.0);
  EXPECT_DOUBLE_EQ(q.initial.density[q.mesh.cell(3, 0)], 0.0);
  EXPECT_DOUBLE_EQ(q.initial.density[q.mesh.cell(0, 0)], 2.0);
}

TEST(DeckParse, ResolvedDeckReloadsToTheSameProblem) {
  const std::string deck = kBase + R"(
[objects.hole]
shape = "sphere"
material = "void"
center = [0.5, 0.25]
radius = 0.2
[objects.blob]
shape = "box"
material = "gas"
x = [0.0, 0.5]
y = [0.0, 0.5]
pressure = 3.0
speed = 5.0
)";
  const Problem p = parse_deck(deck, {}, "orig.toml");
  std::ostringstream os;
  os << p.resolved;  // toml++ prints tables sorted by name: `order` keeps the paint order
  const Problem q = parse_deck(os.str(), {}, "resolved.toml");
  EXPECT_EQ(q.name, "orig");
  ASSERT_EQ(q.mesh.cell_count(), p.mesh.cell_count());
  for (std::size_t m = 0; m < p.materials.size(); ++m)
    for (std::size_t k = 0; k < p.mesh.cell_count(); ++k) {
      EXPECT_EQ(q.initial.mat[m].vf[k], p.initial.mat[m].vf[k]);
      EXPECT_EQ(q.initial.mat[m].sie[k], p.initial.mat[m].sie[k]);
    }
  for (std::size_t n = 0; n < p.mesh.node_count(); ++n) EXPECT_EQ(q.initial.v[n], p.initial.v[n]);
}

}  // namespace
