#pragma once
// Cracks as void (DESIGN §3 departure, docs/numerics.md "Cracks"): a failed solid (damage >= 1/2,
// no tension) that the Lagrange step has pulled below the density at which its pressure is zero
// returns to that density at the same specific energy, and the volume it gives up becomes void in
// its cell. Mass and energy are unchanged: the failed material's pressure is already zero there
// (material_response.hpp clamps it), so the volume it hands over does no work. This is what CTH
// does in fractured cells; without it a failed solid stretches as a continuum of ever lower
// density, which the remap mixes back with intact material, and its 4 G / (3 rho) shear term sets
// a tiny time step (docs/study_history.md, session 7).
#include <cstddef>

#include "setup/problem.hpp"
#include "state/state.hpp"

namespace crater {

// The density at which material `mat` (a solid) has zero pressure at specific energy `sie`:
// for a porous solid, its intermediate surface's rho_i / T_f (eq. 2.5 with P_i = 0); otherwise
// the root of the EOS p(rho, sie) = 0 above `rho_hint` (bisection; `rho_hint` itself where the
// EOS is not in tension there). 0 where the EOS stays in tension up to 1e5 x the reference
// density: such material never opens.
[[nodiscard]] double zero_pressure_density(const Material& mat, const MaterialState& ms,
                                           std::size_t c, double rho_hint);

// Opens every failed solid below its zero-pressure density into void, cell by cell (interior
// cells only; the remap and ghost fill follow). Returns the number of material cells opened.
long open_cracks(const Problem& problem, State& s);

}  // namespace crater
