#pragma once
// cg: Eigen's preconditioned conjugate gradient with a diagonal (Jacobi)
// preconditioner, for symmetric positive definite matrices (Hestenes &
// Stiefel 1952). The matrix is row-major and read as Lower|Upper, so that
// Eigen's sparse matrix-vector product runs on every OpenMP thread. Warm
// starts from the x it is given.
#include "numerics/LinearSolver.hpp"

namespace Spume {

class ConjugateGradient final : public LinearSolver {
 public:
  explicit ConjugateGradient(const Dictionary& dict) : LinearSolver(dict) {}
  static std::vector<KeywordInfo> keywords() { return LinearSolver::keywords(); }
  SolverPerformance solve(const Matrix& A, const Vector& b, Vector& x) override;
};

}  // namespace Spume
