#include "remap/plic.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace crater::plic {

namespace {

struct Vertex {
  double x, y;
};

// Polygon moments of the clipped rectangle: area and integral of x dA (shoelace formulas).
double polygon_measure(const std::array<Vertex, 8>& p, int n, bool rz) {
  double a = 0.0, mx = 0.0;
  // Edge k runs from vertex k to k + 1, the last back to vertex 0 (no `% n`: an integer
  // division per vertex was a visible share of the remap's PLIC time).
  for (int k = 0; k < n; ++k) {
    const Vertex& s = p[static_cast<std::size_t>(k)];
    const Vertex& e = p[static_cast<std::size_t>(k + 1 < n ? k + 1 : 0)];
    const double cross = s.x * e.y - e.x * s.y;
    a += cross;
    mx += (s.x + e.x) * cross;
  }
  if (rz) return 2.0 * std::numbers::pi * std::abs(mx / 6.0);
  return std::abs(0.5 * a);
}

}  // namespace

double rect_volume(const Rect& r, bool rz) {
  // |.|: ghost cells beyond the axis have x < 0 and are mirror images.
  if (rz) return std::numbers::pi * std::abs(r.x1 * r.x1 - r.x0 * r.x0) * (r.y1 - r.y0);
  return (r.x1 - r.x0) * (r.y1 - r.y0);
}

double cut_volume(const Rect& r, double nx, double ny, double cx, double cy, double d, bool rz) {
  const std::array<Vertex, 4> box{{{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}}};
  std::array<double, 4> g;
  bool all_in = true, all_out = true;
  for (std::size_t k = 0; k < 4; ++k) {
    g[k] = nx * (box[k].x - cx) + ny * (box[k].y - cy) - d;
    all_in = all_in && g[k] <= 0.0;
    all_out = all_out && g[k] > 0.0;
  }
  if (all_in) return rect_volume(r, rz);
  if (all_out) return 0.0;
  // Sutherland-Hodgman against one half-plane.
  std::array<Vertex, 8> out;  // only [0, n) is read: no zero fill
  int n = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t k1 = (k + 1) % 4;
    const bool in0 = g[k] <= 0.0, in1 = g[k1] <= 0.0;
    if (in0) out[static_cast<std::size_t>(n++)] = box[k];
    if (in0 != in1) {
      const double t = g[k] / (g[k] - g[k1]);
      out[static_cast<std::size_t>(n++)] = {box[k].x + t * (box[k1].x - box[k].x),
                                            box[k].y + t * (box[k1].y - box[k].y)};
    }
  }
  return n < 3 ? 0.0 : polygon_measure(out, n, rz);
}

double find_line_constant(const Rect& cell, double nx, double ny, double fraction, bool rz) {
  const double cx = 0.5 * (cell.x0 + cell.x1), cy = 0.5 * (cell.y0 + cell.y1);
  const double hx = 0.5 * (cell.x1 - cell.x0), hy = 0.5 * (cell.y1 - cell.y0);
  const double reach = std::abs(nx) * hx + std::abs(ny) * hy;
  const double target = fraction * rect_volume(cell, rz);
  // Illinois (modified regula falsi) on the monotone cut volume V(d) - target.
  double a = -reach, b = reach;
  double fa = -target, fb = rect_volume(cell, rz) - target;
  double d = 0.0;
  int side = 0;
  const double tol = 1e-14 * rect_volume(cell, rz);
  for (int it = 0; it < 100; ++it) {
    d = (a * fb - b * fa) / (fb - fa);
    const double fd = cut_volume(cell, nx, ny, cx, cy, d, rz) - target;
    if (std::abs(fd) <= tol || (b - a) <= 1e-15 * reach) break;
    if ((fd > 0.0) == (fb > 0.0)) {
      b = d;
      fb = fd;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = d;
      fa = fd;
      if (side == 1) fb *= 0.5;
      side = 1;
    }
  }
  return d;
}

}  // namespace crater::plic
