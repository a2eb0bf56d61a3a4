#pragma once
// cg: Eigen's preconditioned conjugate gradient with a diagonal (Jacobi)
// preconditioner, for symmetric positive definite matrices (Hestenes &
// Stiefel 1952). The matrix is row-major and read as Lower|Upper, so that
// Eigen's sparse matrix-vector product runs on every OpenMP thread; the
// preconditioner costs nothing to build, which suits a matrix whose pattern
// changes every step. Warm starts from the x it is given.
#include "numerics/LinearSolver.hpp"

namespace Spume {

class ConjugateGradient final : public LinearSolver {
 public:
  explicit ConjugateGradient(const Dictionary& dict) : LinearSolver(dict, "cg") {}
  static std::vector<KeywordInfo> keywords() { return LinearSolver::keywords(); }

 protected:
  void solveSystem(const Matrix& A, const Vector& b, Vector& x, SolverPerformance& perf) override;
};

}  // namespace Spume
