#include "setup/material_library.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <optional>
#include <set>

namespace crater::setup {

namespace {

// The deck's keys over the entry's: sub-tables merge recursively, anything else is replaced.
void overlay(toml::table& base, const toml::table& top) {
  for (const auto& [key, node] : top) {
    toml::node* b = base.get(key);
    if (b && b->is_table() && node.is_table()) {
      overlay(*b->as_table(), *node.as_table());
    } else {
      base.insert_or_assign(key, node);
    }
  }
}

}  // namespace

std::filesystem::path material_library_path() {
  if (const char* env = std::getenv("CRATER_MATERIAL_LIBRARY"); env && *env) return env;
  return CRATER_MATERIAL_LIBRARY;
}

void merge_library_materials(toml::table& deck, std::vector<std::string>& errors) {
  std::set<std::string> wanted;
  const toml::table* mats = deck["materials"].as_table();
  if (mats)
    for (const auto& [name, node] : *mats)
      if (node.is_table() && !node.as_table()->contains("eos")) wanted.insert(std::string(name));
  if (const toml::table* objs = deck["objects"].as_table())
    for (const auto& [name, node] : *objs)
      if (const auto* ob = node.as_table())
        if (auto m = (*ob)["material"].value<std::string>())
          if (*m != "void" && !(mats && mats->contains(*m))) wanted.insert(*m);
  if (wanted.empty()) return;

  const std::filesystem::path path = material_library_path();
  toml::table lib;
  try {
    lib = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    errors.push_back(fmt::format("{}:{}:{}: error: material library: {}", path.string(),
                                 e.source().begin.line, e.source().begin.column, e.description()));
    return;
  }
  if (!deck.contains("materials")) deck.insert("materials", toml::table{});
  toml::table& out = *deck["materials"].as_table();
  for (const auto& name : wanted) {
    const toml::table* entry = lib[name].as_table();
    if (!entry) continue;  // the deck reader reports the unknown material
    toml::table merged = *entry;
    if (const toml::table* given = out[name].as_table()) overlay(merged, *given);
    out.insert_or_assign(name, std::move(merged));
  }
}

}  // namespace crater::setup
