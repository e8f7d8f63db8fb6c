// Cell part of a remap sweep: material volume, mass and energy fluxes and the cell update.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "remap/interface_normal.hpp"
#include "remap/plic.hpp"
#include "remap/sweep.hpp"

namespace crater {

namespace {

constexpr std::size_t kMaxMaterials = 32;

// CloverLeaf's limited donor-cell correction (advec_cell): a third-order-weighted van Leer slope,
// (1 - sigma) times the limited difference, sigma the Courant number of the flux in the donor.
inline double limited_correction(double up, double donor, double down, double sigma) {
  const double duw = donor - up, ddw = down - donor;
  if (duw * ddw <= 0.0) return 0.0;
  const double wind = ddw > 0.0 ? 1.0 : -1.0;
  const double a = std::abs(duw), b = std::abs(ddw);
  return (1.0 - sigma) * wind * std::min({a, b, ((1.0 + sigma) * a + (2.0 - sigma) * b) / 6.0});
}

// A stale flux read as +0 where the face carries none of the material: a bit mask, not a
// branch or a select, so the sums keep the exact floating-point shape (and the same FMA
// contraction) they had when the flux arrays were zero-filled for every face.
inline std::uint64_t all_bits_if(bool keep) {
  return keep ? ~std::uint64_t{0} : std::uint64_t{0};
}
inline double masked(double x, std::uint64_t keep) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) & keep);
}

// Fraction of the flux slab of `donor` held by each present material (onion skin, void last).
void slab_fractions(const Mesh& m, const State& s, std::size_t nmat, InterfaceMethod method, int i,
                    int j, Direction dir, bool out_high, double flux_volume,
                    std::array<double, kMaxMaterials>& frac) {
  const bool rz = m.axisymmetric();
  std::array<std::size_t, kMaxMaterials> order{};
  std::size_t k = 0;
  const std::size_t c = m.cell(i, j);
  for (std::size_t mat = 1; mat < nmat; ++mat)
    if (s.mat[mat].vf[c] > 0.0) order[k++] = mat;
  if (s.mat[0].vf[c] > 0.0) order[k++] = 0;
  const std::size_t count = k;
  frac.fill(0.0);    // fixed size: inline stores, not a memset call
  if (count == 0) {  // an empty donor (never in a valid state): take it as void, never index -1
    frac[0] = 1.0;
    return;
  }

  // Geometry, mirrored to positive radius for RZ ghost cells beyond the axis.
  plic::Rect cell{m.x_node(i), m.x_node(i + 1), m.y_node(j), m.y_node(j + 1)};
  const bool mirror = rz && cell.x1 <= 0.0;
  bool high = out_high;
  if (mirror) {
    cell = {-cell.x1, -cell.x0, cell.y0, cell.y1};
    if (dir == Direction::x) high = !high;
  }
  plic::Rect slab = cell;
  const double V = flux_volume;
  if (dir == Direction::x) {
    const double h = cell.y1 - cell.y0;
    if (rz) {
      const double a = V / (std::numbers::pi * h);
      if (high)
        slab.x0 = std::sqrt(std::max(cell.x1 * cell.x1 - a, cell.x0 * cell.x0));
      else
        slab.x1 = std::sqrt(std::min(cell.x0 * cell.x0 + a, cell.x1 * cell.x1));
    } else {
      const double w = std::min(V / h, cell.x1 - cell.x0);
      if (high)
        slab.x0 = cell.x1 - w;
      else
        slab.x1 = cell.x0 + w;
    }
  } else {
    const double area = plic::rect_volume({cell.x0, cell.x1, 0.0, 1.0}, rz);
    const double w = std::min(V / area, cell.y1 - cell.y0);
    if (high)
      slab.y0 = cell.y1 - w;
    else
      slab.y1 = cell.y0 + w;
  }
  const double slab_volume = plic::rect_volume(slab, rz);
  if (!(slab_volume > 1e-12 * plic::rect_volume(cell, rz))) {
    // A sliver of a flux (round-off scale): the donor's fractions are as good as any cut.
    for (std::size_t q = 0; q < count; ++q) frac[order[q]] = s.mat[order[q]].vf[c];
    return;
  }
  const double cx = 0.5 * (cell.x0 + cell.x1), cy = 0.5 * (cell.y0 + cell.y1);

  double cum = 0.0, prev_cut = 0.0;
  for (std::size_t q = 0; q + 1 < count; ++q) {
    cum += s.mat[order[q]].vf[c];
    double cut;
    double block[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const std::size_t cc = m.cell(i + a - 1, j + b - 1);
        double f = 0.0;
        for (std::size_t r = 0; r <= q; ++r) f += s.mat[order[r]].vf[cc];
        block[a][b] = f;
      }
    Normal n = method == InterfaceMethod::elvira ? elvira_normal(m, i, j, block)
                                                 : youngs_normal(m, i, j, block);
    if (mirror) n.nx = -n.nx;
    if (n.nx == 0.0 && n.ny == 0.0) {
      cut = std::min(cum, 1.0) * slab_volume;  // no orientation: treat as homogeneous
    } else {
      const double d = plic::find_line_constant(cell, n.nx, n.ny, std::clamp(cum, 0.0, 1.0), rz);
      cut = plic::cut_volume(slab, n.nx, n.ny, cx, cy, d, rz);
    }
    cut = std::clamp(cut, prev_cut, slab_volume);
    frac[order[q]] = (cut - prev_cut) / slab_volume;
    prev_cut = cut;
  }
  frac[order[count - 1]] = (slab_volume - prev_cut) / slab_volume;
}

}  // namespace

void remap_cells(Direction dir, bool last, const Problem& pb, State& s, Workspace& ws) {
  const Mesh& m = pb.mesh;
  const std::size_t nmat = pb.materials.size();
  const auto& bc = pb.boundaries;
  const bool is_x = dir == Direction::x;
  const int di = is_x ? 1 : 0, dj = is_x ? 0 : 1;
  const std::vector<double>& flux = is_x ? ws.vol_flux_x : ws.vol_flux_y;
  const bool limited_solid_state = pb.numerics.solid_state_remap == SolidStateRemap::limited;

  // Ghosts of the state this sweep reads.
  for (std::size_t k = 0; k < nmat; ++k) {
    fill_cell_ghosts(m, bc, s.mat[k].vf);
    if (k > 0) {
      fill_cell_ghosts(m, bc, s.mat[k].rho);
      fill_cell_ghosts(m, bc, s.mat[k].sie);
    }
    MaterialState& ms = s.mat[k];
    if (!ms.has_strength()) continue;
    for (auto* a : {&ms.sxx, &ms.syy, &ms.eps_p, &ms.damage, &ms.rho_i})
      fill_cell_ghosts(m, bc, *a);
    fill_cell_ghosts(m, bc, ms.sxy, true, true);
  }
  fill_cell_ghosts(m, bc, ws.vol_pre);

  // Pure-cell flags: pure donors skip the interface reconstruction.
  const auto ncell = static_cast<long>(m.cell_count());
#pragma omp parallel for schedule(static)
  for (long c = 0; c < ncell; ++c) {
    int only = -1, count = 0;
    for (std::size_t k = 0; k < nmat; ++k) {
      if (s.mat[k].vf[c] <= 0.0) continue;
      ++count;
      only = static_cast<int>(k);
    }
    ws.pure[c] = static_cast<signed char>(count == 1 ? only : -1);
  }

  // Face fluxes over the extended range the momentum remap needs: two faces beyond the
  // boundary along the sweep, one row beyond it across.
  const int ilo = is_x ? -2 : -1, jlo = is_x ? -1 : -2;
  const int ihi = is_x ? m.nx + 2 : m.nx, jhi = is_x ? m.ny : m.ny + 2;
#pragma omp parallel for schedule(static)
  for (int j = jlo; j <= jhi; ++j) {
    std::array<double, kMaxMaterials> frac;
    for (int i = ilo; i <= ihi; ++i) {
      const std::size_t f = m.node(i, j);
      const double F = flux[f];
      ws.face_materials[f] = 0;
      if (F == 0.0) continue;
      const bool pos = F > 0.0;
      // donor, upwind (beyond the donor) and downwind (the acceptor) cells
      const int id = pos ? i - di : i, jd = pos ? j - dj : j;
      const int iu = pos ? id - di : id + di, ju = pos ? jd - dj : jd + dj;
      const int iw = pos ? i : i - di, jw = pos ? j : j - dj;
      const std::size_t D = m.cell(id, jd), U = m.cell(iu, ju), W = m.cell(iw, jw);
      // Material k's share fv of the face flux, with its mass, energy and (solids) the mass
      // fluxes of its stress, plastic strain, damage and rho_i.
      auto material_fluxes = [&](std::size_t k, double fv) {
        ws.face_materials[f] |= std::uint32_t{1} << k;
        ws.mat[k].f_vol[f] = fv;
        if (k == 0) return;
        const MaterialState& ms = s.mat[k];
        const double vD = ms.vf[D] * ws.vol_pre[D];
        const bool smooth = ms.vf[U] > 0.0 && ms.vf[W] > 0.0 && vD > 0.0;
        double rho = ms.rho[D], sie = ms.sie[D];
        if (smooth) {
          rho +=
              limited_correction(ms.rho[U], ms.rho[D], ms.rho[W], std::min(std::abs(fv) / vD, 1.0));
        }
        const double fm = fv * rho;
        // The Courant number of the mass flux in the donor, for the specific quantities.
        const double sigma_m = smooth ? std::min(std::abs(fm) / (vD * ms.rho[D]), 1.0) : 1.0;
        if (smooth) sie += limited_correction(ms.sie[U], ms.sie[D], ms.sie[W], sigma_m);
        ws.mat[k].f_mass[f] = fm;
        ws.mat[k].f_energy[f] = fm * sie;
        if (ms.has_strength()) {
          // Stress, plastic strain, damage and the porous rho_i move with their material's mass,
          // per unit mass like sie. The plastic strain and rho_i, the state's memory, take sie's
          // limited correction too (DESIGN.md §3): as donor values a transport over L smears
          // them over about sqrt(h L), a projectile's radius at 12.5 um (docs/numerics.md,
          // "Remap phase"). The deviator and damage stay donor values: a cell's deviator is
          // then a mass average of deviators inside their yield surfaces (a correction per
          // component is not), and a sharper damage front splits the spall plate's failed
          // layer in two (the mass average of partly failed cells, docs/numerics.md).
          // numerics.solid_state_remap = "donor" keeps all six as donor values.
          const bool second = smooth && limited_solid_state;
          auto value = [&](const std::vector<double>& a) {
            return second ? a[D] + limited_correction(a[U], a[D], a[W], sigma_m) : a[D];
          };
          auto& w = ws.mat[k];
          w.f_sxx[f] = fm * ms.sxx[D];
          w.f_syy[f] = fm * ms.syy[D];
          w.f_sxy[f] = fm * ms.sxy[D];
          w.f_eps[f] = fm * value(ms.eps_p);
          w.f_dmg[f] = fm * ms.damage[D];
          w.f_rhoi[f] = fm * value(ms.rho_i);
        }
      };
      // A pure donor (most faces) gives the whole flux to its material: fraction 1, so fv = F
      // exactly, without filling and reading back a fraction array (a memset) per face.
      if (ws.pure[D] >= 0) {
        material_fluxes(static_cast<std::size_t>(ws.pure[D]), F);
        continue;
      }
      const double aF = std::abs(F);
      slab_fractions(m, s, nmat, pb.numerics.interface, id, jd, dir, pos, aF, frac);
      // Never take more of a material than the donor holds; the rest goes to the others.
      double excess = 0.0, room = 0.0;
      for (std::size_t k = 0; k < nmat; ++k) {
        const double have = s.mat[k].vf[D] * ws.vol_pre[D];
        if (frac[k] * aF > have) {
          excess += frac[k] * aF - have;
          frac[k] = have / aF;
        } else {
          room += have - frac[k] * aF;
        }
      }
      if (excess > 0.0 && room > 0.0) {
        const double scale = std::min(excess / room, 1.0);
        for (std::size_t k = 0; k < nmat; ++k) {
          const double have = s.mat[k].vf[D] * ws.vol_pre[D];
          if (frac[k] * aF < have) frac[k] += scale * (have - frac[k] * aF) / aF;
        }
      }
      for (std::size_t k = 0; k < nmat; ++k)
        if (frac[k] > 0.0) material_fluxes(k, F * frac[k]);
    }
  }

  // Cell update.
#pragma omp parallel for schedule(static)
  for (int j = 0; j < m.ny; ++j) {
    std::array<double, kMaxMaterials> vol, mass, energy;
    // Solids: mass x (sxx, syy, sxy, eps_p, damage, rho_i) after the sweep.
    std::array<std::array<double, 6>, kMaxMaterials> solid;
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      const std::size_t lo = m.node(i, j), hi = m.node(i + di, j + dj);
      const std::uint32_t at_lo = ws.face_materials[lo], at_hi = ws.face_materials[hi];
      double vtot = 0.0;
      for (std::size_t k = 0; k < nmat; ++k) {
        const MaterialState& ms = s.mat[k];
        const std::uint32_t bit = std::uint32_t{1} << k;
        const bool from_lo = (at_lo & bit) != 0, from_hi = (at_hi & bit) != 0;
        if (!from_lo && !from_hi && !(ms.vf[c] > 0.0)) {
          // Absent and no flux (most cells for most materials): empty, as the sums below give.
          vol[k] = 0.0;
          mass[k] = 0.0;
          continue;
        }
        // A face without this material's flux counts zero (its flux arrays are not cleared).
        const auto& w = ws.mat[k];
        const std::uint64_t keep_lo = all_bits_if(from_lo), keep_hi = all_bits_if(from_hi);
        auto net = [&](const std::vector<double>& a, double here) {
          return here + masked(a[lo], keep_lo) - masked(a[hi], keep_hi);
        };
        const double v0 = ms.vf[c] * ws.vol_pre[c];
        vol[k] = std::max(net(w.f_vol, v0), 0.0);
        vtot += vol[k];
        if (k == 0) continue;
        mass[k] = net(w.f_mass, v0 * ms.rho[c]);
        energy[k] = net(w.f_energy, v0 * ms.rho[c] * ms.sie[c]);
        if (ms.has_strength()) {
          const double m0 = v0 * ms.rho[c];
          solid[k] = {net(w.f_sxx, m0 * ms.sxx[c]),    net(w.f_syy, m0 * ms.syy[c]),
                      net(w.f_sxy, m0 * ms.sxy[c]),    net(w.f_eps, m0 * ms.eps_p[c]),
                      net(w.f_dmg, m0 * ms.damage[c]), net(w.f_rhoi, m0 * ms.rho_i[c])};
        }
      }
      const double vcell = last ? m.volume[c] : vtot;
      ws.vol_pre[c] = vcell;
      for (std::size_t k = 0; k < nmat; ++k) {
        MaterialState& ms = s.mat[k];
        const double f = vtot > 0.0 ? vol[k] / vtot : 0.0;
        ms.vf[c] = f;
        if (k == 0) continue;
        const bool solid_here = ms.has_strength();
        if (f > 0.0 && mass[k] > 0.0) {
          ms.rho[c] = mass[k] / (f * vcell);
          ms.sie[c] = energy[k] / mass[k];
          if (solid_here) {
            ms.sxx[c] = solid[k][0] / mass[k];
            ms.syy[c] = solid[k][1] / mass[k];
            ms.sxy[c] = solid[k][2] / mass[k];
            ms.eps_p[c] = solid[k][3] / mass[k];
            ms.damage[c] = std::clamp(solid[k][4] / mass[k], 0.0, 1.0);
            ms.rho_i[c] = solid[k][5] / mass[k];
          }
          continue;
        }
        if (solid_here)
          ms.sxx[c] = ms.syy[c] = ms.sxy[c] = ms.eps_p[c] = ms.damage[c] = ms.rho_i[c] = 0.0;
        if (f > 0.0) {
          // Volume without mass (round-off at an interface): hand the volume to void.
          ms.vf[c] = 0.0;
          s.mat[0].vf[c] += f;
          ms.rho[c] = 0.0;
          ms.sie[c] = 0.0;
        } else {
          ms.rho[c] = 0.0;
          ms.sie[c] = 0.0;
        }
      }
    }
  }
}

}  // namespace crater
