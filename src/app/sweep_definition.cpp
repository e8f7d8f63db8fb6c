#include "app/sweep_definition.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include <cstdint>
#include <sstream>

namespace crater::app {

namespace {

toml::array string_array(const std::vector<std::string>& v) {
  toml::array a;
  for (const auto& s : v) a.push_back(s);
  return a;
}

std::vector<std::string> strings_of(const toml::node* n) {
  std::vector<std::string> out;
  if (const auto* a = n ? n->as_array() : nullptr)
    for (const auto& e : *a) out.push_back(e.value_or<std::string>(""));
  return out;
}

std::string quoted_list(const std::vector<std::string>& v) {
  return v.empty() ? "none" : fmt::format("{}", fmt::join(v, ", "));
}

}  // namespace

std::string deck_fingerprint(std::string_view text) {
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a offset basis and prime
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

std::string definition_toml(const SweepDefinition& def) {
  toml::table t;
  t.insert("command", def.command);
  t.insert("crater_version", CRATER_VERSION);
  t.insert("deck", def.deck.string());
  t.insert("deck_fnv1a64", def.deck_hash);
  t.insert("set", string_array(def.sets));
  toml::array params;
  for (const auto& p : def.params) {
    toml::table pt;
    pt.insert("key", p.key);
    pt.insert("spec", p.spec);
    pt.insert("values", string_array(p.values));
    params.push_back(std::move(pt));
  }
  t.insert("param", std::move(params));
  std::ostringstream out;
  out << "# crater sweep: this directory's sweep definition. `crater sweep` with the same deck,\n"
         "# --set and --param values resumes it; any other definition is refused.\n"
      << t << '\n';
  return out.str();
}

std::string definition_difference(const SweepDefinition& current, std::string_view recorded,
                                  const std::filesystem::path& file) {
  toml::table t;
  try {
    t = toml::parse(recorded, file.string());
  } catch (const toml::parse_error& e) {
    return fmt::format("{} cannot be read ({})", file.string(), e.description());
  }
  const std::string deck = t["deck"].value_or<std::string>("");
  if (deck != current.deck.string())
    return fmt::format("it was made with the deck {}, not {}", deck, current.deck.string());
  if (t["deck_fnv1a64"].value_or<std::string>("") != current.deck_hash)
    return fmt::format("the deck {} has been edited since that sweep started", deck);
  const auto sets = strings_of(t.get("set"));
  if (sets != current.sets)
    return fmt::format("its --set overrides were [{}], now [{}]", quoted_list(sets),
                       quoted_list(current.sets));
  std::vector<std::string> had, now;
  if (const auto* a = t["param"].as_array())
    for (const auto& e : *a) {
      const toml::table* p = e.as_table();
      if (!p) continue;
      had.push_back(fmt::format("{}=[{}]", (*p)["key"].value_or<std::string>(""),
                                fmt::join(strings_of(p->get("values")), ",")));
    }
  for (const auto& p : current.params)
    now.push_back(fmt::format("{}=[{}]", p.key, fmt::join(p.values, ",")));
  if (had != now)
    return fmt::format("its --param values were {}, now {}", quoted_list(had), quoted_list(now));
  return {};
}

std::string shell_command(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& a : argv) {
    if (!out.empty()) out += ' ';
    const bool plain = !a.empty() && a.find_first_not_of(
                                         "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                         "0123456789_./=:,+-@%") == std::string::npos;
    if (plain) {
      out += a;
      continue;
    }
    out += '\'';
    for (char c : a) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += '\'';
  }
  return out;
}

}  // namespace crater::app
