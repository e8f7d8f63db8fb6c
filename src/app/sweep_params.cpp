#include "app/sweep_params.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>

namespace crater::app {

namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

// A dotted deck key: non-empty parts of letters, digits, '_' or '-' (as --set accepts).
bool valid_key(std::string_view key) {
  if (key.empty()) return false;
  std::size_t part = 0;
  for (char c : key) {
    if (c == '.') {
      if (part == 0) return false;
      part = 0;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') {
      ++part;
    } else {
      return false;
    }
  }
  return part > 0;
}

// Splits at commas that are not inside [], {} or a quoted string (TOML arrays and inline tables
// are single values).
std::vector<std::string> split_top_level(std::string_view s) {
  std::vector<std::string> items;
  int depth = 0;
  char quote = 0;
  std::size_t begin = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (quote) {
      if (c == '\\' && quote == '"' && i + 1 < s.size())
        ++i;
      else if (c == quote)
        quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    } else if (c == ',' && depth == 0) {
      items.push_back(trim(s.substr(begin, i - begin)));
      begin = i + 1;
    }
  }
  items.push_back(trim(s.substr(begin)));
  return items;
}

bool is_integer_literal(std::string_view s) {
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isdigit(static_cast<unsigned char>(c));
  });
}

std::optional<double> parse_finite(const std::string& s) {
  std::string_view v = s;
  if (!v.empty() && v[0] == '+') v.remove_prefix(1);  // from_chars takes no leading '+'
  double x = 0.0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || end != v.data() + v.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

// A float as TOML reads it back as a float: 15 significant digits (drops the ~1e-16 relative
// round-off of start + i * step), with ".0" added to integral values.
std::string float_text(double x) {
  std::string s = fmt::format("{:.15g}", x);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

std::vector<std::string> expand_range(std::string_view arg, const std::vector<std::string>& part) {
  const auto bad = [&](const std::string& why) {
    return SweepParamError(fmt::format("--param {}: {}", arg, why));
  };
  std::vector<std::string> out;
  if (std::all_of(part.begin(), part.end(), is_integer_literal)) {
    std::int64_t v[3];
    for (int k = 0; k < 3; ++k) {
      const std::string& s = part[static_cast<std::size_t>(k)];
      const char* b = s.data() + (s[0] == '+' ? 1 : 0);
      const auto [end, ec] = std::from_chars(b, s.data() + s.size(), v[k]);
      if (ec != std::errc() || end != s.data() + s.size() || std::abs(v[k]) > (1LL << 52))
        throw bad(fmt::format("range value '{}' is out of range (|value| <= 2^52)", s));
    }
    const auto [start, stop, step] = v;
    if (step == 0) throw bad("the step of start:stop:step must not be 0");
    if ((stop - start) != 0 && ((stop - start) > 0) != (step > 0))
      throw bad(fmt::format("step {} never goes from {} to {}", step, start, stop));
    const std::int64_t count = (stop - start) / step + 1;
    if (count > static_cast<std::int64_t>(kMaxSweepRuns))
      throw bad(fmt::format("{} values; at most {} runs", count, kMaxSweepRuns));
    for (std::int64_t i = 0; i < count; ++i) out.push_back(std::to_string(start + i * step));
    return out;
  }
  double v[3];
  for (int k = 0; k < 3; ++k) {
    const auto x = parse_finite(part[static_cast<std::size_t>(k)]);
    if (!x)
      throw bad(fmt::format("'{}' is not a finite number (a range is start:stop:step of numbers)",
                            part[static_cast<std::size_t>(k)]));
    v[k] = *x;
  }
  const auto [start, stop, step] = v;
  if (step == 0.0) throw bad("the step of start:stop:step must not be 0");
  const double q = (stop - start) / step;  // steps from start to stop
  // Inclusive: stop counts when it is within 1e-9 of a step past the last whole step.
  constexpr double kTol = 1e-9;
  if (q < -kTol)
    throw bad(fmt::format("step {:g} never goes from {:g} to {:g}", step, start, stop));
  if (!(q < static_cast<double>(kMaxSweepRuns)))
    throw bad(fmt::format("{:.0f} values or more; at most {} runs", q, kMaxSweepRuns));
  const auto last = static_cast<std::size_t>(std::max(0.0, std::floor(q + kTol)));
  for (std::size_t i = 0; i <= last; ++i) {
    double x = start + static_cast<double>(i) * step;
    if (i == last && std::abs(x - stop) <= kTol * std::abs(step)) x = stop;
    if (std::abs(x) <= kTol * std::abs(step)) x = 0.0;  // e.g. -0.3 + 3 * 0.1 = 5.6e-17
    out.push_back(float_text(x));
  }
  return out;
}

}  // namespace

SweepParam parse_sweep_param(std::string_view arg) {
  const auto eq = arg.find('=');
  if (eq == std::string_view::npos)
    throw SweepParamError(
        fmt::format("--param {}: expected KEY=a,b,c or KEY=start:stop:step", arg));
  SweepParam p;
  p.key = trim(arg.substr(0, eq));
  p.spec = trim(arg.substr(eq + 1));
  if (!valid_key(p.key))
    throw SweepParamError(fmt::format(
        "--param {}: bad key '{}': a dotted deck key whose parts are non-empty names of "
        "letters, digits, '_' or '-'",
        arg, p.key));
  if (p.spec.empty()) throw SweepParamError(fmt::format("--param {}: no values after '='", arg));
  const std::vector<std::string> items = split_top_level(p.spec);
  for (const auto& it : items)
    if (it.empty())
      throw SweepParamError(
          fmt::format("--param {}: empty value in the list (values are separated by ',')", arg));
  // A single unquoted item with ':' is a range (quote a string that contains ':').
  const std::string& first = items.front();
  if (items.size() == 1 && first.find(':') != std::string::npos &&
      std::string_view("\"'[{").find(first.front()) == std::string_view::npos) {
    std::vector<std::string> part;
    for (std::size_t b = 0;;) {
      const auto d = first.find(':', b);
      part.push_back(trim(std::string_view(first).substr(b, d == std::string::npos ? d : d - b)));
      if (d == std::string::npos) break;
      b = d + 1;
    }
    if (part.size() != 3)
      throw SweepParamError(
          fmt::format("--param {}: a range is start:stop:step (three numbers), got {} part{}", arg,
                      part.size(), part.size() == 1 ? "" : "s"));
    p.values = expand_range(arg, part);
  } else {
    p.values = items;
  }
  return p;
}

std::size_t sweep_size(const std::vector<SweepParam>& params) {
  std::size_t n = 1;
  for (const auto& p : params) {
    if (p.values.empty()) return 0;
    if (n > kMaxSweepRuns / p.values.size())
      throw SweepParamError(
          fmt::format("the --param values make more than {} runs", kMaxSweepRuns));
    n *= p.values.size();
  }
  if (n > kMaxSweepRuns)
    throw SweepParamError(
        fmt::format("the --param values make {} runs; at most {}", n, kMaxSweepRuns));
  return n;
}

std::vector<std::string> sweep_values(const std::vector<SweepParam>& params, std::size_t index) {
  std::vector<std::string> v(params.size());
  for (std::size_t k = params.size(); k-- > 0;) {
    const std::size_t n = params[k].values.size();
    v[k] = params[k].values[index % n];
    index /= n;
  }
  return v;
}

std::string sweep_run_name(const std::vector<SweepParam>& params,
                           const std::vector<std::string>& values, std::size_t index,
                           std::size_t total) {
  const std::size_t width =
      std::max<std::size_t>(4, std::to_string(total > 0 ? total - 1 : 0).size());
  std::string name = fmt::format("run_{:0{}}", index, width);
  std::string tail;
  for (std::size_t k = 0; k < params.size() && k < values.size(); ++k) {
    const std::string& key = params[k].key;
    const auto dot = key.rfind('.');
    tail += "_" + (dot == std::string::npos ? key : key.substr(dot + 1)) + "=" + values[k];
  }
  constexpr std::size_t kMaxTail = 120;  // file names stay well under NAME_MAX (255)
  if (tail.size() > kMaxTail) tail.resize(kMaxTail);
  for (char& c : tail)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '=' ||
          c == '+' || c == '-'))
      c = '_';
  return name + tail;
}

}  // namespace crater::app
