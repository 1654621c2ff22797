#pragma once
// The rows of a sparse system in fixed blocks: the unit of the parallel passes of the Krylov
// solvers written here (stacked_solver.cpp) and of their partial sums, so that a
// sum is added up in the same order, and a solve gives the same bits, whatever the thread
// count. m unknowns a row (m right-hand sides side by side) are stored interleaved,
// x[k m + c].

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/parallel.hpp"
#include "linalg/sparse_solver.hpp"

namespace freshflow::linalg {

template <int M>
class BlockedRows {
 public:
  static constexpr std::size_t kBlockRows = 512;

  BlockedRows(const SparseMatrix& a, std::size_t rows)
      : a_(a), rows_(rows), blocks_((rows + kBlockRows - 1) / kBlockRows), partial_(blocks_) {}

  std::size_t blocks() const { return blocks_; }
  /// Block b's first and one-past-last entries of an interleaved vector.
  std::size_t begin(std::size_t b) const { return b * kBlockRows * M; }
  std::size_t end(std::size_t b) const { return std::min(rows_, (b + 1) * kBlockRows) * M; }

  /// q = (A (x) I) p for the rows of block b; returns the block's share of p . q. Four partial
  /// sums a row: one running sum would wait on each multiply-add's latency (a row has 50-60
  /// entries at the 4.1 l0 Laplacian in 2D, about 290 in 3D).
  double product_block(std::size_t b, const double* p, double* q) const {
    const int* outer = a_.outerIndexPtr();
    const int* inner = a_.innerIndexPtr();
    const double* value = a_.valuePtr();
    double pq = 0.0;
    for (std::size_t k = begin(b) / M; k < end(b) / M; ++k) {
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

  /// The sum of per-block partial sums, in block order.
  static double ordered_sum(const std::vector<double>& partial) {
    double sum = 0.0;
    for (double s : partial) sum += s;
    return sum;
  }

  /// 1 / A's diagonal repeated for the m columns (Jacobi), or ones; empty when a diagonal
  /// entry is zero (no Jacobi then).
  std::vector<double> inverse_diagonal(bool jacobi) const {
    std::vector<double> inverse(rows_ * M, 1.0);
    if (!jacobi) return inverse;
    const Vector d = a_.diagonal();
    for (std::size_t k = 0; k < rows_; ++k) {
      const double dk = d[static_cast<Eigen::Index>(k)];
      if (dk == 0.0) return {};
      for (int c = 0; c < M; ++c) inverse[k * M + c] = 1.0 / dk;
    }
    return inverse;
  }

 private:
  const SparseMatrix& a_;
  std::size_t rows_;
  std::size_t blocks_;
  std::vector<double> partial_;
};

}  // namespace freshflow::linalg
