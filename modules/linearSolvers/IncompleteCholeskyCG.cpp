#include "IncompleteCholeskyCG.hpp"

#include <Eigen/IterativeLinearSolvers>

namespace Spume {

IncompleteCholeskyCG::IncompleteCholeskyCG(const Dictionary& dict)
    : LinearSolver(dict, "iccg"), initialShift_(dict.getOrDefault<scalar>("initialShift", 1e-3)), amd_(false) {
  if (!(initialShift_ > 0)) throw FatalIOError("iccg: initialShift must be positive", dict.file(), dict.line());
  if (const Entry* e = dict.findEntry("ordering")) {
    const auto ordering = Dictionary::convert<word>(*e);
    if (ordering != "amd" && ordering != "natural")
      throw FatalIOError("iccg: ordering must be amd or natural, not '" + ordering + "'", e->file(), e->line());
    amd_ = ordering == "amd";
  }
}

std::vector<KeywordInfo> IncompleteCholeskyCG::keywords() {
  auto k = LinearSolver::keywords();
  k.push_back({"initialShift", "1e-3", "-", "first diagonal shift tried when a pivot is not positive"});
  k.push_back({"ordering", "natural", "-", "natural | amd: the order in which the factor is built"});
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
