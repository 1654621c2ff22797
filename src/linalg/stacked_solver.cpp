#include "linalg/stacked_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/parallel.hpp"
#include "linalg/blocked_rows.hpp"
#include "linalg/two_level.hpp"

namespace freshflow::linalg {
namespace {

/// Preconditioned conjugate gradients (Hestenes & Stiefel 1952) with Jacobi (or none) on the
/// stacked system, each iteration three parallel passes: q = A p with p . q; x, r and r . z
/// with |r|^2; p = z + beta p. With `coarse`, z also takes the two-level preconditioner's
/// coarse correction (two_level.hpp), solved between the second and the third pass.
template <int M>
SolveReport conjugate_gradients(const SparseMatrix& a, const double* b, double* x,
                                const SparseSolverParams& params,
                                const TwoLevelPreconditioner* coarse) {
  const auto rows = static_cast<std::size_t>(a.rows());
  const std::size_t n = rows * M;
  BlockedRows<M> s(a, rows);
  const std::vector<double> inverse =
      s.inverse_diagonal(params.preconditioner != Preconditioner::None);
  if (inverse.empty()) return {};  // no Jacobi without a diagonal
  std::vector<double> r(n), p(n), q(n);
  const double b_norm2 = s.reduce([&](std::size_t blk) {
    double sum = 0.0;
    for (std::size_t i = s.begin(blk); i < s.end(blk); ++i) sum += b[i] * b[i];
    return sum;
  });
  const double limit2 = params.tolerance * params.tolerance * b_norm2;

  // r = b - A x, p = z = M^-1 r
  s.reduce([&](std::size_t blk) { return s.product_block(blk, x, q.data()); });
  double r2 = s.reduce([&](std::size_t blk) {
    double sum = 0.0;
    for (std::size_t i = s.begin(blk); i < s.end(blk); ++i) {
      r[i] = b[i] - q[i];
      p[i] = inverse[i] * r[i];
      sum += r[i] * r[i];
    }
    return sum;
  });
  double rz = s.reduce([&](std::size_t blk) {
    double sum = 0.0;
    for (std::size_t i = s.begin(blk); i < s.end(blk); ++i) sum += r[i] * p[i];
    return sum;
  });
  Eigen::MatrixXd e;  // the coarse correction of r, one row an aggregate
  const auto add_correction = [&](std::size_t i) {
    const int c = coarse->aggregate(i / M);
    return c >= 0 ? e(c, static_cast<Eigen::Index>(i % M)) : 0.0;
  };
  if (coarse) {
    rz += coarse->solve_coarse(r.data(), M, e);
    for_each_index(s.blocks(), [&](std::size_t blk) {
      for (std::size_t i = s.begin(blk); i < s.end(blk); ++i) p[i] += add_correction(i);
    });
  }

  SolveReport report;
  std::vector<double> partial_rz(s.blocks());
  int k = 0;
  while (r2 > limit2 && k < params.max_iterations) {
    const double pq =
        s.reduce([&](std::size_t blk) { return s.product_block(blk, p.data(), q.data()); });
    const double alpha = rz / pq;
    if (!std::isfinite(alpha)) break;
    r2 = s.reduce([&](std::size_t blk) {
      double sum = 0.0, sum_rz = 0.0;
      for (std::size_t i = s.begin(blk); i < s.end(blk); ++i) {
        x[i] += alpha * p[i];
        r[i] -= alpha * q[i];
        sum += r[i] * r[i];
        sum_rz += r[i] * inverse[i] * r[i];
      }
      partial_rz[blk] = sum_rz;
      return sum;
    });
    double rz_next = BlockedRows<M>::ordered_sum(partial_rz);
    ++k;
    if (r2 <= limit2) break;
    if (coarse) rz_next += coarse->solve_coarse(r.data(), M, e);
    const double beta = rz_next / rz;
    rz = rz_next;
    if (coarse) {
      for_each_index(s.blocks(), [&](std::size_t blk) {
        for (std::size_t i = s.begin(blk); i < s.end(blk); ++i)
          p[i] = inverse[i] * r[i] + add_correction(i) + beta * p[i];
      });
    } else {
      for_each_index(s.blocks(), [&](std::size_t blk) {
        for (std::size_t i = s.begin(blk); i < s.end(blk); ++i)
          p[i] = inverse[i] * r[i] + beta * p[i];
      });
    }
  }
  report.iterations = k;
  report.relative_residual = b_norm2 > 0.0 ? std::sqrt(r2 / b_norm2) : 0.0;
  report.converged = std::isfinite(r2) && r2 <= limit2 &&
                     std::all_of(x, x + n, [](double v) { return std::isfinite(v); });
  return report;
}

}  // namespace

SolveReport blocked_conjugate_gradients(const SparseMatrix& a, const double* b, double* x,
                                        int columns, const SparseSolverParams& params,
                                        const TwoLevelPreconditioner* coarse) {
  switch (columns) {
    case 1:
      return conjugate_gradients<1>(a, b, x, params, coarse);
    case 2:
      return conjugate_gradients<2>(a, b, x, params, coarse);
    case 3:
      return conjugate_gradients<3>(a, b, x, params, coarse);
    default:
      throw std::invalid_argument("solve_stacked: 1 to 3 columns");
  }
}

SolveReport solve_stacked(const SparseMatrix& a, const ColumnBlock& b, ColumnBlock& x,
                          const SparseSolverParams& params) {
  SparseSolver solver;
  return solver.solve_stacked(a, b, x, params);
}

}  // namespace freshflow::linalg
