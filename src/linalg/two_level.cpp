#include "linalg/two_level.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <mutex>

namespace freshflow::linalg {

/// The coarse matrix's factors: Eigen's simplicial LDL^T, or CHOLMOD's supernodal LL^T for a
/// large one. CHOLMOD's solve works in its one workspace, so its solves take turns (the
/// viscosity components' BiCGSTAB solves run side by side on one preconditioner).
struct TwoLevelPreconditioner::CoarseFactor {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> simplicial;
  std::unique_ptr<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>> supernodal;
  mutable std::mutex turn;

  bool factor(const Eigen::SparseMatrix<double>& s) {
    if (static_cast<std::size_t>(s.rows()) > kSupernodalRows) {
      supernodal = std::make_unique<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>>>();
      supernodal->compute(s);
      if (supernodal->info() == Eigen::Success) return true;
      supernodal.reset();
    }
    simplicial.compute(s);
    return simplicial.info() == Eigen::Success;
  }

  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const {
    if (!supernodal) return simplicial.solve(b);
    const std::lock_guard<std::mutex> hold(turn);
    return supernodal->solve(b);
  }
};

TwoLevelPreconditioner::TwoLevelPreconditioner() = default;
TwoLevelPreconditioner::~TwoLevelPreconditioner() = default;
TwoLevelPreconditioner::TwoLevelPreconditioner(TwoLevelPreconditioner&&) noexcept = default;
TwoLevelPreconditioner& TwoLevelPreconditioner::operator=(TwoLevelPreconditioner&&) noexcept =
    default;

bool TwoLevelPreconditioner::supernodal() const {
  return coarse_ && coarse_->supernodal;
}

namespace {

/// Calls f(j, |a_kj|) for every strong off-diagonal coupling of row k (two_level.hpp).
template <class F>
void for_strong(const SparseMatrix& a, Eigen::Index k, F&& f) {
  double largest = 0.0;
  for (SparseMatrix::InnerIterator it(a, k); it; ++it)
    if (it.index() != k) largest = std::max(largest, std::abs(it.value()));
  if (largest == 0.0) return;
  const double limit = TwoLevelPreconditioner::kStrongCoupling * largest;
  for (SparseMatrix::InnerIterator it(a, k); it; ++it)
    if (it.index() != k && std::abs(it.value()) >= limit)
      f(static_cast<std::size_t>(it.index()), std::abs(it.value()));
}

constexpr int kFree = -1;

}  // namespace

void TwoLevelPreconditioner::renumber(const std::vector<std::size_t>& old_row_of_new) {
  std::vector<int> renumbered(old_row_of_new.size());
  for (std::size_t k = 0; k < old_row_of_new.size(); ++k)
    renumbered[k] = aggregate_[old_row_of_new[k]];
  aggregate_ = std::move(renumbered);
}

void TwoLevelPreconditioner::aggregate_rows(const SparseMatrix& a) {
  const auto rows = static_cast<std::size_t>(a.rows());
  aggregate_.assign(rows, kFree);
  int count = 0;
  // 1: a row whose strong neighbours are all free seeds an aggregate of them
  for (std::size_t k = 0; k < rows; ++k) {
    if (aggregate_[k] != kFree) continue;
    bool free = true;
    bool coupled = false;
    for_strong(a, static_cast<Eigen::Index>(k), [&](std::size_t j, double) {
      coupled = true;
      free = free && aggregate_[j] == kFree;
    });
    if (!free || !coupled) continue;
    aggregate_[k] = count;
    for_strong(a, static_cast<Eigen::Index>(k),
               [&](std::size_t j, double) { aggregate_[j] = count; });
    ++count;
  }
  // 2: the rows left join their strongest neighbour's aggregate of step 1 (not one joined in
  // this step, so aggregates do not grow chains)
  std::vector<int> joined(rows, kFree);
  for (std::size_t k = 0; k < rows; ++k) {
    if (aggregate_[k] != kFree) continue;
    double strongest = 0.0;
    for_strong(a, static_cast<Eigen::Index>(k), [&](std::size_t j, double value) {
      if (aggregate_[j] != kFree && value > strongest) {
        strongest = value;
        joined[k] = aggregate_[j];
      }
    });
  }
  // 3: a row with strong neighbours but none aggregated forms its own; one with no coupling
  // stays in none (Jacobi solves it exactly)
  for (std::size_t k = 0; k < rows; ++k) {
    if (aggregate_[k] != kFree) continue;
    if (joined[k] != kFree) {
      aggregate_[k] = joined[k];
      continue;
    }
    bool coupled = false;
    for_strong(a, static_cast<Eigen::Index>(k), [&](std::size_t, double) { coupled = true; });
    if (coupled) aggregate_[k] = count++;
  }
  coarse_rows_ = static_cast<std::size_t>(count);
}

/// A_c(I, J) = sum of a_ij over i in I, j in J (rows and columns in no aggregate left out).
Eigen::SparseMatrix<double> TwoLevelPreconditioner::coarse_matrix(const SparseMatrix& a) const {
  const auto rows = static_cast<std::size_t>(a.rows());
  std::vector<int> start(coarse_rows_ + 1, 0);  // the members of each aggregate, CSR
  for (std::size_t k = 0; k < rows; ++k)
    if (aggregate_[k] >= 0) ++start[static_cast<std::size_t>(aggregate_[k]) + 1];
  for (std::size_t c = 0; c < coarse_rows_; ++c) start[c + 1] += start[c];
  std::vector<int> member(static_cast<std::size_t>(start[coarse_rows_]));
  std::vector<int> next(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < rows; ++k)
    if (aggregate_[k] >= 0)
      member[static_cast<std::size_t>(next[static_cast<std::size_t>(aggregate_[k])]++)] =
          static_cast<int>(k);

  std::vector<double> sum(coarse_rows_, 0.0);
  std::vector<int> where(coarse_rows_, -1);  // column J's place in `columns`, this row
  std::vector<int> columns;
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t c = 0; c < coarse_rows_; ++c) {
    columns.clear();
    for (int m = start[c]; m < start[c + 1]; ++m)
      for (SparseMatrix::InnerIterator it(a, member[static_cast<std::size_t>(m)]); it; ++it) {
        const int col = aggregate_[static_cast<std::size_t>(it.index())];
        if (col < 0) continue;
        const auto j = static_cast<std::size_t>(col);
        if (where[j] < 0) {
          where[j] = static_cast<int>(columns.size());
          columns.push_back(col);
          sum[j] = 0.0;
        }
        sum[j] += it.value();
      }
    for (int col : columns) {
      const auto j = static_cast<std::size_t>(col);
      entries.emplace_back(static_cast<int>(c), col, sum[j]);
      where[j] = -1;
    }
  }
  Eigen::SparseMatrix<double> result(static_cast<Eigen::Index>(coarse_rows_),
                                     static_cast<Eigen::Index>(coarse_rows_));
  result.setFromTriplets(entries.begin(), entries.end());
  return result;
}

bool TwoLevelPreconditioner::setup(const SparseMatrix& a) {
  const Vector d = a.diagonal();
  if ((d.array() == 0.0).any()) return false;
  aggregate_rows(a);
  coarse_.reset();
  if (coarse_rows_ == 0) return true;
  const Eigen::SparseMatrix<double> coarse = coarse_matrix(a);
  const Eigen::SparseMatrix<double> transposed = coarse.transpose();
  coarse_ = std::make_unique<CoarseFactor>();
  return coarse_->factor(0.5 * (coarse + transposed));
}

double TwoLevelPreconditioner::solve_coarse(const double* r, int columns,
                                            Eigen::MatrixXd& e) const {
  Eigen::MatrixXd restricted =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(coarse_rows_), columns);
  if (coarse_rows_ == 0) {
    e = restricted;
    return 0.0;
  }
  for (std::size_t k = 0; k < aggregate_.size(); ++k)
    if (aggregate_[k] >= 0)
      for (int c = 0; c < columns; ++c)
        restricted(aggregate_[k], c) += r[k * static_cast<std::size_t>(columns) + c];
  e = coarse_->solve(restricted);
  return (restricted.array() * e.array()).sum();
}

}  // namespace freshflow::linalg
