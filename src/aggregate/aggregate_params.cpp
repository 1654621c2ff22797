// Reading and checking the aggregate.* keys (aggregate_params.hpp, docs/aggregate.md).

#include "aggregate/aggregate_params.hpp"

#include <fmt/format.h>

#include <climits>
#include <cmath>
#include <numeric>

#include "core/errors.hpp"

namespace freshflow::aggregate {
namespace {

constexpr const char* kClasses = "aggregate.size_classes_m";
constexpr const char* kFractions = "aggregate.class_fractions";

std::string class_text(std::size_t k, const std::array<double, 2>& c) {
  return fmt::format("class {} [{:g}, {:g}] m", k + 1, c[0], c[1]);
}

}  // namespace

AggregateParams read_aggregate_params(io::CaseReader& reader, double spacing) {
  using io::Limits;
  AggregateParams p;
  p.size_classes_m = reader.real_pairs(kClasses, p.size_classes_m, Limits::positive(), "m");
  p.class_fractions =
      reader.real_list(kFractions, p.class_fractions, Limits::between(0.0, 1.0), "");
  const auto shape = reader.choice("aggregate.shape", "round", {"round", "random"});
  p.shape = shape == "random" ? Shape::Random : Shape::Round;
  if (p.shape == Shape::Random) {
    p.shape_roughness =
        reader.real("aggregate.shape_roughness", p.shape_roughness, Limits::between(0.0, 0.5), "");
    p.shape_modes = static_cast<int>(reader.integer("aggregate.shape_modes", p.shape_modes, 1, 8));
  } else {
    const std::string owner = "the aggregate shape \"random\", not the chosen \"round\"";
    reader.set_aside("aggregate.shape_roughness", owner);
    reader.set_aside("aggregate.shape_modes", owner);
  }
  const Limits fraction{0.0, 1.0, false, true};  // [0, 1)
  p.volume_fraction = reader.real("aggregate.volume_fraction", fraction, "");
  p.max_packing_fraction = reader.real("aggregate.max_packing_fraction", p.max_packing_fraction,
                                       Limits{0.0, 1.0, true, true}, "");
  p.min_gap_m = reader.real("aggregate.min_gap_m", p.min_gap_m, Limits::non_negative(), "m");
  check_aggregate_params(p, spacing);
  return p;
}

void check_aggregate_params(const AggregateParams& p, double spacing) {
  const auto& classes = p.size_classes_m;
  if (classes.empty()) throw InputError(kClasses, "needs at least one size class [d_min, d_max]");
  for (std::size_t k = 0; k < classes.size(); ++k) {
    if (!(classes[k][0] > 0.0) || !(classes[k][0] < classes[k][1]))
      throw InputError(kClasses,
                       fmt::format("{}: needs 0 < d_min < d_max", class_text(k, classes[k])));
    if (k > 0 && classes[k][0] < classes[k - 1][1])
      throw InputError(
          kClasses,
          fmt::format("{} starts below the end of class {} ({:g} m): classes must be "
                      "ascending and not overlap (start it at >= {:g} m)",
                      class_text(k, classes[k]), k, classes[k - 1][1], classes[k - 1][1]));
  }
  if (classes.front()[0] < spacing * (1.0 - 1e-9))
    throw InputError(kClasses,
                     fmt::format("{} starts under one particle spacing (run.spacing = {:g} m): a "
                                 "cluster needs at least one lattice point; start it at >= {:g} m "
                                 "or use a finer run.spacing",
                                 class_text(0, classes.front()), spacing, spacing));
  const auto& fractions = p.class_fractions;
  if (fractions.size() != classes.size())
    throw InputError(kFractions, fmt::format("has {} entries, but {} has {} classes: give one "
                                             "volume share per class",
                                             fractions.size(), kClasses, classes.size()));
  const double sum = std::accumulate(fractions.begin(), fractions.end(), 0.0);
  if (std::abs(sum - 1.0) > 1e-6) {
    std::vector<std::string> normalised;
    for (double f : fractions) normalised.push_back(fmt::format("{:.4g}", sum > 0 ? f / sum : 0.0));
    throw InputError(kFractions,
                     fmt::format("sums to {:.8g}, not 1 (within 1e-6){}", sum,
                                 sum > 0 ? fmt::format(": e.g. [{}] (each divided by the sum)",
                                                       fmt::join(normalised, ", "))
                                         : ""));
  }
  if (p.volume_fraction >= p.max_packing_fraction)
    throw InputError("aggregate.volume_fraction",
                     fmt::format("{:g} is at or above aggregate.max_packing_fraction ({:g}): use a "
                                 "value below it",
                                 p.volume_fraction, p.max_packing_fraction));
}

std::vector<std::string> aggregate_warnings(const AggregateParams& p, double spacing) {
  std::vector<std::string> warnings;
  for (std::size_t k = 0; k < p.size_classes_m.size(); ++k)
    if (p.size_classes_m[k][0] < 2.0 * spacing * (1.0 - 1e-9))
      warnings.push_back(fmt::format(
          "{}: {} starts under two particle spacings (run.spacing = {:g} m): its smallest "
          "clusters hold one or a few lattice points",
          kClasses, class_text(k, p.size_classes_m[k]), spacing));
  return warnings;
}

}  // namespace freshflow::aggregate
