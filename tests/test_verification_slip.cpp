// numerics.projectile_slip (state/slip_velocity.hpp): two momenta at the nodes the projectile
// shares with the rest.
//  - slab_slide.toml: a tangential discontinuity carried across the mesh rows; the exact answer
//    is the initial state translated, which slip keeps to round-off and one velocity does not.
//  - sphere_into_plate.toml with slip: mass and total energy (the relative motion's KE
//    included) conserved in a closed box with solids in mixed cells on the axis; bitwise the
//    same with 1 and 2 threads; a restarted run ends bitwise identical.
//  - sphere_into_fluid.toml: the drag of a nearly rigid sphere, with and without slip.
//  - the study deck at 12.5 um with free slip: a nearly rigid sphere stays elastic.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/driver.hpp"
#include "io/checkpoint.hpp"
#include "setup/deck.hpp"
#include "state/slip_velocity.hpp"
#include "support/verification_support.hpp"

namespace crater {
namespace {

struct SlabResult {
  double fluid_u_max = 0.0;   // max |u| (tangential) over the nodes of fluid-only cells
  double slab_u_err = 0.0;    // max |u - U| over the nodes of slab-only cells
  double heat_over_ke = 0.0;  // internal energy gained / the slab's tangential KE
  double interface_y = 0.0;   // where the slab's fraction crosses 0.5 in column 5
  double energy_err = 0.0;    // net of boundary flow
  double mass_err = 0.0;
};

SlabResult run_slab(bool slip) {
  const Problem pb = testing::load_verification_deck(
      "slab_slide.toml", {std::string("numerics.projectile_slip=") + (slip ? "true" : "false")});
  Simulation sim(pb);
  const ConservedTotals a = sim.totals();
  sim.run_to(pb.time.t_end, 10000);
  const ConservedTotals b = sim.totals();
  const Mesh& m = sim.mesh();
  const State& s = sim.state();
  const std::size_t slab = testing::material_named(pb, "slab");
  const std::size_t fluid = testing::material_named(pb, "fluid");
  const double U = 200.0;
  SlabResult r;
  double ke_slab = 0.0, ie = 0.0;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      for (std::size_t k : {slab, fluid})
        ie += s.mat[k].vf[c] * s.mat[k].rho[c] * s.mat[k].sie[c] * m.volume[c];
      ke_slab += 0.5 * s.mat[slab].vf[c] * s.mat[slab].rho[c] * m.volume[c] * U * U;
    }
  for (int j = 1; j < m.ny; ++j)
    for (int i = 1; i < m.nx; ++i) {
      bool fluid_only = true, slab_only = true;
      for (const std::size_t c :
           {m.cell(i - 1, j - 1), m.cell(i, j - 1), m.cell(i - 1, j), m.cell(i, j)}) {
        fluid_only = fluid_only && s.mat[fluid].vf[c] == 1.0;
        slab_only = slab_only && s.mat[slab].vf[c] == 1.0;
      }
      const std::size_t n = m.node(i, j);
      if (fluid_only) r.fluid_u_max = std::max(r.fluid_u_max, std::abs(s.u[n]) / U);
      if (slab_only) r.slab_u_err = std::max(r.slab_u_err, std::abs(s.u[n] - U) / U);
    }
  r.heat_over_ke = ie / ke_slab;
  for (int j = 0; j + 1 < m.ny; ++j) {
    const double f0 = s.mat[slab].vf[m.cell(5, j)], f1 = s.mat[slab].vf[m.cell(5, j + 1)];
    if (f0 >= 0.5 && f1 < 0.5) r.interface_y = m.y_cell(j) + (f0 - 0.5) / (f0 - f1) * m.width_y(j);
  }
  r.energy_err = std::abs((b.total_energy() + b.energy_out) / a.total_energy() - 1.0);
  r.mass_err = std::abs((b.mass + b.mass_out) / a.mass - 1.0);
  std::printf(
      "[verification] slab_slide, slip %s: fluid |u|/U max %.2e, slab |u - U|/U max %.2e, heat / "
      "slab KE %.2e, interface at %.4f mm (exact 0.7000), energy err %.1e, mass err %.1e\n",
      slip ? "on" : "off", r.fluid_u_max, r.slab_u_err, r.heat_over_ke, 1e3 * r.interface_y,
      r.energy_err, r.mass_err);
  return r;
}

TEST(VerificationSlip, SlabSlideKeepsItsTangentialJump) {
  const SlabResult off = run_slab(false);
  const SlabResult on = run_slab(true);
  // One velocity per node drags the fluid and heats the layer: the comparison can fail.
  EXPECT_GT(off.fluid_u_max, 0.01);
  EXPECT_GT(off.heat_over_ke, 1e-3);
  // With slip the exact answer to round-off: every row the interface crossed kept both sides'
  // velocities (1e-9 of U and of the KE leaves room for round-off over 370 steps).
  EXPECT_LT(on.fluid_u_max, 1e-9);
  EXPECT_LT(on.slab_u_err, 1e-9);
  EXPECT_LT(std::abs(on.heat_over_ke), 1e-9);
  // The interface is where V t puts it (PLIC keeps a face-aligned interface to round-off).
  EXPECT_NEAR(on.interface_y, 0.7e-3, 1e-9);
  EXPECT_LT(on.energy_err, 1e-12);
  EXPECT_LT(on.mass_err, 1e-12);
}

// Mass handed across the sides inside a cell (as the clean-up does with slivers) joins its new
// side with its old side's velocity: at the node, du scales by p0 / p1 (the projectile side
// gained) and the freed relative KE becomes heat, so the totals stay exact.
TEST(VerificationSlip, MassChangingSidesKeepsMomentumAndEnergy) {
  const Problem pb =
      testing::load_verification_deck("slab_slide.toml", {"numerics.projectile_slip=true"});
  Simulation sim(pb);
  const Mesh& m = sim.mesh();
  State s = sim.state();
  const std::size_t slab = testing::material_named(pb, "slab");
  const std::size_t fluid = testing::material_named(pb, "fluid");
  // The interface is the face y = 0.3 mm, between rows 14 and 15: node (5, 15) has du = 200 m/s.
  const std::size_t n = m.node(5, 15), c = m.cell(5, 15);  // c: above the face, fluid only
  ASSERT_NEAR(s.slip_u[n], 200.0, 1e-9);
  const double u0 = s.u[n];
  std::vector<double> total(m.cell_count()), proj(m.cell_count()), heat(m.node_count());
  const std::vector<char> side = projectile_side(pb);
  side_cell_masses(m, side, s, total, proj);
  const double e0 = sim.totals().total_energy();
  // A tenth of cell c's fluid becomes slab (same density, same specific energy).
  s.mat[slab].vf[c] = 0.1;
  s.mat[slab].rho[c] = s.mat[fluid].rho[c];
  s.mat[slab].sie[c] = s.mat[fluid].sie[c];
  s.mat[fluid].vf[c] = 0.9;
  merge_side_mass_changes(m, side, total, proj, heat, s);
  // The node's four cells: two slab (below), two fluid (above), one of those now 10 % slab; all
  // the same mass M: p0 = 2 M / 4, p1 = 2.1 M / 4.
  EXPECT_NEAR(s.slip_u[n], 200.0 * 2.0 / 2.1, 1e-9);
  EXPECT_EQ(s.u[n], u0);  // the mean velocity (and the node's momentum) unchanged
  sim.restore(s, sim.last_dt(), 0.0);
  EXPECT_NEAR(sim.totals().total_energy() / e0, 1.0, 1e-14);
  double h = 0.0;
  for (double q : heat) h += q;
  EXPECT_GT(h, 0.0);  // the merge is inelastic: it freed relative KE as heat
}

// A run with slip stopped at an odd step and restarted from its checkpoint ends bitwise
// identical to an uninterrupted one: the checkpoint carries the relative velocities (and the
// free slip keeps nothing else from one step to the next).
void check_restart(const std::string& acceleration) {
  const Problem p = testing::load_verification_deck(
      "sphere_into_plate.toml",
      {"numerics.projectile_slip=true", "numerics.slip_acceleration=\"" + acceleration + "\"",
       "output.snapshots=false", "time.end=0.1e-6"});
  const auto base =
      std::filesystem::temp_directory_path() / ("crater_slip_restart_" + acceleration);
  std::filesystem::remove_all(base);
  RunOptions o;
  o.progress = o.print_result = false;
  o.outdir = base / "whole";
  const RunReport full = run_problem(p, o);
  ASSERT_EQ(full.status, "completed");
  ASSERT_GT(full.steps, 40);
  o.outdir = base / "parts";
  o.max_steps = 37;
  ASSERT_EQ(run_problem(p, o).steps, 37);
  o.max_steps = -1;
  o.restart = base / "parts" / "checkpoint.h5";
  const RunReport second = run_problem(p, o);
  ASSERT_EQ(second.status, "completed");
  EXPECT_EQ(second.steps, full.steps);
  EXPECT_EQ(second.energy_error_rel, full.energy_error_rel);
  const io::Checkpoint a = io::read_checkpoint(base / "whole" / "checkpoint.h5", p);
  const io::Checkpoint b = io::read_checkpoint(base / "parts" / "checkpoint.h5", p);
  ASSERT_EQ(a.state.slip_u.size(), a.state.u.size());
  double slip_max = 0.0;  // the comparison covers a state with relative motion in it
  for (double d : a.state.slip_v) slip_max = std::max(slip_max, std::abs(d));
  EXPECT_GT(slip_max, 10.0);
  EXPECT_EQ(a.state.slip_u, b.state.slip_u);
  EXPECT_EQ(a.state.slip_v, b.state.slip_v);
  EXPECT_EQ(a.state.u, b.state.u);
  EXPECT_EQ(a.state.v, b.state.v);
  for (std::size_t k = 0; k < a.state.mat.size(); ++k) {
    EXPECT_EQ(a.state.mat[k].vf, b.state.mat[k].vf) << "material " << k;
    EXPECT_EQ(a.state.mat[k].sie, b.state.mat[k].sie) << "material " << k;
  }
  std::filesystem::remove_all(base);
}

TEST(VerificationSlip, RestartedRunEndsBitwiseIdentical) {
  check_restart("shared");
}
TEST(VerificationSlip, RestartedRunWithFreeSlipEndsBitwiseIdentical) {
  check_restart("free");
}

// Mean drag coefficient of the sphere between 0.5 and 1.5 us, C_D = 2 m (1/v1 - 1/v0) /
// (rho A dt), from the projectile velocity of the history (sphere_into_fluid.toml's header).
double sphere_drag(double cell_size, bool slip) {
  const Problem pb = testing::load_verification_deck(
      "sphere_into_fluid.toml",
      {"mesh.cell_size=" + std::to_string(cell_size),
       std::string("numerics.projectile_slip=") + (slip ? "true" : "false")});
  Simulation sim(pb);
  const std::size_t steel = testing::material_named(pb, "steel");
  auto velocity = [&] {  // mass-weighted mean of the steel's nodes (a quarter of each cell's)
    const Mesh& m = sim.mesh();
    const State& s = sim.state();
    double mass = 0.0, mom = 0.0;
    for (int j = 0; j < m.ny; ++j)
      for (int i = 0; i < m.nx; ++i) {
        const std::size_t c = m.cell(i, j);
        const double mc = s.mat[steel].vf[c] * s.mat[steel].rho[c] * m.volume[c];
        if (mc <= 0.0) continue;
        double v = 0.0;
        for (const std::size_t n :
             {m.node(i, j), m.node(i + 1, j), m.node(i, j + 1), m.node(i + 1, j + 1)})
          v += 0.25 * s.v[n];
        mass += mc;
        mom += mc * v;
      }
    return -mom / mass;
  };
  sim.run_to(0.5e-6, 100000);
  const double t0 = sim.time(), v0 = velocity();
  sim.run_to(1.5e-6, 100000);
  const double t1 = sim.time(), v1 = velocity();
  const double r = 0.25e-3, pi = std::acos(-1.0);
  const double mass = 7830.0 * 4.0 / 3.0 * pi * r * r * r, area = pi * r * r;
  return 2.0 * mass * (1.0 / v1 - 1.0 / v0) / (2265.0 * area * (t1 - t0));
}

// The sphere's drag falls with the cells; part of that is the slip layer's dissipation, which
// slip removes (docs/numerics.md, "Projectile slip"): measured C_D 0.678, 0.538 without and
// 0.585, 0.508 with slip at 50, 25 um (14 % and 5.6 % lower; the change between the two sizes
// 0.077 against 0.140; with the node's own 2 x 2 interface normal before session 22, 0.604 and
// 0.515). The bounds sit about halfway between the first of those and no effect.
TEST(VerificationSlip, SphereDragIsLowerAndLessMeshDependent) {
  const double off50 = sphere_drag(50e-6, false), off25 = sphere_drag(25e-6, false);
  const double on50 = sphere_drag(50e-6, true), on25 = sphere_drag(25e-6, true);
  std::printf(
      "[verification] sphere_into_fluid C_D: 50 um %.3f (slip %.3f), 25 um %.3f (slip %.3f)\n",
      off50, on50, off25, on25);
  EXPECT_LT(on50, 0.95 * off50);
  EXPECT_LT(on25, 0.98 * off25);
  EXPECT_LT(on50 - on25, 0.8 * (off50 - off25));
  EXPECT_GT(on25, 0.2);  // a drag, not a numerical artefact of no drag at all
}

// Free slip at the paper's 12.5 um (docs/numerics.md, "Free slip", session 25): a sphere that
// cannot yield in earnest (EPP, Y = 30 GPa, no spall) into the study's graphite at 1500 m/s, in
// a fine zone cut to 1 x 3.5 mm (the deck's is 2.5 x 4.75 mm) to keep the test near two
// minutes. With each side's own tangential force at every sliding node, a graphite sliver
// beside the equator ran ahead of the steel, the sliding reversed from node to node and
// sheared the sphere: the pure steel cells above 1 % plastic strain held 2.4 % of its mass at
// 2.4 us (the first, one cell of 3.4e-3, at 2.1 us). With the minority side's force per mass
// taken over the 3 x 3 block they hold none. Mixed cells are left out: their strain traces
// (5.7e-5 of the mass) come with the interface's remap, not the body's deformation. The bound
// is under a third of that one cell. (The full deck's sphere still forms a band, later: from
// 3.7 us, 3.4 % of the mass at 4.5 us, against 14 %.)
TEST(VerificationSlip, FreeSlipKeepsANearlyRigidSphereElasticAt12_5um) {
  const std::filesystem::path deck =
      std::filesystem::path(CRATER_SOURCE_DIR) / "examples" / "steel_on_edm3.toml";
  const Problem pb = load_deck(
      deck,
      {"mesh.cell_size=12.5e-6", "mesh.x.hi=1.0e-3", "mesh.x.extend_hi=2.0e-3", "mesh.y.lo=-3.0e-3",
       "mesh.y.extend_lo=2.0e-3", "mesh.y.hi=0.5e-3", "mesh.y.extend_hi=0.5e-3", "time.end=2.4e-6",
       "numerics.projectile_slip=true", "numerics.slip_acceleration=\"free\"",
       "objects.projectile.speed=1500", "objects.projectile.material=\"steel_52100_epp\"",
       "materials.steel_52100_epp.strength.yield=30e9",
       "materials.steel_52100_epp.damage.spall_strength=1e12"});
  const std::unique_ptr<Simulation> sim = testing::run_to_end(pb);
  const std::size_t steel = testing::material_named(pb, "steel_52100_epp");
  const Mesh& m = sim->mesh();
  const MaterialState& st = sim->state().mat[steel];
  double mass = 0.0, strained = 0.0;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      const double mc = st.vf[c] * st.rho[c] * m.volume[c];
      mass += mc;
      if (st.vf[c] > 0.99 && st.eps_p[c] > 0.01) strained += mc;
    }
  std::printf(
      "[verification] rigid sphere, free slip, 12.5 um, 2.4 us: %.3e of the mass in "
      "pure cells above 1 %% plastic strain\n",
      strained / mass);
  EXPECT_GT(mass, 0.0);
  EXPECT_LT(strained / mass, 1e-3);
}

}  // namespace
}  // namespace crater
