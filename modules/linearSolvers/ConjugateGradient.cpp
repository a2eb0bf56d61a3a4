#include "ConjugateGradient.hpp"

#include <Eigen/IterativeLinearSolvers>

namespace Spume {

SolverPerformance ConjugateGradient::solve(const Matrix& A, const Vector& b, Vector& x) {
  SolverPerformance perf;
  perf.solver = "cg";
  const scalar bnorm = b.norm();
  if (x.size() != b.size()) x = Vector::Zero(b.size());
  perf.initialResidual = bnorm > 0 ? (b - A * x).norm() / bnorm : 0;
  if (bnorm == 0) {
    x.setZero();
    perf.converged = true;
    return perf;
  }
  Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<scalar>> cg;
  cg.setTolerance(tolerance_);
  cg.setMaxIterations(maxIter_);
  cg.compute(A);
  x = cg.solveWithGuess(b, x);
  perf.iterations = static_cast<int>(cg.iterations());
  perf.finalResidual = cg.error();
  perf.converged = cg.info() == Eigen::Success;
  return perf;
}

SPUME_REGISTER(LinearSolver, ConjugateGradient, "cg", "conjugate gradient, diagonal preconditioner (Eigen)")

}  // namespace Spume
