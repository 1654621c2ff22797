#pragma once
// The geometry registry: every kind `geometry.kind` may name, with the reader of its
// `<kind>.*` keys. The kinds of this repository are listed in registry.cpp; a test (or a
// program built on the library) adds its own with register_geometry().

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cases/geometry.hpp"
#include "io/case_reader.hpp"

namespace freshflow {

/// Reads the kind's keys (its `<kind>.*` section) against the rest of the case; throws
/// InputError naming the first bad key.
using GeometryReader =
    std::function<std::unique_ptr<const Geometry>(io::CaseReader&, const CaseContext&)>;

struct GeometryKind {
  std::string name;  ///< `geometry.kind`, also the section of its keys
  GeometryReader read;
};

/// Every registered kind, the built-in ones first, in the order they were registered.
const std::vector<GeometryKind>& geometry_kinds();

/// Adds (or replaces) a kind.
void register_geometry(GeometryKind kind);

/// Reads `geometry.kind` and that kind's keys; the other kinds' sections are set aside (a key
/// there is ignored with a warning that names its geometry).
std::unique_ptr<const Geometry> read_geometry(io::CaseReader& reader, const CaseContext& context,
                                              std::string& kind);

}  // namespace freshflow
