#include "app/sweep_results.hpp"

#include <array>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace crater::app {

namespace {

// The fixed leading order of the summary columns (issue #6): the crater and projectile
// diagnostics, then the run's cost and conservation.
constexpr std::array<std::string_view, 20> kKnownColumns = {
    "ppd_m",
    "ppd_over_dp",
    "crater_diameter_m",
    "crater_diameter_over_dp",
    "crater_depth_m",
    "crater_volume_m3",
    "crater_volume_over_vp",
    "projectile_failed",
    "projectile_damaged_mass_fraction",
    "projectile_max_plastic_strain",
    "max_strain_rate",
    "target_damage_radius_m",
    "target_damage_depth_m",
    "steps",
    "t_end",
    "wall_s",
    "ns_per_cell_update",
    "mass_error_rel",
    "energy_error_rel",
    "energy_error_net_rel",
};

}  // namespace

std::optional<RunSummary> parse_run_summary(std::string_view json_text) {
  const nlohmann::json j = nlohmann::json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return std::nullopt;  // also the "discarded" value of a parse error
  RunSummary s;
  for (const auto& [key, v] : j.items()) {
    if (key == "status" || key == "reason") {
      if (v.is_string()) (key == "status" ? s.status : s.reason) = v.get<std::string>();
      continue;
    }
    if (v.is_string())
      s.scalars[key] = v.get<std::string>();
    else if (v.is_number() || v.is_boolean())
      s.scalars[key] = v.dump();  // shortest text that reads back as the same double
  }
  return s;
}

std::optional<RunSummary> read_run_summary(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_run_summary(ss.str());
}

std::vector<std::string> summary_columns(const std::vector<RunRecord>& records) {
  std::set<std::string> present;
  for (const auto& r : records)
    for (const auto& [k, v] : r.scalars) present.insert(k);
  std::vector<std::string> cols;
  for (std::string_view k : kKnownColumns)
    if (present.erase(std::string(k))) cols.emplace_back(k);
  cols.insert(cols.end(), present.begin(), present.end());  // std::set: sorted by name
  return cols;
}

std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + '"';
}

std::string results_csv(const std::vector<std::string>& swept_keys,
                        const std::vector<RunRecord>& records) {
  const std::vector<std::string> cols = summary_columns(records);
  std::string out;
  // Appends one field, with the separator before all but the first of a line.
  const auto field = [&out](std::string_view s, bool first = false) {
    if (!first) out += ',';
    out += csv_field(s);
  };
  field("run", true);
  for (const auto& k : swept_keys) field(k);
  field("status");
  field("reason");
  for (const auto& c : cols) field(c);
  out += '\n';
  for (const auto& r : records) {
    field(r.name, true);
    for (std::size_t k = 0; k < swept_keys.size(); ++k)
      field(k < r.values.size() ? std::string_view(r.values[k]) : std::string_view());
    field(r.status);
    field(r.reason);
    for (const auto& c : cols) {
      const auto it = r.scalars.find(c);
      field(it == r.scalars.end() ? std::string_view() : std::string_view(it->second));
    }
    out += '\n';
  }
  return out;
}

}  // namespace crater::app
