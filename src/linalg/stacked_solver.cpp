#include "linalg/stacked_solver.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <stdexcept>
#include <type_traits>

#include "core/parallel.hpp"

namespace freshflow::linalg {
class StackedOperator;
}

namespace Eigen::internal {
template <>
struct traits<freshflow::linalg::StackedOperator>
    : public traits<Eigen::SparseMatrix<double, Eigen::RowMajor, int>> {};
}  // namespace Eigen::internal

namespace freshflow::linalg {

/// A (x) I_m on interleaved columns, without forming it: y[k m + c] = sum_j A_kj x[j m + c].
class StackedOperator : public Eigen::EigenBase<StackedOperator> {
 public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum {
    ColsAtCompileTime = Eigen::Dynamic,
    MaxColsAtCompileTime = Eigen::Dynamic,
    IsRowMajor = false
  };

  StackedOperator(const SparseMatrix& a, Eigen::Index columns) : a_(a), m_(columns) {}
  Eigen::Index rows() const { return a_.rows() * m_; }
  Eigen::Index cols() const { return a_.cols() * m_; }

  template <class Rhs>
  Eigen::Product<StackedOperator, Rhs, Eigen::AliasFreeProduct> operator*(
      const Eigen::MatrixBase<Rhs>& x) const {
    return Eigen::Product<StackedOperator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }

  /// y += alpha (A (x) I_m) x, rows in parallel (each row writes only its own m entries).
  void add_product(double alpha, const double* x, double* y) const {
    switch (m_) {
      case 1:
        return add_product_fixed<1>(alpha, x, y);
      case 2:
        return add_product_fixed<2>(alpha, x, y);
      case 3:
        return add_product_fixed<3>(alpha, x, y);
      default:
        throw std::logic_error("solve_stacked: 1 to 3 columns");
    }
  }

  /// The diagonal of A (x) I_m.
  Vector diagonal() const {
    const Vector d = a_.diagonal();
    Vector out(rows());
    for (Eigen::Index k = 0; k < d.size(); ++k) out.segment(k * m_, m_).setConstant(d[k]);
    return out;
  }

 private:
  template <int M>
  void add_product_fixed(double alpha, const double* x, double* y) const {
    const int* outer = a_.outerIndexPtr();
    const int* inner = a_.innerIndexPtr();
    const double* value = a_.valuePtr();
    // Four partial sums a row: one running sum waits on each multiply-add's latency (a row
    // has 50-60 entries at the 4.1 l0 Laplacian), four keep the unit busy. The order of the
    // additions is fixed by the row, so the result does not depend on the thread count.
    constexpr int lanes = 4;
    for_each_index(static_cast<std::size_t>(a_.rows()), [&](std::size_t k) {
      double sum[lanes][M] = {};
      int e = outer[k];
      for (; e + lanes <= outer[k + 1]; e += lanes)
        for (int l = 0; l < lanes; ++l) {
          const double* xj = x + static_cast<std::ptrdiff_t>(inner[e + l]) * M;
          for (int c = 0; c < M; ++c) sum[l][c] += value[e + l] * xj[c];
        }
      for (; e < outer[k + 1]; ++e) {
        const double* xj = x + static_cast<std::ptrdiff_t>(inner[e]) * M;
        for (int c = 0; c < M; ++c) sum[0][c] += value[e] * xj[c];
      }
      for (int c = 0; c < M; ++c)
        y[k * M + c] += alpha * ((sum[0][c] + sum[1][c]) + (sum[2][c] + sum[3][c]));
    });
  }

  const SparseMatrix& a_;
  Eigen::Index m_;
};

}  // namespace freshflow::linalg

namespace Eigen::internal {

template <class Rhs>
struct generic_product_impl<freshflow::linalg::StackedOperator, Rhs, SparseShape, DenseShape,
                            GemvProduct>
    : generic_product_impl_base<freshflow::linalg::StackedOperator, Rhs,
                                generic_product_impl<freshflow::linalg::StackedOperator, Rhs>> {
  template <class Dest>
  static void scaleAndAddTo(Dest& dst, const freshflow::linalg::StackedOperator& lhs,
                            const Rhs& rhs, const double& alpha) {
    const Eigen::Ref<const freshflow::linalg::Vector> x(rhs);  // contiguous, copied if not
    lhs.add_product(alpha, x.data(), dst.data());
  }
};

}  // namespace Eigen::internal

namespace freshflow::linalg {

namespace {

/// Jacobi on the stacked operator, in the shape Eigen's iterative solvers ask of a
/// preconditioner.
class StackedJacobi {
 public:
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };
  StackedJacobi() = default;
  template <class M>
  explicit StackedJacobi(const M& op) {
    compute(op);
  }
  template <class M>
  StackedJacobi& analyzePattern(const M&) {
    return *this;
  }
  template <class M>
  StackedJacobi& factorize(const M& op) {
    return compute(op);
  }
  template <class M>
  StackedJacobi& compute(const M& op) {
    if constexpr (std::is_same_v<M, StackedOperator>) {
      inverse_ = op.diagonal();
      ok_ = (inverse_.array() != 0.0).all();
      inverse_ = inverse_.cwiseInverse();
    }
    return *this;
  }
  template <class Rhs>
  Vector solve(const Eigen::MatrixBase<Rhs>& b) const {
    return inverse_.cwiseProduct(b);
  }
  Eigen::ComputationInfo info() const { return ok_ ? Eigen::Success : Eigen::NumericalIssue; }

 private:
  Vector inverse_;
  bool ok_ = false;
};

template <class Solver>
SolveReport run(Solver& solver, const StackedOperator& op, const Vector& b, Vector& x,
                const SparseSolverParams& params) {
  solver.setTolerance(params.tolerance);
  solver.setMaxIterations(params.max_iterations);
  solver.compute(op);
  SolveReport report;
  if (solver.info() != Eigen::Success) return report;
  x = solver.solveWithGuess(b, x);
  report.iterations = static_cast<int>(solver.iterations());
  report.relative_residual = solver.error();
  report.converged = solver.info() == Eigen::Success && x.allFinite();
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
  const StackedOperator op(a, b.cols());
  const Vector rhs = Eigen::Map<const Vector>(b.data(), b.size());
  Vector guess = Eigen::Map<const Vector>(x.data(), x.size());
  SolveReport report;
  if (params.preconditioner == Preconditioner::Jacobi) {
    Eigen::ConjugateGradient<StackedOperator, Eigen::Lower | Eigen::Upper, StackedJacobi> s;
    report = run(s, op, rhs, guess, params);
  } else {
    Eigen::ConjugateGradient<StackedOperator, Eigen::Lower | Eigen::Upper,
                             Eigen::IdentityPreconditioner>
        s;
    report = run(s, op, rhs, guess, params);
  }
  Eigen::Map<Vector>(x.data(), x.size()) = guess;
  return report;
}

}  // namespace freshflow::linalg
