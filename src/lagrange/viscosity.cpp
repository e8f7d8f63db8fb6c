#include "lagrange/viscosity.hpp"

#include <algorithm>
#include <cmath>

#include "lagrange/cell_kinematics.hpp"

namespace crater {

namespace {

double limiter(double g_left, double g, double g_right) {
  if (g == 0.0) return 0.0;
  const double rl = g_left / g, rr = g_right / g;
  return std::max(0.0, std::min({1.0, 0.5 * (rl + rr), 2.0 * rl, 2.0 * rr}));
}

// Oscillation limiter of the expansion term: 1 (no viscosity) unless a neighbour's velocity
// gradient has the opposite sign, falling to 0 when it is as large and opposite (the cell-to-cell
// ringing of a sudden release). Kinks (a rarefaction's head and tail, r = 0) are left alone.
double oscillation_limiter(double g_left, double g, double g_right) {
  if (g == 0.0) return 0.0;
  const double rl = g_left / g, rr = g_right / g;
  return std::clamp(1.0 + std::min(rl, rr), 0.0, 1.0);
}

}  // namespace

void compute_viscosity(const Mesh& m, const State& s, const Numerics& num, Workspace& ws) {
  const auto& u = s.u;
  const auto& v = s.v;
  const double cq = num.q_quadratic, cl = num.q_linear;
  const bool expansion = num.expansion_viscosity();
  const bool band = num.q_expansion_interface > 0.0;
  const bool oscillation = num.q_expansion_limiter == ExpansionLimiter::oscillation;
  // psi of the compressive term (monotonic), or of the expansion term (monotonic or oscillation).
  auto cell_limiter = [&](double jump, double g_left, double g, double g_right) {
    return jump > 0.0 && oscillation ? oscillation_limiter(g_left, g, g_right)
                                     : limiter(g_left, g, g_right);
  };
  auto du = [&](int i, int j) { return velocity_jump_x(m, u, i, j); };
  auto dv = [&](int i, int j) { return velocity_jump_y(m, v, i, j); };
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j) {
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      ws.q_x[c] = 0.0;
      ws.q_y[c] = 0.0;
      const double rho = s.density[c];
      if (rho <= 0.0) continue;
      const double cs = s.soundspeed[c];
      const double ce = expansion_coefficient(num, ws, c, band);
      // Per unit rho (1 - psi): compression c_q du^2 + c_l c |du|; expansion -c_e c du (tension).
      auto viscous_pressure = [&](double jump) {
        return jump < 0.0 ? cq * jump * jump - cl * cs * jump : -ce * cs * jump;
      };
      // x direction
      const double ux = du(i, j);
      const double flux_x =
          m.area_x[m.node(i + 1, j)] * 0.5 * (u[m.node(i + 1, j)] + u[m.node(i + 1, j + 1)]) -
          m.area_x[m.node(i, j)] * 0.5 * (u[m.node(i, j)] + u[m.node(i, j + 1)]);
      if ((ux < 0.0 && flux_x < 0.0) || (expansion && ux > 0.0 && flux_x > 0.0)) {
        const double psi = cell_limiter(ux, du(i - 1, j) / m.width_x(i - 1), ux / m.width_x(i),
                                        du(i + 1, j) / m.width_x(i + 1));
        ws.q_x[c] = rho * (1.0 - psi) * viscous_pressure(ux);
      }
      const double vy = dv(i, j);
      const double flux_y =
          m.area_y[m.node(i, j + 1)] * 0.5 * (v[m.node(i, j + 1)] + v[m.node(i + 1, j + 1)]) -
          m.area_y[m.node(i, j)] * 0.5 * (v[m.node(i, j)] + v[m.node(i + 1, j)]);
      if ((vy < 0.0 && flux_y < 0.0) || (expansion && vy > 0.0 && flux_y > 0.0)) {
        const double psi = cell_limiter(vy, dv(i, j - 1) / m.width_y(j - 1), vy / m.width_y(j),
                                        dv(i, j + 1) / m.width_y(j + 1));
        ws.q_y[c] = rho * (1.0 - psi) * viscous_pressure(vy);
      }
    }
  }
}

}  // namespace crater
