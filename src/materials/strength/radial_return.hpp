#pragma once
// The hypo-elastic stress update with von Mises radial return (DESIGN §2, §3; Wilkins 1964):
// pure, allocation-free, inline functions of one material point, shared by the solver's stress
// update and by `crater material`.
//
// The deviator is stored as its in-plane components (xx, yy, xy) with the out-of-plane (RZ:
// hoop) component zz = -(xx + yy), so tr S = 0 holds by construction. Shear components are
// tensor components (eps_xy = gamma_xy / 2).
#include <algorithm>
#include <cmath>

namespace crater::strength {

struct StressDeviator {
  double xx = 0.0, yy = 0.0, xy = 0.0;  // Pa
  [[nodiscard]] constexpr double zz() const { return -(xx + yy); }
};

// A total strain increment over one step (strain rate x dt). zz is the out-of-plane (hoop,
// u_r / r dt in RZ) component; the volumetric part is removed by the update.
struct StrainIncrement {
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0;
};

struct ReturnResult {
  double deps_p = 0.0;        // equivalent plastic strain increment
  double plastic_work = 0.0;  // J/m^3 dissipated by the return (divide by rho for J/kg)
  double trial_vm = 0.0;      // von Mises stress of the elastic trial state, Pa
  bool yielded = false;
};

// S:S with the out-of-plane component included.
[[nodiscard]] inline double double_dot(const StressDeviator& s) {
  const double zz = s.zz();
  return s.xx * s.xx + s.yy * s.yy + zz * zz + 2.0 * s.xy * s.xy;
}

// von Mises equivalent stress sqrt(3/2 S:S).
[[nodiscard]] inline double von_mises(const StressDeviator& s) {
  return std::sqrt(1.5 * double_dot(s));
}

// Jaumann co-rotation of the deviator over one step: S += (W S - S W) dt with the in-plane spin
// W_xy = omega = (du/dy - dv/dx) / 2; `omega_dt` is omega x dt. The out-of-plane component does
// not rotate (its axis is the spin axis).
inline void jaumann_rotate(StressDeviator& s, double omega_dt) {
  const double dxx = 2.0 * omega_dt * s.xy;
  const double dxy = omega_dt * (s.yy - s.xx);
  s.xx += dxx;
  s.yy -= dxx;
  s.xy += dxy;
}

// Trial elastic step S* = S + 2 G dev(de), then the von Mises check sqrt(3/2 S*:S*) <= Y and, if
// violated, the radial return S = (Y / sigma*) S*, which keeps the deviator's direction. The
// equivalent plastic strain increment is (sigma* - Y) / (3 G) and the plastic work Y deps_p (the
// returned stress times the plastic strain increment along the return direction). Y <= 0 (melt,
// damage) returns S = 0. G <= 0 leaves S unchanged before the check (no elastic response).
inline ReturnResult radial_return(StressDeviator& s, const StrainIncrement& de, double G,
                                  double Y) {
  ReturnResult r;
  if (G > 0.0) {
    const double mean = (de.xx + de.yy + de.zz) / 3.0;
    s.xx += 2.0 * G * (de.xx - mean);
    s.yy += 2.0 * G * (de.yy - mean);
    s.xy += 2.0 * G * de.xy;
  }
  const double q = von_mises(s);
  r.trial_vm = q;
  const double y = Y > 0.0 ? Y : 0.0;
  if (q <= y) return r;
  r.yielded = true;
  const double scale = y / q;
  s.xx *= scale;
  s.yy *= scale;
  s.xy *= scale;
  if (G > 0.0) r.deps_p = (q - y) / (3.0 * G);
  r.plastic_work = y * r.deps_p;
  return r;
}

// Largest principal value of the Cauchy stress sigma = -P I + S (tension positive), for the
// spall criterion: the in-plane pair from the 2x2 block, the out-of-plane value -P + S_zz.
[[nodiscard]] inline double first_principal_stress(const StressDeviator& s, double P) {
  const double c = 0.5 * (s.xx + s.yy);
  const double d = 0.5 * (s.xx - s.yy);
  const double in_plane = c + std::sqrt(d * d + s.xy * s.xy);
  const double out = s.zz();
  return -P + (in_plane > out ? in_plane : out);
}

// Smallest and largest principal values of the deviator (in-plane pair and out-of-plane zz):
// POREQST compares P - S_min with the compaction surface and P - S_max with the re-opening curve.
struct DeviatorExtremes {
  double min, max;
};
[[nodiscard]] inline DeviatorExtremes deviator_extremes(const StressDeviator& s) {
  const double c = 0.5 * (s.xx + s.yy);
  const double d = 0.5 * (s.xx - s.yy);
  const double r = std::sqrt(d * d + s.xy * s.xy);
  const double out = s.zz();
  return {std::min(c - r, out), std::max(c + r, out)};
}

}  // namespace crater::strength
