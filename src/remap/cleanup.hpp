#pragma once
// Clean-up after the remap, two kinds of material that have no meaningful state left:
//  - tiny volume fractions (below numerics.vf_min): a sliver's volume goes to the cell's
//    dominant material, and a non-void sliver's mass and energy with it, so mass and energy are
//    unchanged;
//  - dust: a failed solid whose density has fallen below numerics.rho_min_fraction of its
//    reference density (its zero sound speed let it take a cell's whole opening, step after
//    step): its volume becomes void and its mass and energy go to the cell's largest other
//    material, so the cell's pressure state is not disturbed. Fluids and intact solids are never
//    dust (a gas behind a blast legitimately tends to zero density).
// The exception is matter in a cell that is otherwise void: such a sliver or dust is discarded
// (its mass, at most vf_min or rho_min_fraction of a full cell's, shows in the mass error).
#include "setup/problem.hpp"

namespace crater {

void clean_small_fractions(const Problem& problem, State& s);

}  // namespace crater
