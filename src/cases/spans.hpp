#pragma once
// The lengths of a geometry on the particle lattice: fluid centres sit at (k + 1/2) l0 from the
// walls, so a length L holds L / l0 particles across, which must be a whole number and at least
// 4 (fewer leave no particle with a full neighbourhood inside).

#include <optional>
#include <string>

#include "io/case_reader.hpp"

namespace freshflow {

/// Checks that `length` (m, given by `key`) holds at least 4 spacings and, where `whole`, a
/// whole number of them; `what` prefixes the length in the message ("the gap of ").
void check_span(const std::string& key, double length, double spacing, bool whole = true,
                const std::string& what = "");

/// Reads a length that must hold a whole number (at least 4) of spacings; required unless a
/// `fallback` is given.
double read_span(io::CaseReader& reader, const std::string& key, double spacing,
                 std::optional<double> fallback = std::nullopt);

}  // namespace freshflow
