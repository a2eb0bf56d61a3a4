#pragma once
// cholmod: sparse Cholesky factorisation A = L L' by SuiteSparse CHOLMOD
// (Chen, Davis, Hager & Rajamanickam 2008), supernodal or simplicial as
// CHOLMOD judges from the fill, after a fill-reducing ordering (AMD, or METIS
// when AMD fills badly). One "iteration"; the residual |b - Ax| / |b| is
// computed after the solve and converged means it is within the tolerance.
// maxIter is read but has no use.
//
// The symbolic analysis (ordering and elimination tree) is kept and reused
// while the sparsity pattern stays the same: comparing the index arrays
// costs one pass over them, much less than a new analysis. Moving particles
// change the pattern nearly every step, and then the analysis is redone.
//
// A matrix that is not positive definite, or numerically singular (a
// pressure equation with no Dirichlet row), is a FatalError: a direct solver
// has nothing to offer in its place.
#include <cholmod.h>

#include <vector>

#include "numerics/LinearSolver.hpp"

namespace Spume {

class Cholmod final : public LinearSolver {
 public:
  explicit Cholmod(const Dictionary& dict);
  ~Cholmod() override;
  Cholmod(const Cholmod&) = delete;
  Cholmod& operator=(const Cholmod&) = delete;
  static std::vector<KeywordInfo> keywords() { return LinearSolver::keywords(); }

 protected:
  void solveSystem(const Matrix& A, const Vector& b, Vector& x, SolverPerformance& perf) override;

 private:
  bool samePattern(const Matrix& A) const;
  [[noreturn]] void fail(const std::string& why) const;

  cholmod_common common_;
  cholmod_factor* factor_ = nullptr;
  // Pattern of the matrix factor_ was analysed for.
  std::vector<int> outer_, inner_;
};

}  // namespace Spume
