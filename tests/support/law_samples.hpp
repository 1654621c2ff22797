#pragma once
// A sample of any law with a schema (io::Schema), made from the schema alone, so that tests
// over every alternative of a variant need no hand-written list: each parameter takes its
// default, else a point inside its limits (a quarter of a bounded range, 10 above an open
// lower bound), booleans true.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "io/parameter_schema.hpp"

namespace freshflow::testing {

inline std::vector<double> sample_values(const io::Schema& schema) {
  std::vector<double> values;
  for (const auto& p : schema) {
    if (p.fallback)
      values.push_back(*p.fallback);
    else if (p.boolean)
      values.push_back(1.0);
    else if (std::isfinite(p.limits.lo) && std::isfinite(p.limits.hi))
      values.push_back(p.limits.lo + 0.25 * (p.limits.hi - p.limits.lo));
    else
      values.push_back((std::isfinite(p.limits.lo) ? p.limits.lo : 0.0) + 10.0);
  }
  return values;
}

/// The case-file lines `key = value` of a schema's values.
inline std::string schema_lines(const io::Schema& schema, const std::vector<double>& values) {
  std::string text;
  for (std::size_t k = 0; k < schema.size(); ++k)
    text += schema[k].key + " = " +
            (schema[k].boolean ? (values[k] != 0.0 ? "true" : "false")
                               : fmt::format("{:.17g}", values[k])) +
            "\n";
  return text;
}

/// ::testing::Types<...> of a std::variant's alternatives.
template <class Variant>
struct AlternativesOf;
template <class... T>
struct AlternativesOf<std::variant<T...>> {
  using type = ::testing::Types<T...>;
};

}  // namespace freshflow::testing
