#pragma once
// Strength models: yield stress Y and shear modulus G of a material from its local state
// (DESIGN §4). Each model is a small value type; `Model` is a std::variant so the stress update
// dispatches once per material. A material without strength (a fluid) has no model.
#include <variant>

#include "materials/strength/elastic_plastic.hpp"
#include "materials/strength/johnson_cook.hpp"
#include "materials/strength/pressure_dependent.hpp"
#include "materials/strength/strength_state.hpp"

namespace crater::strength {

using Model = std::variant<ElasticPlastic, JohnsonCook, PressureDependent>;

inline double yield_stress(const Model& m, const StrengthState& s) {
  return std::visit([&](const auto& x) { return x.yield(s); }, m);
}
inline double shear_modulus(const Model& m, const StrengthState& s) {
  return std::visit([&](const auto& x) { return x.shear_modulus(s); }, m);
}

// Whether a model reads the temperature (only Johnson-Cook's thermal factor does), so callers
// can skip computing it for the others.
inline bool uses_temperature(const Model& m) {
  return std::holds_alternative<JohnsonCook>(m);
}

// The energy softening f(e) a model applies to its yield and shear modulus (eq. 2.3); 1 for
// models without one.
inline double softening(const Model& m, double sie) {
  if (const auto* pd = std::get_if<PressureDependent>(&m)) return pd->softening(sie);
  return 1.0;
}

}  // namespace crater::strength
