#pragma once
// Hand-built impact states for the diagnostics tests: an RZ mesh (uniform fine zone around the
// impact, stretched beyond it), materials void / steel (projectile) / graphite (target), both
// solids, and helpers that set volume fractions from shapes. No time stepping.
#include <functional>

#include "setup/problem.hpp"

namespace crater::testing {

inline constexpr int kSteel = 1;
inline constexpr int kGraphite = 2;

struct ImpactScene {
  Mesh mesh;
  State state;
  ImpactDiagnosticsControls controls;
  double h = 0.0;  // fine-zone cell size (m)

  [[nodiscard]] double& vf(int mat, int i, int j) {
    return state.mat[static_cast<std::size_t>(mat)].vf[mesh.cell(i, j)];
  }
  [[nodiscard]] double& damage(int mat, int i, int j) {
    return state.mat[static_cast<std::size_t>(mat)].damage[mesh.cell(i, j)];
  }
};

// Fine zone r in [0, 1 mm], z in [-1 mm, 0.5 mm] with cells of h = 25 um, stretched by 10 % per
// cell for 0.5 mm beyond r = 1 mm and below z = -1 mm. Everything void; controls: steel the
// projectile, graphite the target, surface 0, d_p 0.5 mm, threshold 0.5, min depth h.
ImpactScene make_impact_scene();

// Fraction of cell (i, j)'s true volume inside the box [x0, x1] x [y0, y1] (exact).
double box_fraction(const Mesh& m, int i, int j, double x0, double x1, double y0, double y1);

// Fraction of cell (i, j)'s true volume where `inside(x, y)`, from n x n sub-cell midpoints
// (r-weighted in RZ).
double sampled_fraction(const Mesh& m, int i, int j,
                        const std::function<bool(double, double)>& inside, int n = 32);

// The interior column / row whose cell contains x / y.
int column_at(const Mesh& m, double x);
int row_at(const Mesh& m, double y);

// Sets every material's density to its reference where present (steel 7830, graphite 2265) and
// void to whatever the other fractions leave.
void finish_scene(ImpactScene& s);

}  // namespace crater::testing
