#include "linalg/amg_solver.hpp"

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_mv.h>
#include <mpi.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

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

/// A hypre ParCSR matrix filled directly from Eigen's row-major one (a single process: all of
/// it is the "diagonal block"). hypre's smoothers read a row's first entry as its diagonal, so
/// each row is copied with the diagonal moved to the front; rows keep their other entries in
/// order. Building it directly, not through hypre's IJ interface, saves that interface's
/// hashing and assembly (2.8 ms of a 12 ms pressure solve at 2 mm: docs/performance.md).
class HypreMatrix {
 public:
  explicit HypreMatrix(const SparseMatrix& a) {
    if (!a.isCompressed()) throw std::invalid_argument("multigrid: the matrix is not compressed");
    const auto n = static_cast<HYPRE_BigInt>(a.rows());
    HYPRE_BigInt starts[2] = {0, n};
    const auto nnz = static_cast<HYPRE_Int>(a.nonZeros());
    parcsr_ = hypre_ParCSRMatrixCreate(MPI_COMM_SELF, n, n, starts, starts, 0, nnz, 0);
    hypre_ParCSRMatrixInitialize(parcsr_);
    hypre_CSRMatrix* diag = hypre_ParCSRMatrixDiag(parcsr_);
    HYPRE_Int* row_start = hypre_CSRMatrixI(diag);
    HYPRE_Int* column = hypre_CSRMatrixJ(diag);
    HYPRE_Complex* value = hypre_CSRMatrixData(diag);
    const int* outer = a.outerIndexPtr();
    const int* inner = a.innerIndexPtr();
    const double* data = a.valuePtr();
    row_start[0] = 0;
    for (HYPRE_Int row = 0; row < static_cast<HYPRE_Int>(n); ++row) {
      const int begin = outer[row];
      const int end = outer[row + 1];
      row_start[row + 1] = end;
      int next = begin + 1;  // where the next off-diagonal entry goes
      bool has_diagonal = false;
      for (int k = begin; k < end; ++k) {
        if (inner[k] == row && !has_diagonal) {
          column[begin] = inner[k];
          value[begin] = data[k];
          has_diagonal = true;
        } else if (next < end) {
          column[next] = inner[k];
          value[next] = data[k];
          ++next;
        }
      }
      if (!has_diagonal) {
        hypre_ParCSRMatrixDestroy(parcsr_);
        throw std::invalid_argument("multigrid: row " + std::to_string(row) +
                                    " of the matrix has no diagonal entry");
      }
    }
    hypre_ParCSRMatrixSetNumNonzeros(parcsr_);
  }
  ~HypreMatrix() { hypre_ParCSRMatrixDestroy(parcsr_); }
  HypreMatrix(const HypreMatrix&) = delete;
  HypreMatrix& operator=(const HypreMatrix&) = delete;
  HYPRE_ParCSRMatrix get() const { return reinterpret_cast<HYPRE_ParCSRMatrix>(parcsr_); }

 private:
  hypre_ParCSRMatrix* parcsr_ = nullptr;
};

/// A hypre vector that works in an Eigen vector's memory (no copy; hypre does not free it).
/// hypre writes only to the solution vector; the right-hand side is read through it.
class HypreVectorView {
 public:
  explicit HypreVectorView(const Vector& v) {
    const auto n = static_cast<HYPRE_BigInt>(v.size());
    HYPRE_BigInt starts[2] = {0, n};
    par_ = hypre_ParVectorCreate(MPI_COMM_SELF, n, starts);
    hypre_Vector* local = hypre_ParVectorLocalVector(par_);
    hypre_VectorData(local) = const_cast<double*>(v.data());
    hypre_SeqVectorSetDataOwner(local, 0);
    hypre_ParVectorInitialize(par_);
  }
  ~HypreVectorView() { hypre_ParVectorDestroy(par_); }
  HypreVectorView(const HypreVectorView&) = delete;
  HypreVectorView& operator=(const HypreVectorView&) = delete;
  HYPRE_ParVector get() const { return reinterpret_cast<HYPRE_ParVector>(par_); }

 private:
  hypre_ParVector* par_ = nullptr;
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

void AmgSolver::forget_setup() {
  hierarchy_.reset();
}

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
  const HypreVectorView rhs(b);
  const HypreVectorView solution(x);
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
  SolveReport report;
  report.iterations = static_cast<int>(iterations);
  report.relative_residual = static_cast<double>(residual);
  report.converged = std::isfinite(report.relative_residual) &&
                     report.relative_residual <= params.tolerance && x.allFinite();
  return report;
}

}  // namespace freshflow::linalg
