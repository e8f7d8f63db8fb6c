// Evaluation of a SESAME table-301 EOS: bilinear interpolation in (rho, T).
//
// For a given rho the energy along the bracketing density pair, E(rho, T_j), is linear in rho;
// e -> T is found by bisection on this (assumed monotone in T) column and is exact inside a cell
// because the bilinear E is linear in T at fixed rho. P is then bilinear at (rho, T).
// c^2 = dP/drho|_e + (P / rho^2) dP/de|_rho uses the exact derivatives of this interpolant in the
// cell (the limit of its finite differences):
//   dP/de|_rho = P_T / E_T,   dP/drho|_e = P_rho - P_T E_rho / E_T.
// Clamping (documented choice): rho outside [rho_0, rho_n] is treated as the edge density (no rho
// dependence, P_rho = E_rho = 0); e outside [E(rho, T_0), E(rho, T_n)] gives T = the edge
// temperature, so P does not follow e there (dP/de = 0). c^2 is floored at data.c2_floor and
// capped at kSesameC2Max (c_light^2).
#include "materials/eos/sesame_table.hpp"

#include <algorithm>
#include <stdexcept>

namespace crater::eos {

namespace {

// Cell (i, j) and local weights (w in rho, v in T) of one state.
struct Cell {
  std::size_t i = 0, j = 0;
  double w = 0.0, v = 0.0;
  bool rho_clamped = false, T_clamped = false;
};

void locate(const std::vector<double>& x, double value, std::size_t& i, double& w, bool& clamped) {
  const std::size_t n = x.size();
  if (!(value > x[0])) {  // also catches NaN
    i = 0, w = 0.0, clamped = true;
  } else if (value >= x[n - 1]) {
    i = n - 2, w = 1.0, clamped = true;
  } else {
    i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), value) - x.begin()) - 1;
    w = (value - x[i]) / (x[i + 1] - x[i]);
    clamped = false;
  }
}

const SesameData& checked(const SesameTable& t) {
  if (!t.data) throw std::logic_error("SesameTable used before read_sesame loaded a table");
  return *t.data;
}

double at(const std::vector<double>& f, const SesameData& d, std::size_t i, std::size_t j) {
  return f[j * d.rho.size() + i];
}

// f along T index j, interpolated in rho with weight w between i and i + 1.
double column(const std::vector<double>& f, const SesameData& d, const Cell& c, std::size_t j) {
  return (1.0 - c.w) * at(f, d, c.i, j) + c.w * at(f, d, c.i + 1, j);
}

double bilinear(const std::vector<double>& f, const SesameData& d, const Cell& c) {
  return (1.0 - c.v) * column(f, d, c, c.j) + c.v * column(f, d, c, c.j + 1);
}

Cell locate_rho_e(const SesameData& d, double rho, double e) {
  Cell c;
  locate(d.rho, rho, c.i, c.w, c.rho_clamped);
  const std::size_t nt = d.T.size();
  const double e_lo = column(d.E, d, c, 0);
  const double e_hi = column(d.E, d, c, nt - 1);
  if (!(e > e_lo)) {
    c.j = 0, c.v = 0.0, c.T_clamped = true;
  } else if (e >= e_hi) {
    c.j = nt - 2, c.v = 1.0, c.T_clamped = true;
  } else {
    std::size_t lo = 0, hi = nt - 1;  // invariant: E_lo <= e < E_hi
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      (column(d.E, d, c, mid) <= e ? lo : hi) = mid;
    }
    c.j = lo;
    const double e0 = column(d.E, d, c, lo);
    const double e1 = column(d.E, d, c, lo + 1);
    c.v = e1 > e0 ? (e - e0) / (e1 - e0) : 0.0;
  }
  return c;
}

double temperature_of(const SesameData& d, const Cell& c) {
  return (1.0 - c.v) * d.T[c.j] + c.v * d.T[c.j + 1];
}

}  // namespace

Point sesame_eval_unfloored(const SesameData& d, double rho, double e) {
  const Cell c = locate_rho_e(d, rho, e);
  const double p = bilinear(d.P, d, c);
  const double dR = d.rho[c.i + 1] - d.rho[c.i];
  const double dT = d.T[c.j + 1] - d.T[c.j];
  auto d_dT = [&](const std::vector<double>& f) {
    return (column(f, d, c, c.j + 1) - column(f, d, c, c.j)) / dT;
  };
  auto d_drho = [&](const std::vector<double>& f) {
    if (c.rho_clamped) return 0.0;
    return ((1.0 - c.v) * (at(f, d, c.i + 1, c.j) - at(f, d, c.i, c.j)) +
            c.v * (at(f, d, c.i + 1, c.j + 1) - at(f, d, c.i, c.j + 1))) /
           dR;
  };
  const double P_rho = d_drho(d.P);
  double dp_drho = P_rho;
  double dp_de = 0.0;
  const double E_T = d_dT(d.E);
  if (!c.T_clamped && E_T > 0.0) {
    const double P_T = d_dT(d.P);
    dp_de = P_T / E_T;
    dp_drho = P_rho - P_T * d_drho(d.E) / E_T;
  }
  return {p, dp_drho + p / (rho * rho) * dp_de};
}

Point SesameTable::eval(double rho, double e) const {
  const SesameData& d = checked(*this);
  if (!(rho > 0.0)) return {0.0, d.c2_floor};
  const Point r = sesame_eval_unfloored(d, rho, e);
  // Floor (NaN included) and ceiling (inf included): always a usable, finite sound speed.
  const double c2 = r.c2 > d.c2_floor ? (r.c2 < kSesameC2Max ? r.c2 : kSesameC2Max) : d.c2_floor;
  return {r.p, c2};
}

double SesameTable::temperature(double rho, double e) const {
  const SesameData& d = checked(*this);
  return temperature_of(d, locate_rho_e(d, rho, e));
}

double SesameTable::energy_from_temperature(double rho, double T) const {
  const SesameData& d = checked(*this);
  Cell c;
  locate(d.rho, rho, c.i, c.w, c.rho_clamped);
  locate(d.T, T, c.j, c.v, c.T_clamped);
  return bilinear(d.E, d, c);
}

double SesameTable::reference_density() const {
  return checked(*this).rho_ref;
}

}  // namespace crater::eos
