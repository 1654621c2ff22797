// The star-shaped hull r(u) = R (1 + a p(u)) of a coarse-aggregate particle, its equal-volume
// scaling and the overlap test (hull.hpp).

#include "aggregate/hull.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace freshflow::aggregate {
namespace {

/// Z_k(t): Chebyshev T_k (2D) or Legendre P_k (3D), by their three-term recurrences.
template <int D>
double zonal(int degree, double t) {
  double previous = 1.0, current = t;
  for (int k = 1; k < degree; ++k) {
    const double next = D == 2 ? 2.0 * t * current - previous
                               : ((2.0 * k + 1.0) * t * current - k * previous) / (k + 1.0);
    previous = current;
    current = next;
  }
  return degree == 0 ? 1.0 : current;
}

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton's method on P_n).
std::vector<std::pair<double, double>> gauss_legendre(int n) {
  std::vector<std::pair<double, double>> nodes;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      const double p = zonal<3>(n, x), q = zonal<3>(n - 1, x);
      derivative = n * (x * p - q) / (x * x - 1.0);
      const double step = p / derivative;
      x -= step;
      if (std::abs(step) < 1e-15) break;
    }
    nodes.emplace_back(x, 2.0 / ((1.0 - x * x) * derivative * derivative));
  }
  return nodes;
}

/// Directions about evenly spread for sampling a boundary (2D: 720 uniform angles; 3D: a
/// Fibonacci sphere of 2000), `spacing` the angle between neighbours, grouped in patches (2D: 36
/// arcs; 3D: about the 64 points of a coarser Fibonacci sphere) so that a test can skip a whole
/// patch that looks away from the other hull.
template <int D>
struct BoundarySamples {
  struct Patch {
    Vec<D> axis;
    double half_angle;  ///< the largest angle between the axis and a direction of the patch
    std::size_t begin, end;
  };
  std::vector<Vec<D>> units;  ///< patch by patch
  std::vector<Patch> patches;
  double spacing;
};

template <int D>
std::vector<Vec<D>> spread_directions(int n) {
  std::vector<Vec<D>> units;
  for (int k = 0; k < n; ++k) {
    Vec<D> u;
    if constexpr (D == 2) {
      const double t = 2.0 * std::numbers::pi * (k + 0.5) / n;
      u << std::cos(t), std::sin(t);
    } else {
      const double z = 1.0 - (2.0 * k + 1.0) / n;
      const double t = k * std::numbers::pi * (3.0 - std::sqrt(5.0));  // the golden angle
      const double r = std::sqrt(1.0 - z * z);
      u << r * std::cos(t), r * std::sin(t), z;
    }
    units.push_back(u);
  }
  return units;
}

template <int D>
const BoundarySamples<D>& boundary_samples() {
  static const BoundarySamples<D> samples = [] {
    BoundarySamples<D> s;
    const auto fine = spread_directions<D>(D == 2 ? 720 : 2000);
    const auto axes = spread_directions<D>(D == 2 ? 36 : 64);
    std::vector<std::vector<Vec<D>>> members(axes.size());
    for (const auto& u : fine) {
      std::size_t best = 0;
      for (std::size_t k = 1; k < axes.size(); ++k)
        if (axes[k].dot(u) > axes[best].dot(u)) best = k;
      members[best].push_back(u);
    }
    for (std::size_t k = 0; k < axes.size(); ++k) {
      double half_angle = 0.0;
      for (const auto& u : members[k])
        half_angle = std::max(half_angle, std::acos(std::clamp(axes[k].dot(u), -1.0, 1.0)));
      s.patches.push_back(
          {axes[k], half_angle, s.units.size(), s.units.size() + members[k].size()});
      s.units.insert(s.units.end(), members[k].begin(), members[k].end());
    }
    s.spacing = D == 2 ? 2.0 * std::numbers::pi / 720 : std::sqrt(4.0 * std::numbers::pi / 2000);
    return s;
  }();
  return samples;
}

/// The least distance from the point v to the segments s u, s in [s_lo, s_hi], of the unit
/// vectors u at an angle theta or more from v (it grows with theta).
double segment_distance(double distance, double cos_theta, double s_lo, double s_hi) {
  const double s = std::clamp(distance * cos_theta, s_lo, s_hi);
  return std::sqrt(std::max(0.0, s * s + distance * distance - 2.0 * s * distance * cos_theta));
}

/// True when some sampled boundary point of `a` (grown by `grow`) lies inside `b` grown by
/// `grow` plus the sampling margin.
template <int D>
bool boundary_enters(const Hull<D>& a, const Vec<D>& ca, const Hull<D>& b, const Vec<D>& cb,
                     double grow) {
  const auto& samples = boundary_samples<D>();
  const double margin = 0.5 * samples.spacing * a.max_radius();
  const Vec<D> v = cb - ca;
  const double distance = v.norm();
  const Vec<D> towards = v / distance;
  // A boundary point lies on a segment ca + s u, s in [s_lo, s_hi]: the directions whose
  // segments all stay out of reach of b are skipped, patch by patch, then one by one.
  const double s_lo = a.min_radius() + grow, s_hi = a.max_radius() + grow;
  const double reach = b.max_radius() + grow + margin;
  for (const auto& patch : samples.patches) {
    const double angle = std::acos(std::clamp(patch.axis.dot(towards), -1.0, 1.0));
    const double nearest = std::max(0.0, angle - patch.half_angle);
    if (segment_distance(distance, std::cos(nearest), s_lo, s_hi) >= reach) continue;
    for (std::size_t k = patch.begin; k < patch.end; ++k) {
      const Vec<D>& u = samples.units[k];
      if (segment_distance(distance, u.dot(towards), s_lo, s_hi) >= reach) continue;
      const Vec<D> q = ca + (a.radius(u) + grow) * u;
      if (b.contains(q - cb, grow + margin)) return true;
    }
  }
  return false;
}

}  // namespace

template <int D>
const std::vector<DirectionNode<D>>& direction_quadrature() {
  static const std::vector<DirectionNode<D>> nodes = [] {
    std::vector<DirectionNode<D>> out;
    if constexpr (D == 2) {
      const int n = 64;
      for (int k = 0; k < n; ++k) {
        const double t = 2.0 * std::numbers::pi * k / n;
        out.push_back({Vec<2>(std::cos(t), std::sin(t)), 1.0 / n});
      }
    } else {
      const int azimuths = 32;
      for (const auto& [z, w] : gauss_legendre(16))
        for (int k = 0; k < azimuths; ++k) {
          const double t = 2.0 * std::numbers::pi * k / azimuths;
          const double r = std::sqrt(1.0 - z * z);
          out.push_back({Vec<3>(r * std::cos(t), r * std::sin(t), z), 0.5 * w / azimuths});
        }
    }
    return out;
  }();
  return nodes;
}

template <int D>
Hull<D> Hull<D>::round(double diameter) {
  Hull h;
  h.diameter_ = diameter;
  h.scale_ = 0.5 * diameter;
  return h;
}

template <int D>
Hull<D> Hull<D>::random(double diameter, double roughness, int modes, RandomStream& random) {
  Hull h;
  h.diameter_ = diameter;
  h.roughness_ = roughness;
  double total = 0.0;
  for (int k = 2; k <= modes + 1; ++k) {
    const Vec<D> axis = random.direction<D>();
    const double weight = random.uniform() / k;
    h.modes_.push_back({axis, k, weight});
    total += weight;
  }
  if (total > 0.0)
    for (auto& m : h.modes_) m.weight /= total;
  else
    h.modes_.clear();  // every weight drew 0: the round hull
  h.scale_ = 0.5 * diameter / std::pow(h.mean_power(), 1.0 / D);
  return h;
}

template <int D>
double Hull<D>::perturbation(const Vec<D>& unit) const {
  double p = 0.0;
  for (const auto& m : modes_) p += m.weight * zonal<D>(m.degree, m.axis.dot(unit));
  return p;
}

template <int D>
double Hull<D>::mean_power() const {
  if (modes_.empty()) return 1.0;
  double mean = 0.0;
  for (const auto& node : direction_quadrature<D>())
    mean += node.weight * std::pow(1.0 + roughness_ * perturbation(node.unit), D);
  return mean;
}

template <int D>
double Hull<D>::radius(const Vec<D>& unit) const {
  return modes_.empty() ? scale_ : scale_ * (1.0 + roughness_ * perturbation(unit));
}

template <int D>
bool Hull<D>::contains(const Vec<D>& offset, double grow) const {
  const double n = offset.norm();
  if (n <= min_radius() + grow) return true;
  if (n > max_radius() + grow) return false;
  return n <= radius(offset / n) + grow;
}

template <int D>
Hull<D> Hull<D>::scaled(double factor) const {
  Hull h = *this;
  h.diameter_ *= factor;
  h.scale_ *= factor;
  return h;
}

template <int D>
double Hull<D>::volume() const {
  const double ball = D == 2 ? std::numbers::pi * scale_ * scale_
                             : 4.0 / 3.0 * std::numbers::pi * scale_ * scale_ * scale_;
  return ball * mean_power();
}

template <int D>
bool hulls_overlap(const Hull<D>& a, const Vec<D>& ca, const Hull<D>& b, const Vec<D>& cb,
                   double gap) {
  const double distance = (cb - ca).norm();
  if (distance >= a.max_radius() + b.max_radius() + gap) return false;
  if (distance < a.min_radius() + b.min_radius() + gap) return true;  // also: both round
  const double grow = 0.5 * gap;
  return boundary_enters(a, ca, b, cb, grow) || boundary_enters(b, cb, a, ca, grow);
}

template class Hull<2>;
template class Hull<3>;
template const std::vector<DirectionNode<2>>& direction_quadrature<2>();
template const std::vector<DirectionNode<3>>& direction_quadrature<3>();
template bool hulls_overlap<2>(const Hull<2>&, const Vec<2>&, const Hull<2>&, const Vec<2>&,
                               double);
template bool hulls_overlap<3>(const Hull<3>&, const Vec<3>&, const Hull<3>&, const Vec<3>&,
                               double);

}  // namespace freshflow::aggregate
