#include "numerics/LinearSolver.hpp"

#include <ostream>

namespace Spume {

std::ostream& operator<<(std::ostream& os, const SolverPerformance& p) {
  return os << p.solver << ":  Solving for " << (p.field.empty() ? "x" : p.field)
            << ", Initial residual = " << p.initialResidual << ", Final residual = " << p.finalResidual
            << ", No Iterations " << p.iterations;
}

std::unique_ptr<LinearSolver> LinearSolver::New(const Dictionary& dict) { return Table::New(dict, "solver", dict); }

LinearSolver::LinearSolver(const Dictionary& dict)
    : tolerance_(dict.getOrDefault<scalar>("tolerance", 1e-8)),
      maxIter_(dict.getOrDefault<label>("maxIter", 1000)) {
  if (!(tolerance_ > 0)) throw FatalIOError("linear solver: tolerance must be positive", dict.file(), dict.line());
  if (maxIter_ < 1) throw FatalIOError("linear solver: maxIter must be at least 1", dict.file(), dict.line());
}

std::vector<KeywordInfo> LinearSolver::keywords() {
  return {{"tolerance", "1e-8", "-", "relative residual |b - Ax| / |b| to reach"},
          {"maxIter", "1000", "-", "iteration limit"}};
}

}  // namespace Spume
