#pragma once
// `crater sweep` results: one record per run, read from the run's summary.json, and the
// results.csv table built from them (docs/cli.md lists its columns).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crater::app {

// What one run's summary.json says: its status and reason, and every other scalar top-level
// key (numbers as JSON writes them, booleans as true/false, strings as they are).
struct RunSummary {
  std::string status;  // empty when summary.json has no string "status"
  std::string reason;
  std::map<std::string, std::string> scalars;
};

// Parses summary.json text; nullopt unless it is one JSON object.
[[nodiscard]] std::optional<RunSummary> parse_run_summary(std::string_view json_text);
// The same from a file; nullopt when the file is missing or unreadable.
[[nodiscard]] std::optional<RunSummary> read_run_summary(const std::filesystem::path& file);

struct RunRecord {
  std::string name;                 // run directory name
  std::vector<std::string> values;  // one per swept key
  std::string status = "not_run";   // completed / failed / error / not_run
  std::string reason;
  std::map<std::string, std::string> scalars;  // from summary.json
};

// The summary columns in results.csv order: the known diagnostics and cost keys first (those
// present in any record), then every other scalar key, sorted by name.
[[nodiscard]] std::vector<std::string> summary_columns(const std::vector<RunRecord>& records);

// results.csv: header "run,<swept keys>,status,reason,<summary columns>", one row per record,
// fields quoted as RFC 4180 says when they hold a comma, quote or line break.
[[nodiscard]] std::string results_csv(const std::vector<std::string>& swept_keys,
                                      const std::vector<RunRecord>& records);

[[nodiscard]] std::string csv_field(std::string_view s);

}  // namespace crater::app
