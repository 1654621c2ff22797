#include "linalg/bicgstab.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parallel.hpp"

namespace freshflow::linalg {
namespace {

/// The rows in blocks, the unit of the parallel passes; a system of fewer entries than
/// kSerialEntries runs them on the calling thread (a parallel region costs more than the pass).
class RowPasses {
 public:
  static constexpr std::size_t kBlockRows = 1024;
  static constexpr Eigen::Index kSerialEntries = 20000;

  explicit RowPasses(const SparseMatrix& a)
      : a_(a),
        rows_(static_cast<std::size_t>(a.rows())),
        parallel_(a.nonZeros() > kSerialEntries) {}

  /// body(i) for every row i.
  template <class Body>
  void each(Body&& body) const {
    const std::size_t blocks = (rows_ + kBlockRows - 1) / kBlockRows;
    const auto block = [&](std::size_t b) {
      const std::size_t end = std::min(rows_, (b + 1) * kBlockRows);
      for (std::size_t i = b * kBlockRows; i < end; ++i) body(i);
    };
    if (parallel_) {
      for_each_index(blocks, block);
    } else {
      for (std::size_t b = 0; b < blocks; ++b) block(b);
    }
  }

  /// (A p)_i as Eigen forms it: a running sum from zero over the row in its stored order,
  /// added to a zeroed result.
  double row_product(std::size_t i, const Vector& p) const {
    const int* outer = a_.outerIndexPtr();
    const int* inner = a_.innerIndexPtr();
    const double* value = a_.valuePtr();
    double sum = 0.0;
    for (int e = outer[i]; e < outer[i + 1]; ++e) sum += value[e] * p[inner[e]];
    return 0.0 + sum;
  }

 private:
  const SparseMatrix& a_;
  std::size_t rows_;
  bool parallel_;
};

Vector inverse_diagonal(const SparseMatrix& a, bool jacobi) {
  Vector inverse = Vector::Ones(a.rows());
  if (!jacobi) return inverse;
  for (Eigen::Index j = 0; j < a.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(a, j); it; ++it)
      if (it.index() == j) {
        if (it.value() != 0.0) inverse[j] = 1.0 / it.value();
        break;
      }
  return inverse;
}

}  // namespace

SolveReport jacobi_bicgstab(const SparseMatrix& a, const Vector& b, Vector& x,
                            const SparseSolverParams& params) {
  const RowPasses rows(a);
  const Vector inverse = inverse_diagonal(a, params.preconditioner == Preconditioner::Jacobi);
  const Eigen::Index n = a.rows();
  Vector r(n);
  rows.each([&](std::size_t i) {
    r[static_cast<Eigen::Index>(i)] = b[static_cast<Eigen::Index>(i)] - rows.row_product(i, x);
  });
  Vector r0 = r;
  double r0_norm2 = r0.squaredNorm();
  const double b_norm2 = b.squaredNorm();
  double rho = 1.0, alpha = 1.0, w = 1.0;
  Vector v = Vector::Zero(n), p = Vector::Zero(n), y(n), z(n), s(n), t(n);
  const double limit2 = params.tolerance * params.tolerance * b_norm2;
  const double eps = std::numeric_limits<double>::epsilon();
  const double eps2 = eps * eps;
  int k = 0;
  int restarts = 0;
  while (r.squaredNorm() > limit2 && k < params.max_iterations) {
    const double rho_old = rho;
    rho = r0.dot(r);
    if (std::abs(rho) < eps2 * r0_norm2) {  // r too nearly orthogonal to r0: start again
      rows.each([&](std::size_t i) {
        r[static_cast<Eigen::Index>(i)] =
            b[static_cast<Eigen::Index>(i)] - rows.row_product(i, x);
      });
      r0 = r;
      rho = r0_norm2 = r.squaredNorm();
      if (restarts++ == 0) k = 0;
    }
    const double beta = (rho / rho_old) * (alpha / w);
    rows.each([&](std::size_t u) {
      const auto i = static_cast<Eigen::Index>(u);
      p[i] = r[i] + beta * (p[i] - w * v[i]);
      y[i] = inverse[i] * p[i];
    });
    rows.each([&](std::size_t i) { v[static_cast<Eigen::Index>(i)] = rows.row_product(i, y); });
    alpha = rho / r0.dot(v);
    rows.each([&](std::size_t u) {
      const auto i = static_cast<Eigen::Index>(u);
      s[i] = r[i] - alpha * v[i];
      z[i] = inverse[i] * s[i];
    });
    rows.each([&](std::size_t i) { t[static_cast<Eigen::Index>(i)] = rows.row_product(i, z); });
    const double t_norm2 = t.squaredNorm();
    w = t_norm2 > 0.0 ? t.dot(s) / t_norm2 : 0.0;
    rows.each([&](std::size_t u) {
      const auto i = static_cast<Eigen::Index>(u);
      x[i] += alpha * y[i] + w * z[i];
      r[i] = s[i] - w * t[i];
    });
    ++k;
  }
  SolveReport report;
  report.iterations = k;
  report.relative_residual = std::sqrt(r.squaredNorm() / b_norm2);
  report.converged = report.relative_residual <= params.tolerance && x.allFinite();
  return report;
}

}  // namespace freshflow::linalg
