#include "io/case_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "core/errors.hpp"
#include "io/case_text.hpp"

namespace freshflow::io {
namespace {

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream stream(key);
  for (std::string part; std::getline(stream, part, '.');) parts.push_back(part);
  return parts;
}

/// The table that holds the last part of a dotted key, created on the way where missing; a
/// part that exists but is not a table is an error naming the key.
toml::table& parent_table(toml::table& root, const std::vector<std::string>& parts,
                          const std::string& key) {
  toml::table* table = &root;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    auto* node = table->get(parts[k]);
    if (node == nullptr)
      node = table->insert_or_assign(parts[k], toml::table{}).first->second.as_table();
    table = node->as_table();
    if (table == nullptr) throw InputError(key, fmt::format("'{}' is not a table", parts[k]));
  }
  return *table;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

void collect_leaf_keys(const toml::table& table, const std::string& prefix,
                       std::vector<std::string>& out) {
  for (const auto& [name, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (const auto* sub = node.as_table())
      collect_leaf_keys(*sub, key, out);
    else
      out.push_back(key);
  }
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    default:
      return "a date or time";
  }
}

std::string format_number(double x) {
  return fmt::format("{:g}", x);
}

}  // namespace

bool Limits::admits(double x) const {
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

std::string Limits::describe(const std::string& unit) const {
  const std::string u = unit.empty() ? "" : " " + unit;
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return fmt::format("between {}{} and {}{}", format_number(lo), u, format_number(hi), u);
  if (has_lo) return fmt::format("{} {}{}", lo_open ? ">" : ">=", format_number(lo), u);
  if (has_hi) return fmt::format("{} {}{}", hi_open ? "<" : "<=", format_number(hi), u);
  return "finite";
}

CaseReader::CaseReader(toml::table table) : input_(std::move(table)) {}

CaseReader CaseReader::from_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, "cannot open the case file");
  std::stringstream content;
  content << file.rdbuf();
  return from_text(content.str(), path);
}

CaseReader CaseReader::from_text(std::string_view text, const std::string& source) {
  check_case_text(text, source);
  try {
    return CaseReader(toml::parse(text, source));
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw InputError(source, fmt::format("TOML syntax error at line {}, column {}: {}", where.line,
                                         where.column, e.description()));
  }
}

void CaseReader::set_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", fmt::format("'{}' is not KEY=VALUE", assignment));
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  check_case_text(value, "--set " + key);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};  // a bare word is taken as a string
  }
  const auto parts = split_key(key);
  parent_table(input_, parts, key).insert_or_assign(parts.back(), std::move(*parsed.get("v")));
}

const toml::node* CaseReader::find(const std::string& key) const {
  const toml::table* table = &input_;
  const auto parts = split_key(key);
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    const auto* node = table->get(parts[k]);
    if (node == nullptr) return nullptr;
    table = node->as_table();
    if (table == nullptr) throw InputError(key, fmt::format("'{}' must be a table", parts[k]));
  }
  return table->get(parts.back());
}

bool CaseReader::has(const std::string& key) const {
  return find(key) != nullptr;
}

template <class T>
void CaseReader::record(const std::string& key, T&& value) {
  used_.insert(key);
  const auto parts = split_key(key);
  parent_table(resolved_, parts, key).insert_or_assign(parts.back(), std::forward<T>(value));
}

std::optional<double> CaseReader::optional_real(const std::string& key, Limits limits,
                                                const std::string& unit) {
  used_.insert(key);
  const auto* node = find(key);
  if (node == nullptr) return std::nullopt;
  double x = 0.0;
  if (const auto* f = node->as_floating_point())
    x = f->get();
  else if (const auto* i = node->as_integer())
    x = static_cast<double>(i->get());
  else
    throw InputError(key, fmt::format("must be a number{}, got {}",
                                      unit.empty() ? "" : " in " + unit, type_name(*node)));
  if (!std::isfinite(x)) throw InputError(key, "must be a finite number");
  if (!limits.admits(x))
    throw InputError(key,
                     fmt::format("must be {}, got {}", limits.describe(unit), format_number(x)));
  record(key, toml::value<double>(x));
  return x;
}

double CaseReader::real(const std::string& key, double fallback, Limits limits,
                        const std::string& unit) {
  if (auto x = optional_real(key, limits, unit)) return *x;
  record(key, toml::value<double>(fallback));
  return fallback;
}

double CaseReader::real(const std::string& key, Limits limits, const std::string& unit) {
  if (auto x = optional_real(key, limits, unit)) return *x;
  throw InputError(key, fmt::format("is required ({})", unit.empty() ? "a number" : "in " + unit));
}

long CaseReader::integer(const std::string& key, long fallback, long lo, long hi) {
  const auto* node = find(key);
  long x = fallback;
  if (node != nullptr) {
    const auto* i = node->as_integer();
    if (i == nullptr)
      throw InputError(key, fmt::format("must be an integer, got {}", type_name(*node)));
    if (i->get() < lo || i->get() > hi)
      throw InputError(key, fmt::format("must be between {} and {}, got {}", lo, hi, i->get()));
    x = static_cast<long>(i->get());
  }
  record(key, toml::value<int64_t>(x));
  return x;
}

bool CaseReader::boolean(const std::string& key, bool fallback) {
  const auto* node = find(key);
  bool x = fallback;
  if (node != nullptr) {
    const auto* b = node->as_boolean();
    if (b == nullptr)
      throw InputError(key, fmt::format("must be true or false, got {}", type_name(*node)));
    x = b->get();
  }
  record(key, toml::value<bool>(x));
  return x;
}

std::string CaseReader::choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& options) {
  const auto* node = find(key);
  std::string x = fallback;
  if (node != nullptr) {
    const auto* s = node->as_string();
    if (s == nullptr)
      throw InputError(key, fmt::format("must be one of \"{}\", got {}",
                                        fmt::join(options, "\", \""), type_name(*node)));
    x = s->get();
  }
  if (std::find(options.begin(), options.end(), x) == options.end())
    throw InputError(
        key, fmt::format("must be one of \"{}\", got \"{}\"", fmt::join(options, "\", \""), x));
  record(key, toml::value<std::string>(x));
  return x;
}

std::string CaseReader::choice(const std::string& key, const std::vector<std::string>& options) {
  if (!has(key))
    throw InputError(key, fmt::format("is required (one of \"{}\")", fmt::join(options, "\", \"")));
  return choice(key, options.front(), options);
}

namespace {

/// The number of a TOML element, or nothing for another type.
std::optional<double> number_of(const toml::node& element) {
  if (const auto* f = element.as_floating_point()) return f->get();
  if (const auto* i = element.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

}  // namespace

std::vector<double> CaseReader::real_list(const std::string& key,
                                          const std::vector<double>& fallback, Limits limits,
                                          const std::string& unit) {
  const auto* node = find(key);
  std::vector<double> out = fallback;
  if (node != nullptr) {
    const auto* array = node->as_array();
    if (array == nullptr)
      throw InputError(key, fmt::format("must be an array of numbers, got {}", type_name(*node)));
    out.clear();
    for (const auto& element : *array) {
      const auto x = number_of(element);
      if (!x) throw InputError(key, "must be an array of numbers");
      if (!std::isfinite(*x) || !limits.admits(*x))
        throw InputError(key, fmt::format("every entry must be {}, got {}", limits.describe(unit),
                                          format_number(*x)));
      out.push_back(*x);
    }
  }
  toml::array resolved;
  for (double x : out) resolved.push_back(x);
  record(key, std::move(resolved));
  return out;
}

std::vector<std::array<double, 2>> CaseReader::real_pairs(
    const std::string& key, const std::vector<std::array<double, 2>>& fallback, Limits limits,
    const std::string& unit) {
  const auto* node = find(key);
  std::vector<std::array<double, 2>> out = fallback;
  if (node != nullptr) {
    const auto* array = node->as_array();
    if (array == nullptr)
      throw InputError(
          key, fmt::format("must be an array of pairs [[a, b], ...], got {}", type_name(*node)));
    out.clear();
    for (const auto& element : *array) {
      const auto* pair = element.as_array();
      if (pair == nullptr || pair->size() != 2)
        throw InputError(key, fmt::format("must be an array of pairs [[a, b], ...]: entry {} is "
                                          "not a pair",
                                          out.size() + 1));
      std::array<double, 2> entry{};
      for (std::size_t k = 0; k < 2; ++k) {
        const auto x = number_of(*pair->get(k));
        if (!x)
          throw InputError(key, fmt::format("entry {} must be a pair of numbers", out.size() + 1));
        if (!std::isfinite(*x) || !limits.admits(*x))
          throw InputError(key, fmt::format("every number must be {}, got {}",
                                            limits.describe(unit), format_number(*x)));
        entry[k] = *x;
      }
      out.push_back(entry);
    }
  }
  toml::array resolved;
  for (const auto& [a, b] : out) resolved.push_back(toml::array{a, b});
  record(key, std::move(resolved));
  return out;
}

void CaseReader::ignore(const std::string& key) {
  used_.insert(key);
}

void CaseReader::set_aside(const std::string& key, const std::string& owner) {
  set_aside_.emplace(key, owner);
}

namespace {

/// The entry of `entries` (keys or sections) that is `key` or a section holding it.
template <class Entries>
auto covering(const Entries& entries, const std::string& key) {
  for (auto it = entries.begin(); it != entries.end(); ++it) {
    const std::string& entry = [&]() -> const std::string& {
      if constexpr (std::is_same_v<Entries, std::set<std::string>>)
        return *it;
      else
        return it->first;
    }();
    if (entry == key || key.rfind(entry + ".", 0) == 0) return it;
  }
  return entries.end();
}

}  // namespace

std::vector<std::string> CaseReader::finish() const {
  std::vector<std::string> keys;
  collect_leaf_keys(input_, "", keys);
  std::vector<std::pair<std::string, std::vector<std::string>>> aside;  // owner, its keys
  for (const auto& key : keys) {
    if (covering(used_, key) != used_.end()) continue;  // read, or in an ignored section
    if (const auto owner = covering(set_aside_, key); owner != set_aside_.end()) {
      auto group = std::find_if(aside.begin(), aside.end(),
                                [&](const auto& g) { return g.first == owner->second; });
      if (group == aside.end()) group = aside.insert(aside.end(), {owner->second, {}});
      group->second.push_back(key);
      continue;
    }
    std::string best;
    std::size_t best_distance = 4;
    auto consider = [&](const std::string& candidate) {
      const auto d = edit_distance(key, candidate);
      if (d < best_distance) best_distance = d, best = candidate;
    };
    for (const auto& u : used_) consider(u);
    for (const auto& [aside, owner] : set_aside_) consider(aside);
    throw InputError(
        key, best.empty() ? "unknown key" : fmt::format("unknown key (did you mean '{}'?)", best));
  }
  std::vector<std::string> warnings;
  for (const auto& [owner, owned] : aside)
    warnings.push_back(fmt::format("{} belong{} to {}: ignored", fmt::join(owned, ", "),
                                   owned.size() > 1 ? "" : "s", owner));
  return warnings;
}

std::string CaseReader::resolved_text() const {
  std::stringstream out;
  // Full float precision: `--resume` reads this file back, and must get the same numbers.
  out << "# The resolved case: every key freshflow read, defaults filled in.\n" << resolved_;
  return out.str() + "\n";
}

}  // namespace freshflow::io
