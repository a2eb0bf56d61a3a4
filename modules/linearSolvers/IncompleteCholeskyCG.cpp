#include "IncompleteCholeskyCG.hpp"

#include <Eigen/IterativeLinearSolvers>

#include "dictionary/Keyword.hpp"

namespace Spume {

namespace {
const Keyword<scalar> initialShiftKw{"initialShift", 1e-3, "-",
                                     "first diagonal shift tried when a pivot is not positive", Range::above(0, 1)};
const Keyword<word> orderingKw{
    "ordering", "natural", "natural | amd: the order in which the factor is built", {"natural", "amd"}};
}  // namespace

IncompleteCholeskyCG::IncompleteCholeskyCG(const Dictionary& dict)
    : LinearSolver(dict, "iccg"), initialShift_(initialShiftKw.read(dict)), amd_(orderingKw.read(dict) == "amd") {}

std::vector<KeywordInfo> IncompleteCholeskyCG::keywords() {
  auto k = LinearSolver::keywords();
  k.push_back(initialShiftKw.info());
  k.push_back(orderingKw.info());
  return k;
}

template <class Ordering>
void IncompleteCholeskyCG::solveOrdered(const Matrix& A, const Vector& b, Vector& x, SolverPerformance& perf) const {
  // The row-major input is read through selfadjointView<Lower>: Eigen
  // permutes it into its own column-major factor, so no copy is made here.
  using Preconditioner = Eigen::IncompleteCholesky<scalar, Eigen::Lower, Ordering>;
  Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper, Preconditioner> cg;
  cg.setTolerance(tolerance_);
  cg.setMaxIterations(maxIter_);
  cg.preconditioner().setInitialShift(initialShift_);
  cg.compute(A);
  if (cg.preconditioner().info() != Eigen::Success)
    throw FatalError("iccg solving for " + (field().empty() ? std::string("x") : field()) +
                     ": the incomplete Cholesky factorisation failed after ten diagonal shifts (is the matrix "
                     "symmetric positive definite?)");
  x = cg.solveWithGuess(b, x);
  perf.iterations = static_cast<int>(cg.iterations());
  perf.finalResidual = cg.error();
  perf.converged = cg.info() == Eigen::Success;
}

void IncompleteCholeskyCG::solveSystem(const Matrix& A, const Vector& b, Vector& x, SolverPerformance& perf) {
  if (amd_)
    solveOrdered<Eigen::AMDOrdering<int>>(A, b, x, perf);
  else
    solveOrdered<Eigen::NaturalOrdering<int>>(A, b, x, perf);
}

SPUME_REGISTER(LinearSolver, IncompleteCholeskyCG, "iccg",
               "conjugate gradient, incomplete Cholesky preconditioner (Eigen)")

}  // namespace Spume
