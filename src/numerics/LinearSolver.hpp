#pragma once
// Linear-solver family, for the MPS pressure Poisson equation and any other
// implicit step. A solver takes the matrix, the right-hand side and the
// initial guess (warm start from the last solution) and reports its
// performance, which the calling solver logs in OpenFOAM's style.
#include <Eigen/Sparse>
#include <memory>
#include <string>

#include "registry/RunTimeSelectionTable.hpp"

namespace Spume {

struct SolverPerformance {
  std::string solver;
  std::string field;
  int iterations = 0;
  scalar initialResidual = 0;
  scalar finalResidual = 0;
  bool converged = false;
};
std::ostream& operator<<(std::ostream& os, const SolverPerformance& p);

class LinearSolver {
 public:
  static constexpr const char* familyName = "linearSolver";
  static constexpr const char* pluginName = "linearSolvers";
  using Table = RunTimeSelectionTable<LinearSolver, const Dictionary&>;
  // Row-major and symmetric: Eigen's product then runs on every thread.
  using Matrix = Eigen::SparseMatrix<scalar, Eigen::RowMajor>;
  using Vector = Eigen::VectorXd;

  // Select by the `solver` entry of `dict` (e.g. system/solution's `p { ... }`).
  static std::unique_ptr<LinearSolver> New(const Dictionary& dict);

  explicit LinearSolver(const Dictionary& dict);
  virtual ~LinearSolver() = default;
  static std::vector<KeywordInfo> keywords();

  // Solve A x = b; x holds the initial guess on entry.
  virtual SolverPerformance solve(const Matrix& A, const Vector& b, Vector& x) = 0;

  scalar tolerance() const { return tolerance_; }
  int maxIterations() const { return maxIter_; }

 protected:
  scalar tolerance_;
  int maxIter_;
};

}  // namespace Spume
