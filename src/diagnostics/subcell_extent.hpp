#pragma once
// The sub-cell rule that places the edge of a material inside a line of cells (a column or a
// row), shared by the penetration depth, the crater profile and the projectile's size.
//
// The edge cell is the outermost cell whose fraction reaches the threshold. The material of that
// cell and of its outer neighbour (whose fraction is below the threshold) is stacked against the
// edge cell's inner face: edge = inner face + f_edge * w_edge + f_next * w_next, in the measure
// in which a volume fraction is a length fraction (y, planar x: the coordinate; RZ radius: r^2,
// since an RZ cell's volume is proportional to r1^2 - r0^2). For a flat interface normal to the
// line this is exact whichever of the two cells the interface lies in; for a slanted one the
// error is below one cell.
#include <cmath>

namespace crater::diagnostics {

// Edge position going outward from `inner_face` (the edge cell's face on the material side) by
// `sign` (+1: towards larger coordinate, -1: smaller), with `f_edge` / `w_edge` the edge cell's
// fraction and width and `f_next` / `w_next` those of the next cell outward (0 width at the end
// of the mesh). Planar measure (y, or x in planar geometry).
inline double stacked_edge(double inner_face, double sign, double f_edge, double w_edge,
                           double f_next, double w_next) {
  return inner_face + sign * (f_edge * w_edge + f_next * w_next);
}

// The same outward in radius (RZ): the material fills r^2 from the edge cell's inner face r0;
// r1 is its outer face and r2 the next cell's outer face.
inline double stacked_edge_radial(double r0, double r1, double r2, double f_edge, double f_next) {
  const double a = r0 * r0 + f_edge * (r1 * r1 - r0 * r0) + f_next * (r2 * r2 - r1 * r1);
  return std::sqrt(a > 0.0 ? a : 0.0);
}

}  // namespace crater::diagnostics
