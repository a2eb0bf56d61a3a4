#include "Cholmod.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

namespace Spume {

namespace {

// CHOLMOD reads a compressed sparse column matrix. The row-major arrays of a
// symmetric matrix are the column-major arrays of its transpose, that is of
// the matrix itself, so A is passed without a copy; stype -1 tells CHOLMOD to
// read one triangle only.
cholmod_sparse viewAsCholmod(const LinearSolver::Matrix& A) {
  cholmod_sparse s{};
  s.nrow = static_cast<std::size_t>(A.rows());
  s.ncol = static_cast<std::size_t>(A.cols());
  s.nzmax = static_cast<std::size_t>(A.nonZeros());
  s.p = const_cast<int*>(A.outerIndexPtr());
  s.i = const_cast<int*>(A.innerIndexPtr());
  s.x = const_cast<double*>(A.valuePtr());
  s.stype = -1;
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

cholmod_dense viewAsCholmod(const LinearSolver::Vector& v) {
  cholmod_dense d{};
  d.nrow = static_cast<std::size_t>(v.size());
  d.ncol = 1;
  d.nzmax = d.nrow;
  d.d = d.nrow;
  d.x = const_cast<double*>(v.data());
  d.xtype = CHOLMOD_REAL;
  d.dtype = CHOLMOD_DOUBLE;
  return d;
}

}  // namespace

Cholmod::Cholmod(const Dictionary& dict) : LinearSolver(dict, "cholmod") {
  cholmod_start(&common_);
  // Failures are reported by status and thrown from here, not printed.
  common_.print = 0;
}

Cholmod::~Cholmod() {
  if (factor_) cholmod_free_factor(&factor_, &common_);
  cholmod_finish(&common_);
}

bool Cholmod::samePattern(const Matrix& A) const {
  const auto n = static_cast<std::size_t>(A.rows()) + 1, nnz = static_cast<std::size_t>(A.nonZeros());
  return factor_ && outer_.size() == n && inner_.size() == nnz &&
         std::equal(outer_.begin(), outer_.end(), A.outerIndexPtr()) &&
         std::equal(inner_.begin(), inner_.end(), A.innerIndexPtr());
}

void Cholmod::fail(const std::string& why) const {
  throw FatalError("cholmod solving for " + (field().empty() ? std::string("x") : field()) + ": " + why);
}

void Cholmod::solveSystem(const Matrix& A, const Vector& b, Vector& x, SolverPerformance& perf) {
  Matrix compressed;
  const Matrix* M = &A;
  if (!A.isCompressed()) {
    compressed = A;
    compressed.makeCompressed();
    M = &compressed;
  }
  cholmod_sparse S = viewAsCholmod(*M);
  if (!samePattern(*M)) {
    if (factor_) cholmod_free_factor(&factor_, &common_);
    outer_.assign(M->outerIndexPtr(), M->outerIndexPtr() + M->rows() + 1);
    inner_.assign(M->innerIndexPtr(), M->innerIndexPtr() + M->nonZeros());
    factor_ = cholmod_analyze(&S, &common_);
    if (!factor_) {
      outer_.clear();
      fail("the symbolic analysis failed (CHOLMOD status " + std::to_string(common_.status) + ")");
    }
  }
  cholmod_factorize(&S, factor_, &common_);
  const auto n = static_cast<std::size_t>(A.rows());
  if (common_.status == CHOLMOD_NOT_POSDEF || factor_->minor < n) {
    std::ostringstream msg;
    msg << "the matrix is not positive definite (the pivot of column " << factor_->minor << " of " << n
        << " is not positive); a pressure equation needs at least one Dirichlet row";
    fail(msg.str());
  }
  if (common_.status < CHOLMOD_OK)
    fail("the factorisation failed (CHOLMOD status " + std::to_string(common_.status) + ")");
  // The smallest over the largest pivot bounds 1/cond(A) from above. Below
  // n eps no digit of x is sure: a pivot that only rounding kept positive,
  // as the null space of a matrix without a Dirichlet row leaves.
  const double rcond = cholmod_rcond(factor_, &common_);
  if (!(rcond > static_cast<double>(n) * std::numeric_limits<double>::epsilon())) {
    std::ostringstream msg;
    msg << "the matrix is numerically singular (reciprocal condition estimate " << rcond
        << "); a pressure equation needs at least one Dirichlet row";
    fail(msg.str());
  }
  cholmod_dense B = viewAsCholmod(b);
  cholmod_dense* X = cholmod_solve(CHOLMOD_A, factor_, &B, &common_);
  if (!X) fail("the triangular solves failed (CHOLMOD status " + std::to_string(common_.status) + ")");
  x = Eigen::Map<const Vector>(static_cast<const double*>(X->x), A.rows());
  cholmod_free_dense(&X, &common_);
  perf.iterations = 1;
  perf.finalResidual = (b - A * x).norm() / b.norm();
  perf.converged = perf.finalResidual <= tolerance_;
}

SPUME_REGISTER(LinearSolver, Cholmod, "cholmod", "sparse direct Cholesky factorisation (SuiteSparse CHOLMOD)")

}  // namespace Spume
