#pragma once
// Reading timeseries.csv columns in tests.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace freshflow::testing {

/// A timeseries.csv column against time_s.
inline std::vector<std::pair<double, double>> read_series(const std::filesystem::path& csv,
                                                          const std::string& column) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream s(line); std::getline(s, line, ',');) header.push_back(line);
  const auto at = std::find(header.begin(), header.end(), column) - header.begin();
  std::vector<std::pair<double, double>> out;
  while (std::getline(in, line)) {
    std::vector<double> v;
    for (std::stringstream s(line); std::getline(s, line, ',');) v.push_back(std::stod(line));
    out.emplace_back(v[0], v[at]);
  }
  return out;
}

/// Linear interpolation of a series at time t.
inline double at_time(const std::vector<std::pair<double, double>>& series, double t) {
  for (std::size_t i = 1; i < series.size(); ++i)
    if (series[i].first >= t) {
      const auto [t0, v0] = series[i - 1];
      const auto [t1, v1] = series[i];
      return v0 + (t - t0) / (t1 - t0) * (v1 - v0);
    }
  return std::nan("");
}

/// The smallest and largest value of a column over the rows at time_s >= from, and how many.
struct SeriesRange {
  double min = INFINITY;
  double max = -INFINITY;
  int rows = 0;
};
inline SeriesRange range_from(const std::vector<std::pair<double, double>>& series, double from) {
  SeriesRange r;
  for (const auto& [t, v] : series) {
    if (t < from) continue;
    r.min = std::min(r.min, v), r.max = std::max(r.max, v), ++r.rows;
  }
  return r;
}

}  // namespace freshflow::testing
