// BiCGSTAB (van der Vorst 1992, Algorithm 3 of Barrett et al. 1994 "Templates") with right
// Jacobi preconditioning K = diag(A):
//
//   rho_i = (r^, r_{i-1});  p_i = r_{i-1} + beta (p_{i-1} - omega_{i-1} v_{i-1}),
//   beta = (rho_i / rho_{i-1}) (alpha_{i-1} / omega_{i-1});
//   y = K^-1 p_i;  v_i = A y;  alpha = rho_i / (r^, v_i);  s = r_{i-1} - alpha v_i;
//   z = K^-1 s;  t = A z;  omega_i = (t, s) / (t, t);
//   x_i = x_{i-1} + alpha y + omega_i z;  r_i = s - omega_i t,
//
// in four parallel passes an iteration, each fused with the dot products that follow it
// (blocked_rows.hpp). When rho_i falls to round-off of |r|^2 the shadow residual r^ is reset to
// r (a restart), as Eigen's BiCGSTAB does.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "linalg/blocked_krylov.hpp"
#include "linalg/blocked_rows.hpp"

namespace freshflow::linalg {

SolveReport blocked_bicgstab(const SparseMatrix& a, const double* b, double* x,
                             const SparseSolverParams& params) {
  const auto n = static_cast<std::size_t>(a.rows());
  BlockedRows<1> s(a, n);
  const std::vector<double> inverse =
      s.inverse_diagonal(params.preconditioner == Preconditioner::Jacobi);
  if (inverse.empty()) return {};  // no Jacobi without a diagonal
  std::vector<double> r(n), shadow(n), p(n, 0.0), v(n, 0.0), y(n), z(n), sv(n), t(n);
  std::vector<double> partial(s.blocks()), partial2(s.blocks());
  const auto over = [&](std::size_t blk, auto&& body) {
    for (std::size_t i = s.begin(blk); i < s.end(blk); ++i) body(i);
  };

  const double b_norm2 = s.reduce([&](std::size_t blk) {
    double sum = 0.0;
    over(blk, [&](std::size_t i) { sum += b[i] * b[i]; });
    return sum;
  });
  const double limit2 = params.tolerance * params.tolerance * b_norm2;
  // r = b - A x, r^ = r
  s.reduce([&](std::size_t blk) { return s.product_block(blk, x, t.data()); });
  double r2 = s.reduce([&](std::size_t blk) {
    double sum = 0.0;
    over(blk, [&](std::size_t i) {
      r[i] = b[i] - t[i];
      shadow[i] = r[i];
      sum += r[i] * r[i];
    });
    return sum;
  });
  double restart2 = r2;  // |r|^2 when r^ was last set
  double rho = r2, rho_old = 1.0, alpha = 1.0, omega = 1.0;
  const double eps2 =
      std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();

  int k = 0;
  while (r2 > limit2 && k < params.max_iterations) {
    if (std::abs(rho) < eps2 * restart2) {  // r^ nearly orthogonal to r: restart
      for_each_index(s.blocks(), [&](std::size_t blk) {
        over(blk, [&](std::size_t i) { shadow[i] = r[i], p[i] = 0.0, v[i] = 0.0; });
      });
      rho = restart2 = r2;
      rho_old = alpha = omega = 1.0;
    }
    const double beta = (rho / rho_old) * (alpha / omega);
    for_each_index(s.blocks(), [&](std::size_t blk) {
      over(blk, [&](std::size_t i) {
        p[i] = r[i] + beta * (p[i] - omega * v[i]);
        y[i] = inverse[i] * p[i];
      });
    });
    const double shadow_v = s.reduce(
        [&](std::size_t blk) { return s.product_block(blk, y.data(), v.data(), shadow.data()); });
    alpha = rho / shadow_v;
    if (!std::isfinite(alpha)) break;
    for_each_index(s.blocks(), [&](std::size_t blk) {
      over(blk, [&](std::size_t i) {
        sv[i] = r[i] - alpha * v[i];
        z[i] = inverse[i] * sv[i];
      });
    });
    const double ts = s.reduce([&](std::size_t blk) {
      double tt = 0.0;
      const double dot = s.product_block(blk, z.data(), t.data(), sv.data());
      over(blk, [&](std::size_t i) { tt += t[i] * t[i]; });
      partial2[blk] = tt;
      return dot;
    });
    const double tt = BlockedRows<1>::ordered_sum(partial2);
    omega = tt > 0.0 ? ts / tt : 0.0;
    rho_old = rho;
    r2 = s.reduce([&](std::size_t blk) {
      double sum = 0.0, rs = 0.0;
      over(blk, [&](std::size_t i) {
        x[i] += alpha * y[i] + omega * z[i];
        r[i] = sv[i] - omega * t[i];
        sum += r[i] * r[i];
        rs += shadow[i] * r[i];
      });
      partial[blk] = rs;
      return sum;
    });
    rho = BlockedRows<1>::ordered_sum(partial);
    ++k;
    if (omega == 0.0 || !std::isfinite(r2)) break;  // stagnation or breakdown
  }
  SolveReport report;
  report.iterations = k;
  report.relative_residual = b_norm2 > 0.0 ? std::sqrt(r2 / b_norm2) : 0.0;
  report.converged = std::isfinite(r2) && r2 <= limit2 &&
                     std::all_of(x, x + n, [](double e) { return std::isfinite(e); });
  return report;
}

}  // namespace freshflow::linalg
