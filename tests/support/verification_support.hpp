#pragma once
// Helpers of the deck-driven verification suite (tests/test_verification_*.cpp): loading the
// decks in examples/verification/, running them, and measuring errors against exact answers.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/simulation.hpp"
#include "support/exact_riemann.hpp"

namespace crater::testing {

// Loads examples/verification/<file> through the deck reader with --set style overrides.
Problem load_verification_deck(const std::string& file,
                               const std::vector<std::string>& overrides = {});

// Index of the material named `name` in the problem (0, void, if there is none).
std::size_t material_named(const Problem& problem, const std::string& name);

// The initial state of sphere_into_plate.toml (steel sphere over a dense graphite plate, RZ) and
// one of its cells, for unit tests that set a mixed cell's state by hand.
struct SteelGraphiteCell {
  Problem pb;
  State s;
  std::size_t c = 0, steel = 0, graphite = 0;
  SteelGraphiteCell();
};

// Runs a problem to its deck's end time and returns the simulation (not copyable, hence owned).
std::unique_ptr<Simulation> run_to_end(const Problem& problem);

// A verification deck run to its end time, with the totals it started from (the conservation
// and boundary-flow balances).
struct FinishedRun {
  Problem problem;
  std::unique_ptr<Simulation> sim;
  ConservedTotals initial, final;
};
FinishedRun run_verification_deck(const std::string& file,
                                  const std::vector<std::string>& overrides = {});

// ---- 1D strips (row j = 0 of an nx x 1 planar mesh) ----

// L1 density error sum |rho - rho_exact(x_i)| dx_i at time t, diaphragm at x0.
double l1_density_error(const Simulation& sim, const ExactRiemann& exact, double x0, double t);

// Mean cell pressure in the exact star region [tail, shock] at time t, leaving out `edge_cells`
// cells inside each of its ends (the smeared tail and shock) and the cells within
// `contact_cells` of the exact contact x0 + u* t. `cells_used` (optional) says how many remain.
double star_region_pressure(const Simulation& sim, const ExactRiemann& exact, double x0, double t,
                            int edge_cells, int contact_cells, int* cells_used = nullptr);

// The x where material `mat`'s volume fraction crosses 0.5 going down (rightmost crossing),
// linear between cell centres.
double fraction_crossing(const Simulation& sim, std::size_t mat);

// Outermost x where the node velocity u of row j = 0 crosses `level` (linear between nodes): the
// leading front of that level for waves running from a wall at x = 0 into the strip.
double velocity_front(const Simulation& sim, double level);

// The cell of row j = 0 whose x extent holds x (the last cell for x beyond the mesh).
std::size_t strip_cell_at(const Mesh& m, double x);

// ---- 2D ----

// Volume of material `mat` (sum vf V over the interior; RZ volumes are true 2 pi r volumes).
double material_volume(const Simulation& sim, std::size_t mat);

// Exact fraction of cell (i, j) inside the disc (planar) or sphere (RZ, centre on the axis) of
// centre (cx, cy), radius R: area (planar) or r-weighted volume (RZ) by quadrature of the chord.
double exact_disc_fraction(const Mesh& mesh, int i, int j, double cx, double cy, double R);

// Shape error sum |vf_mat - f_exact| V over the interior.
double shape_l1_error(const Simulation& sim, std::size_t mat, double cx, double cy, double R);

// Density along a ray from the origin: the cells of column i = 0 (the y axis), of row j = 0
// (the x axis) or of the diagonal i = j, as (distance of the cell centre, density) pairs.
enum class Ray { along_x, along_y, diagonal };
struct RayPoint {
  double R, rho;
};
std::vector<RayPoint> density_ray(const Simulation& sim, Ray ray);

// Outermost R where the density on a ray falls through `level` going outward (linear between
// cells); -1 if it never does.
double outermost_crossing(const std::vector<RayPoint>& ray, double level);
// R of the largest density on a ray.
double peak_radius(const std::vector<RayPoint>& ray);
// Mean density of the ray points with R in (r0, r1).
double mean_density(const std::vector<RayPoint>& ray, double r0, double r1);

}  // namespace crater::testing
