#pragma once
// The band of cells near a material interface, where numerics.q_expansion_interface replaces
// numerics.q_expansion (lagrange/viscosity.hpp). An interface cell holds more than one material
// (void counts as one) or a dominant material other than one of its face neighbours'; the band is
// every cell within `width` cells of one (in i and in j, a square neighbourhood).
//
// Why: at a sudden release against a much softer medium (a stiff liquid against a light gas or
// void) the staggered scheme's interface node overshoots the star velocity for the first few
// cell-crossing times and the liquid beside it goes into tension; a Godunov nodal solver damps
// that with the acoustic impedance rho c |du| on both sides, in expansion as in compression. The
// band applies that damping where the impedance jump is, without smearing the rarefaction fan
// elsewhere.
#include <cstdint>
#include <vector>

#include "mesh/mesh.hpp"
#include "state/state.hpp"

namespace crater {

// band[c] = 1 for cells of the band, 0 elsewhere (cell-sized, ghosts 0). `dominant` and `scratch`
// are cell-sized work arrays (no allocation when they already have the size).
void mark_interface_band(const Mesh& mesh, const State& s, int width,
                         std::vector<std::uint8_t>& band, std::vector<signed char>& dominant,
                         std::vector<std::uint8_t>& scratch);

}  // namespace crater
