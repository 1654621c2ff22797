#pragma once
// One case-file parameter of a law: its key, unit, admissible range and default. A law's
// schema is the list of these; reading it, writing it back and telling which law a key
// belongs to all follow from the list.

#include <optional>
#include <string>
#include <vector>

#include "io/case_reader.hpp"

namespace freshflow::io {

struct Parameter {
  std::string key;                 ///< the full dotted key, e.g. "material.yield_stress"
  std::string unit;                ///< "" for a pure number
  Limits limits = Limits::any();   ///< ignored for a boolean
  std::optional<double> fallback;  ///< none: required
  bool boolean = false;            ///< true/false in the file, 1/0 in values()

  /// Reads the key with its limits and default (a boolean as 1 or 0).
  double read(CaseReader& reader) const {
    if (boolean) return reader.boolean(key, fallback.value_or(0.0) != 0.0) ? 1.0 : 0.0;
    return fallback ? reader.real(key, *fallback, limits, unit) : reader.real(key, limits, unit);
  }
};

using Schema = std::vector<Parameter>;

/// Reads every parameter of `schema` in its order.
inline std::vector<double> read_schema(CaseReader& reader, const Schema& schema) {
  std::vector<double> values;
  for (const auto& parameter : schema) values.push_back(parameter.read(reader));
  return values;
}

/// Whether `key` is one of `schema`'s keys.
inline bool in_schema(const Schema& schema, const std::string& key) {
  for (const auto& parameter : schema)
    if (parameter.key == key) return true;
  return false;
}

}  // namespace freshflow::io
