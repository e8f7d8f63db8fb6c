// POREQST material point in uniaxial strain: loading, unloading, tension (porous_path.hpp).
#include "materials/porosity/porous_path.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace crater::porosity {

namespace {

// damage >= 0.5 is failed material, as in the solver (state/state.hpp).
bool failed(double damage) {
  return damage >= 0.5;
}

class Integrator {
 public:
  Integrator(const Poreqst& m, const eos::Eos& dense, const strength::Model& model, double rate)
      : m_(m), dense_(dense), model_(model), rate_(rate) {}

  // Y_i, G_i (eq. 2.6) from the dense Y_g(P) f, G_g(P) f at the point's state.
  void moduli(PorousPoint& q) const {
    strength::StrengthState st;
    st.eps_p = q.eps_p;
    st.eps_rate = rate_;
    st.p = q.P;
    st.sie = q.sie;
    st.T = eos::temperature(dense_, q.rho, q.sie);
    const double f = strength::softening(model_, q.sie);
    q.shear_modulus = porous_modulus(m_, strength::shear_modulus(model_, st), f, m_.G0, q.rho_i);
    q.yield = porous_modulus(m_, strength::yield_stress(model_, st), f, m_.Y0, q.rho_i);
  }

  // The derived columns of a point whose rho, rho_i, sie, P, deviator and eps_p are set.
  void finish(PorousPoint& q) const {
    const auto ext = strength::deviator_extremes(q.s);
    q.s_min = ext.min;
    q.s_max = ext.max;
    q.axial = q.P - q.s.xx;
    q.first_principal = strength::first_principal_stress(q.s, q.P);
    q.von_mises = strength::von_mises(q.s);
    const double f = m_.softening(q.sie);
    q.sigma_c = m_.compaction_stress(q.rho) * f;
    q.sigma_o = -(q.eps_p > m_.eps_g ? 0.0 : m_.P_l) * (q.rho / m_.rho_1) * f;
    moduli(q);
  }

  PorousPoint initial(double sie0) const {
    PorousPoint q;
    q.rho = q.rho_i = m_.rho0;
    q.sie = sie0;
    q.P = evaluate(m_, dense_, q.rho, q.sie, q.rho_i, 0.0, 0.0, 0.0, false).p;
    finish(q);
    return q;
  }

  // One axial increment dexx (< 0 compresses) from p.
  PorousPoint step(const PorousPoint& p, double dexx, Leg leg) const {
    PorousPoint q = p;
    q.leg = leg;
    // 1. Deviator: trial and radial return with G_i, Y_i of the start of the step.
    const strength::StrainIncrement de{dexx, 0.0, 0.0, 0.0};
    q.eps_p += strength::radial_return(q.s, de, p.shear_modulus, p.yield).deps_p;
    const bool damaged = failed(p.damage);
    if (damaged && p.P <= 0.0) q.s = {};  // failed material keeps no tension
    // 2. Density (log strain) and 3. energy: deviatoric work S:de = S_xx dexx (mid-step stress)
    // and P dv with a trapezoidal pressure, the figure-4 pressure at the new density with the
    // new deviator's extremes on the start-of-step intermediate surface.
    q.rho = p.rho * std::exp(-dexx);
    const double dv = 1.0 / q.rho - 1.0 / p.rho;
    const double w_dev = 0.5 * (p.s.xx + q.s.xx) * dexx / (0.5 * (p.rho + q.rho));
    const auto ext = strength::deviator_extremes(q.s);
    const auto pressure = [&](double e) {
      return evaluate(m_, dense_, q.rho, e, p.rho_i, ext.min, ext.max, q.eps_p, damaged);
    };
    const double p_pred = pressure(p.sie + w_dev - p.P * dv).p;
    q.sie = p.sie + w_dev - 0.5 * (p.P + p_pred) * dv;
    const Result r = pressure(q.sie);
    q.P = r.p;
    q.rho_i = r.rho_i;
    q.branch = r.branch;
    if (r.branch == Branch::failed) {  // cavitation
      q.damage = 1.0;
      q.s = {};
    }
    q.exx = p.exx + dexx;
    q.time = p.time + std::abs(dexx) / rate_;
    finish(q);
    return q;
  }

  // Steps of size dexx from out.back() until `event` holds; the last increment is bisected so
  // the leg ends on the event. With `keep_before`, the state just before the event is kept too.
  template <class Event>
  void leg(std::vector<PorousPoint>& out, double dexx, Leg which, int max_steps, Event event,
           bool keep_before, const char* what) const {
    for (int k = 0; k < max_steps; ++k) {
      const PorousPoint& p = out.back();
      PorousPoint q = step(p, dexx, which);
      if (!event(q)) {
        out.push_back(q);
        continue;
      }
      double lo = 0.0, hi = 1.0;  // fraction of the increment: no event at lo, event at hi
      PorousPoint before = p;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        PorousPoint t = step(p, mid * dexx, which);
        if (event(t)) {
          hi = mid;
          q = t;
        } else {
          lo = mid;
          before = t;
        }
      }
      // A leg that must end on intact material (unloading: eps_p > eps_g leaves no tensile
      // strength, so the material fails as the axial stress crosses zero) ends just before.
      if (q.branch == Branch::failed && !keep_before) {
        if (lo > 0.0) out.push_back(before);  // (lo = 0: `before` is out.back() already)
        return;
      }
      if (keep_before && lo > 0.0) out.push_back(before);
      out.push_back(q);
      return;
    }
    throw std::invalid_argument(
        fmt::format("the {} leg did not end within {} increments of {:g}", what, max_steps, dexx));
  }

 private:
  const Poreqst& m_;
  const eos::Eos& dense_;
  const strength::Model& model_;
  double rate_;
};

}  // namespace

std::vector<PorousPoint> integrate_porous_path(const Poreqst& m, const eos::Eos& dense,
                                               const strength::Model& model,
                                               const PorousPathOptions& opt) {
  if (opt.steps < 1) throw std::invalid_argument("steps must be >= 1");
  if (!(opt.rate > 0.0) || !std::isfinite(opt.rate))
    throw std::invalid_argument("strain rate must be > 0");
  if (!std::isfinite(opt.sie0) || !(opt.sie0 >= 0.0))
    throw std::invalid_argument("the initial energy must be >= 0");
  const bool load = opt.path == PorousPath::oedometric || opt.density > 0.0;
  if (load && !(opt.density > m.rho0 && opt.density <= 2.0 * m.rho_s))
    throw std::invalid_argument(
        fmt::format("density = {:g} must lie in (rho0, 2 rho_s] = ({:g}, {:g}]", opt.density,
                    m.rho0, 2.0 * m.rho_s));

  const Integrator in(m, dense, model, opt.rate);
  std::vector<PorousPoint> out{in.initial(opt.sie0)};
  const double d = load ? std::log(opt.density / m.rho0) / opt.steps : 0.01 / opt.steps;
  if (load)
    for (int k = 0; k < opt.steps; ++k) out.push_back(in.step(out.back(), -d, Leg::load));
  const int max_steps = 100 * opt.steps;
  const auto zero_axial = [](const PorousPoint& q) {
    return q.axial <= 0.0 || q.branch == Branch::failed;
  };
  if (opt.path == PorousPath::tension) {
    if (load) in.leg(out, d, Leg::unload, max_steps, zero_axial, false, "unloading");
    const auto event = [](const PorousPoint& q) {
      return q.branch == Branch::reopening || q.branch == Branch::failed;
    };
    in.leg(out, d, Leg::tension, max_steps, event, true, "tension");
  } else if (opt.unload) {
    in.leg(out, d, Leg::unload, max_steps, zero_axial, false, "unloading");
  }
  return out;
}

}  // namespace crater::porosity
