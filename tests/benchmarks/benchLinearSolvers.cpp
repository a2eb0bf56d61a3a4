// Time per solve of the linear solvers on pressure-equation-like matrices:
//   poisson2D  5-point Laplacian, 500 x 500 = 250,000 unknowns
//   laplace3D  7-point Laplacian, 31^3 = 29,791 unknowns (the MPS 3D benchmark's size)
//   mps3D      MPS weights re/r - 1, re = 2.1 l0, jittered 30^3 lattice = 27,000
//              particles, about 32 neighbours each (what the MPS solver assembles)
// Walls (Neumann) on every side but the top, whose layer is Dirichlet (the
// free surface); b = 1 (a body force) off the Dirichlet rows.
//   cg, iccg (natural order), iccgAmd: tolerance 1e-6 and 1e-8, cold (x = 0)
//     and warm (x = the solution for b (1 + 1e-3 noise), as the last step's
//     pressure is);
//   cholmod/newPattern: a new solver per solve (analysis + factorisation +
//     solve, as after particles have moved); cholmod/samePattern: one solver
//     on the same matrix (analysis reused);
//   1 and 2 threads;
//   icFactor: Eigen's incomplete Cholesky alone (AMD order), from the
//     row-major matrix and from a column-major copy, and the copy alone: what
//     the storage order costs.
// Run from the build directory (the plugin is found in lib/spume) with
//   OMP_WAIT_POLICY=PASSIVE bin/benchLinearSolvers [--benchmark_filter=mps3D]
#include <benchmark/benchmark.h>
#include <omp.h>

#include <Eigen/IterativeLinearSolvers>
#include <array>
#include <cstdlib>
#include <map>
#include <random>
#include <sstream>

#include "numerics/LinearSolver.hpp"
#include "particles/NeighbourSearch.hpp"

using namespace Spume;
using Matrix = LinearSolver::Matrix;
using Vector = LinearSolver::Vector;

namespace {

// Symmetric assembly: a Dirichlet unknown is an identity row, its couplings
// stay on the diagonals of its neighbours only.
struct Coupling {
  int i, j;
  scalar w;
};
Matrix assemble(int n, const std::vector<Coupling>& couplings, const std::vector<bool>& dirichlet) {
  std::vector<Eigen::Triplet<scalar>> t;
  t.reserve(2 * couplings.size() + n);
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

Matrix gridLaplacian(int dim, int m) {
  const int n = dim == 2 ? m * m : m * m * m;
  const int stride[3] = {1, m, m * m};
  std::vector<Coupling> c;
  std::vector<bool> dirichlet(n);
  for (int k = 0; k < n; ++k) {
    const int idx[3] = {k % m, (k / m) % m, k / (m * m)};
    for (int d = 0; d < dim; ++d)
      if (idx[d] + 1 < m) c.push_back({k, k + stride[d], 1.0});
    dirichlet[k] = idx[dim - 1] == m - 1;
  }
  return assemble(n, c, dirichlet);
}

Matrix mpsMatrix3D(int m) {
  const scalar l0 = 1.0 / m, re = 2.1 * l0;
  std::mt19937 gen(1);
  std::uniform_real_distribution<scalar> jitter(-0.1 * l0, 0.1 * l0);
  std::vector<Vec3> x;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        x.emplace_back((i + 0.5) * l0 + jitter(gen), (j + 0.5) * l0 + jitter(gen), (k + 0.5) * l0 + jitter(gen));
  NeighbourSearch search(3, re);
  NeighbourList list;
  search.build(x, list);
  const int n = static_cast<int>(x.size());
  std::vector<Coupling> c;
  std::vector<bool> dirichlet(n);
  for (int i = 0; i < n; ++i) {
    dirichlet[i] = x[i].z() > 1 - l0;
    for (std::size_t a = list.begin(i); a < list.end(i); ++a)
      if (list.j[a] > i) c.push_back({i, list.j[a], re / list.dist[a] - 1});
  }
  return assemble(n, c, dirichlet);
}

std::unique_ptr<LinearSolver> makeSolver(const std::string& name, scalar tol, const std::string& extra = "") {
  std::ostringstream text;
  text << "p { solver " << name << "; tolerance " << tol << "; maxIter 100000; " << extra << " }";
  const Dictionary d = Dictionary::fromString(text.str());
  return LinearSolver::New(d.subDict("p"));
}

struct Problem {
  Matrix A;
  Vector b, warm;  // warm: the exact solution for a perturbed b
};

const char* problemNames[] = {"poisson2D", "laplace3D", "mps3D"};

const Problem& problem(const std::string& name) {
  static std::map<std::string, Problem> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Problem p;
  p.A = name == "poisson2D" ? gridLaplacian(2, 500) : name == "laplace3D" ? gridLaplacian(3, 31) : mpsMatrix3D(30);
  std::mt19937 gen(2);
  std::uniform_real_distribution<scalar> u(-1, 1);
  p.b = Vector::Constant(p.A.rows(), 1.0);  // a body force, as gravity is in the pressure equation
  for (int i = 0; i < p.A.rows(); ++i)
    if (p.A.row(i).nonZeros() == 1) p.b[i] = 0;
  Vector perturbed = p.b;
  for (auto& v : perturbed) v *= 1 + 1e-3 * u(gen);
  makeSolver("cholmod", 1e-12)->solve(p.A, perturbed, p.warm);
  return cache.emplace(name, std::move(p)).first->second;
}

void setCounters(benchmark::State& state, const Problem& p, const SolverPerformance& perf) {
  state.counters["unknowns"] = static_cast<double>(p.A.rows());
  state.counters["nnzPerRow"] = static_cast<double>(p.A.nonZeros()) / p.A.rows();
  state.counters["iters"] = perf.iterations;
  state.counters["initRes"] = perf.initialResidual;
  state.counters["finalRes"] = perf.finalResidual;
}

void iterative(benchmark::State& state, std::string problemName, std::string solverName, std::string extra, scalar tol,
               bool warm, int threads) {
  const Problem& p = problem(problemName);
  omp_set_num_threads(threads);
  auto solver = makeSolver(solverName, tol, extra);
  SolverPerformance perf;
  for (auto _ : state) {
    Vector x = warm ? p.warm : Vector::Zero(p.A.rows());
    perf = solver->solve(p.A, p.b, x);
    benchmark::DoNotOptimize(x.data());
  }
  if (!perf.converged) state.SkipWithError("did not converge");
  setCounters(state, p, perf);
}

// newSolver: the analysis is redone at every solve, as after particles move.
void direct(benchmark::State& state, std::string problemName, bool newSolver, int threads) {
  const Problem& p = problem(problemName);
  omp_set_num_threads(threads);
  auto solver = makeSolver("cholmod", 1e-8);
  SolverPerformance perf;
  Vector x;
  perf = solver->solve(p.A, p.b, x);
  for (auto _ : state) {
    if (newSolver) solver = makeSolver("cholmod", 1e-8);
    perf = solver->solve(p.A, p.b, x);
    benchmark::DoNotOptimize(x.data());
  }
  setCounters(state, p, perf);
}

// The incomplete Cholesky factor alone: Eigen reads the row-major matrix
// through a selfadjoint view and permutes it into its own column-major
// factor; "colMajorCopy" converts first, as the factor's storage would suggest.
void icFactor(benchmark::State& state, std::string problemName, bool copy) {
  const Problem& p = problem(problemName);
  omp_set_num_threads(1);
  for (auto _ : state) {
    Eigen::IncompleteCholesky<scalar, Eigen::Lower, Eigen::AMDOrdering<int>> ic;
    if (copy) {
      const Eigen::SparseMatrix<scalar, Eigen::ColMajor> C = p.A;
      ic.compute(C);
    } else {
      ic.compute(p.A);
    }
    benchmark::DoNotOptimize(ic.info());
  }
}

void conversion(benchmark::State& state, std::string problemName) {
  const Problem& p = problem(problemName);
  for (auto _ : state) {
    const Eigen::SparseMatrix<scalar, Eigen::ColMajor> C = p.A;
    benchmark::DoNotOptimize(C.valuePtr());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  benchmark::AddCustomContext("OMP_WAIT_POLICY", policy ? policy : "(unset)");
  for (const std::string prob : problemNames) {
    for (int threads : {1, 2}) {
      const std::string t = "/threads:" + std::to_string(threads);
      // label, solver, extra keywords
      const std::array<std::array<const char*, 3>, 3> variants{
          {{"cg", "cg", ""}, {"iccg", "iccg", ""}, {"iccgAmd", "iccg", "ordering amd;"}}};
      for (const auto& [label, solver, extra] : variants)
        for (scalar tol : {1e-6, 1e-8})
          for (bool warm : {false, true}) {
            const std::string name = std::string(label) + "/" + prob + "/tol:" + (tol == 1e-6 ? "1e-6" : "1e-8") +
                                     (warm ? "/warm" : "/cold") + t;
            benchmark::RegisterBenchmark(name.c_str(), iterative, prob, solver, extra, tol, warm, threads)
                ->UseRealTime()
                ->MinTime(0.3)
                ->Unit(benchmark::kMillisecond);
          }
      for (bool newSolver : {true, false})
        benchmark::RegisterBenchmark(("cholmod/" + prob + (newSolver ? "/newPattern" : "/samePattern") + t).c_str(),
                                     direct, prob, newSolver, threads)
            ->UseRealTime()
            ->MinTime(0.3)
            ->Unit(benchmark::kMillisecond);
    }
    for (bool copy : {false, true})
      benchmark::RegisterBenchmark(("icFactor/" + prob + (copy ? "/colMajorCopy" : "/rowMajorInput")).c_str(), icFactor,
                                   prob, copy)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("rowToColMajorCopy/" + prob).c_str(), conversion, prob)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
