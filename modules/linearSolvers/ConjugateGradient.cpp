#include "ConjugateGradient.hpp"

#include <Eigen/IterativeLinearSolvers>

namespace Spume {

void ConjugateGradient::solveSystem(const Matrix& A, const Vector& b, Vector& x, SolverPerformance& perf) {
  Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<scalar>> cg;
  cg.setTolerance(tolerance_);
  cg.setMaxIterations(maxIter_);
  cg.compute(A);
  x = cg.solveWithGuess(b, x);
  perf.iterations = static_cast<int>(cg.iterations());
  perf.finalResidual = cg.error();
  perf.converged = cg.info() == Eigen::Success;
}

SPUME_REGISTER(LinearSolver, ConjugateGradient, "cg", "conjugate gradient, diagonal preconditioner (Eigen)")

}  // namespace Spume
