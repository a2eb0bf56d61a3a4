// Linear solvers (cg, iccg, cholmod, amg) on two symmetric positive definite
// matrices: the 5-point Laplacian of a square with a Dirichlet top row, and an
// MPS-like matrix on scattered particles (weights re/r - 1, the particles near
// the top Dirichlet). Each solver reaches its tolerance, they agree, a warm
// start from the solution costs no iteration, non-convergence is reported as
// onFailure says, a singular matrix fails cleanly, b = 0 gives x = 0,
// cholmod's kept analysis never serves a matrix of another pattern, and a
// misspelt solver name gets a "did you mean".
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "numerics/LinearSolver.hpp"

using namespace Spume;
using Matrix = LinearSolver::Matrix;
using Vector = LinearSolver::Vector;

namespace {

const char* solverNames[] = {"cg", "iccg", "cholmod", "amg"};

// A solver selected the way a case selects it: solvers { p { ... } }.
std::unique_ptr<LinearSolver> makeSolver(const std::string& name, const std::string& extra = "") {
  const Dictionary d = Dictionary::fromString("solvers { p { solver " + name + "; " + extra + " } }");
  return LinearSolver::New(d.subDict("solvers").subDict("p"));
}

// Symmetric matrix from couplings w_ij (i<j) on n unknowns: row i of a free
// unknown is sum_j w_ij on the diagonal and -w_ij off it; a Dirichlet unknown
// is an identity row and its couplings stay on the others' diagonals only,
// which keeps the matrix symmetric (the Dirichlet value, zero, moves to b).
struct Coupling {
  int i, j;
  scalar w;
};
Matrix assemble(int n, const std::vector<Coupling>& couplings, const std::vector<bool>& dirichlet) {
  std::vector<Eigen::Triplet<scalar>> t;
  Vector diag = Vector::Zero(n);
  for (const auto& c : couplings) {
    diag[c.i] += c.w;
    diag[c.j] += c.w;
    if (!dirichlet[c.i] && !dirichlet[c.j]) {
      t.emplace_back(c.i, c.j, -c.w);
      t.emplace_back(c.j, c.i, -c.w);
    }
  }
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, dirichlet[i] ? 1.0 : diag[i]);
  Matrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// 5-point Laplacian on an m x m grid, walls (Neumann) on three sides and, if
// asked, a Dirichlet top row; without it the matrix is singular (constants).
Matrix poisson2D(int m, bool dirichletTop = true) {
  std::vector<Coupling> c;
  std::vector<bool> dirichlet(m * m, false);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const int k = j * m + i;
      if (i + 1 < m) c.push_back({k, k + 1, 1.0});
      if (j + 1 < m) c.push_back({k, k + m, 1.0});
      if (dirichletTop && j == m - 1) dirichlet[k] = true;
    }
  return assemble(m * m, c, dirichlet);
}

// Scattered particles in the unit square or cube (a jittered lattice, as
// particles are after a few steps), MPS weights re/r - 1 within re = 2.1 l0,
// the particles in the top band Dirichlet (the free surface), if there is one.
Matrix mpsLike(int m, unsigned seed, int dim = 2, bool freeSurface = true) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<scalar> jitter(-0.3, 0.3);
  const scalar l0 = 1.0 / m, re = 2.1 * l0;
  std::vector<Vec3> x;
  for (int k = 0; k < (dim == 3 ? m : 1); ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        Vec3 p((i + 0.5 + jitter(gen)) * l0, (j + 0.5 + jitter(gen)) * l0, 0);
        if (dim == 3) p.z() = (k + 0.5 + jitter(gen)) * l0;
        x.push_back(p);
      }
  const int n = static_cast<int>(x.size());
  std::vector<Coupling> c;
  std::vector<bool> dirichlet(n);
  for (int i = 0; i < n; ++i) {
    dirichlet[i] = freeSurface && x[i][dim - 1] > 1 - l0;
    for (int j = i + 1; j < n; ++j) {
      const scalar r = (x[i] - x[j]).norm();
      if (r < re) c.push_back({i, j, re / r - 1});
    }
  }
  return assemble(n, c, dirichlet);
}

Vector rhs(const Matrix& A, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<scalar> u(-1, 1);
  Vector b(A.rows());
  for (auto& v : b) v = u(gen);
  // Dirichlet rows (identity rows) carry the boundary value, zero.
  for (int i = 0; i < A.rows(); ++i)
    if (A.row(i).nonZeros() == 1) b[i] = 0;
  return b;
}

scalar relativeResidual(const Matrix& A, const Vector& b, const Vector& x) { return (b - A * x).norm() / b.norm(); }

struct Problem {
  std::string name;
  Matrix A;
  Vector b;
};
std::vector<Problem> problems() { return {{"poisson2D", poisson2D(40), {}}, {"mpsLike", mpsLike(45, 7), {}}}; }

std::string str(scalar v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

TEST(LinearSolvers, EachReachesTheToleranceAndTheyAgree) {
  for (auto& p : problems()) {
    p.b = rhs(p.A, 3);
    ASSERT_GT(p.A.nonZeros(), 4 * p.A.rows()) << p.name;
    ASSERT_LT((Matrix(p.A.transpose()) - p.A).norm(), 1e-14) << p.name << " is not symmetric";
    std::vector<Vector> solutions;
    for (scalar tol : {1e-6, 1e-10}) {
      solutions.clear();
      for (const char* name : solverNames) {
        auto solver = makeSolver(name, "tolerance " + str(tol) + ";");
        Vector x;  // no guess: starts from zero
        const SolverPerformance perf = solver->solve(p.A, p.b, x);
        EXPECT_TRUE(perf.converged) << name << " " << p.name << " " << perf;
        EXPECT_EQ(perf.solver, name);
        EXPECT_EQ(perf.field, "p");
        EXPECT_DOUBLE_EQ(perf.initialResidual, 1.0) << name;  // from x = 0
        EXPECT_LE(perf.finalResidual, tol) << name << " " << p.name;
        // Eigen's CG reports the recursively updated residual; the true one
        // may drift from it by rounding only.
        EXPECT_LE(relativeResidual(p.A, p.b, x), 1.5 * tol) << name << " " << p.name;
        if (std::string(name) == "cholmod") {
          EXPECT_EQ(perf.iterations, 1);
          EXPECT_LT(perf.finalResidual, 1e-13) << p.name;
        } else {
          EXPECT_GT(perf.iterations, 5) << name << " " << p.name;
        }
        solutions.push_back(x);
      }
      // |x - x*| / |x*| <= cond(A) |b - Ax| / |b|; cond(A) is a few thousand here.
      const Vector& exact = solutions[2];
      for (int s = 0; s < 2; ++s)
        EXPECT_LT((solutions[s] - exact).norm() / exact.norm(), 1e4 * tol) << solverNames[s] << " " << p.name;
    }
  }
}

TEST(LinearSolvers, IccgTakesFewerIterationsThanCg) {
  for (auto& p : problems()) {
    p.b = rhs(p.A, 5);
    Vector x1, x2, x3;
    const auto cg = makeSolver("cg")->solve(p.A, p.b, x1);
    const auto iccg = makeSolver("iccg")->solve(p.A, p.b, x2);
    const auto amd = makeSolver("iccg", "ordering amd;")->solve(p.A, p.b, x3);
    EXPECT_TRUE(cg.converged && iccg.converged && amd.converged) << p.name;
    EXPECT_LT(iccg.iterations, cg.iterations) << p.name;
    EXPECT_LT(amd.iterations, cg.iterations) << p.name;
    // Particles in lattice order: the natural order is the better one.
    EXPECT_LE(iccg.iterations, amd.iterations) << p.name;
  }
}

TEST(LinearSolvers, WarmStartFromTheSolutionTakesNoIteration) {
  for (auto& p : problems()) {
    p.b = rhs(p.A, 11);
    Vector exact;
    ASSERT_TRUE(makeSolver("cholmod")->solve(p.A, p.b, exact).converged);
    for (const char* name : solverNames) {
      Vector x = exact;
      const auto perf = makeSolver(name, "tolerance 1e-8;")->solve(p.A, p.b, x);
      EXPECT_TRUE(perf.converged) << name;
      EXPECT_LE(perf.iterations, 1) << name << " " << p.name;
      EXPECT_LT(perf.initialResidual, 1e-12) << name;
      EXPECT_LT((x - exact).norm(), 1e-6 * exact.norm()) << name;
    }
    // A guess near the solution needs fewer iterations than none.
    for (const char* name : {"cg", "iccg"}) {
      auto solver = makeSolver(name);
      Vector cold, warm = exact + 1e-4 * rhs(p.A, 12);
      const auto c = solver->solve(p.A, p.b, cold), w = solver->solve(p.A, p.b, warm);
      EXPECT_LT(w.iterations, c.iterations) << name << " " << p.name;
      EXPECT_LT(w.initialResidual, 1e-2) << name;
    }
  }
}

TEST(LinearSolvers, NotConvergingWarnsOrStopsAsTheUserSays) {
  const Matrix A = poisson2D(40);
  const Vector b = rhs(A, 1);
  for (const char* name : {"cg", "iccg", "amg"}) {
    auto warn = makeSolver(name, "tolerance 1e-12; maxIter 3;");
    EXPECT_EQ(warn->onFailure(), LinearSolver::OnFailure::warn);  // the default
    Vector x;
    const SolverPerformance perf = warn->solve(A, b, x);
    EXPECT_FALSE(perf.converged) << name;
    EXPECT_EQ(perf.iterations, 3) << name;
    EXPECT_GT(perf.finalResidual, 1e-12) << name;
    testing::internal::CaptureStderr();
    EXPECT_NO_THROW(warn->check(perf, 42));
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("WARNING"), std::string::npos) << err;
    EXPECT_NE(err.find("linear solver " + std::string(name) + " did not converge solving for p at step 42"),
              std::string::npos)
        << err;
    EXPECT_NE(err.find("residual " + str(perf.finalResidual) + " after 3 iterations"), std::string::npos) << err;

    auto fatal = makeSolver(name, "tolerance 1e-12; maxIter 3; onFailure fatal;");
    x.setZero();
    const SolverPerformance again = fatal->solve(A, b, x);
    try {
      fatal->check(again, 1234567890123);
      ADD_FAILURE() << name << ": check() did not throw";
    } catch (const FatalError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("at step 1234567890123"), std::string::npos) << msg;
      EXPECT_NE(msg.find("residual " + str(again.finalResidual) + " after 3 iterations"), std::string::npos) << msg;
      EXPECT_NE(msg.find("maxIter 3"), std::string::npos) << msg;
    }
    // A converged solve passes silently.
    Vector y;
    const auto ok = makeSolver(name, "onFailure fatal;")->solve(A, b, y);
    testing::internal::CaptureStderr();
    EXPECT_NO_THROW(fatal->check(ok, 43));
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  }
  // A residual that is not finite cannot be carried on with, whatever onFailure says.
  SolverPerformance nan;
  nan.solver = "cg";
  nan.finalResidual = std::nan("");
  EXPECT_THROW(makeSolver("cg")->check(nan, 1), FatalError);
}

TEST(LinearSolvers, SingularMatrixFailsCleanly) {
  // Walls all round, no Dirichlet row: constants are in the null space and
  // b = 1 is not in the range, so A x = b has no solution. CHOLMOD factors
  // the 2D grid by columns and the 3D particles by supernodes, which meet
  // the zero pivot differently.
  const Matrix A = poisson2D(30, false);
  const Vector b = Vector::Ones(A.rows());
  Vector x;
  for (const Matrix& M : {A, mpsLike(10, 5, 3, false)}) {
    try {
      makeSolver("cholmod")->solve(M, Vector::Ones(M.rows()), x);
      ADD_FAILURE() << "cholmod solved a singular system of " << M.rows();
    } catch (const FatalError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("cholmod solving for p"), std::string::npos) << msg;
      EXPECT_TRUE(msg.find("not positive definite") != std::string::npos || msg.find("singular") != std::string::npos)
          << msg;
    }
  }
  for (const char* name : {"cg", "iccg"}) {
    auto solver = makeSolver(name, "maxIter 300; onFailure fatal;");
    Vector y;
    const auto perf = solver->solve(A, b, y);
    EXPECT_FALSE(perf.converged) << name << " " << perf;
    EXPECT_EQ(perf.iterations, 300) << name;
    EXPECT_THROW(solver->check(perf, 7), FatalError) << name;
  }
}

// amg's point: its iterations hardly grow with the problem, where cg's grow
// with the grid's width.
TEST(LinearSolvers, AmgIterationsHardlyGrowWithTheProblem) {
  int amg[2], cg[2];
  int k = 0;
  for (int m : {40, 160}) {
    const Matrix A = poisson2D(m);
    const Vector b = rhs(A, 3);
    Vector x1, x2;
    const auto a = makeSolver("amg", "tolerance 1e-8;")->solve(A, b, x1);
    const auto c = makeSolver("cg", "tolerance 1e-8; maxIter 5000;")->solve(A, b, x2);
    ASSERT_TRUE(a.converged && c.converged) << m;
    EXPECT_LT(relativeResidual(A, b, x1), 1e-8);
    amg[k] = a.iterations;
    cg[k] = c.iterations;
    ++k;
  }
  EXPECT_LE(amg[1], 2 * amg[0]) << amg[0] << " -> " << amg[1];
  EXPECT_GT(cg[1], 3 * cg[0]) << cg[0] << " -> " << cg[1];
  EXPECT_LT(amg[1] * 5, cg[1]);
}

// setupEvery: the hierarchy of an earlier matrix preconditions the next ones
// (the same size, new values or a new pattern), and a new size rebuilds it.
// Every solve still reaches the tolerance.
TEST(LinearSolvers, AmgKeepsItsHierarchyAsAsked) {
  auto solver = makeSolver("amg", "tolerance 1e-9; setupEvery 3;");
  const Matrix A = mpsLike(20, 1);
  Matrix scaled = A;
  scaled.diagonal() *= 1.3;
  const Matrix other = mpsLike(20, 2), small = mpsLike(10, 1);
  int k = 0;
  for (const Matrix* M : std::vector<const Matrix*>{&A, &scaled, &other, &small, &A}) {
    const Vector b = rhs(*M, 6);
    Vector x;
    const auto perf = solver->solve(*M, b, x);
    EXPECT_TRUE(perf.converged) << "matrix " << k << " " << perf;
    EXPECT_LT(relativeResidual(*M, b, x), 1e-9) << "matrix " << k;
    ++k;
  }
}

TEST(LinearSolvers, ZeroRightHandSideGivesZero) {
  const Matrix A = mpsLike(20, 3);
  for (const char* name : solverNames) {
    Vector x = rhs(A, 2);  // a nonzero guess
    const auto perf = makeSolver(name)->solve(A, Vector::Zero(A.rows()), x);
    EXPECT_TRUE(perf.converged) << name;
    EXPECT_EQ(perf.iterations, 0) << name;
    EXPECT_EQ(x.size(), A.rows());
    EXPECT_EQ(x.cwiseAbs().maxCoeff(), 0.0) << name;
  }
}

TEST(LinearSolvers, CholmodReanalysesOnlyWhenThePatternChanges) {
  // One solver, five matrices: the same pattern with new values (the analysis
  // is reused, the factor must not be), a new pattern of the same size, a
  // matrix that is not compressed, the first again. Every solve must be
  // exact. In 3D, where CHOLMOD factors by supernodes: their structure is
  // fixed by the analysis, so a stale one gives a wrong factor.
  auto solver = makeSolver("cholmod");
  const Matrix A = mpsLike(10, 1, 3);
  Matrix scaled = A;
  scaled.diagonal() *= 1.7;
  const Matrix other = mpsLike(10, 2, 3);
  // Eigen compresses a sparse matrix it copies: this one is never copied.
  Matrix loose = other;
  loose.coeffRef(0, 0) += 1;
  loose.uncompress();
  ASSERT_EQ(A.nonZeros(), scaled.nonZeros());
  ASSERT_NE(A.nonZeros(), other.nonZeros());
  ASSERT_FALSE(loose.isCompressed());
  int k = 0;
  for (const Matrix* M : std::vector<const Matrix*>{&A, &scaled, &other, &loose, &A}) {
    const Vector b = rhs(*M, 4);
    Vector x;
    const auto perf = solver->solve(*M, b, x);
    EXPECT_TRUE(perf.converged) << "matrix " << k;
    EXPECT_LT(relativeResidual(*M, b, x), 1e-13) << "matrix " << k;
    ++k;
  }
}

TEST(LinearSolvers, SelectionAndInputErrors) {
  try {
    makeSolver("cgg");
    ADD_FAILURE() << "an unknown solver was selected";
  } catch (const FatalIOError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown linearSolver 'cgg'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'cg'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cholmod"), std::string::npos) << msg;  // the registered ones are listed
    EXPECT_EQ(e.line(), 1);
  }
  try {
    makeSolver("cholmd");
    ADD_FAILURE();
  } catch (const FatalIOError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'cholmod'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeSolver("cg", "onFailure stop;"), FatalIOError);
  EXPECT_THROW(makeSolver("cg", "tolerance 0;"), FatalIOError);
  EXPECT_THROW(makeSolver("iccg", "ordering metis;"), FatalIOError);
  EXPECT_THROW(makeSolver("iccg", "initialShift -1;"), FatalIOError);

  const Matrix A = poisson2D(10);
  Vector x;
  EXPECT_THROW(makeSolver("cg")->solve(A, Vector::Ones(50), x), FatalError);
  Vector b = Vector::Ones(A.rows());
  b[3] = std::nan("");
  for (const char* name : solverNames) EXPECT_THROW(makeSolver(name)->solve(A, b, x), FatalError) << name;
  // A guess of the wrong size is replaced by zero, not read out of bounds.
  Vector guess = Vector::Ones(3);
  const auto perf = makeSolver("cg")->solve(A, Vector::Ones(A.rows()), guess);
  EXPECT_EQ(guess.size(), A.rows());
  EXPECT_DOUBLE_EQ(perf.initialResidual, 1.0);
}
