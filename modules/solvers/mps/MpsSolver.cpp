#include "MpsSolver.hpp"

#include <iostream>
#include <limits>

#include "dictionary/Keyword.hpp"
#include "registry/selectModel.hpp"

namespace Spume {

namespace {
const Keyword<word> sourceKw{"sourceTerm/type", "numberDensity", "-",
                             "numberDensity | mixed | higherOrder | errorCompensated"};
const Keyword<word> surfaceKw{"freeSurface/type", "neighbourDistribution", "-",
                              "the Dirichlet particles p = 0: numberDensity (beta 0.97) | neighbourDistribution (ASA)"};
const Keyword<scalar> compressibilityKw{"compressibility", 0, "1/Pa",
                                        "artificial compressibility alpha on the PPE diagonal", Range::nonNegative()};
const Keyword<bool> clampKw{"clampNegativePressure", true, "-", "set negative pressures to zero after the solve"};
}  // namespace

MpsSolver::MpsSolver(Case& c) : MpsBase(c) {
  const Dictionary& schemes = c.dict("system/schemes");
  source_ = selectModel<MpsSourceTerm>(schemes, sourceKw);
  surface_ = selectModel<MpsFreeSurface>(schemes, surfaceKw);
  alpha_ = compressibilityKw.read(schemes);
  clamp_ = clampKw.read(schemes);
  linearSolver_ = LinearSolver::New(c.dict("system/solution").subDict("p"));
}

std::vector<KeywordInfo> MpsSolver::keywords() {
  auto k = MpsBase::keywords();
  k.insert(k.end(), {sourceKw.info(), surfaceKw.info(), compressibilityKw.info(), clampKw.info()});
  k.push_back({"p", "", "-", "system/solution: linear solver of the PPE (spumeInfo -family linearSolver)", ""});
  return k;
}

void MpsSolver::assemble() {
  const auto& type = case_.particles().types();
  const std::size_t np = type.size();
  const label dummy = ctx_.dummy;
  row_.assign(np, -1);
  label nRows = 0;
  for (std::size_t i = 0; i < np; ++i)
    if (type[i] != dummy && !surfaceFlag_[i]) row_[i] = nRows++;
  laplacian_->coefficients(ctx_, lapCoeff_);

  // Row sizes, then the CSR arrays of a row-major Eigen matrix, written in
  // place (neighbours are sorted by index, and rows follow particle order, so
  // columns come out sorted; the diagonal is inserted where it belongs).
  std::vector<std::int64_t> start(static_cast<std::size_t>(nRows) + 1, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    if (row_[i] < 0) continue;
    std::int64_t cnt = 1;
    for (std::size_t k = list_.begin(i); k < list_.end(i); ++k)
      if (lapCoeff_[k] != 0 && row_[list_.j[k]] >= 0) ++cnt;
    start[row_[i] + 1] = cnt;
  }
  for (label r = 0; r < nRows; ++r) start[r + 1] += start[r];
  A_.resize(nRows, nRows);
  A_.resizeNonZeros(start[nRows]);
  auto* outer = A_.outerIndexPtr();
  auto* inner = A_.innerIndexPtr();
  auto* val = A_.valuePtr();
  for (label r = 0; r <= nRows; ++r) outer[r] = static_cast<int>(start[r]);
  // Diagonal regularisation: the user's compressibility, and at least 1e-9 of
  // the diagonal so that no cluster without a free surface is singular.
  const scalar dt2 = ctx_.dt * ctx_.dt;
  anchored_.assign(nRows, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    const label r = row_[i];
    if (r < 0) continue;
    scalar diag = 0;
    std::int64_t pos = start[r];
    std::int64_t diagPos = -1;
    for (std::size_t k = list_.begin(i); k < list_.end(i); ++k) {
      const scalar a = lapCoeff_[k];
      if (a == 0 || type[list_.j[k]] == dummy) continue;
      diag += a;
      const label c = row_[list_.j[k]];
      if (c < 0) {
        anchored_[r] = 1;  // a free-surface neighbour: p = 0 there
        continue;
      }
      if (diagPos < 0 && c > r) diagPos = pos++;
      inner[pos] = c;
      val[pos] = -a;
      ++pos;
    }
    if (diagPos < 0) diagPos = pos;
    inner[diagPos] = r;
    val[diagPos] = diag * (1 + 1e-9) + rho_ * alpha_ / dt2 + (diag == 0 ? 1.0 : 0.0);
  }
  b_.resize(nRows);
  source_->rhs(ctx_, row_, b_);
  wall_->addToPressureEquation(ctx_, row_, b_);
  if (alpha_ == 0) findClosedClusters();
}

void MpsSolver::findClosedClusters() {
  // Union-find over the matrix graph: components are the clusters of unknowns.
  const label n = static_cast<label>(A_.rows());
  std::vector<label> parent(n);
  for (label r = 0; r < n; ++r) parent[r] = r;
  const auto root = [&](label r) {
    while (parent[r] != r) r = parent[r] = parent[parent[r]];
    return r;
  };
  const auto* outer = A_.outerIndexPtr();
  const auto* inner = A_.innerIndexPtr();
  // The matrix is symmetric: the entries above the diagonal give every edge once.
  for (label r = 0; r < n; ++r)
    for (auto k = outer[r + 1] - 1; k >= outer[r] && inner[k] > r; --k) {
      const label a = root(r), b = root(inner[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  // A cluster is closed when none of its rows is anchored and one holds fluid.
  const auto& type = case_.particles().types();
  std::vector<unsigned char> anchored(n, 0), fluid(n, 0);
  for (std::size_t i = 0; i < row_.size(); ++i) {
    const label r = row_[i];
    if (r < 0) continue;
    const label c = root(r);
    anchored[c] |= anchored_[r];
    fluid[c] |= type[i] == ctx_.fluid;
  }
  cluster_.assign(n, -1);
  std::vector<label> index(n, -1);
  closedClusters_ = 0;
  for (label r = 0; r < n; ++r) {
    const label c = root(r);
    if (anchored[c] || !fluid[c]) continue;
    if (index[c] < 0) index[c] = closedClusters_++;
    cluster_[r] = index[c];
  }
  if (closedClusters_ == 0) return;
  // The part of b along D 1 (D the diagonal) goes: what the regularised
  // equation (A + eps D) p = b would turn into a huge constant pressure,
  // leaving the rest of its solution as it is.
  std::vector<scalar> sum(closedClusters_, 0), diag(closedClusters_, 0);
  for (label r = 0; r < n; ++r)
    if (cluster_[r] >= 0) {
      sum[cluster_[r]] += b_[r];
      diag[cluster_[r]] += A_.coeff(r, r);
    }
  for (label r = 0; r < n; ++r)
    if (cluster_[r] >= 0) b_[r] -= A_.coeff(r, r) * sum[cluster_[r]] / diag[cluster_[r]];
}

void MpsSolver::shiftClosedClusters() {
  if (alpha_ != 0 || closedClusters_ == 0) return;
  std::vector<scalar> least(closedClusters_, std::numeric_limits<scalar>::max());
  const label n = static_cast<label>(x_.size());
  for (label r = 0; r < n; ++r)
    if (cluster_[r] >= 0) least[cluster_[r]] = std::min(least[cluster_[r]], x_[r]);
  for (label r = 0; r < n; ++r)
    if (cluster_[r] >= 0) x_[r] -= least[cluster_[r]];
}

void MpsSolver::pressureStep() {
  // Number density and neighbours at the predicted positions.
  searchAndWeigh();
  {
    PhaseTimer::Scope scope(timer_, "assembly");
    surface_->detect(ctx_, surfaceFlag_);
    assemble();
  }
  ParticleSet& p = case_.particles();
  auto& pr = p.field<scalar>("p");
  // Warm start from the last pressure.
  x_.resize(b_.size());
  for (std::size_t i = 0; i < row_.size(); ++i)
    if (row_[i] >= 0) x_[row_[i]] = pr[i];
  SolverPerformance perf;
  {
    PhaseTimer::Scope scope(timer_, "linearSolve");
    perf = linearSolver_->solve(A_, b_, x_);
  }
  case_.log() << perf << "\n";
  linearSolver_->check(perf, case_.time().timeIndex());
  shiftClosedClusters();
  auto& fs = p.field<label>("freeSurface");
  const std::size_t np = p.size();
  const auto& type = p.types();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    fs[i] = type[i] != ctx_.dummy && surfaceFlag_[i];
    const scalar v = row_[i] >= 0 ? x_[row_[i]] : 0;
    pr[i] = clamp_ && v < 0 ? 0 : v;
  }
}

SPUME_REGISTER(ParticleSolver, MpsSolver, "mps", "semi-implicit MPS (Koshizuka & Oka 1996), dt <= C l0/u_max")

}  // namespace Spume
