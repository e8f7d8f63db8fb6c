// The [objects.NAME] sections: shapes, their material and initial state.
#include <fmt/format.h>

#include <cmath>
#include <map>

#include "setup/deck_sections.hpp"
#include "setup/energy_from_pressure.hpp"

namespace crater::setup {

namespace {

// Reads a required [lo, hi] pair with lo < hi.
std::optional<std::array<double, 2>> extent(TableReader& r, std::string_view key) {
  if (!r.has(key)) {
    r.node(key);
    r.fail(key, r.key_path(key) + ": required key is missing (an array [lo, hi])");
    return std::nullopt;
  }
  auto e = r.optional_pair(key);
  if (e && !((*e)[0] < (*e)[1])) {
    r.fail(key, fmt::format("{} = [{:g}, {:g}]: the first entry must be less than the second",
                            r.key_path(key), (*e)[0], (*e)[1]));
    return std::nullopt;
  }
  return e;
}

// Fills rho, sie, u, v of a non-void object; false on error.
bool read_state(TableReader& r, Object& ob, const Material& mat) {
  bool ok = true;
  for (const char* k : {"velocity", "speed", "direction"}) r.node(k);  // allowed even on early exit
  const double rho_ref = mat.default_density();
  const std::size_t before = r.diagnostics().messages().size();
  if (rho_ref > 0.0) {
    ob.rho = r.number("density", rho_ref, Range::positive());
  } else {
    ob.rho = r.required_number("density", Range::positive());
  }
  int given = 0;
  for (const char* k : {"pressure", "sie", "temperature"}) given += r.has(k) ? 1 : 0;
  const auto p = r.optional_number("pressure");
  const auto e = r.optional_number("sie");
  const auto T = r.optional_number("temperature", Range::non_negative());
  if (given > 1) {
    r.fail("pressure", fmt::format("{}: give at most one of pressure, sie, temperature", r.path()));
    ok = false;
  }
  if (p && mat.porosity) {
    r.fail("pressure", fmt::format("{}: pressure is not supported for porous materials (give "
                                   "sie or temperature)",
                                   r.path()));
    ok = false;
  }
  if (r.diagnostics().messages().size() != before) return false;
  try {
    if (p) {
      ob.sie = energy_from_pressure(mat.eos, ob.rho, *p);
    } else if (T) {
      ob.sie = eos::energy_from_temperature(mat.eos, ob.rho, *T);
    } else {
      ob.sie = e.value_or(0.0);
      if (!e) r.echo("sie", 0.0);
      // A given energy below the EOS's zero of temperature is as unphysical as a negative
      // pressure-derived one (energy_from_pressure refuses that too).
      const double T_of_e = e ? eos::temperature(mat.eos, ob.rho, *e) : 0.0;
      if (e && !(T_of_e >= 0.0)) {
        r.fail("sie", fmt::format("{} = {:g}: gives temperature {:g} K for material {} ({}); "
                                  "allowed: an energy with T >= 0",
                                  r.key_path("sie"), *e, T_of_e, mat.name, eos::name(mat.eos)));
        return false;
      }
    }
  } catch (const std::exception& ex) {
    r.fail(p ? "pressure" : "temperature",
           fmt::format("{} (material {}): {}", r.key_path(p ? "pressure" : "temperature"), mat.name,
                       ex.what()));
    return false;
  }

  const bool has_speed = r.has("speed"), has_dir = r.has("direction");
  if (r.has("velocity") && (has_speed || has_dir)) {
    r.fail("velocity", r.path() + ": give velocity = [u, v] or speed (with direction), not both");
    return false;
  }
  if (has_dir && !has_speed) {
    r.fail("direction", r.key_path("direction") + ": needs speed");
    return false;
  }
  if (const auto vel = r.optional_pair("velocity")) {
    ob.u = (*vel)[0];
    ob.v = (*vel)[1];
  } else if (has_speed) {
    const auto speed = r.optional_number("speed");
    auto dir = r.optional_pair("direction");
    if (!dir && !has_dir) {
      dir = std::array<double, 2>{0.0, -1.0};
      r.echo("direction", toml::array{0.0, -1.0});
    }
    if (!speed || !dir) return false;
    const double len = std::hypot((*dir)[0], (*dir)[1]);
    if (!(len > 0.0)) {
      r.fail("direction", r.key_path("direction") + " = [0, 0]: must be a non-zero vector");
      return false;
    }
    ob.u = *speed * (*dir)[0] / len;
    ob.v = *speed * (*dir)[1] / len;
  } else {
    r.node("speed");
    r.node("direction");
    if (!r.has("velocity")) r.echo("velocity", toml::array{0.0, 0.0});
  }
  return ok;
}

}  // namespace

std::vector<Object> read_objects(TableReader r, const Problem& p) {
  std::vector<Object> objects;
  std::map<std::string, int, std::less<>> index;
  for (std::size_t m = 0; m < p.materials.size(); ++m)
    index[p.materials[m].name] = static_cast<int>(m);
  std::string names;
  for (const auto& m : p.materials) names += (names.empty() ? "" : ", ") + m.name;
  const bool rz = p.mesh.geometry == Geometry::axisymmetric;

  std::vector<std::pair<long, std::size_t>> order;  // (order key, position) per object
  if (!r.input()) return objects;
  const auto entries = in_deck_order(*r.input(), r.diagnostics().file());
  for (std::size_t pos = 0; pos < entries.size(); ++pos) {
    const auto& entry = entries[pos];
    TableReader o = r.table(entry.name);
    if (!o.input()) continue;
    const std::size_t before = o.diagnostics().messages().size();
    Object ob;
    ob.name = entry.name;
    // `order` lets a resolved deck (whose tables print sorted by name) keep the paint order.
    const long ord = o.integer("order", static_cast<long>(pos), 0, 1000000000L);
    if (!o.has("shape"))
      o.fail("shape", o.key_path("shape") +
                          ": required key is missing (one of box, layer, "
                          "sphere, cylinder)");
    const auto shape = o.optional_string("shape", {"box", "layer", "sphere", "cylinder"});
    if (!o.has("material"))
      o.fail("material",
             o.key_path("material") + ": required key is missing (one of " + names + ")");
    const auto mat = o.optional_string("material");
    if (mat) {
      const auto it = index.find(*mat);
      if (it == index.end())
        o.fail("material", fmt::format("{} = \"{}\": unknown material; defined: {}",
                                       o.key_path("material"), *mat, names));
      else
        ob.material = it->second;
    }
    if (!shape || o.diagnostics().messages().size() != before) continue;

    if (*shape == "box") {
      ob.shape = Shape::box;
      const auto x = extent(o, "x"), y = extent(o, "y");
      if (x && y) ob.x0 = (*x)[0], ob.x1 = (*x)[1], ob.y0 = (*y)[0], ob.y1 = (*y)[1];
    } else if (*shape == "layer") {
      ob.shape = Shape::layer;
      if (const auto y = extent(o, "y")) ob.y0 = (*y)[0], ob.y1 = (*y)[1];
    } else if (*shape == "sphere") {
      ob.shape = Shape::sphere;
      if (!o.has("center"))
        o.fail("center", o.key_path("center") + ": required key is missing (an array [x, y])");
      if (const auto c = o.optional_pair("center")) {
        ob.cx = (*c)[0], ob.cy = (*c)[1];
        if (rz && ob.cx != 0.0)
          o.fail("center", fmt::format("{} = [{:g}, {:g}]: in axisymmetric geometry the centre "
                                       "must be on the axis (x = 0)",
                                       o.key_path("center"), ob.cx, ob.cy));
      }
      ob.radius = o.required_number("radius", Range::positive());
    } else {
      ob.shape = Shape::cylinder;
      ob.radius = o.required_number("radius", Range::positive());
      if (const auto y = extent(o, "y")) ob.y0 = (*y)[0], ob.y1 = (*y)[1];
      ob.cx = o.number("center_x", 0.0);
      if (rz && ob.cx != 0.0)
        o.fail("center_x", fmt::format("{} = {:g}: in axisymmetric geometry the cylinder axis is "
                                       "the symmetry axis (center_x = 0)",
                                       o.key_path("center_x"), ob.cx));
    }
    if (ob.material != 0 && o.diagnostics().messages().size() == before)
      read_state(o, ob, p.materials[static_cast<std::size_t>(ob.material)]);
    o.finish();
    if (o.diagnostics().messages().size() != before) continue;
    order.emplace_back(ord, objects.size());
    objects.push_back(ob);
  }
  r.finish();

  std::stable_sort(order.begin(), order.end());
  std::vector<Object> sorted;
  for (std::size_t k = 0; k < order.size(); ++k) {
    sorted.push_back(objects[order[k].second]);
    // Echo the effective paint order so the resolved deck reproduces it.
    if (auto* out = r.output())
      if (auto* t = out->get_as<toml::table>(sorted.back().name))
        t->insert_or_assign("order", static_cast<int64_t>(k));
  }
  return sorted;
}

}  // namespace crater::setup
