// The cubic spline kernel (solvers/sph/cubic_spline.hpp, thesis (3.2) with the normalisation
// corrected): it integrates to 1 over a fine lattice in 2D and 3D, its gradient is the
// derivative of its value, it is continuous at q = 1 and q = 2, and its gradient sums to zero
// over a full neighbourhood; divided by its lattice moment it is exact for a linear field.

#include "solvers/sph/cubic_spline.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace freshflow {
namespace {

/// sum_j W(|x_j|) dx^d over a lattice of spacing dx around the origin (offset by `shift`).
template <int D>
double lattice_integral(const CubicSpline<D>& w, double dx, double shift) {
  const int reach = static_cast<int>(std::ceil(w.support() / dx)) + 1;
  double sum = 0.0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int k = (D == 3 ? -reach : 0); k <= (D == 3 ? reach : 0); ++k) {
        Vec<D> x;
        x[0] = (i + shift) * dx;
        x[1] = (j + shift) * dx;
        if constexpr (D == 3) x[2] = (k + shift) * dx;
        sum += w.value(x.norm());
      }
  return sum * std::pow(dx, D);
}

TEST(CubicSpline, IntegratesToOneIn2D) {
  const CubicSpline<2> w(0.013);
  EXPECT_NEAR(lattice_integral(w, 0.013 / 40.0, 0.0), 1.0, 1e-6);
  EXPECT_NEAR(lattice_integral(w, 0.013 / 40.0, 0.37), 1.0, 1e-6);
  // The thesis's printed 1/(4 pi h^2) integrates to 7/40 of that: a misprint.
  EXPECT_NEAR(lattice_integral(w, 0.013 / 40.0, 0.0) * 7.0 / 40.0, 0.175, 1e-6);
}

TEST(CubicSpline, IntegratesToOneIn3D) {
  const CubicSpline<3> w(0.02);
  EXPECT_NEAR(lattice_integral(w, 0.02 / 16.0, 0.5), 1.0, 1e-4);
}

TEST(CubicSpline, ContinuousAndCompact) {
  const CubicSpline<2> w(1.0);
  EXPECT_NEAR(w.value(1.0 - 1e-12), w.value(1.0 + 1e-12), 1e-9);
  EXPECT_NEAR(w.derivative(1.0 - 1e-12), w.derivative(1.0 + 1e-12), 1e-9);
  EXPECT_EQ(w.value(2.0), 0.0);
  EXPECT_EQ(w.derivative(2.0), 0.0);
  EXPECT_NEAR(w.value(0.0), 10.0 / (7.0 * M_PI), 1e-12);
  EXPECT_EQ(w.derivative(0.0), 0.0);
}

TEST(CubicSpline, GradientIsTheDerivativeOfTheValue) {
  const CubicSpline<3> w(0.5);
  for (double r : {0.05, 0.2, 0.33, 0.49, 0.51, 0.7, 0.9, 0.99}) {
    const double e = 1e-6;
    EXPECT_NEAR(w.derivative(r), (w.value(r + e) - w.value(r - e)) / (2 * e), 1e-6) << r;
    const Vec<3> x(0.3 * r, -0.4 * r, std::sqrt(0.75) * r);
    const Vec<3> g = w.gradient(x);
    for (int a = 0; a < 3; ++a) {
      Vec<3> dx = Vec<3>::Zero();
      dx[a] = e;
      EXPECT_NEAR(g[a], (w.value((x + dx).norm()) - w.value((x - dx).norm())) / (2 * e), 1e-5);
    }
  }
}

TEST(CubicSpline, GradientSumsToZeroAndItsFirstMomentIsTheIdentity) {
  // sum_j V_j (x_j - x_i) grad_i W_ij^T = I on a full lattice (the kernel's consistency, which
  // the corrected velocity gradient of the WCSPH step relies on), and sum_j grad_i W_ij = 0.
  const double dx = 0.01;
  const CubicSpline<2> w(1.2 * dx);
  Vec<2> sum = Vec<2>::Zero();
  Eigen::Matrix2d moment = Eigen::Matrix2d::Zero();
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      const Vec<2> r_ij(-i * dx, -j * dx);  // x_i - x_j with x_i at the origin
      sum += w.gradient(r_ij);
      moment += dx * dx * (-r_ij) * w.gradient(r_ij).transpose();
    }
  EXPECT_NEAR(sum.norm(), 0.0, 1e-9);
  EXPECT_NEAR(moment(0, 0), 1.0, 0.02);
  EXPECT_NEAR(moment(1, 1), 1.0, 0.02);
  EXPECT_NEAR(moment(0, 1), 0.0, 1e-12);
}

TEST(CubicSpline, LatticeNormalisedGradientIsExactForALinearField) {
  // The lattice moment m (an independent sum of -W'(r) r over the offsets: 0.99079 in 2D,
  // 0.98169 in 3D at h = 1.2 l0), and with grad W / m the SPH gradient
  // sum_j V (f_j - f_i) grad_i W_ij of f = 3x - 2y (+ 5z) is exact to round-off on the lattice.
  const double dx = 0.01;
  CubicSpline<2> w2(1.2 * dx);
  CubicSpline<3> w3(1.2 * dx);
  const double m2 = lattice_gradient_moment(w2, dx), m3 = lattice_gradient_moment(w3, dx);
  EXPECT_NEAR(m2, 0.99079, 1e-5);
  EXPECT_NEAR(m3, 0.98169, 1e-5);
  w2.gradient_scale = 1.0 / m2;
  w3.gradient_scale = 1.0 / m3;
  Vec<2> g2 = Vec<2>::Zero();
  Vec<3> g3 = Vec<3>::Zero();
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) {
      const Vec<2> x(i * dx, j * dx);  // x_j, with x_i at the origin
      g2 += dx * dx * (3.0 * x[0] - 2.0 * x[1]) * w2.gradient(-x);
      for (int k = -3; k <= 3; ++k) {
        const Vec<3> y(i * dx, j * dx, k * dx);
        g3 += dx * dx * dx * (3.0 * y[0] - 2.0 * y[1] + 5.0 * y[2]) * w3.gradient(-y);
      }
    }
  EXPECT_NEAR((g2 - Vec<2>(3.0, -2.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((g3 - Vec<3>(3.0, -2.0, 5.0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace freshflow
