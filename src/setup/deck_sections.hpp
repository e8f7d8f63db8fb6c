#pragma once
// Internal to the deck reader: one function per deck section, each reading through a
// TableReader into the Problem (errors go to the reader's Diagnostics).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "setup/objects.hpp"
#include "setup/problem.hpp"
#include "setup/table_reader.hpp"

namespace crater::setup {

// A table's entries in the order they appear in the deck text (toml++ tables are sorted maps):
// by source line and column; entries that did not come from the deck file (created by --set)
// go last, by name.
struct Entry {
  std::string name;
  const toml::node* node;
};
std::vector<Entry> in_deck_order(const toml::table& t, const std::string& deck_file);

void read_problem(TableReader r, Problem& p, const std::string& default_name);
// Refuses meshes of more than `max_cells` interior cells before allocating them.
void read_mesh(TableReader r, Problem& p, std::size_t max_cells);
void read_time(TableReader r, TimeControls& t);
void read_numerics(TableReader r, Numerics& n);
void read_output(TableReader r, OutputControls& o);
void read_boundaries(TableReader r, Problem& p);
// Fills p.materials (index 0 void, then the deck's materials in deck order).
void read_materials(TableReader r, Problem& p, const std::filesystem::path& deck_dir);
// Objects in paint order; needs p.materials and p.mesh.geometry.
std::vector<Object> read_objects(TableReader r, const Problem& p);
// Fills p.diagnostics (the impact diagnostics); needs p.materials, p.mesh and the objects.
void read_diagnostics(TableReader r, Problem& p, const std::vector<Object>& objects);

}  // namespace crater::setup
