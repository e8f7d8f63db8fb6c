#include "setup/boundary_advice.hpp"

#include <fmt/format.h>

namespace crater {

std::vector<std::string> boundary_advice(const Problem& p) {
  const Mesh& m = p.mesh;
  std::vector<std::string> out;
  for (int side = 0; side < 4; ++side) {
    if (p.boundaries[static_cast<std::size_t>(side)].kind != BoundaryKind::outflow) continue;
    const bool is_x = side == x_lo || side == x_hi;
    const int along = is_x ? m.ny : m.nx;
    const int at = side == x_lo || side == y_lo ? 0 : (is_x ? m.nx - 1 : m.ny - 1);
    for (std::size_t k = 1; k < p.materials.size(); ++k) {
      if (!p.materials[k].strength) continue;
      bool touches = false;
      for (int a = 0; a < along && !touches; ++a)
        touches = p.initial.mat[k].vf[is_x ? m.cell(at, a) : m.cell(a, at)] > 0.0;
      if (!touches) continue;
      out.push_back(fmt::format(
          "note: boundaries.{} = \"outflow\" touches the solid '{}': a solid's waves reflect off "
          "an outflow side and the material beyond it drifts; \"absorbing\" lets them leave "
          "(docs/numerics.md, \"Boundaries\")",
          kSideNames[side], p.materials[k].name));
      break;
    }
  }
  return out;
}

}  // namespace crater
