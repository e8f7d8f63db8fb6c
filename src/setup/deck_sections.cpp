// The scalar deck sections: problem, mesh, time, numerics, output, boundaries.
#include "setup/deck_sections.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string_view>
#include <tuple>
#include <utility>

namespace crater::setup {

std::vector<Entry> in_deck_order(const toml::table& t, const std::string& deck_file) {
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::string, const toml::node*>> items;
  constexpr auto last = std::numeric_limits<std::uint32_t>::max();
  for (auto&& [k, v] : t) {
    const auto& src = v.source();
    const bool from_deck = src.path && *src.path == deck_file && src.begin.line > 0;
    items.emplace_back(from_deck ? src.begin.line : last, from_deck ? src.begin.column : last,
                       std::string(k.str()), &v);
  }
  std::sort(items.begin(), items.end(), [](const auto& a, const auto& b) {
    return std::tie(std::get<0>(a), std::get<1>(a), std::get<2>(a)) <
           std::tie(std::get<0>(b), std::get<1>(b), std::get<2>(b));
  });
  std::vector<Entry> out;
  for (auto& it : items) out.push_back({std::get<2>(it), std::get<3>(it)});
  return out;
}

void read_problem(TableReader r, Problem& p, const std::string& default_name) {
  p.name = r.string("name", default_name);
  // The name becomes the default output directory out/<name>: keep it a plain file name.
  const bool plain = !p.name.empty() &&
                     std::all_of(p.name.begin(), p.name.end(),
                                 [](char c) {
                                   return std::isalnum(static_cast<unsigned char>(c)) || c == '_' ||
                                          c == '-' || c == '.';
                                 }) &&
                     p.name != "." && p.name != "..";
  if (!plain)
    r.fail("name", fmt::format("problem.name = \"{}\": must be a non-empty name of letters, "
                               "digits, '_', '-', '.' (it names the output directory)",
                               p.name));
  const auto g = r.string("geometry", "planar", {"planar", "axisymmetric"});
  p.mesh.geometry = g == "axisymmetric" ? Geometry::axisymmetric : Geometry::planar;
  r.finish();
}

namespace {

constexpr long kMaxCellsPerAxis = 1000000;

// Upper estimate of the extension cells build_axis makes for a zone of `length`.
double extension_cells(double h, double ratio, double length, double max_h) {
  if (length <= 0.0) return 0.0;
  double n = ratio > 1.0 ? std::log1p(length * (ratio - 1.0) / h) / std::log(ratio) : length / h;
  if (max_h > 0.0) n += length / max_h;
  return n;
}

std::optional<AxisSpec> read_axis(TableReader& mesh, std::string_view key,
                                  std::optional<double> global_cell_size, bool rz) {
  if (!mesh.has(key)) {
    mesh.node(key);
    mesh.fail(key, fmt::format("{}: required key is missing (a table {{ lo, hi, cells or "
                               "cell_size }})",
                               mesh.key_path(key)));
    return std::nullopt;
  }
  TableReader a = mesh.table(key);
  if (!a.input()) return std::nullopt;
  AxisSpec s;
  const std::size_t before = a.diagnostics().messages().size();
  s.lo = a.required_number("lo");
  s.hi = a.required_number("hi");
  const auto cells = a.optional_integer("cells", 1, kMaxCellsPerAxis);
  const auto cs = a.optional_number("cell_size", Range::positive());
  s.extend_lo = a.number("extend_lo", 0.0, Range::non_negative());
  s.extend_hi = a.number("extend_hi", 0.0, Range::non_negative());
  s.ratio = a.number("ratio", s.ratio, Range::closed(1.0, 2.0));
  s.max_cell_size = a.number("max_cell_size", 0.0, Range::non_negative());
  a.finish();
  if (a.diagnostics().messages().size() != before) return std::nullopt;

  if (!(s.hi > s.lo)) {
    a.fail("hi",
           fmt::format("{}.hi = {:g}: must exceed {}.lo = {:g}", a.path(), s.hi, a.path(), s.lo));
    return std::nullopt;
  }
  // The mesh's ghost nodes mirror the outer cells (up to 3x the largest |coordinate|): those,
  // and the axis length, must stay finite.
  const double x_lo = s.lo - s.extend_lo, x_hi = s.hi + s.extend_hi;
  if (!std::isfinite(3.0 * std::max(std::abs(x_lo), std::abs(x_hi)))) {
    a.fail("hi", fmt::format("{}: the axis from lo - extend_lo = {:g} to hi + extend_hi = {:g} m "
                             "is too long for double precision",
                             a.path(), x_lo, x_hi));
    return std::nullopt;
  }
  if (a.has("cells") && a.has("cell_size")) {
    a.fail("cell_size", fmt::format("{}: give cells or cell_size, not both", a.path()));
    return std::nullopt;
  }
  if (global_cell_size) {
    s.cell_size = *global_cell_size;
  } else if (cells) {
    s.cell_size = (s.hi - s.lo) / static_cast<double>(*cells);
  } else if (cs) {
    s.cell_size = *cs;
  } else {
    a.fail("cells", fmt::format("{}: required key is missing: cells (an integer >= 1) or "
                                "cell_size (a number > 0), or mesh.cell_size",
                                a.path()));
    return std::nullopt;
  }
  if (rz && key == "x" && s.lo - s.extend_lo < 0.0) {
    a.fail("lo", fmt::format("{}: the radius must start at >= 0 in axisymmetric geometry "
                             "(lo - extend_lo = {:g})",
                             a.path(), s.lo - s.extend_lo));
    return std::nullopt;
  }
  const double h = (s.hi - s.lo) / std::max(1.0, std::round((s.hi - s.lo) / s.cell_size));
  const double n = (s.hi - s.lo) / s.cell_size +
                   extension_cells(h, s.ratio, s.extend_lo, s.max_cell_size) +
                   extension_cells(h, s.ratio, s.extend_hi, s.max_cell_size);
  if (n > static_cast<double>(kMaxCellsPerAxis)) {
    a.fail("cell_size", fmt::format("{}: about {:.0f} cells along this axis, more than the "
                                    "allowed {}",
                                    a.path(), n, kMaxCellsPerAxis));
    return std::nullopt;
  }
  return s;
}

// An enumerated key read into its value: the deck's names in the order an error lists them, the
// current value's name as the default.
template <class E>
E read_choice(TableReader& r, std::string_view key, E current,
              std::initializer_list<std::pair<const char*, E>> names) {
  std::vector<std::string> allowed;
  std::string now;
  for (const auto& [name, value] : names) {
    allowed.emplace_back(name);
    if (value == current) now = name;
  }
  const std::string got = r.string(key, now, allowed);
  for (const auto& [name, value] : names)
    if (got == name) return value;
  return current;  // r.string has reported any other name
}

}  // namespace

void read_mesh(TableReader r, Problem& p, std::size_t max_cells) {
  const auto global = r.optional_number("cell_size", Range::positive());
  const bool rz = p.mesh.geometry == Geometry::axisymmetric;
  const auto sx = read_axis(r, "x", global, rz);
  const auto sy = read_axis(r, "y", global, rz);
  r.finish();
  if (!sx || !sy) return;
  try {
    const auto xn = build_axis(*sx), yn = build_axis(*sy);
    const std::size_t nx = xn.size() - 1, ny = yn.size() - 1;
    if (nx * ny > max_cells) {
      r.diagnostics().error(r.input(), fmt::format("mesh: {} x {} = {} cells, more than the "
                                                   "allowed {}",
                                                   nx, ny, nx * ny, max_cells));
      return;
    }
    p.mesh = Mesh(p.mesh.geometry, xn, yn);
    // Coordinates of an unphysical size can make cell volumes overflow or underflow to 0.
    const Mesh& m = p.mesh;
    for (int j = 0; j < m.ny; ++j)
      for (int i = 0; i < m.nx; ++i) {
        const double vol = m.volume[m.cell(i, j)];
        if (!(vol > 0.0) || !std::isfinite(vol)) {
          r.diagnostics().error(r.input(), fmt::format("mesh: cell ({}, {}) has volume {:g} m^3 "
                                                       "(coordinates too large or cells too "
                                                       "small for double precision)",
                                                       i, j, vol));
          const Geometry g = p.mesh.geometry;
          p.mesh = Mesh{};
          p.mesh.geometry = g;
          return;
        }
      }
  } catch (const std::exception& e) {
    r.diagnostics().error(r.input(), fmt::format("mesh: {}", e.what()));
  }
}

void read_time(TableReader r, TimeControls& t) {
  t.t_end = r.required_number("end", Range::positive());
  t.cfl = r.number("cfl", t.cfl, {0.0, 1.0, true, false});
  t.dt_initial = r.number("dt_initial", t.dt_initial, Range::non_negative());
  t.dt_max = r.number("dt_max", t.dt_max, Range::positive());
  t.dt_growth = r.number("dt_growth", t.dt_growth, Range::closed(1.0, 2.0));
  t.max_steps = r.integer("max_steps", t.max_steps, 1, 1000000000000L);
  r.finish();
}

void read_numerics(TableReader r, Numerics& n) {
  n.q_quadratic = r.number("q_quadratic", n.q_quadratic, Range::closed(0.0, 10.0));
  n.q_linear = r.number("q_linear", n.q_linear, Range::closed(0.0, 10.0));
  n.q_expansion = r.number("q_expansion", n.q_expansion, Range::closed(0.0, 5.0));
  n.q_expansion_limiter = read_choice(
      r, "q_expansion_limiter", n.q_expansion_limiter,
      {{"monotonic", ExpansionLimiter::monotonic}, {"oscillation", ExpansionLimiter::oscillation}});
  n.q_expansion_interface =
      r.number("q_expansion_interface", n.q_expansion_interface, Range::closed(0.0, 5.0));
  n.q_expansion_interface_cells = static_cast<int>(
      r.integer("q_expansion_interface_cells", n.q_expansion_interface_cells, 1, 8));
  n.vf_min = r.number("vf_min", n.vf_min, Range::closed(0.0, 0.1));
  n.rho_min_fraction = r.number("rho_min_fraction", n.rho_min_fraction, Range::closed(0.0, 0.1));
  n.mixed_strain = read_choice(r, "mixed_strain", n.mixed_strain,
                               {{"equal", MixedStrain::equal},
                                {"compliance", MixedStrain::compliance},
                                {"laminate", MixedStrain::laminate}});
  n.solid_state_remap =
      read_choice(r, "solid_state_remap", n.solid_state_remap,
                  {{"limited", SolidStateRemap::limited}, {"donor", SolidStateRemap::donor}});
  n.pressure_relaxation = r.boolean("pressure_relaxation", n.pressure_relaxation);
  n.crack_opening = r.boolean("crack_opening", n.crack_opening);
  n.kinetic_energy_fix = r.boolean("kinetic_energy_fix", n.kinetic_energy_fix);
  n.projectile_slip = r.boolean("projectile_slip", n.projectile_slip);
  n.free_slip =
      read_choice(r, "slip_acceleration", n.free_slip, {{"shared", false}, {"free", true}});
  n.slip_friction = r.number("slip_friction", n.slip_friction, Range::closed(0.0, 2.0));
  n.interface =
      read_choice(r, "interface", n.interface,
                  {{"elvira", InterfaceMethod::elvira}, {"youngs", InterfaceMethod::youngs}});
  n.rz_area_weighted =
      read_choice(r, "rz_forces", n.rz_area_weighted, {{"area_weighted", true}, {"volume", false}});
  n.heat_linear = r.number("heat_linear", n.heat_linear, Range::closed(0.0, 2.0));
  n.heat_quadratic = r.number("heat_quadratic", n.heat_quadratic, Range::closed(0.0, 2.0));
  r.finish();
}

void read_output(TableReader r, OutputControls& o) {
  o.snapshot_interval = r.number("snapshot_interval", o.snapshot_interval, Range::non_negative());
  o.history_interval = r.number("history_interval", o.history_interval, Range::non_negative());
  o.snapshots = r.boolean("snapshots", o.snapshots);
  o.checkpoint_interval =
      r.number("checkpoint_interval", o.checkpoint_interval, Range::non_negative());
  r.finish();
}

void read_boundaries(TableReader r, Problem& p) {
  static const std::vector<std::string> kinds = {"reflective", "wall", "outflow",
                                                 "absorbing",  "axis", "fixed_velocity"};
  const std::string allowed = fmt::format("{}", fmt::join(kinds, ", "));
  const bool rz = p.mesh.geometry == Geometry::axisymmetric;
  for (int s = 0; s < 4; ++s) {
    const std::string side = kSideNames[s];
    const toml::node* n = r.node(side);
    Boundary b;
    std::string kind = "reflective";
    if (!n) {
      r.echo(side, kind);
    } else if (n->is_string()) {
      TableReader tmp(r.input(), nullptr, r.path(), r.diagnostics());
      kind = tmp.string(side, "reflective", kinds);
      r.echo(side, kind);
    } else if (const toml::table* t = n->as_table()) {
      toml::table* out = nullptr;
      if (r.output()) {
        r.output()->insert_or_assign(side, toml::table{});
        out = r.output()->get_as<toml::table>(side);
      }
      TableReader tr(t, out, r.key_path(side), r.diagnostics());
      if (!tr.has("kind"))
        tr.fail("kind",
                fmt::format("{}.kind: required key is missing (one of {})", tr.path(), allowed));
      kind = tr.string("kind", "reflective", kinds);
      if (kind == "fixed_velocity") {
        b.u = tr.number("u", 0.0);
        b.v = tr.number("v", 0.0);
      }
      tr.finish();
    } else {
      r.fail(side, fmt::format("{} = {}: expected a string ({}) or a table {{ kind = ..., u, v }}, "
                               "got {}",
                               r.key_path(side), render(*n), allowed, type_name(*n)));
    }
    if (kind == "outflow") b.kind = BoundaryKind::outflow;
    if (kind == "absorbing") b.kind = BoundaryKind::absorbing;
    if (kind == "fixed_velocity") b.kind = BoundaryKind::fixed_velocity;
    if (kind == "axis" && !(rz && s == x_lo))
      r.fail(side, fmt::format("{} = \"axis\": only boundaries.x_lo of an axisymmetric problem "
                               "can be the axis",
                               r.key_path(side)));
    if (rz && s == x_lo && kind != "axis" && kind != "reflective" && kind != "wall")
      r.fail(side, fmt::format("{} = \"{}\": in axisymmetric geometry x_lo is the axis r = 0; "
                               "allowed: axis, reflective",
                               r.key_path(side), kind));
    p.boundaries[static_cast<std::size_t>(s)] = b;
  }
  r.finish();
}

}  // namespace crater::setup
