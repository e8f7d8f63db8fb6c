// Deck entry points: parse, apply --set overrides, read every section, paint the objects.
#include "setup/deck.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "setup/deck_sections.hpp"
#include "setup/material_library.hpp"

namespace crater {

namespace {

std::string join_lines(const std::vector<std::string>& msgs) {
  std::string s;
  for (const auto& m : msgs) s += (s.empty() ? "" : "\n") + m;
  return s;
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

bool bare_key(std::string_view k) {
  if (k.empty()) return false;
  for (char c : k)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

// Parses `text` as the value of a TOML key; nullopt if it is not one valid TOML value.
std::optional<toml::table> parse_value(const std::string& text) {
  try {
    toml::table t = toml::parse("v = " + text, std::string("--set"));
    if (t.size() == 1 && t.contains("v")) return t;
  } catch (const toml::parse_error&) {
  }
  return std::nullopt;
}

}  // namespace

DeckError::DeckError(std::vector<std::string> msgs)
    : std::runtime_error(join_lines(msgs)), messages(std::move(msgs)) {}

void apply_override(toml::table& deck, std::string_view assignment,
                    std::vector<std::string>& errors) {
  const auto fail = [&](const std::string& why) {
    errors.push_back(fmt::format("--set {}: error: {}", assignment, why));
  };
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos) return fail("expected dotted.key=value");
  const std::string key = trim(assignment.substr(0, eq));
  const std::string value = trim(assignment.substr(eq + 1));
  std::vector<std::string> parts;
  for (std::size_t b = 0;;) {
    const auto d = key.find('.', b);
    parts.push_back(key.substr(b, d == std::string::npos ? std::string::npos : d - b));
    if (d == std::string::npos) break;
    b = d + 1;
  }
  for (const auto& p : parts)
    if (!bare_key(p))
      return fail(
          fmt::format("bad key '{}': each dotted part must be a non-empty name of "
                      "letters, digits, '_' or '-'",
                      key));
  if (value.empty()) return fail("empty value");

  toml::table* t = &deck;
  std::string walked;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    walked += (walked.empty() ? "" : ".") + parts[k];
    toml::node* n = t->get(parts[k]);
    if (!n) {
      t->insert(parts[k], toml::table{});
      n = t->get(parts[k]);
    }
    t = n->as_table();
    if (!t) return fail(fmt::format("'{}' is a {}, not a table", walked, setup::type_name(*n)));
  }
  // A TOML value if it parses as one, else the text as a bare string (quoted and re-parsed so
  // the node remembers it came from --set).
  auto parsed = parse_value(value);
  if (!parsed) {
    std::string quoted;
    for (char c : value) {
      if (c == '"' || c == '\\') quoted += '\\';
      quoted += c;
    }
    parsed = parse_value("\"" + quoted + "\"");
    if (!parsed) return fail("cannot use the value as a string");
  }
  static_cast<toml::node&&>(*parsed->get("v")).visit([&](auto&& n) {
    t->insert_or_assign(parts.back(), std::move(n));
  });
}

Problem parse_deck(std::string_view text, const std::vector<std::string>& overrides,
                   const std::filesystem::path& deck_path, std::size_t max_cells) {
  const std::string file = deck_path.string();
  toml::table deck;
  try {
    deck = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw DeckError({fmt::format("{}:{}:{}: error: TOML syntax: {}", file, e.source().begin.line,
                                 e.source().begin.column, e.description())});
  }
  std::vector<std::string> set_errors;
  for (const auto& o : overrides) apply_override(deck, o, set_errors);
  if (!set_errors.empty()) throw DeckError(set_errors);
  setup::merge_library_materials(deck, set_errors);
  if (!set_errors.empty()) throw DeckError(set_errors);

  using setup::TableReader;
  setup::Diagnostics diag(file);
  Problem p;
  TableReader root(&deck, &p.resolved, "", diag);
  setup::read_problem(root.table("problem"), p, deck_path.stem().string());
  setup::read_mesh(root.table("mesh"), p, max_cells);
  if (!root.has("time")) root.fail("time", "time: required table is missing ([time] with end)");
  setup::read_time(root.table("time"), p.time);
  setup::read_numerics(root.table("numerics"), p.numerics);
  setup::read_output(root.table("output"), p.output);
  setup::read_boundaries(root.table("boundaries"), p);
  setup::read_materials(root.table("materials"), p, deck_path.parent_path());
  const auto objects = setup::read_objects(root.table("objects"), p);
  setup::read_diagnostics(root.table("diagnostics"), p, objects);
  if (p.numerics.projectile_slip && p.diagnostics.projectile_materials.empty())
    root.fail("numerics",
              "numerics.projectile_slip = true needs the projectile's materials: an object named "
              "'projectile' or diagnostics.projectile_materials (with diagnostics.enabled true)");
  if (p.numerics.free_slip && !p.numerics.projectile_slip)
    root.fail("numerics",
              "numerics.slip_acceleration = \"free\" needs numerics.projectile_slip = "
              "true (the relative velocity it accelerates)");
  if (p.numerics.slip_friction > 0.0 && !p.numerics.free_slip)
    root.fail("numerics",
              "numerics.slip_friction > 0 needs numerics.slip_acceleration = "
              "\"free\" (the friction acts on the free sliding)");
  if (p.numerics.free_slip && p.numerics.rz_area_weighted)
    root.fail("numerics",
              "numerics.slip_acceleration = \"free\" needs numerics.rz_forces = "
              "\"volume\" (its side forces are the volume-consistent ones)");
  root.finish();
  if (!diag.ok()) throw DeckError(diag.messages());
  try {
    setup::paint(p, objects);
  } catch (const std::exception& e) {
    throw DeckError({fmt::format("{}: error: setting up the initial state: {}", file, e.what())});
  }
  return p;
}

Problem load_deck(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DeckError({fmt::format("{}: error: cannot read the deck file", file.string())});
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_deck(ss.str(), overrides, file);
}

std::string describe(const Problem& p) {
  const Mesh& m = p.mesh;
  std::string mats;
  for (std::size_t k = 1; k < p.materials.size(); ++k)
    mats += fmt::format("{}{} ({})", k > 1 ? ", " : "", p.materials[k].name,
                        eos::name(p.materials[k].eos));
  std::string objs;
  int nobj = 0;
  if (const auto* t = p.resolved["objects"].as_table()) {
    std::vector<std::pair<int64_t, std::string>> list;
    for (auto&& [k, v] : *t) {
      const auto* o = v.as_table();
      if (!o) continue;
      list.emplace_back(
          (*o)["order"].value_or<int64_t>(0),
          fmt::format("{} ({} of {})", k.str(), (*o)["shape"].value_or<std::string>("?"),
                      (*o)["material"].value_or<std::string>("?")));
    }
    std::sort(list.begin(), list.end());
    for (const auto& [ord, s] : list) objs += (nobj++ ? ", " : "") + s;
  }
  return fmt::format(
      "Problem '{}': {} geometry, mesh {} x {} = {} cells over x [{:g}, {:g}] m, y [{:g}, {:g}] "
      "m (smallest cell {:g} m); {} material{}: {}; {} object{} painted in order: {}; end time "
      "{:g} s, CFL {:g}.",
      p.name, to_string(m.geometry), m.nx, m.ny, m.interior_cells(), m.x_node(0), m.x_node(m.nx),
      m.y_node(0), m.y_node(m.ny), m.min_width(), p.materials.size() - 1,
      p.materials.size() == 2 ? "" : "s", mats, nobj, nobj == 1 ? "" : "s",
      nobj ? objs : std::string("none (all void)"), p.time.t_end, p.time.cfl);
}

}  // namespace crater
