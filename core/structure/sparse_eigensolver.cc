#include "core/structure/sparse_eigensolver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <suitesparse/cholmod.h>

namespace aeromu::structure {
namespace {

using SpMat = Eigen::SparseMatrix<double>;  // column-major, int indices = CHOLMOD_INT

// Non-owning CHOLMOD view of the lower triangle (stype = -1) of a compressed
// Eigen matrix; CHOLMOD only reads it.
cholmod_sparse ViewLower(SpMat& lower) {
  cholmod_sparse a{};
  a.nrow = static_cast<size_t>(lower.rows());
  a.ncol = static_cast<size_t>(lower.cols());
  a.nzmax = static_cast<size_t>(lower.nonZeros());
  a.p = lower.outerIndexPtr();
  a.i = lower.innerIndexPtr();
  a.nz = nullptr;
  a.x = lower.valuePtr();
  a.z = nullptr;
  a.stype = -1;
  a.itype = CHOLMOD_INT;
  a.xtype = CHOLMOD_REAL;
  a.dtype = CHOLMOD_DOUBLE;
  a.sorted = 1;
  a.packed = 1;
  return a;
}

// The one place where CHOLMOD outcomes become a Status. `ok` is the call's
// own return (non-null factor, TRUE from solve2); a not-positive-definite
// factorisation (Common->status NOT_POSDEF, or L->minor < n) is kNumericalIssue
// with the failing pivot, any other CHOLMOD error kNumericalIssue with its code.
Status CholmodStatus(bool ok, const cholmod_common& common, const cholmod_factor* factor, const std::string& step) {
  if (ok && factor != nullptr && (common.status == CHOLMOD_NOT_POSDEF || factor->minor < factor->n)) {
    return NumericalIssue(step + ": matrix is not positive definite (CHOLMOD: pivot " +
                          std::to_string(factor->minor) + " of " + std::to_string(factor->n) + ")");
  }
  if (!ok || common.status < CHOLMOD_OK) {
    return NumericalIssue(step + ": CHOLMOD error (status " + std::to_string(common.status) + ")");
  }
  return Status::Ok();
}

// The one place where Spectra outcomes become a Status: a thrown breakdown is
// kNumericalIssue, running out of restarts kNotConverged.
Status SpectraStatus(Spectra::CompInfo info, Eigen::Index nconv, int nev, Eigen::Index restarts,
                     const char* exception_what) {
  if (exception_what != nullptr) {
    return NumericalIssue(std::string("shift-invert Lanczos failed: ") + exception_what);
  }
  if (info != Spectra::CompInfo::Successful || nconv < nev) {
    return NotConverged("shift-invert Lanczos converged " + std::to_string(nconv) + " of " + std::to_string(nev) +
                        " eigenpairs in " + std::to_string(restarts) + " restarts");
  }
  return Status::Ok();
}

// The operator y = (K - sigma M)^{-1} x that Spectra's shift-invert mode asks
// for (Spectra::SymShiftInvert interface: Scalar, rows, cols, set_shift,
// perform_op). It owns its cholmod_common: no global CHOLMOD state.
// set_shift cannot return an error to Spectra, so it records one in status().
class CholmodShiftInvert {
 public:
  using Scalar = double;

  CholmodShiftInvert(const SpMat& K, const SpMat& M) : K_(K), M_(M) {
    cholmod_start(&common_);
    common_.print = 0;                          // core does not log
    common_.supernodal = CHOLMOD_SIMPLICIAL;    // banded beam matrices: no BLAS, no threads
    common_.nmethods = 1;                       // one AMD ordering: deterministic and cheap
    common_.method[0].ordering = CHOLMOD_AMD;
    common_.postorder = 1;
    common_.final_ll = 1;  // LL' (not LDL'): a non-positive pivot is reported as NOT_POSDEF
  }
  ~CholmodShiftInvert() {
    if (x_ != nullptr) cholmod_free_dense(&x_, &common_);
    if (y_ != nullptr) cholmod_free_dense(&y_, &common_);
    if (e_ != nullptr) cholmod_free_dense(&e_, &common_);
    if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
    cholmod_finish(&common_);
  }
  CholmodShiftInvert(const CholmodShiftInvert&) = delete;
  CholmodShiftInvert& operator=(const CholmodShiftInvert&) = delete;

  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  const Status& status() const { return status_; }

  void set_shift(double sigma) {
    SpMat a = (K_ - sigma * M_).triangularView<Eigen::Lower>();
    a.makeCompressed();
    status_ = Factorize(a, "K - sigma M (sigma = " + std::to_string(sigma) + ")");
  }

  /// Factorises a (lower triangle, compressed) into factor_; Status on failure.
  Status Factorize(SpMat& lower, const std::string& what) {
    if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
    cholmod_sparse view = ViewLower(lower);
    factor_ = cholmod_analyze(&view, &common_);
    AEROMU_RETURN_IF_ERROR(CholmodStatus(factor_ != nullptr, common_, nullptr, "analyse " + what));
    const bool ok = cholmod_factorize(&view, factor_, &common_);
    return CholmodStatus(ok, common_, factor_, "factorise " + what);
  }

  void perform_op(const double* x_in, double* y_out) const {
    cholmod_dense b{};
    b.nrow = b.d = static_cast<size_t>(rows());
    b.ncol = 1;
    b.nzmax = b.nrow;
    b.x = const_cast<double*>(x_in);  // read only by cholmod_solve2
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    if (!status_.ok() || !cholmod_solve2(CHOLMOD_A, factor_, &b, nullptr, &x_, nullptr, &y_, &e_, &common_)) {
      // Spectra has no error channel here; return NaN so its iteration fails
      // and record why for the caller.
      std::fill(y_out, y_out + rows(), std::numeric_limits<double>::quiet_NaN());
      if (status_.ok()) status_ = CholmodStatus(false, common_, nullptr, "solve with K - sigma M");
      return;
    }
    const double* x = static_cast<const double*>(x_->x);
    std::copy(x, x + rows(), y_out);
  }

 private:
  const SpMat& K_;
  const SpMat& M_;
  mutable cholmod_common common_{};
  cholmod_factor* factor_ = nullptr;
  // Reusable solve2 workspaces: one allocation for the whole Lanczos run.
  mutable cholmod_dense* x_ = nullptr;
  mutable cholmod_dense* y_ = nullptr;
  mutable cholmod_dense* e_ = nullptr;
  mutable Status status_;
};

// M-normalises columns (the Lanczos vectors are M-orthonormal already up to
// the tolerance; this makes Phi^T M Phi = I hold to round-off on the diagonal).
void MassNormalise(const SpMat& M, Eigen::MatrixXd& v) {
  for (Eigen::Index j = 0; j < v.cols(); ++j) v.col(j) /= std::sqrt(v.col(j).dot(M * v.col(j)));
}

Status CheckSizes(const SpMat& K, const SpMat& M) {
  if (K.rows() != K.cols() || M.rows() != M.cols() || K.rows() != M.rows() || K.rows() == 0) {
    return InvalidArgument("K and M must be square, non-empty and of equal size");
  }
  return Status::Ok();
}

}  // namespace

StatusOr<EigenPairs> SolveLowestSparse(const SpMat& K, const SpMat& M, const EigenSolveOptions& options) {
  AEROMU_RETURN_IF_ERROR(CheckSizes(K, M));
  const int n = static_cast<int>(K.rows());
  const int nev = options.num_pairs;
  if (nev < 1 || nev >= n) {
    return InvalidArgument("num_pairs = " + std::to_string(nev) + ": the Lanczos solver needs 1 <= num_pairs < " +
                           std::to_string(n) + " (use the dense solver)");
  }
  // Spectra's B-inner product needs M > 0: check it with the same factoriser.
  CholmodShiftInvert op(K, M);
  {
    SpMat m_lower = M.triangularView<Eigen::Lower>();
    m_lower.makeCompressed();
    AEROMU_RETURN_IF_ERROR(op.Factorize(m_lower, "M"));
  }
  Spectra::SparseSymMatProd<double> m_op(M);
  const int ncv = std::min(n, std::max(2 * nev + 1, nev + 20));
  Spectra::SymGEigsShiftSolver<CholmodShiftInvert, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert>
      solver(op, m_op, nev, ncv, options.shift);
  AEROMU_RETURN_IF_ERROR(op.status());
  Eigen::Index nconv = 0;
  std::string exception_what;
  try {  // Spectra reports some numerical breakdowns by throwing: keep them inside.
    solver.init();
    // Largest |nu| = 1/(lambda - sigma) are the lambda nearest sigma; sort by ascending lambda.
    nconv = solver.compute(Spectra::SortRule::LargestMagn, options.max_restarts, options.tolerance,
                           Spectra::SortRule::SmallestAlge);
  } catch (const std::exception& e) {
    exception_what = e.what();
  }
  AEROMU_RETURN_IF_ERROR(op.status());
  AEROMU_RETURN_IF_ERROR(SpectraStatus(solver.info(), nconv, nev, solver.num_iterations(),
                                       exception_what.empty() ? nullptr : exception_what.c_str()));
  EigenPairs out{solver.eigenvalues(), solver.eigenvectors(nev)};
  if (!out.lambda.allFinite() || !out.vectors.allFinite()) return NumericalIssue("non-finite eigenpairs");
  MassNormalise(M, out.vectors);
  return out;
}

StatusOr<EigenPairs> SolveLowestDense(const SpMat& K, const SpMat& M, const EigenSolveOptions& options) {
  AEROMU_RETURN_IF_ERROR(CheckSizes(K, M));
  const int n = static_cast<int>(K.rows());
  const int nev = options.num_pairs;
  if (nev < 1 || nev > n) {
    return InvalidArgument("num_pairs = " + std::to_string(nev) + ": must be in [1, " + std::to_string(n) + "]");
  }
  const Eigen::MatrixXd kd(K), md(M);
  if (Eigen::LLT<Eigen::MatrixXd>(md).info() != Eigen::Success) {
    return NumericalIssue("M is not positive definite (dense Cholesky)");
  }
  if (Eigen::LLT<Eigen::MatrixXd>(kd - options.shift * md).info() != Eigen::Success) {
    return NumericalIssue("K - sigma M is not positive definite (dense Cholesky)");
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(kd, md, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (es.info() != Eigen::Success) return NumericalIssue("M is not positive definite (dense Cholesky)");
  // Eigen returns ascending eigenvalues with M-orthonormal vectors.
  EigenPairs out{es.eigenvalues().head(nev), es.eigenvectors().leftCols(nev)};
  MassNormalise(M, out.vectors);
  return out;
}

}  // namespace aeromu::structure
