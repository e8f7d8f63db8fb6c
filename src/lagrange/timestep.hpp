#pragma once
// Stable time step: CFL on the longitudinal sound speed plus flow speed, with the artificial
// viscosity's contribution (c_eff^2 = c^2 + 2 q / rho) and a bound on the relative volume
// change per step. With expansion viscosity on (numerics.q_expansion, q_expansion_interface) the
// linear term is a velocity diffusion of coefficient c_e c h whatever the jump's size, so the
// speed becomes c_e c + sqrt((c_e c)^2 + c_eff^2) (Wilkins 1980, the linear-viscosity bound).
#include "core/workspace.hpp"
#include "setup/problem.hpp"

namespace crater {

struct TimestepLimit {
  double dt;
  int i, j;  // limiting cell
};

// The stability limit (before the CFL factor and growth bound are applied).
TimestepLimit stable_timestep(const Mesh& mesh, const State& s, const Workspace& ws,
                              const Numerics& num);

}  // namespace crater
