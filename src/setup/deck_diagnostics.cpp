// The [diagnostics] section: which materials are projectile and target, the original surface,
// d_p and the thresholds of the impact diagnostics (docs/diagnostics.md). Defaults come from the
// object named `projectile`; a deck with neither that object nor projectile_materials has the
// impact diagnostics off.
#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <map>

#include "setup/deck_sections.hpp"

namespace crater::setup {

namespace {

constexpr const char* kProjectileObject = "projectile";

// Reads an array of material names into indices (each a defined, non-void material, no
// repeats); nullopt (an error recorded) on any problem.
std::optional<std::vector<int>> material_list(TableReader& r, std::string_view key,
                                              const Problem& p) {
  const toml::node* n = r.node(key);
  if (!n) return std::nullopt;
  std::map<std::string, int, std::less<>> index;
  std::string names;
  for (std::size_t m = 1; m < p.materials.size(); ++m) {
    index[p.materials[m].name] = static_cast<int>(m);
    names += (names.empty() ? "" : ", ") + p.materials[m].name;
  }
  const toml::array* a = n->as_array();
  if (!a || a->empty()) {
    r.fail(key, fmt::format("{} = {}: expected a non-empty array of material names (defined: {})",
                            r.key_path(key), render(*n), names));
    return std::nullopt;
  }
  std::vector<int> out;
  toml::array echo;
  for (const auto& e : *a) {
    const auto s = e.value<std::string>();
    const auto it = s ? index.find(*s) : index.end();
    if (it == index.end()) {
      r.fail(key, fmt::format("{} = {}: entry {} is not a non-void material name; defined: {}",
                              r.key_path(key), render(*n), render(e), names));
      return std::nullopt;
    }
    if (std::find(out.begin(), out.end(), it->second) != out.end()) {
      r.fail(key, fmt::format("{} = {}: \"{}\" is listed twice", r.key_path(key), render(*n), *s));
      return std::nullopt;
    }
    out.push_back(it->second);
    echo.push_back(*s);
  }
  r.echo(key, std::move(echo));
  return out;
}

toml::array names_of(const Problem& p, const std::vector<int>& mats) {
  toml::array a;
  for (int m : mats) a.push_back(p.materials[static_cast<std::size_t>(m)].name);
  return a;
}

// d_p of the projectile object where its shape defines one (sphere, cylinder: 2 radius; an RZ
// box on the axis: 2 x its outer radius).
std::optional<double> object_diameter(const Object& ob, bool rz) {
  if (ob.shape == Shape::sphere || ob.shape == Shape::cylinder) return 2.0 * ob.radius;
  if (ob.shape == Shape::box && rz && ob.x0 <= 0.0) return 2.0 * ob.x1;
  return std::nullopt;
}

// Width of the interior y cell just below `surface` (the cell whose top face is the first node
// at or above it).
double cell_below(const Mesh& m, double surface) {
  for (int j = 0; j < m.ny; ++j)
    if (m.y_node(j + 1) >= surface) return m.width_y(j);
  return m.width_y(m.ny - 1);
}

}  // namespace

void read_diagnostics(TableReader r, Problem& p, const std::vector<Object>& objects) {
  ImpactDiagnosticsControls& d = p.diagnostics;
  const Object* projectile = nullptr;
  for (const auto& ob : objects)
    if (ob.name == kProjectileObject && ob.material != 0) projectile = &ob;
  const bool rz = p.mesh.geometry == Geometry::axisymmetric;
  const bool mesh_ok = p.mesh.ny > 0 && p.mesh.nx > 0;
  const std::size_t before = r.diagnostics().messages().size();

  d.enabled = r.boolean("enabled", projectile != nullptr || r.has("projectile_materials"));
  const auto proj = material_list(r, "projectile_materials", p);
  const auto target = material_list(r, "target_materials", p);
  const double y_lo = mesh_ok ? p.mesh.y_node(0) : -std::numeric_limits<double>::infinity();
  const double y_hi = mesh_ok ? p.mesh.y_node(p.mesh.ny) : std::numeric_limits<double>::infinity();
  const auto surface = r.optional_number("surface", Range::closed(y_lo, y_hi));
  const auto dp = r.optional_number("projectile_diameter", Range::positive());
  const auto thr = r.optional_number("fraction_threshold", {0.0, 1.0, true, true});
  const auto outline = r.optional_number("outline_fraction", {0.0, 1.0, true, true});
  const auto min_depth = r.optional_number("crater_min_depth", Range::non_negative());
  r.finish();
  if (!d.enabled || r.diagnostics().messages().size() != before) return;

  if (proj) {
    d.projectile_materials = *proj;
  } else if (projectile) {
    d.projectile_materials = {projectile->material};
    r.echo("projectile_materials", names_of(p, d.projectile_materials));
  } else {
    r.node("projectile_materials");
    r.fail("projectile_materials",
           fmt::format("{}: required key is missing (an array of material names): no object is "
                       "named '{}' to take the projectile from",
                       r.key_path("projectile_materials"), kProjectileObject));
    return;
  }
  const auto is_projectile = [&](int m) {
    return std::find(d.projectile_materials.begin(), d.projectile_materials.end(), m) !=
           d.projectile_materials.end();
  };
  if (target) {
    for (int m : *target)
      if (is_projectile(m)) {
        r.fail("target_materials", fmt::format("{}: \"{}\" is also a projectile material",
                                               r.key_path("target_materials"),
                                               p.materials[static_cast<std::size_t>(m)].name));
        return;
      }
    d.target_materials = *target;
  } else {
    d.target_materials.clear();
    for (std::size_t m = 1; m < p.materials.size(); ++m)
      if (!is_projectile(static_cast<int>(m))) d.target_materials.push_back(static_cast<int>(m));
    r.echo("target_materials", names_of(p, d.target_materials));
  }

  d.surface = surface.value_or(0.0);
  if (!surface) {
    if (mesh_ok && !Range::closed(y_lo, y_hi).contains(0.0)) {
      r.node("surface");
      r.fail("surface", fmt::format("{}: required key is missing: the default 0 lies outside the "
                                    "mesh, allowed {}",
                                    r.key_path("surface"), Range::closed(y_lo, y_hi).describe()));
      return;
    }
    r.echo("surface", d.surface);
  }

  if (dp) {
    d.projectile_diameter = *dp;
  } else if (const auto od = projectile ? object_diameter(*projectile, rz) : std::nullopt) {
    d.projectile_diameter = *od;
    r.echo("projectile_diameter", d.projectile_diameter);
  } else {
    r.node("projectile_diameter");
    r.fail("projectile_diameter",
           fmt::format("{}: required key is missing (a number in (0, inf) m): {}",
                       r.key_path("projectile_diameter"),
                       projectile ? "the object 'projectile' is not a sphere, cylinder or RZ box "
                                    "on the axis"
                                  : "no object is named 'projectile'"));
    return;
  }

  d.fraction_threshold = thr.value_or(d.fraction_threshold);
  if (!thr) r.echo("fraction_threshold", d.fraction_threshold);
  d.outline_fraction = outline.value_or(d.outline_fraction);
  if (!outline) r.echo("outline_fraction", d.outline_fraction);
  // Default: one cell of the fine zone at the surface, the smallest depth the profile resolves.
  d.crater_min_depth = min_depth ? *min_depth : (mesh_ok ? cell_below(p.mesh, d.surface) : 0.0);
  if (!min_depth) r.echo("crater_min_depth", d.crater_min_depth);
}

}  // namespace crater::setup
