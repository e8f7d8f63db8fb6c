#pragma once
// Elastic-perfectly plastic (H = 0) or linear hardening: Y = Y0 + H eps_p; constant G.
#include "materials/strength/strength_state.hpp"

namespace crater::strength {

struct ElasticPlastic {
  double G = 80e9;  // Pa
  double Y0 = 3e9;  // Pa
  double H = 0.0;   // Pa, hardening modulus

  [[nodiscard]] double yield(const StrengthState& s) const { return Y0 + H * s.eps_p; }
  [[nodiscard]] double shear_modulus(const StrengthState&) const { return G; }
};

}  // namespace crater::strength
