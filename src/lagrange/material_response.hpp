#pragma once
// The response of one material in one cell from its state: pressure and sound speed (the EOS, or
// POREQST for porous solids, with the no-tension rule of damaged material), and the shear modulus
// and yield stress its strength model gives (eq. 2.6 on a porous solid's intermediate surface).
// Every place that needs a material's pressure or moduli calls these, so the porous and damaged
// cases are handled once.
#include <algorithm>
#include <cstddef>

#include "materials/strength/radial_return.hpp"
#include "setup/problem.hpp"

namespace crater {

// POREQST at (rho, sie) with the cell's rho_i, deviator, plastic strain and damage; commits
// nothing (the caller decides whether to keep rho_i and the failure).
inline porosity::Result porous_response(const Material& mat, const MaterialState& ms, std::size_t c,
                                        double rho, double sie) {
  const auto ext = strength::deviator_extremes({ms.sxx[c], ms.syy[c], ms.sxy[c]});
  return porosity::evaluate(*mat.porosity, mat.eos, rho, sie, ms.rho_i[c], ext.min, ext.max,
                            ms.eps_p[c], is_failed(ms.damage[c]));
}

// Pressure and squared sound speed of material `mat` in cell c at (rho, sie).
inline eos::Point material_response(const Material& mat, const MaterialState& ms, std::size_t c,
                                    double rho, double sie) {
  if (mat.porosity) {
    const porosity::Result r = porous_response(mat, ms, c, rho, sie);
    return {r.p, r.c2};
  }
  eos::Point pt = eos::evaluate(mat.eos, rho, sie);
  // Damaged material carries no tension (the paper's cavitation algorithm).
  if (ms.has_strength() && is_failed(ms.damage[c])) pt.p = std::max(pt.p, 0.0);
  return pt;
}

struct Moduli {
  double G = 0.0;  // shear modulus, Pa
  double Y = 0.0;  // yield stress, Pa
};

inline strength::StrengthState strength_state(const Material& mat, const MaterialState& ms,
                                              std::size_t c, double rate) {
  strength::StrengthState st;
  st.eps_p = ms.has_strength() ? ms.eps_p[c] : 0.0;  // setup evaluates before solids exist
  st.eps_rate = rate;
  st.p = ms.p[c];
  st.sie = ms.sie[c];
  // Left at its default where the model does not read it (it is called per cell and phase).
  if (strength::uses_temperature(*mat.strength))
    st.T = eos::temperature(mat.eos, ms.rho[c], ms.sie[c]);
  return st;
}

// A porous solid's value on its intermediate surface (eq. 2.6) from the dense one, with the
// model's softening f at the cell's energy.
inline double porous_value(const Material& mat, const MaterialState& ms, std::size_t c,
                           double dense, double virgin, double f) {
  if (!mat.porosity || !ms.has_strength()) return dense;
  return porosity::porous_modulus(*mat.porosity, dense, f, virgin, ms.rho_i[c]);
}
inline double porous_value(const Material& mat, const MaterialState& ms, std::size_t c,
                           double dense, double virgin) {
  if (!mat.porosity || !ms.has_strength()) return dense;
  return porous_value(mat, ms, c, dense, virgin, strength::softening(*mat.strength, ms.sie[c]));
}

// Shear modulus of solid `mat` in cell c (the time step's longitudinal sound speed).
inline double material_shear_modulus(const Material& mat, const MaterialState& ms, std::size_t c) {
  const double G = strength::shear_modulus(*mat.strength, strength_state(mat, ms, c, 0.0));
  return mat.porosity ? porous_value(mat, ms, c, G, mat.porosity->G0) : G;
}

// Shear modulus and yield of solid `mat` in cell c at equivalent strain rate `rate`; porous
// solids on their intermediate surface (eq. 2.6, with G0 and Y0 of the virgin material).
inline Moduli material_moduli(const Material& mat, const MaterialState& ms, std::size_t c,
                              double rate) {
  const strength::StrengthState st = strength_state(mat, ms, c, rate);
  Moduli md{strength::shear_modulus(*mat.strength, st), strength::yield_stress(*mat.strength, st)};
  if (mat.porosity && ms.has_strength()) {
    const double f = strength::softening(*mat.strength, ms.sie[c]);  // once for both
    md.G = porous_value(mat, ms, c, md.G, mat.porosity->G0, f);
    md.Y = porous_value(mat, ms, c, md.Y, mat.porosity->Y0, f);
  }
  return md;
}

}  // namespace crater
