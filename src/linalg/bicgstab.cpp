#include "linalg/bicgstab.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parallel.hpp"
#include "linalg/two_level.hpp"

namespace freshflow::linalg {
namespace {

/// The rows in blocks, the unit of the parallel passes (each row, or element, is computed
/// whole by one thread, so the blocks do not change the result). A pass is parallel only where
/// it pays for its parallel region (a few microseconds): a product above kSerialEntries
/// entries (as Eigen's), a vector update above kSerialRows rows, neither inside a parallel loop
/// (the implicit ghosts' components are solved side by side, one thread each). Eight blocks a
/// thread under static scheduling: on the 4 mm viscous collapse, blocks of 1024 rows (two or
/// three a thread) and updates in parallel at every size made the step 17 % slower than
/// Eigen's; these settings, 8 % faster.
class RowPasses {
 public:
  static constexpr Eigen::Index kSerialEntries = 20000;
  static constexpr Eigen::Index kSerialRows = 50000;

  /// eigen_order: each product's sums in Eigen's order (below); otherwise four partial sums.
  RowPasses(const SparseMatrix& a, bool eigen_order)
      : a_(a),
        eigen_order_(eigen_order),
        rows_(static_cast<std::size_t>(a.rows())),
        parallel_products_(a.nonZeros() > kSerialEntries && !in_parallel_loop()),
        parallel_updates_(a.rows() > kSerialRows && !in_parallel_loop()),
        block_rows_(
            std::max<std::size_t>(64, (rows_ + 8 * static_cast<std::size_t>(thread_count()) - 1) /
                                          (8 * static_cast<std::size_t>(thread_count())))) {}

  /// body(begin, end) for every block of rows [begin, end) of a vector update.
  template <class Body>
  void each(Body&& body) const {
    over_blocks(parallel_updates_, body);
  }

  /// q = A p, or b - A p with `minus_from`. In Eigen's order each (A p)_i is a running sum from
  /// zero over the row in its stored order, added to a zeroed result; otherwise four partial
  /// sums a row, since one running sum waits on each multiply-add's latency (50 entries a row
  /// in 2D), as the conjugate gradients' product (blocked_rows.hpp).
  void multiply(const double* p, double* q, const double* minus_from = nullptr) const {
    const int* outer = a_.outerIndexPtr();
    const int* inner = a_.innerIndexPtr();
    const double* value = a_.valuePtr();
    over_blocks(parallel_products_, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        double sum = 0.0;
        int e = outer[i];
        if (!eigen_order_) {
          double lane[4] = {};
          for (; e + 4 <= outer[i + 1]; e += 4)
            for (int l = 0; l < 4; ++l) lane[l] += value[e + l] * p[inner[e + l]];
          sum = (lane[0] + lane[1]) + (lane[2] + lane[3]);
        }
        for (; e < outer[i + 1]; ++e) sum += value[e] * p[inner[e]];
        q[i] = minus_from ? minus_from[i] - (0.0 + sum) : 0.0 + sum;
      }
    });
  }

 private:
  template <class Body>
  void over_blocks(bool parallel, Body&& body) const {
    const std::size_t blocks = (rows_ + block_rows_ - 1) / block_rows_;
    const auto block = [&](std::size_t b) {
      body(b * block_rows_, std::min(rows_, (b + 1) * block_rows_));
    };
    if (parallel) {
      for_each_index(blocks, block);
    } else {
      for (std::size_t b = 0; b < blocks; ++b) block(b);
    }
  }

  const SparseMatrix& a_;
  bool eigen_order_;
  std::size_t rows_;
  bool parallel_products_;
  bool parallel_updates_;
  std::size_t block_rows_;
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
                            const SparseSolverParams& params,
                            const TwoLevelPreconditioner* coarse) {
  const RowPasses rows(a, coarse == nullptr);
  const Vector inverse = inverse_diagonal(a, params.preconditioner != Preconditioner::None);
  Eigen::MatrixXd e;  // the coarse correction, one row an aggregate
  // y += P A_c^-1 P^T of what y = D^-1 was taken of (two_level.hpp)
  const auto add_coarse_correction = [&](const Vector& of, Vector& y) {
    if (!coarse) return;
    coarse->solve_coarse(of.data(), 1, e);
    rows.each([&](std::size_t i0, std::size_t i1) {
      for (std::size_t i = i0; i < i1; ++i) {
        const int c = coarse->aggregate(i);
        if (c >= 0) y[static_cast<Eigen::Index>(i)] += e(c, 0);
      }
    });
  };
  const Eigen::Index n = a.rows();
  Vector r(n);
  const auto residual = [&] { rows.multiply(x.data(), r.data(), b.data()); };
  residual();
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
      residual();
      r0 = r;
      rho = r0_norm2 = r.squaredNorm();
      if (restarts++ == 0) k = 0;
    }
    const double beta = (rho / rho_old) * (alpha / w);
    // Each pass on raw pointers to distinct vectors (restrict within the pass alone), so that
    // its loop vectorises as Eigen's expressions do.
    rows.each([&](std::size_t i0, std::size_t i1) {
      double* __restrict pp = p.data();
      double* __restrict yp = y.data();
      const double* __restrict rp = r.data();
      const double* __restrict vp = v.data();
      const double* __restrict dp = inverse.data();
      for (std::size_t i = i0; i < i1; ++i) {
        pp[i] = rp[i] + beta * (pp[i] - w * vp[i]);
        yp[i] = dp[i] * pp[i];
      }
    });
    add_coarse_correction(p, y);
    rows.multiply(y.data(), v.data());
    alpha = rho / r0.dot(v);
    rows.each([&](std::size_t i0, std::size_t i1) {
      double* __restrict sp = s.data();
      double* __restrict zp = z.data();
      const double* __restrict rp = r.data();
      const double* __restrict vp = v.data();
      const double* __restrict dp = inverse.data();
      for (std::size_t i = i0; i < i1; ++i) {
        sp[i] = rp[i] - alpha * vp[i];
        zp[i] = dp[i] * sp[i];
      }
    });
    add_coarse_correction(s, z);
    rows.multiply(z.data(), t.data());
    const double t_norm2 = t.squaredNorm();
    w = t_norm2 > 0.0 ? t.dot(s) / t_norm2 : 0.0;
    rows.each([&](std::size_t i0, std::size_t i1) {
      double* __restrict xp = x.data();
      double* __restrict rp = r.data();
      const double* __restrict yp = y.data();
      const double* __restrict zp = z.data();
      const double* __restrict sp = s.data();
      const double* __restrict tp = t.data();
      for (std::size_t i = i0; i < i1; ++i) {
        xp[i] += alpha * yp[i] + w * zp[i];
        rp[i] = sp[i] - w * tp[i];
      }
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
