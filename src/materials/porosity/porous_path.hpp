#pragma once
// One POREQST material point driven in uniaxial strain (no mesh), for `crater material`: confined
// (oedometric) compression to a chosen density, optional unloading to zero axial stress, and
// extension until pore re-opening or tensile failure (the paths of the paper's figures 1 and 5).
//
// Each step follows the solver's order: the deviator's hypo-elastic trial and radial return
// (strength/radial_return.hpp) with the porous shear modulus and yield of eq. (2.6) on the
// start-of-step intermediate surface; then the figure-4 pressure (poreqst.hpp) at the new density
// with S_min / S_max of the new deviator; the energy from the deviatoric and P dV work
// (trapezoidal pressure, predictor-corrector). Failure (cavitation) zeroes the stresses and sets
// damage = 1; damaged material carries no tension.
#include <vector>

#include "materials/eos/eos.hpp"
#include "materials/porosity/poreqst.hpp"
#include "materials/strength/radial_return.hpp"
#include "materials/strength/strength.hpp"

namespace crater::porosity {

enum class PorousPath {
  oedometric,  // confined compression to `density`, then (with `unload`) back to zero axial stress
  tension,     // extension from the current state until re-opening or failure
};

enum class Leg { load = 0, unload = 1, tension = 2 };

struct PorousPathOptions {
  PorousPath path = PorousPath::oedometric;
  // oedometric: the density the loading reaches (> rho0). tension: 0 starts from the virgin
  // state; a density > rho0 first loads to it and unloads to zero axial stress (figure 5).
  double density = 0.0;
  bool unload = false;  // oedometric: unload to zero axial stress after loading
  // Equal axial log-strain increments of the loading leg; unloading and tension use the same
  // increment (tension from the virgin state: 0.01 / steps).
  int steps = 1000;
  double rate = 1e5;  // axial strain rate |d eps_xx / dt|, 1/s (time column; the model's rate)
  double sie0 = 0.0;  // initial specific internal energy, J/kg
};

struct PorousPoint {
  Leg leg = Leg::load;
  double time = 0.0;
  double exx = 0.0;  // axial log strain (negative in compression), rho = rho0 exp(-exx)
  double rho = 0.0, rho_i = 0.0, sie = 0.0;
  double P = 0.0;  // pressure, Pa
  strength::StressDeviator s;
  double s_min = 0.0, s_max = 0.0;  // extreme principal deviatoric stresses
  double axial = 0.0;               // P - S_xx, the axial stress (compression positive)
  double first_principal = 0.0;     // largest principal stress of -P I + S (tension positive)
  double von_mises = 0.0;
  double yield = 0.0, shear_modulus = 0.0;  // Y_i, G_i (eq. 2.6) at the point's state
  double eps_p = 0.0;
  Branch branch = Branch::elastic;
  double damage = 0.0;
  double sigma_c = 0.0;  // compaction surface Sigma_c(rho) f(e), eq. (2.7)
  double sigma_o =
      0.0;  // re-opening curve -P_l (rho / rho_1) f(e), eq. (2.8) (P_l = 0 beyond eps_g)
};

// Integrates the path; the initial state first, then every step. An unloading leg ends on zero
// axial stress and a tension leg at its first re-opening or failure (the last increment of each
// refined by bisection so the end lands on the event): a tension leg's last two points are the
// state just before the event and the event itself. Throws std::invalid_argument on bad options
// or when a leg does not reach its end (e.g. no re-opening within 100 x steps increments).
std::vector<PorousPoint> integrate_porous_path(const Poreqst& m, const eos::Eos& dense,
                                               const strength::Model& model,
                                               const PorousPathOptions& opt);

}  // namespace crater::porosity
