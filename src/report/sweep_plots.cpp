#include <algorithm>
#include <cmath>
#include <set>

#include "report/run_plots.hpp"

namespace freshflow::report {

std::vector<Plot> sweep_plots(const std::vector<RunDirectory>& runs) {
  struct Point {
    double q, sim, theory, thesis;
    bool two_phase;  // the run's concrete is mortar plus aggregate clusters
  };
  std::vector<Point> points;
  std::set<double> rates;
  for (const auto& run : runs) {
    const auto& q = run.value("pipe.flow_rate");
    const auto& s = run.summary;
    if (run.geometry() != "pipe" || !q.is_number() || !s.is_object() ||
        !s.contains("piston_pressure_pa"))
      continue;
    const auto theory = s.value("theory", nlohmann::json::object());
    const auto thesis = theory.value("thesis", nlohmann::json::object());
    points.push_back({q.get<double>(), s["piston_pressure_pa"].get<double>(),
                      theory.value("piston_pressure_pa", NAN),
                      thesis.value("piston_pressure_pa", NAN), s.value("ca_count", 0) > 0});
    rates.insert(q.get<double>());
  }
  if (rates.size() < 2) return {};
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.q < b.q; });
  Plot plot{"pipe_pq",
            "Piston pressure against flow rate (P-Q)",
            "Q (cm3/s)",
            "piston pressure (Pa)",
            "Each point one run's mean over its last averaging window; the lines the steady "
            "theory and the thesis at the same flow rates (of the mixture's mean density where "
            "the run has aggregate).",
            {}};
  const bool both =
      std::any_of(points.begin(), points.end(), [](auto& p) { return p.two_phase; }) &&
      std::any_of(points.begin(), points.end(), [](auto& p) { return !p.two_phase; });
  Series one{both ? "one phase" : "simulated", SeriesKind::Experiment, 0, {}, {}},
      two{both ? "mortar + aggregate (DPMP)" : "simulated", SeriesKind::Experiment, 1, {}, {}},
      theory{"theory", SeriesKind::Theory, 0, {}, {}},
      thesis{"thesis", SeriesKind::Thesis, 0, {}, {}};
  std::set<double> drawn;  // one theory point per flow rate
  for (const auto& p : points) {
    const double q = 1e6 * p.q;  // cm3/s, as the thesis gives flow rates
    auto& sim = p.two_phase ? two : one;
    sim.x.push_back(q), sim.y.push_back(p.sim);
    if (!drawn.insert(p.q).second) continue;
    if (std::isfinite(p.theory)) theory.x.push_back(q), theory.y.push_back(p.theory);
    if (std::isfinite(p.thesis)) thesis.x.push_back(q), thesis.y.push_back(p.thesis);
  }
  for (auto* s : {&one, &two, &theory, &thesis})
    if (!s->x.empty()) plot.series.push_back(std::move(*s));
  return {std::move(plot)};
}

}  // namespace freshflow::report
