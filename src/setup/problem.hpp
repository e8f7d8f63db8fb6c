#pragma once
// A fully resolved, ready-to-run problem: what `setup` builds from a deck and the solver consumes.
#include <toml++/toml.h>

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "materials/eos/eos.hpp"
#include "materials/porosity/poreqst.hpp"
#include "materials/strength/strength.hpp"
#include "mesh/mesh.hpp"
#include "remap/interface_normal.hpp"
#include "state/state.hpp"

namespace crater {

struct Material {
  std::string name;  // "void" for index 0
  bool is_void = false;
  eos::Eos eos;  // unused for void
  // Solid materials carry a deviatoric stress limited by this model; fluids have none.
  std::optional<strength::Model> strength;
  // Damage (the paper's cavitation algorithm): when the first principal stress exceeds this, the
  // material's pressure and deviator are relaxed to zero, its damage becomes 1 and it carries no
  // tension afterwards. +inf: never.
  double spall_strength = std::numeric_limits<double>::infinity();
  // Porous solids (POREQST, materials/porosity/poreqst.hpp): the EOS above is then the dense
  // material's, and the pressure, yield and shear modulus follow the porous model.
  std::optional<porosity::Poreqst> porosity;
  // Provenance (materials/library.toml): a one-line description of the parameter set and a tag
  // per parameter (paper / literature / reconstructed), echoed into summary.json.
  std::string parameter_set;
  std::vector<std::pair<std::string, std::string>> tags;

  // The density an object of this material gets by default: the porous initial density, else
  // the EOS reference density (0 where the EOS has none, e.g. SESAME).
  [[nodiscard]] double default_density() const {
    return porosity ? porosity->rho0 : eos::reference_density(eos);
  }
};

enum class BoundaryKind { reflective, outflow, fixed_velocity, absorbing };
// Sides in the order x_lo (RZ: the axis), x_hi, y_lo, y_hi.
enum Side { x_lo = 0, x_hi = 1, y_lo = 2, y_hi = 3 };
// Their deck keys (boundaries.x_lo, ...), in that order.
inline constexpr const char* kSideNames[4] = {"x_lo", "x_hi", "y_lo", "y_hi"};
struct Boundary {
  BoundaryKind kind = BoundaryKind::reflective;
  double u = 0.0, v = 0.0;  // prescribed node velocity for fixed_velocity
};

struct TimeControls {
  double t_end = 1.0;
  double dt_initial = 0.0;  // 0: take the stability limit x dt_initial_fraction
  double dt_max = 1e30;
  double cfl = 0.5;        // fraction of the stability limit
  double dt_growth = 1.1;  // max ratio dt(n+1)/dt(n)
  long max_steps = 10000000;
};

enum class ExpansionLimiter { monotonic, oscillation };
// How the solids of a mixed cell share its deviatoric strain rate (lagrange/strain_partition.hpp).
enum class MixedStrain { equal, compliance, laminate };
enum class SolidStateRemap { limited, donor };

struct Numerics {
  double q_quadratic = 2.0;  // coefficient of rho (L div u)^2
  double q_linear = 0.1;     // coefficient of rho c L |div u|
  // Linear viscosity in expansion (a tension -rho c_e c du); 0 = compression only.
  double q_expansion = 0.0;
  // Limiter of the expansion term: the compressive one (monotonic: acts at every kink) or one
  // that acts only where the velocity jumps oscillate cell to cell (lagrange/viscosity.hpp).
  ExpansionLimiter q_expansion_limiter = ExpansionLimiter::monotonic;
  // The expansion coefficient in the band of cells within q_expansion_interface_cells of a
  // material interface (lagrange/interface_band.hpp); 0 = the band takes q_expansion too.
  double q_expansion_interface = 0.0;
  int q_expansion_interface_cells = 2;
  [[nodiscard]] bool expansion_viscosity() const {
    return q_expansion > 0.0 || q_expansion_interface > 0.0;
  }
  // Fractions below this are cleaned conservatively (mass and energy kept; the sliver's
  // volume changes material, so keep it small: 1e-9 keeps material volumes to ~1e-12).
  double vf_min = 1e-9;
  // A failed solid below this fraction of its reference density is dust: its volume becomes
  // void, its mass and energy go to the cell's largest other material (remap/cleanup.hpp).
  // Fluids and intact solids are never dust. 0 = off.
  double rho_min_fraction = 1e-3;
  MixedStrain mixed_strain = MixedStrain::equal;
  // How the remap moves a solid's plastic strain and rho_i: with the limited (van Leer)
  // correction that the specific energy gets, or as donor values (first order, crater before
  // session 19). The deviator and damage are donor values either way (remap/remap_cells.cpp).
  SolidStateRemap solid_state_remap = SolidStateRemap::limited;
  bool pressure_relaxation = true;  // relax mixed-cell pressures toward equilibrium
  // Failed solids stretched below their zero-pressure density open into void (cracks,
  // lagrange/crack_opening.hpp) instead of stretching as a continuum.
  bool crack_opening = false;
  bool kinetic_energy_fix = true;  // put the KE the momentum remap dissipates into heat
  // Frictionless slip between the projectile's materials (diagnostics.projectile_materials) and
  // the rest: nodes they share carry a second, tangential velocity, the two sides' relative
  // velocity, which the momentum remap carries with each side's own mass fluxes
  // (state/slip_velocity.hpp).
  bool projectile_slip = false;
  // With projectile_slip: "free" gives each side of a shared node its own tangential
  // acceleration from its own stresses (a frictionless contact in the Lagrange phase,
  // lagrange/free_slip.hpp); "shared" (false) gives both the node's acceleration.
  bool free_slip = false;
  // With free_slip: Coulomb friction coefficient of the sliding (0: frictionless).
  double slip_friction = 0.0;
  InterfaceMethod interface = InterfaceMethod::elvira;  // PLIC normal (remap/interface_normal.hpp)
  // RZ nodal forces: area-weighted (Wilkins; a = planar force / planar-area mass) or
  // volume-consistent (true face areas / true nodal mass). Identical in planar geometry.
  bool rz_area_weighted = false;
  // Artificial heat conduction in shocked single-material cells (lagrange/heat_conduction.hpp):
  // kappa = rho h (heat_linear c + heat_quadratic |du|); both 0 = off.
  double heat_linear = 0.0;
  double heat_quadratic = 0.0;
};

struct OutputControls {
  double snapshot_interval = 0.0;  // simulated seconds between field snapshots; 0: only start+end
  double history_interval = 0.0;   // 0: every step
  bool snapshots = true;
  double checkpoint_interval = 0.0;  // simulated seconds between checkpoints; 0: only at the end
};

// The impact diagnostics (src/diagnostics/, docs/diagnostics.md), resolved from the deck's
// [diagnostics] section and the object named `projectile`. Material indices into
// Problem::materials.
struct ImpactDiagnosticsControls {
  bool enabled = false;
  std::vector<int> projectile_materials;
  std::vector<int> target_materials;
  double surface = 0.0;              // y (z) of the original target surface (m)
  double projectile_diameter = 0.0;  // d_p (m)
  double fraction_threshold = 0.5;   // volume fraction that counts as "material present"
  double outline_fraction = 0.5;     // contour level of the projectile outline
  double crater_min_depth = 0.0;     // shallowest profile depth that counts as crater (m)
};

struct Problem {
  std::string name;
  Mesh mesh;
  std::vector<Material> materials;  // materials[0] is void
  std::array<Boundary, 4> boundaries;
  TimeControls time;
  Numerics numerics;
  OutputControls output;
  ImpactDiagnosticsControls diagnostics;
  State initial;         // fully initialised state at t = 0
  toml::table resolved;  // the fully resolved deck (defaults filled in), echoed by every run
};

}  // namespace crater
