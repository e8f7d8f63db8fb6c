#include "setup/table_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

namespace crater::setup {

namespace {

std::string format_bound(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return fmt::format("{:g}", x);
}

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& it : items) s += (s.empty() ? "" : ", ") + it;
  return s;
}

}  // namespace

void Diagnostics::error(const toml::node* at, const std::string& message) {
  messages_.push_back(location(at) + ": error: " + message);
}

std::string Diagnostics::location(const toml::node* at) const {
  if (at) {
    const auto& src = at->source();
    const bool from_deck = src.path && *src.path == file_;
    if (from_deck && src.begin.line > 0)
      return fmt::format("{}:{}:{}", file_, src.begin.line, src.begin.column);
    if (src.path && *src.path == "--set") return fmt::format("{} (--set)", file_);
  }
  return file_;
}

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  return fmt::format("{}{}, {}{}", lo_open || std::isinf(lo) ? "(" : "[", format_bound(lo),
                     format_bound(hi), hi_open || std::isinf(hi) ? ")" : "]");
}

std::string render(const toml::node& n) {
  if (n.is_table()) return "a table";
  if (const auto* str = n.as_string()) {
    // Double quotes in messages, whichever quoting the deck used.
    std::string q = "\"";
    for (char c : str->get())
      q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    return q + "\"";
  }
  std::ostringstream os;
  n.visit([&](const auto& v) { os << v; });
  // toml++ prints some arrays over several lines; messages are one line each: a newline and the
  // indentation after it become one space.
  std::string out;
  bool indent = false;
  for (const char c : os.str()) {
    if (c == '\n') {
      out += ' ';
      indent = true;
    } else if (!(indent && c == ' ')) {
      out += c;
      indent = false;
    }
  }
  return out;
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "table";
    case toml::node_type::array:
      return "array";
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "float";
    case toml::node_type::boolean:
      return "boolean";
    default:
      return "date/time";
  }
}

TableReader::TableReader(const toml::table* in, toml::table* out, std::string path,
                         Diagnostics& diag)
    : in_(in), out_(out), path_(std::move(path)), diag_(&diag) {}

std::string TableReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

const toml::node* TableReader::find(std::string_view key) {
  allowed_.emplace(key);
  return in_ ? in_->get(key) : nullptr;
}

bool TableReader::has(std::string_view key) const {
  return in_ && in_->contains(key);
}

const toml::node* TableReader::node(std::string_view key) {
  return find(key);
}

void TableReader::fail(std::string_view key, const std::string& message) {
  const toml::node* at = in_ ? in_->get(key) : nullptr;
  diag_->error(at ? at : in_, message);
}

void TableReader::type_error(std::string_view key, const toml::node& n, std::string_view expected) {
  diag_->error(&n, fmt::format("{} = {}: expected {}, got {}", key_path(key), render(n), expected,
                               type_name(n)));
}

std::optional<double> TableReader::optional_number(std::string_view key, Range r) {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  if (!n->is_number()) {
    type_error(key, *n, "a number");
    return std::nullopt;
  }
  const double x = n->value<double>().value_or(0.0);
  if (!r.contains(x)) {
    diag_->error(n, fmt::format("{} = {}: out of range, allowed {}", key_path(key), render(*n),
                                r.describe()));
    return std::nullopt;
  }
  echo(key, x);
  return x;
}

double TableReader::number(std::string_view key, double fallback, Range r) {
  const bool present = has(key);
  if (auto x = optional_number(key, r)) return *x;
  if (!present) echo(key, fallback);
  return fallback;
}

double TableReader::required_number(std::string_view key, Range r) {
  if (!has(key)) {
    find(key);
    diag_->error(in_, fmt::format("{}: required key is missing (a number in {})", key_path(key),
                                  r.describe()));
    return 0.0;
  }
  return optional_number(key, r).value_or(0.0);
}

std::optional<long> TableReader::optional_integer(std::string_view key, long lo, long hi) {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  if (!n->is_integer()) {
    type_error(key, *n, "an integer");
    return std::nullopt;
  }
  const auto x = n->value<int64_t>().value_or(0);
  if (x < lo || x > hi) {
    diag_->error(n, fmt::format("{} = {}: out of range, allowed integers in [{}, {}]",
                                key_path(key), x, lo, hi));
    return std::nullopt;
  }
  echo(key, static_cast<int64_t>(x));
  return static_cast<long>(x);
}

long TableReader::integer(std::string_view key, long fallback, long lo, long hi) {
  const bool present = has(key);
  if (auto x = optional_integer(key, lo, hi)) return *x;
  if (!present) echo(key, static_cast<int64_t>(fallback));
  return fallback;
}

bool TableReader::boolean(std::string_view key, bool fallback) {
  const toml::node* n = find(key);
  if (!n) {
    echo(key, fallback);
    return fallback;
  }
  if (!n->is_boolean()) {
    type_error(key, *n, "a boolean (true or false)");
    return fallback;
  }
  const bool b = n->value<bool>().value_or(fallback);
  echo(key, b);
  return b;
}

std::optional<std::string> TableReader::optional_string(std::string_view key,
                                                        const std::vector<std::string>& allowed) {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  if (!n->is_string()) {
    type_error(key, *n, allowed.empty() ? std::string("a string") : "one of " + join(allowed));
    return std::nullopt;
  }
  std::string s = n->value<std::string>().value_or("");
  if (!allowed.empty()) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == s;
    if (!ok) {
      diag_->error(n, fmt::format("{} = \"{}\": not allowed, expected one of {}", key_path(key), s,
                                  join(allowed)));
      return std::nullopt;
    }
  }
  echo(key, s);
  return s;
}

std::string TableReader::string(std::string_view key, std::string fallback,
                                const std::vector<std::string>& allowed) {
  const bool present = has(key);
  if (auto s = optional_string(key, allowed)) return *s;
  if (!present) echo(key, fallback);
  return fallback;
}

std::optional<std::array<double, 2>> TableReader::optional_pair(std::string_view key, Range r) {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number()) {
    type_error(key, *n, "an array of two numbers");
    return std::nullopt;
  }
  const std::array<double, 2> p{(*a)[0].value<double>().value_or(0.0),
                                (*a)[1].value<double>().value_or(0.0)};
  for (double x : p)
    if (!r.contains(x)) {
      diag_->error(n, fmt::format("{} = {}: out of range, each entry allowed in {}", key_path(key),
                                  render(*n), r.describe()));
      return std::nullopt;
    }
  echo(key, toml::array{p[0], p[1]});
  return p;
}

TableReader TableReader::table(std::string_view key) {
  const toml::node* n = find(key);
  const toml::table* t = n ? n->as_table() : nullptr;
  if (n && !t) type_error(key, *n, "a table");
  toml::table* out = nullptr;
  if (out_) {
    out_->insert_or_assign(key, toml::table{});
    out = out_->get_as<toml::table>(key);
  }
  return TableReader(t, out, key_path(key), *diag_);
}

void TableReader::finish() {
  if (!in_) return;
  std::vector<std::string> allowed(allowed_.begin(), allowed_.end());
  for (auto&& [k, v] : *in_) {
    if (allowed_.contains(k.str())) continue;
    diag_->error(&v, fmt::format("{} = {}: unknown key{}", key_path(k.str()), render(v),
                                 allowed.empty() ? std::string(" (no keys allowed here)")
                                                 : "; allowed here: " + join(allowed)));
  }
}

}  // namespace crater::setup
