#pragma once
// The fixed Eulerian grid: a logically rectangular, non-uniform rectilinear mesh in planar (x, y)
// or axisymmetric (r, z) geometry. In RZ, "x" is the radius r (>= 0) and "y" the axis z.
//
// Storage uses NG ghost layers on every side so boundary conditions and the second-order remap
// stencils never branch on the index. Cell (i, j), i in [-NG, nx+NG), j in [-NG, ny+NG), lives at
// cell(i, j); node (i, j), i in [-NG, nx+NG], at node(i, j). Row-major with j slowest, so the
// interior of a cell array reshaped (ny, nx) is what the HDF5 output writes.
#include <cstddef>
#include <string>
#include <vector>

namespace crater {

enum class Geometry { planar, axisymmetric };

// Ghost layers: the momentum remap needs exact nodal masses one node beyond each boundary, so
// its mass fluxes (and their upwind stencils) reach four cells out.
inline constexpr int NG = 4;

// One direction of a stretched mesh (iSALE GRIDEXT style): a uniform fine zone [lo, hi] with
// spacing `cell_size`, optionally extended on either side by cells that grow geometrically by
// `ratio` each until `extend_lo` / `extend_hi` lengths are covered (last cell trimmed so the
// extension ends exactly at lo - extend_lo / hi + extend_hi).
struct AxisSpec {
  double lo = 0.0;
  double hi = 1.0;
  double cell_size = 0.01;
  double extend_lo = 0.0;
  double extend_hi = 0.0;
  double ratio = 1.05;
  double max_cell_size = 0.0;  // 0: unlimited
};

// Node coordinates of one axis from its spec (monotonic, first = lo - extend_lo).
std::vector<double> build_axis(const AxisSpec& spec);

struct Mesh {
  Geometry geometry = Geometry::planar;
  int nx = 0, ny = 0;  // interior cells
  int sx = 0, sy = 0;  // padded cell counts (nx + 2 NG); padded node counts are sx + 1, sy + 1

  // Padded coordinate arrays (ghost nodes mirror the interior spacing).
  std::vector<double> xn, yn;  // node coordinates: size sx + 1, sy + 1; xn[k] is node i = k - NG
  std::vector<double> dx, dy;  // cell widths: size sx, sy
  std::vector<double> xc, yc;  // cell centres (in RZ: plain midpoints)

  // Geometry factors, padded cell/face arrays.
  std::vector<double> volume;  // cell volume (RZ: per radian x 2 pi, i.e. the true volume)
  // Face areas, stored node-sized and indexed by node(i, j): area_x[node(i, j)] is the face normal
  // to x at x_node(i) spanning cell row j; area_y[node(i, j)] the face normal to y at y_node(j)
  // spanning cell column i. (RZ: 2 pi r dz and pi (r1^2 - r0^2).)
  std::vector<double> area_x;
  std::vector<double> area_y;

  Mesh() = default;
  Mesh(Geometry g, const std::vector<double>& x_nodes, const std::vector<double>& y_nodes);

  // Padded linear indices.
  [[nodiscard]] std::size_t cell(int i, int j) const {
    return static_cast<std::size_t>(j + NG) * static_cast<std::size_t>(sx) +
           static_cast<std::size_t>(i + NG);
  }
  struct CellIndex {
    int i, j;
  };
  // The (i, j) of padded cell index c, the inverse of cell(i, j) (ghosts give i or j < 0 or
  // >= nx, ny): for messages that name a cell found by a scan over the linear index.
  [[nodiscard]] CellIndex cell_ij(std::size_t c) const {
    const auto w = static_cast<std::size_t>(sx);
    return {static_cast<int>(c % w) - NG, static_cast<int>(c / w) - NG};
  }
  [[nodiscard]] std::size_t node(int i, int j) const {
    return static_cast<std::size_t>(j + NG) * static_cast<std::size_t>(sx + 1) +
           static_cast<std::size_t>(i + NG);
  }
  [[nodiscard]] std::size_t cell_count() const { return static_cast<std::size_t>(sx) * sy; }
  [[nodiscard]] std::size_t node_count() const {
    return static_cast<std::size_t>(sx + 1) * static_cast<std::size_t>(sy + 1);
  }
  [[nodiscard]] std::size_t interior_cells() const { return static_cast<std::size_t>(nx) * ny; }

  [[nodiscard]] double x_node(int i) const { return xn[static_cast<std::size_t>(i + NG)]; }
  [[nodiscard]] double y_node(int j) const { return yn[static_cast<std::size_t>(j + NG)]; }
  [[nodiscard]] double x_cell(int i) const { return xc[static_cast<std::size_t>(i + NG)]; }
  [[nodiscard]] double y_cell(int j) const { return yc[static_cast<std::size_t>(j + NG)]; }
  [[nodiscard]] double width_x(int i) const { return dx[static_cast<std::size_t>(i + NG)]; }
  [[nodiscard]] double width_y(int j) const { return dy[static_cast<std::size_t>(j + NG)]; }
  [[nodiscard]] bool axisymmetric() const { return geometry == Geometry::axisymmetric; }

  // Volume of the region x in [x0, x1], y in [y0, y1] (RZ: pi (x1^2 - x0^2)(y1 - y0)).
  [[nodiscard]] double box_volume(double x0, double x1, double y0, double y1) const;
  // Smallest interior cell width.
  [[nodiscard]] double min_width() const;
};

std::string to_string(Geometry g);

}  // namespace crater
