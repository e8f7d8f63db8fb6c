#pragma once
// Level lines of a field sampled on a rectilinear lattice of points (marching squares, linear
// interpolation along the lattice edges), chained into polylines.
#include <cstddef>
#include <vector>

namespace crater::diagnostics {

struct Polyline {
  std::vector<double> x, y;
  bool closed = false;  // closed loops repeat their first point at the end
};

// Lattice point (a, b) is at (xs[a], ys[b]) with value f[b * xs.size() + a]; xs and ys strictly
// increasing. A point counts as inside where f >= level (a NaN is outside). Saddle squares
// are resolved by the mean of their four corners. Each crossing edge is shared by the (up to
// two) squares beside it, so the polylines join exactly; a lattice point exactly at the level
// gives one point, not one per edge through it.
[[nodiscard]] std::vector<Polyline> contour_lines(const std::vector<double>& xs,
                                                  const std::vector<double>& ys,
                                                  const std::vector<double>& f, double level);

}  // namespace crater::diagnostics
