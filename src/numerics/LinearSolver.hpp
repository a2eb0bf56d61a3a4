#pragma once
// Linear-solver family, for the MPS pressure Poisson equation and any other
// implicit step. A solver takes the matrix, the right-hand side and the
// initial guess (warm start from the last solution) and reports its
// performance, which the calling solver logs in OpenFOAM's style.
//
//   auto solver = LinearSolver::New(solution.subDict("solvers/p"));
//   SolverPerformance perf = solver->solve(A, b, p);   // p: last step's pressure
//   Info << perf;
//   solver->check(perf, timeIndex);                    // warn or stop, per onFailure
//
// Tolerance: every solver stops at the relative residual |b - Ax| / |b| (the
// 2-norm, Eigen's definition), so a tolerance means the same for cg, iccg and
// cholmod. A zero right-hand side gives x = 0 without iterating.
#include <Eigen/Sparse>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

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
  // Row-major and symmetric: Eigen's product then runs on every thread, and
  // the arrays read as column-major are the same matrix, which lets the
  // Cholesky-type solvers take them without a transposed copy.
  using Matrix = Eigen::SparseMatrix<scalar, Eigen::RowMajor>;
  using Vector = Eigen::VectorXd;

  enum class OnFailure { warn, fatal };

  // Select by the `solver` entry of `dict` (e.g. system/solution's `p { ... }`).
  static std::unique_ptr<LinearSolver> New(const Dictionary& dict);

  // `type` is the registered name, printed in the performance line. The field
  // is the dictionary's keyword ("p" for `solvers { p { ... } }`).
  LinearSolver(const Dictionary& dict, std::string type);
  virtual ~LinearSolver() = default;
  static std::vector<KeywordInfo> keywords();

  // Solve A x = b; x holds the initial guess on entry (a guess of the wrong
  // size is replaced by zero). A non-square matrix, sizes that disagree or a
  // right-hand side that is not finite are a FatalError.
  SolverPerformance solve(const Matrix& A, const Vector& b, Vector& x);

  // A system distributed over the ranks of a parallel run: this rank holds
  // the rows [first, first + rows()) of `global` rows, in CSR form with the
  // columns as global row numbers (a neighbour on another rank is a column
  // of that rank's rows), and b and x of its rows.
  struct DistributedMatrix {
    std::int64_t first = 0, global = 0;
    std::vector<std::int64_t> offsets{0}, columns;
    std::vector<scalar> values;
    std::int64_t rows() const { return static_cast<std::int64_t>(offsets.size()) - 1; }
  };
  // True when the solver solves distributed systems (amg: hypre over MPI).
  virtual bool solvesDistributed() const { return false; }
  // Collective: solve the distributed system A x = b, x the initial guess;
  // the residuals are the whole system's. FatalError when the solver cannot
  // (solvesDistributed false).
  SolverPerformance solveDistributed(const DistributedMatrix& A, const Vector& b, Vector& x);

  // Report a solve that did not converge, naming the field, the step, the
  // residual and the iteration count: a warning or a FatalError as the user's
  // onFailure says. A residual that is not finite is always fatal: there is
  // no solution to carry on with.
  void check(const SolverPerformance& perf, std::int64_t step) const;

  const std::string& type() const { return type_; }
  const std::string& field() const { return field_; }
  scalar tolerance() const { return tolerance_; }
  int maxIterations() const { return maxIter_; }
  OnFailure onFailure() const { return onFailure_; }

 protected:
  // Called with A square, sizes checked, |b| > 0 and x sized; fills the
  // iterations, the final residual and converged.
  virtual void solveSystem(const Matrix& A, const Vector& b, Vector& x, SolverPerformance& perf) = 0;
  // As solveSystem, for solveDistributed (x sized, sizes checked); fills the
  // residuals too.
  virtual void solveDistributedSystem(const DistributedMatrix&, const Vector&, Vector&, SolverPerformance&);

  scalar tolerance_;
  int maxIter_;
  OnFailure onFailure_;

 private:
  std::string type_;
  std::string field_;
};

}  // namespace Spume
