#include "numerics/LinearSolver.hpp"

#include <cmath>
#include <ostream>
#include <sstream>

#include "dictionary/Keyword.hpp"

namespace Spume {

std::ostream& operator<<(std::ostream& os, const SolverPerformance& p) {
  return os << p.solver << ":  Solving for " << (p.field.empty() ? "x" : p.field)
            << ", Initial residual = " << p.initialResidual << ", Final residual = " << p.finalResidual
            << ", No Iterations " << p.iterations;
}

std::unique_ptr<LinearSolver> LinearSolver::New(const Dictionary& dict) { return Table::New(dict, "solver", dict); }

namespace {

const Keyword<scalar> toleranceKw{"tolerance", 1e-8, "-", "relative residual |b - Ax| / |b| to reach",
                                  Range::above(0, 1)};
const Keyword<label> maxIterKw{"maxIter", 1000, "-", "iteration limit", Range::atLeast(1)};
const Keyword<word> onFailureKw{
    "onFailure", "warn", "warn | fatal: what a solve that does not converge does", {"warn", "fatal"}};

// The keyword of a sub-dictionary is the field it solves for.
std::string fieldOf(const Dictionary& dict) {
  if (!dict.parent()) return "";
  const auto& name = dict.name();
  return name.substr(name.find_last_of('/') + 1);
}

}  // namespace

LinearSolver::LinearSolver(const Dictionary& dict, std::string type)
    : tolerance_(toleranceKw.read(dict)),
      maxIter_(maxIterKw.read(dict)),
      onFailure_(onFailureKw.read(dict) == "fatal" ? OnFailure::fatal : OnFailure::warn),
      type_(std::move(type)),
      field_(fieldOf(dict)) {}

std::vector<KeywordInfo> LinearSolver::keywords() { return {toleranceKw.info(), maxIterKw.info(), onFailureKw.info()}; }

SolverPerformance LinearSolver::solve(const Matrix& A, const Vector& b, Vector& x) {
  SolverPerformance perf;
  perf.solver = type_;
  perf.field = field_;
  const std::string what = type_ + " solving for " + (field_.empty() ? "x" : field_);
  if (A.rows() != A.cols() || A.rows() != b.size()) {
    std::ostringstream msg;
    msg << what << ": the matrix is " << A.rows() << " x " << A.cols() << ", the right-hand side has " << b.size()
        << " rows";
    throw FatalError(msg.str());
  }
  if (x.size() != b.size()) x = Vector::Zero(b.size());
  const scalar bnorm = b.norm();
  if (!std::isfinite(bnorm)) throw FatalError(what + ": the right-hand side is not finite (NaN or Inf)");
  if (bnorm == 0) {
    x.setZero();
    perf.converged = true;
    return perf;
  }
  perf.initialResidual = (b - A * x).norm() / bnorm;
  solveSystem(A, b, x, perf);
  if (!std::isfinite(perf.finalResidual)) perf.converged = false;
  return perf;
}

SolverPerformance LinearSolver::solveDistributed(const DistributedMatrix& A, const Vector& b, Vector& x) {
  SolverPerformance perf;
  perf.solver = type_;
  perf.field = field_;
  if (A.rows() != b.size() || A.columns.size() != A.values.size() ||
      static_cast<std::size_t>(A.offsets.back()) != A.columns.size())
    throw FatalError(type_ + " solving for " + (field_.empty() ? "x" : field_) +
                     ": a distributed matrix whose rows, columns and right-hand side disagree");
  if (x.size() != b.size()) x = Vector::Zero(b.size());
  solveDistributedSystem(A, b, x, perf);
  if (!std::isfinite(perf.finalResidual)) perf.converged = false;
  return perf;
}

void LinearSolver::solveDistributedSystem(const DistributedMatrix&, const Vector&, Vector&, SolverPerformance&) {
  throw FatalError("linear solver " + type_ +
                   " does not solve a system distributed over the ranks of a parallel run (spumeRun -parallel): "
                   "choose solver amg in system/solution");
}

void LinearSolver::check(const SolverPerformance& perf, std::int64_t step) const {
  if (perf.converged) return;
  std::ostringstream msg;
  msg << "linear solver " << perf.solver << " did not converge solving for " << (perf.field.empty() ? "x" : perf.field)
      << " at step " << step << ": residual " << perf.finalResidual << " after " << perf.iterations
      << (perf.iterations == 1 ? " iteration" : " iterations") << " (tolerance " << tolerance_ << ", maxIter "
      << maxIter_ << ")";
  if (onFailure_ == OnFailure::fatal || !std::isfinite(perf.finalResidual)) throw FatalError(msg.str());
  warning(msg.str());
}

}  // namespace Spume
