#include "cases/spans.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.hpp"

namespace freshflow {

void check_span(const std::string& key, double length, double spacing, bool whole,
                const std::string& what) {
  const double cells = length / spacing;
  if (cells < 4.0 - 1e-9)
    throw InputError(key,
                     fmt::format("{}{:g} m is {:.3g} spacings of run.spacing = {:g} m; at least 4 "
                                 "are needed across",
                                 what, length, cells, spacing));
  if (whole && std::abs(cells - std::round(cells)) > 1e-6 * cells)
    throw InputError(
        key, fmt::format("{}{:g} m is not a whole number of spacings ({:.4g} x {:g} m)", what,
                         length, cells, spacing));
}

double read_span(io::CaseReader& reader, const std::string& key, double spacing,
                 std::optional<double> fallback) {
  const auto positive = io::Limits::positive();
  const double length =
      fallback ? reader.real(key, *fallback, positive, "m") : reader.real(key, positive, "m");
  check_span(key, length, spacing);
  return length;
}

}  // namespace freshflow
