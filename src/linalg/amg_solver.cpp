#include "linalg/amg_solver.hpp"

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

namespace freshflow::linalg {
namespace {

/// The MPI world and hypre's state, made on first use and torn down at exit.
class HypreRuntime {
 public:
  static void ensure() { static HypreRuntime runtime; }

 private:
  HypreRuntime() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      owns_mpi_ = true;
    }
    HYPRE_Init();
  }
  ~HypreRuntime() {
    HYPRE_Finalize();
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (owns_mpi_ && !finalised) MPI_Finalize();
  }
  bool owns_mpi_ = false;
};

/// A hypre IJ (CSR) matrix copied from Eigen's row-major one; destroyed with the object.
class HypreMatrix {
 public:
  explicit HypreMatrix(const SparseMatrix& a) {
    const auto n = static_cast<HYPRE_BigInt>(a.rows());
    HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &ij_);
    HYPRE_IJMatrixSetObjectType(ij_, HYPRE_PARCSR);
    std::vector<HYPRE_Int> sizes(static_cast<std::size_t>(n));
    std::vector<HYPRE_BigInt> rows(static_cast<std::size_t>(n));
    std::iota(rows.begin(), rows.end(), HYPRE_BigInt{0});
    const int* outer = a.outerIndexPtr();
    for (std::size_t i = 0; i < sizes.size(); ++i) sizes[i] = outer[i + 1] - outer[i];
    HYPRE_IJMatrixSetRowSizes(ij_, sizes.data());
    HYPRE_IJMatrixInitialize(ij_);
    HYPRE_IJMatrixSetValues(ij_, static_cast<HYPRE_Int>(n), sizes.data(), rows.data(),
                            a.innerIndexPtr(), a.valuePtr());
    HYPRE_IJMatrixAssemble(ij_);
    HYPRE_IJMatrixGetObject(ij_, reinterpret_cast<void**>(&parcsr_));
  }
  ~HypreMatrix() { HYPRE_IJMatrixDestroy(ij_); }
  HypreMatrix(const HypreMatrix&) = delete;
  HypreMatrix& operator=(const HypreMatrix&) = delete;
  HYPRE_ParCSRMatrix get() const { return parcsr_; }

 private:
  HYPRE_IJMatrix ij_ = nullptr;
  HYPRE_ParCSRMatrix parcsr_ = nullptr;
};

/// A hypre IJ vector holding a copy of an Eigen vector.
class HypreVector {
 public:
  explicit HypreVector(const Vector& v) : size_(static_cast<HYPRE_Int>(v.size())) {
    HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, size_ - 1, &ij_);
    HYPRE_IJVectorSetObjectType(ij_, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(ij_);
    HYPRE_IJVectorSetValues(ij_, size_, nullptr, v.data());  // nullptr: rows 0..size-1
    HYPRE_IJVectorAssemble(ij_);
    HYPRE_IJVectorGetObject(ij_, reinterpret_cast<void**>(&par_));
  }
  ~HypreVector() { HYPRE_IJVectorDestroy(ij_); }
  HypreVector(const HypreVector&) = delete;
  HypreVector& operator=(const HypreVector&) = delete;
  HYPRE_ParVector get() const { return par_; }
  void copy_to(Vector& v) const { HYPRE_IJVectorGetValues(ij_, size_, nullptr, v.data()); }

 private:
  HYPRE_Int size_;
  HYPRE_IJVector ij_ = nullptr;
  HYPRE_ParVector par_ = nullptr;
};

/// BoomerAMG as a one-V-cycle preconditioner, with the settings of amg_solver.hpp: the setup
/// for one solve (aggressive coarsening on the first level, cheap to build) or for a hierarchy
/// kept over several (none: 8x the setup, 2/3 of the iterations), the smoother symmetric for
/// conjugate gradients and forward Gauss-Seidel for BiCGSTAB (half the sweeps' cost, the same
/// iterations on the pipe's pressure systems: docs/performance.md).
class BoomerAmg {
 public:
  BoomerAmg(double average_row_entries, bool kept, bool symmetric) {
    HYPRE_BoomerAMGCreate(&amg_);
    HYPRE_BoomerAMGSetCoarsenType(amg_, 10);  // HMIS
    HYPRE_BoomerAMGSetInterpType(amg_, 6);    // extended+i
    HYPRE_BoomerAMGSetPMaxElmts(amg_, 4);
    HYPRE_BoomerAMGSetAggNumLevels(amg_, kept ? 0 : 1);
    HYPRE_BoomerAMGSetStrongThreshold(amg_, average_row_entries > 100.0 ? 0.5 : 0.25);
    // hybrid symmetric Gauss-Seidel (6) or hybrid forward Gauss-Seidel (3), one sweep each way
    HYPRE_BoomerAMGSetRelaxType(amg_, symmetric ? 6 : 3);
    HYPRE_BoomerAMGSetNumSweeps(amg_, 1);
    HYPRE_BoomerAMGSetMaxIter(amg_, 1);
    HYPRE_BoomerAMGSetTol(amg_, 0.0);
    HYPRE_BoomerAMGSetPrintLevel(amg_, 0);
  }
  ~BoomerAmg() { HYPRE_BoomerAMGDestroy(amg_); }
  BoomerAmg(const BoomerAmg&) = delete;
  BoomerAmg& operator=(const BoomerAmg&) = delete;
  HYPRE_Solver get() const { return amg_; }

 private:
  HYPRE_Solver amg_ = nullptr;
};

}  // namespace

/// The kept hierarchy: BoomerAMG set up on some earlier matrix of the same size. hypre's
/// BoomerAMGSolve takes the matrix it is given as its finest level, so the smoother and the
/// residuals always see the current matrix; only the coarse levels are the old ones.
struct AmgSolver::Hierarchy {
  Hierarchy(double average_row_entries, bool kept, bool symmetric)
      : amg(average_row_entries, kept, symmetric) {}
  BoomerAmg amg;
  Eigen::Index rows = 0;
  int age = 0;  // solves since the setup
};

AmgSolver::AmgSolver() = default;
AmgSolver::~AmgSolver() = default;
AmgSolver::AmgSolver(AmgSolver&&) noexcept = default;
AmgSolver& AmgSolver::operator=(AmgSolver&&) noexcept = default;

namespace {

/// A preconditioner "setup" that keeps what is there (the hierarchy is set up, or kept, by
/// AmgSolver::solve before the Krylov solver asks).
HYPRE_Int keep_setup(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector) {
  return 0;
}

}  // namespace

SolveReport AmgSolver::solve(const SparseMatrix& a, const Vector& b, Vector& x,
                             const SparseSolverParams& params) {
  HypreRuntime::ensure();
  const Vector guess = x;
  const bool kept =
      hierarchy_ && hierarchy_->rows == a.rows() && hierarchy_->age < params.amg_setup_interval;
  SolveReport report = solve_once(a, b, x, params, !kept);
  if (!report.converged && kept) {  // the kept hierarchy may be what failed: once more, fresh
    x = guess;
    report = solve_once(a, b, x, params, true);
  }
  return report;
}

SolveReport AmgSolver::solve_once(const SparseMatrix& a, const Vector& b, Vector& x,
                                  const SparseSolverParams& params, bool fresh_setup) {
  const HypreMatrix matrix(a);
  const HypreVector rhs(b);
  const HypreVector solution(x);
  if (fresh_setup) {
    hierarchy_.reset();
    hierarchy_ = std::make_unique<Hierarchy>(
        static_cast<double>(a.nonZeros()) / static_cast<double>(a.rows()),
        params.amg_setup_interval > 1, params.method == KrylovMethod::ConjugateGradient);
    HYPRE_BoomerAMGSetup(hierarchy_->amg.get(), matrix.get(), rhs.get(), solution.get());
    hierarchy_->rows = a.rows();
    ++setups_;
  }
  ++hierarchy_->age;
  HYPRE_Solver amg = hierarchy_->amg.get();
  HYPRE_Solver krylov = nullptr;
  HYPRE_Int iterations = 0;
  HYPRE_Real residual = 0.0;
  if (params.method == KrylovMethod::ConjugateGradient) {
    HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &krylov);
    HYPRE_ParCSRPCGSetTol(krylov, params.tolerance);
    HYPRE_ParCSRPCGSetTwoNorm(krylov, 1);  // |r| / |b|, as the Eigen path
    HYPRE_ParCSRPCGSetMaxIter(krylov, params.max_iterations);
    HYPRE_ParCSRPCGSetPrecond(krylov, HYPRE_BoomerAMGSolve, keep_setup, amg);
    HYPRE_ParCSRPCGSetup(krylov, matrix.get(), rhs.get(), solution.get());
    HYPRE_ParCSRPCGSolve(krylov, matrix.get(), rhs.get(), solution.get());
    HYPRE_ParCSRPCGGetNumIterations(krylov, &iterations);
    HYPRE_ParCSRPCGGetFinalRelativeResidualNorm(krylov, &residual);
    HYPRE_ParCSRPCGDestroy(krylov);
  } else {
    HYPRE_ParCSRBiCGSTABCreate(MPI_COMM_SELF, &krylov);
    HYPRE_ParCSRBiCGSTABSetTol(krylov, params.tolerance);
    HYPRE_ParCSRBiCGSTABSetMaxIter(krylov, params.max_iterations);
    HYPRE_ParCSRBiCGSTABSetPrecond(krylov, HYPRE_BoomerAMGSolve, keep_setup, amg);
    HYPRE_ParCSRBiCGSTABSetup(krylov, matrix.get(), rhs.get(), solution.get());
    HYPRE_ParCSRBiCGSTABSolve(krylov, matrix.get(), rhs.get(), solution.get());
    HYPRE_ParCSRBiCGSTABGetNumIterations(krylov, &iterations);
    HYPRE_ParCSRBiCGSTABGetFinalRelativeResidualNorm(krylov, &residual);
    HYPRE_ParCSRBiCGSTABDestroy(krylov);
  }
  HYPRE_ClearAllErrors();  // non-convergence is reported below, not through hypre's flag
  solution.copy_to(x);
  SolveReport report;
  report.iterations = static_cast<int>(iterations);
  report.relative_residual = static_cast<double>(residual);
  report.converged = std::isfinite(report.relative_residual) &&
                     report.relative_residual <= params.tolerance && x.allFinite();
  return report;
}

}  // namespace freshflow::linalg
