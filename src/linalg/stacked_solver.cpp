#include "linalg/stacked_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/parallel.hpp"

namespace freshflow::linalg {
namespace {

/// Rows of A in fixed blocks: the unit of the parallel loops and of the partial sums, so that a
/// sum is added up in the same order whatever the thread count.
constexpr std::size_t kBlockRows = 512;

/// The sum of per-block partial sums, in block order.
double ordered_sum(const std::vector<double>& partial) {
  double sum = 0.0;
  for (double s : partial) sum += s;
  return sum;
}

/// The stacked system's pieces on interleaved storage (x[k m + c] = X(k, c)).
template <int M>
class Stacked {
 public:
  Stacked(const SparseMatrix& a, std::size_t rows)
      : a_(a), rows_(rows), blocks_((rows + kBlockRows - 1) / kBlockRows), partial_(blocks_) {}

  std::size_t blocks() const { return blocks_; }
  std::size_t first(std::size_t b) const { return b * kBlockRows; }
  std::size_t last(std::size_t b) const { return std::min(rows_, (b + 1) * kBlockRows); }

  /// q = (A (x) I) p for the rows of block b; returns the block's share of p . q. Four partial
  /// sums a row: one running sum would wait on each multiply-add's latency (a row has 50-60
  /// entries at the 4.1 l0 Laplacian).
  double product_block(std::size_t b, const double* p, double* q) const {
    const int* outer = a_.outerIndexPtr();
    const int* inner = a_.innerIndexPtr();
    const double* value = a_.valuePtr();
    double pq = 0.0;
    for (std::size_t k = first(b); k < last(b); ++k) {
      double sum[4][M] = {};
      int e = outer[k];
      for (; e + 4 <= outer[k + 1]; e += 4)
        for (int l = 0; l < 4; ++l) {
          const double* pj = p + static_cast<std::ptrdiff_t>(inner[e + l]) * M;
          for (int c = 0; c < M; ++c) sum[l][c] += value[e + l] * pj[c];
        }
      for (; e < outer[k + 1]; ++e) {
        const double* pj = p + static_cast<std::ptrdiff_t>(inner[e]) * M;
        for (int c = 0; c < M; ++c) sum[0][c] += value[e] * pj[c];
      }
      for (int c = 0; c < M; ++c) {
        q[k * M + c] = (sum[0][c] + sum[1][c]) + (sum[2][c] + sum[3][c]);
        pq += p[k * M + c] * q[k * M + c];
      }
    }
    return pq;
  }

  /// Runs body(b) for every block in parallel and adds up what the blocks return, in order.
  template <class Body>
  double reduce(Body&& body) {
    for_each_index(blocks_, [&](std::size_t b) { partial_[b] = body(b); });
    return ordered_sum(partial_);
  }

 private:
  const SparseMatrix& a_;
  std::size_t rows_;
  std::size_t blocks_;
  std::vector<double> partial_;
};

/// Preconditioned conjugate gradients (Hestenes & Stiefel 1952) with Jacobi (or none) on the
/// stacked system, each iteration three parallel passes: q = A p with p . q; x, r and r . z
/// with |r|^2; p = z + beta p.
template <int M>
SolveReport conjugate_gradients(const SparseMatrix& a, const ColumnBlock& b_block,
                                ColumnBlock& x_block, const SparseSolverParams& params) {
  const auto rows = static_cast<std::size_t>(a.rows());
  const std::size_t n = rows * M;
  Stacked<M> s(a, rows);
  const double* b = b_block.data();
  double* x = x_block.data();
  std::vector<double> inverse(n, 1.0), r(n), p(n), q(n);
  if (params.preconditioner == Preconditioner::Jacobi) {
    const Vector d = a.diagonal();
    for (std::size_t k = 0; k < rows; ++k) {
      if (d[static_cast<Eigen::Index>(k)] == 0.0) return {};  // no Jacobi without a diagonal
      for (int c = 0; c < M; ++c) inverse[k * M + c] = 1.0 / d[static_cast<Eigen::Index>(k)];
    }
  }
  const double b_norm2 = s.reduce([&](std::size_t blk) {
    double sum = 0.0;
    for (std::size_t i = s.first(blk) * M; i < s.last(blk) * M; ++i) sum += b[i] * b[i];
    return sum;
  });
  const double limit2 = params.tolerance * params.tolerance * b_norm2;

  // r = b - A x, p = z = M^-1 r
  s.reduce([&](std::size_t blk) { return s.product_block(blk, x, q.data()); });
  double r2 = s.reduce([&](std::size_t blk) {
    double sum = 0.0;
    for (std::size_t i = s.first(blk) * M; i < s.last(blk) * M; ++i) {
      r[i] = b[i] - q[i];
      p[i] = inverse[i] * r[i];
      sum += r[i] * r[i];
    }
    return sum;
  });
  double rz = s.reduce([&](std::size_t blk) {
    double sum = 0.0;
    for (std::size_t i = s.first(blk) * M; i < s.last(blk) * M; ++i) sum += r[i] * p[i];
    return sum;
  });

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
      for (std::size_t i = s.first(blk) * M; i < s.last(blk) * M; ++i) {
        x[i] += alpha * p[i];
        r[i] -= alpha * q[i];
        sum += r[i] * r[i];
        sum_rz += r[i] * inverse[i] * r[i];
      }
      partial_rz[blk] = sum_rz;
      return sum;
    });
    const double rz_next = ordered_sum(partial_rz);
    ++k;
    if (r2 <= limit2) break;
    const double beta = rz_next / rz;
    rz = rz_next;
    for_each_index(s.blocks(), [&](std::size_t blk) {
      for (std::size_t i = s.first(blk) * M; i < s.last(blk) * M; ++i)
        p[i] = inverse[i] * r[i] + beta * p[i];
    });
  }
  report.iterations = k;
  report.relative_residual = b_norm2 > 0.0 ? std::sqrt(r2 / b_norm2) : 0.0;
  report.converged = std::isfinite(r2) && r2 <= limit2 && x_block.allFinite();
  return report;
}

}  // namespace

SolveReport solve_stacked(const SparseMatrix& a, const ColumnBlock& b, ColumnBlock& x,
                          const SparseSolverParams& params) {
  if (params.method != KrylovMethod::ConjugateGradient ||
      (params.preconditioner != Preconditioner::Jacobi &&
       params.preconditioner != Preconditioner::None))
    throw std::invalid_argument("solve_stacked: conjugate gradients, Jacobi or no preconditioner");
  if (!params.warm_start || x.rows() != b.rows() || x.cols() != b.cols() || !x.allFinite())
    x = ColumnBlock::Zero(b.rows(), b.cols());
  if (b.size() == 0 || b.squaredNorm() == 0.0) {
    x.setZero();
    return {0, 0.0, true};
  }
  switch (b.cols()) {
    case 1:
      return conjugate_gradients<1>(a, b, x, params);
    case 2:
      return conjugate_gradients<2>(a, b, x, params);
    case 3:
      return conjugate_gradients<3>(a, b, x, params);
    default:
      throw std::invalid_argument("solve_stacked: 1 to 3 columns");
  }
}

}  // namespace freshflow::linalg
