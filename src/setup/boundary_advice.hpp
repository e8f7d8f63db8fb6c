#pragma once
// Advice on a deck's boundaries that is not an error: an outflow side with a solid along it.
// Outflow nodes copy their interior neighbour's velocity, which holds nothing back in a solid,
// so its waves reflect whole and the material beyond drifts back in (docs/numerics.md,
// "Boundaries"); `absorbing` is the side a half-space wants.
#include <string>
#include <vector>

#include "setup/problem.hpp"

namespace crater {

// One line per outflow side whose boundary cells hold a material with strength at t = 0.
[[nodiscard]] std::vector<std::string> boundary_advice(const Problem& problem);

}  // namespace crater
