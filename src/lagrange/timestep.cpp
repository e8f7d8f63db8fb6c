#include "lagrange/timestep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lagrange/cell_kinematics.hpp"
#include "lagrange/viscosity.hpp"

namespace crater {

TimestepLimit stable_timestep(const Mesh& m, const State& s, const Workspace& ws,
                              const Numerics& num) {
  const bool expansion = num.expansion_viscosity();
  const bool band = num.q_expansion_interface > 0.0;
  double best = std::numeric_limits<double>::max();
  long where = -1;
#pragma omp parallel
  {
    double local = std::numeric_limits<double>::max();
    long lw = -1;
#pragma omp for schedule(static) nowait
    for (int j = 0; j < m.ny; ++j) {
      for (int i = 0; i < m.nx; ++i) {
        const std::size_t c = m.cell(i, j);
        const double rho = s.density[c];
        if (rho <= 0.0) continue;
        // |q|: the expansion viscosity is a tension, and its diffusive limit counts the same.
        const double c2 = s.soundspeed[c] * s.soundspeed[c] +
                          2.0 * (std::abs(ws.q_x[c]) + std::abs(ws.q_y[c])) / rho;
        double ce = std::sqrt(c2);
        if (expansion) {
          const double a = expansion_coefficient(num, ws, c, band) * s.soundspeed[c];
          ce = a + std::sqrt(a * a + c2);
        }
        double umax = 0.0, vmax = 0.0;
        for (const std::size_t n :
             {m.node(i, j), m.node(i + 1, j), m.node(i, j + 1), m.node(i + 1, j + 1)}) {
          umax = std::max(umax, std::abs(s.u[n]));
          vmax = std::max(vmax, std::abs(s.v[n]));
        }
        double dt =
            std::min(m.width_x(i) / (ce + umax + 1e-300), m.width_y(j) / (ce + vmax + 1e-300));
        // Divergence bound: relative volume change at most 0.2 x CFL per step.
        const double ux = velocity_jump_x(m, s.u, i, j);
        const double vy = velocity_jump_y(m, s.v, i, j);
        const double div = std::abs(ux) / m.width_x(i) + std::abs(vy) / m.width_y(j);
        if (div > 0.0) dt = std::min(dt, 0.2 / div);
        if (dt < local) {
          local = dt;
          lw = static_cast<long>(j) * m.nx + i;
        }
      }
    }
#pragma omp critical
    if (local < best || (local == best && lw < where)) {
      best = local;
      where = lw;
    }
  }
  if (where < 0) return {std::numeric_limits<double>::max(), -1, -1};
  return {best, static_cast<int>(where % m.nx), static_cast<int>(where / m.nx)};
}

}  // namespace crater
