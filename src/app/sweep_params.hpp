#pragma once
// `crater sweep --param` values: parsing a list (`KEY=a,b,c`) or an inclusive numeric range
// (`KEY=start:stop:step`), the cartesian product of several parameters, and the run directory
// names derived from the values (deterministic, so a resumed sweep finds the same names).
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace crater::app {

// A bad --param (message names the argument and what is allowed).
struct SweepParamError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct SweepParam {
  std::string key;                  // dotted deck key, e.g. objects.projectile.speed
  std::string spec;                 // the text after '=' as given
  std::vector<std::string> values;  // each passed to a run as --set key=value
};

// Most runs one sweep may define (the product of the value counts).
inline constexpr std::size_t kMaxSweepRuns = 100000;

// Parses "KEY=a,b,c" (values kept as written, trimmed; commas inside [], {} or quotes do not
// split) or "KEY=start:stop:step" (numbers; stop included when it lies within 1e-9 of a step
// of the last value). Integer start, stop and step give integers; otherwise every value is
// written as a TOML float ("1000.0"), with the round-off of start + i * step removed.
// Throws SweepParamError.
[[nodiscard]] SweepParam parse_sweep_param(std::string_view arg);

// Number of runs in the product; throws SweepParamError when it exceeds kMaxSweepRuns.
[[nodiscard]] std::size_t sweep_size(const std::vector<SweepParam>& params);

// The values of run `index` in product order (the last parameter varies fastest).
[[nodiscard]] std::vector<std::string> sweep_values(const std::vector<SweepParam>& params,
                                                    std::size_t index);

// "run_<index>_<name>=<value>_..." with <name> the last dotted part of each key, the index
// zero-padded to the width of the largest index (at least 4), characters outside
// [A-Za-z0-9._=+-] replaced by '_', and the value part cut to keep names short.
[[nodiscard]] std::string sweep_run_name(const std::vector<SweepParam>& params,
                                         const std::vector<std::string>& values, std::size_t index,
                                         std::size_t total);

}  // namespace crater::app
