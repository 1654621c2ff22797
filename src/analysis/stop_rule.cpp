// The stop rule of a yield-stress flow (stop_rule.hpp; thesis Section 3.6.2; docs/lflow.md).
#include "analysis/stop_rule.hpp"

#include <algorithm>
#include <vector>

namespace freshflow {

double stop_speed_threshold(double reference_time, double yield_stress, double density,
                            double spacing) {
  return reference_time * yield_stress / (density * spacing);
}

double read_stop_reference_time(io::CaseReader& reader, const std::string& key) {
  return reader.real(key, kStopReferenceTime, io::Limits::positive(), "s");
}

template <int D>
double fluid_speed_quantile(const Particles<D>& particles, double fraction) {
  std::vector<double> speeds;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.type[i] == ParticleType::Fluid) speeds.push_back(particles.velocity[i].norm());
  if (speeds.empty()) return 0.0;
  // Nearest rank: the k-th smallest, k = ceil(fraction n), so that k of n do not exceed it.
  const auto n = static_cast<double>(speeds.size());
  const auto rank = static_cast<std::size_t>(std::ceil(fraction * n - 1e-9 * n));
  const auto at =
      speeds.begin() +
      static_cast<std::ptrdiff_t>(std::clamp<std::size_t>(rank, std::size_t{1}, speeds.size()) - 1);
  std::nth_element(speeds.begin(), at, speeds.end());
  return *at;
}

void StopRule::observe(double time, double speed_quantile) {
  if (stopped()) return;
  // Both times to a part in 10^9 (the steps' times are sums of dt).
  if (time >= kSearchStart * (1 - 1e-9) && speed_quantile < threshold_) {
    if (std::isnan(below_since_)) below_since_ = time;
    if (time - below_since_ >= kHold - 1e-9 * kHold) stop_time_ = below_since_;
  } else {
    below_since_ = kNaN;
  }
}

void StopRule::save(io::ByteWriter& out) const {
  out.put(threshold_), out.put(below_since_), out.put(stop_time_);
}

void StopRule::restore(io::ByteReader& in) {
  in.get(threshold_), in.get(below_since_), in.get(stop_time_);
}

template double fluid_speed_quantile(const Particles<2>&, double);
template double fluid_speed_quantile(const Particles<3>&, double);

}  // namespace freshflow
