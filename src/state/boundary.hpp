#pragma once
// Ghost-layer fills that impose the boundary conditions (DESIGN §3): symmetry axis and
// free-slip wall (mirror images, normal velocity reversed), outflow/transmissive (zero-gradient
// copies), absorbing (zero-gradient ghosts; the boundary nodes move under their own forces and a
// dashpot, lagrange/absorbing_boundary.hpp) and fixed velocity (boundary nodes prescribed, cells
// zero-gradient).
#include <array>
#include <vector>

#include "mesh/mesh.hpp"
#include "setup/problem.hpp"

namespace crater {

using Boundaries = std::array<Boundary, 4>;

// Fills the ghost cells of one cell-centred scalar (even parity under reflection).
void fill_cell_ghosts(const Mesh& mesh, const Boundaries& bc, std::vector<double>& a);
// Same for a cell array whose sign flips under reflection across the x (odd_x) or y (odd_y)
// boundaries (e.g. a shear stress component).
void fill_cell_ghosts(const Mesh& mesh, const Boundaries& bc, std::vector<double>& a, bool odd_x,
                      bool odd_y);
// Imposes the node conditions on (u, v): boundary nodes of walls get zero normal velocity,
// fixed-velocity nodes their value; ghost nodes mirror (walls) or copy (outflow, fixed).
void apply_node_boundaries(const Mesh& mesh, const Boundaries& bc, std::vector<double>& u,
                           std::vector<double>& v);
// The ghost nodes alone, from the boundary and interior nodes as they are (mirrors at walls,
// copies of the boundary node elsewhere).
void fill_ghost_velocities(const Mesh& mesh, const Boundaries& bc, std::vector<double>& u,
                           std::vector<double>& v);

}  // namespace crater
