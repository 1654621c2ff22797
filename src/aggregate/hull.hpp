#pragma once
// The hull of one coarse-aggregate particle: a star-shaped body about its centre,
//   r(u) = R (1 + a p(u)),   |u| = 1,
//   p(u) = sum_{k=2}^{M+1} w_k Z_k(n_k . u) / sum_k w_k,   w_k = v_k / k,  v_k uniform in [0, 1),
// with Z_k the Chebyshev polynomial T_k in 2D (T_k(cos t) = cos k t: a Fourier mode) and the
// Legendre polynomial P_k in 3D (a zonal spherical harmonic), each about its own random axis n_k
// (uniform on the circle / sphere), so the orientation is random too. |Z_k| <= 1 on [-1, 1], so
// |p| <= 1 and R (1 - a) <= r <= R (1 + a): star-shaped for a < 1. Degree 1 is left out (it
// would only shift the body). a = aggregate.shape_roughness, M = aggregate.shape_modes; a = 0 or
// the shape `round` is the disc / sphere r = R.
//
// The diameter d of a hull is that of the disc / sphere of equal volume:
//   V = (1/D) integral r(u)^D du = V_ball(R) <(1 + a p)^D>,   so  R = (d/2) <(1 + a p)^D>^(-1/D),
// the mean <.> over directions taken by a quadrature that is exact for these polynomials
// (2D: uniform angles; 3D: Gauss-Legendre in z times uniform azimuths).

#include <vector>

#include "aggregate/random_stream.hpp"
#include "core/vec.hpp"

namespace freshflow::aggregate {

template <int D>
class Hull {
 public:
  /// The disc / sphere of diameter d.
  static Hull round(double diameter);
  /// A random star-shaped hull of equal-volume diameter d (see the top of this file).
  static Hull random(double diameter, double roughness, int modes, RandomStream& random);

  /// r(u) for a unit vector u.
  double radius(const Vec<D>& unit) const;
  /// True when the offset v from the centre lies within the hull grown radially by `grow`:
  /// |v| <= r(v / |v|) + grow.
  bool contains(const Vec<D>& offset, double grow = 0.0) const;
  /// The same shape with every length times `factor`.
  Hull scaled(double factor) const;

  double diameter() const { return diameter_; }  ///< of the equal-volume disc / sphere
  double min_radius() const { return scale_ * (1.0 - roughness_); }  ///< r >= this
  double max_radius() const { return scale_ * (1.0 + roughness_); }  ///< r <= this
  bool is_round() const { return modes_.empty(); }
  /// The volume (area in 2D) of the hull, from the quadrature of the top of this file.
  double volume() const;

 private:
  struct Mode {
    Vec<D> axis;
    int degree;
    double weight;  ///< w_k / sum w
  };
  double perturbation(const Vec<D>& unit) const;
  double mean_power() const;  ///< <(1 + a p)^D>

  double diameter_ = 0.0;
  double scale_ = 0.0;  ///< R
  double roughness_ = 0.0;
  std::vector<Mode> modes_;
};

/// True when the hulls `a` at `ca` and `b` at `cb`, each grown radially by gap / 2, overlap.
/// Exact for two round hulls. Otherwise bounding circles / spheres decide where they can, and
/// else the boundary of each, sampled in a fixed set of directions (2D: 720, 3D: 2000), is tested
/// against the other grown by a margin of half the samples' spacing (0.0044 R in 2D, 0.04 R in
/// 3D), so that an overlap between two samples is not missed: a conservative test.
template <int D>
bool hulls_overlap(const Hull<D>& a, const Vec<D>& ca, const Hull<D>& b, const Vec<D>& cb,
                   double gap);

/// A quadrature of the mean over unit directions: nodes u_i and weights w_i (sum 1) with
/// <f> = sum_i w_i f(u_i) exact for polynomials in u of degree <= 31 (2D: 64 uniform angles;
/// 3D: 16 Gauss-Legendre nodes in z times 32 uniform azimuths).
template <int D>
struct DirectionNode {
  Vec<D> unit;
  double weight;
};
template <int D>
const std::vector<DirectionNode<D>>& direction_quadrature();

}  // namespace freshflow::aggregate
