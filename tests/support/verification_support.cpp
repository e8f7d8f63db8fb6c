#include "support/verification_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include "setup/deck.hpp"

namespace crater::testing {

Problem load_verification_deck(const std::string& file, const std::vector<std::string>& overrides) {
  const std::filesystem::path path =
      std::filesystem::path(CRATER_SOURCE_DIR) / "examples" / "verification" / file;
  return load_deck(path, overrides);
}

std::size_t material_named(const Problem& problem, const std::string& name) {
  for (std::size_t k = 0; k < problem.materials.size(); ++k)
    if (problem.materials[k].name == name) return k;
  return 0;
}

SteelGraphiteCell::SteelGraphiteCell() : pb(load_verification_deck("sphere_into_plate.toml")) {
  Simulation sim(pb);
  s = sim.state();
  steel = material_named(pb, "steel");
  graphite = material_named(pb, "graphite");
  c = pb.mesh.cell(10, 10);
}

std::unique_ptr<Simulation> run_to_end(const Problem& problem) {
  auto sim = std::make_unique<Simulation>(problem);
  sim->run_to(problem.time.t_end, problem.time.max_steps);
  return sim;
}

FinishedRun run_verification_deck(const std::string& file,
                                  const std::vector<std::string>& overrides) {
  FinishedRun r{load_verification_deck(file, overrides), nullptr, {}, {}};
  r.sim = std::make_unique<Simulation>(r.problem);
  r.initial = r.sim->totals();
  r.sim->run_to(r.problem.time.t_end, r.problem.time.max_steps);
  r.final = r.sim->totals();
  return r;
}

double l1_density_error(const Simulation& sim, const ExactRiemann& exact, double x0, double t) {
  const Mesh& m = sim.mesh();
  double l1 = 0.0;
  for (int i = 0; i < m.nx; ++i) {
    const double rho = sim.state().density[m.cell(i, 0)];
    l1 += std::abs(rho - exact.sample((m.x_cell(i) - x0) / t).rho) * m.width_x(i);
  }
  return l1;
}

double star_region_pressure(const Simulation& sim, const ExactRiemann& exact, double x0, double t,
                            int edge_cells, int contact_cells, int* cells_used) {
  const Mesh& m = sim.mesh();
  // Star cells: where the exact pressure is p* (to round-off of the exact solver).
  std::vector<int> star;
  for (int i = 0; i < m.nx; ++i)
    if (std::abs(exact.sample((m.x_cell(i) - x0) / t).p - exact.p_star()) <=
        1e-9 * std::abs(exact.p_star()))
      star.push_back(i);
  const double x_contact = x0 + exact.u_star() * t;
  double sum = 0.0;
  int n = 0;
  if (static_cast<int>(star.size()) > 2 * edge_cells) {
    const int first = star.front() + edge_cells, last = star.back() - edge_cells;
    for (int i = first; i <= last; ++i) {
      if (std::abs(m.x_cell(i) - x_contact) < (contact_cells + 0.5) * m.width_x(i)) continue;
      sum += sim.state().pressure[m.cell(i, 0)];
      ++n;
    }
  }
  if (cells_used) *cells_used = n;
  return n > 0 ? sum / n : std::nan("");
}

double fraction_crossing(const Simulation& sim, std::size_t mat) {
  const Mesh& m = sim.mesh();
  const auto& vf = sim.state().mat[mat].vf;
  for (int i = m.nx - 2; i >= 0; --i) {
    const double a = vf[m.cell(i, 0)], b = vf[m.cell(i + 1, 0)];
    if (a >= 0.5 && b < 0.5)
      return m.x_cell(i) + (a - 0.5) / (a - b) * (m.x_cell(i + 1) - m.x_cell(i));
  }
  return std::nan("");
}

double material_volume(const Simulation& sim, std::size_t mat) {
  const Mesh& m = sim.mesh();
  double v = 0.0;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i)
      v += sim.state().mat[mat].vf[m.cell(i, j)] * m.volume[m.cell(i, j)];
  return v;
}

namespace {

// Length of [y0, y1] inside the disc's chord at abscissa x.
double chord_in(double x, double y0, double y1, double cx, double cy, double R) {
  const double d2 = R * R - (x - cx) * (x - cx);
  if (d2 <= 0.0) return 0.0;
  const double s = std::sqrt(d2);
  return std::max(0.0, std::min(y1, cy + s) - std::max(y0, cy - s));
}

}  // namespace

double exact_disc_fraction(const Mesh& mesh, int i, int j, double cx, double cy, double R) {
  const double x0 = mesh.x_node(i), x1 = mesh.x_node(i + 1);
  const double y0 = mesh.y_node(j), y1 = mesh.y_node(j + 1);
  // Whole cell inside (all corners inside a convex shape) or outside (nearest point outside).
  bool all_in = true;
  for (double x : {x0, x1})
    for (double y : {y0, y1}) all_in = all_in && (x - cx) * (x - cx) + (y - cy) * (y - cy) <= R * R;
  if (all_in) return 1.0;
  const double nx = std::clamp(cx, x0, x1), ny = std::clamp(cy, y0, y1);
  if ((nx - cx) * (nx - cx) + (ny - cy) * (ny - cy) >= R * R) return 0.0;

  // The integrand chord(x) (times r in RZ) is smooth between these breakpoints: where the
  // circle crosses y = y0, y = y1, and its left/right extremes.
  std::vector<double> bp{x0, x1};
  for (double y : {y0, y1}) {
    const double d2 = R * R - (y - cy) * (y - cy);
    if (d2 > 0.0)
      for (double x : {cx - std::sqrt(d2), cx + std::sqrt(d2)}) bp.push_back(x);
  }
  bp.push_back(cx - R);
  bp.push_back(cx + R);
  std::sort(bp.begin(), bp.end());
  // 3-point Gauss-Legendre on 256 sub-intervals of each smooth piece.
  static constexpr std::array<double, 3> gx{-0.7745966692414834, 0.0, 0.7745966692414834};
  static constexpr std::array<double, 3> gw{5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const bool rz = mesh.axisymmetric();
  double integral = 0.0;
  for (std::size_t k = 0; k + 1 < bp.size(); ++k) {
    const double a = std::max(bp[k], x0), b = std::min(bp[k + 1], x1);
    if (!(b > a)) continue;
    constexpr int pieces = 256;
    const double w = (b - a) / pieces;
    for (int p = 0; p < pieces; ++p) {
      const double mid = a + (p + 0.5) * w;
      for (std::size_t g = 0; g < 3; ++g) {
        const double x = mid + 0.5 * w * gx[g];
        integral += 0.5 * w * gw[g] * chord_in(x, y0, y1, cx, cy, R) * (rz ? x : 1.0);
      }
    }
  }
  const double full = rz ? 0.5 * (x1 * x1 - x0 * x0) * (y1 - y0) : (x1 - x0) * (y1 - y0);
  return std::clamp(integral / full, 0.0, 1.0);
}

double shape_l1_error(const Simulation& sim, std::size_t mat, double cx, double cy, double R) {
  const Mesh& m = sim.mesh();
  double e = 0.0;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      e += std::abs(sim.state().mat[mat].vf[c] - exact_disc_fraction(m, i, j, cx, cy, R)) *
           m.volume[c];
    }
  return e;
}

std::vector<RayPoint> density_ray(const Simulation& sim, Ray ray) {
  const Mesh& m = sim.mesh();
  std::vector<RayPoint> out;
  const int n = ray == Ray::along_x ? m.nx : ray == Ray::along_y ? m.ny : std::min(m.nx, m.ny);
  for (int k = 0; k < n; ++k) {
    const int i = ray == Ray::along_y ? 0 : k;
    const int j = ray == Ray::along_x ? 0 : k;
    out.push_back({std::hypot(m.x_cell(i), m.y_cell(j)), sim.state().density[m.cell(i, j)]});
  }
  return out;
}

double outermost_crossing(const std::vector<RayPoint>& ray, double level) {
  for (std::size_t k = ray.size() - 1; k-- > 0;) {
    const RayPoint a = ray[k], b = ray[k + 1];
    if (a.rho >= level && b.rho < level)
      return a.R + (a.rho - level) / (a.rho - b.rho) * (b.R - a.R);
  }
  return -1.0;
}

double peak_radius(const std::vector<RayPoint>& ray) {
  return std::max_element(ray.begin(), ray.end(),
                          [](const RayPoint& a, const RayPoint& b) { return a.rho < b.rho; })
      ->R;
}

double mean_density(const std::vector<RayPoint>& ray, double r0, double r1) {
  double s = 0.0;
  int n = 0;
  for (const auto& p : ray)
    if (p.R > r0 && p.R < r1) s += p.rho, ++n;
  return n > 0 ? s / n : std::nan("");
}

double velocity_front(const Simulation& sim, double level) {
  const Mesh& m = sim.mesh();
  const auto& u = sim.state().u;
  double x = 0.0;
  for (int i = 0; i < m.nx; ++i) {
    const double a = u[m.node(i, 0)], b = u[m.node(i + 1, 0)];
    if ((a - level) * (b - level) <= 0.0 && a != b)
      x = m.x_node(i) + (level - a) / (b - a) * (m.x_node(i + 1) - m.x_node(i));
  }
  return x;
}

std::size_t strip_cell_at(const Mesh& m, double x) {
  int i = 0;
  while (i + 1 < m.nx && m.x_node(i + 1) < x) ++i;
  return m.cell(i, 0);
}

}  // namespace crater::testing
