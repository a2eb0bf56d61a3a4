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
                                        "artificial compressibility alpha = 1/(rho c^2) on the PPE diagonal",
                                        Range::nonNegative()};
const Keyword<bool> clampKw{"clampNegativePressure", true, "-", "set negative pressures to zero after the solve"};
}  // namespace

MpsSolver::MpsSolver(Case& c) : MpsBase(c) {
  const Dictionary& schemes = c.dict("system/schemes");
  source_ = selectModel<MpsSourceTerm>(schemes, sourceKw);
  surface_ = selectModel<MpsFreeSurface>(schemes, surfaceKw);
  alpha_ = compressibilityKw.read(schemes);
  clamp_ = clampKw.read(schemes);
  linearSolver_ = LinearSolver::New(c.dict("system/solution").subDict("p"));
  if (source_->needsCollision() && collisionCoeff_ <= 0)
    warning("mps: sourceTerm " + sourceKw.read(schemes) +
                " without the collision model: where the fluid has a free surface, two surface particles (p = 0) can "
                "close in on each other and the run diverge; add collision { coefficient 0.2; distance 0.85; } to "
                "system/schemes",
            (c.path() / "system" / "schemes").string());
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

void MpsSolver::initialise() {
  MpsBase::initialise();
  if (dd_ && !linearSolver_->solvesDistributed())
    throw AgreedError("mps: linear solver " + linearSolver_->type() +
                      " of system/solution does not solve a pressure equation spread over the ranks of a parallel "
                      "run (spumeRun -parallel): choose solver amg (hypre's BoomerAMG)");
}

void MpsSolver::assembleDistributed() {
  const ParticleSet& p = case_.particles();
  const auto& type = p.types();
  const std::size_t np = type.size(), mine = owned();
  const label dummy = ctx_.dummy;
  row_.assign(np, -1);
  label nRows = 0;
  for (std::size_t i = 0; i < mine; ++i)
    if (type[i] != dummy && !surfaceFlag_[i]) row_[i] = nRows++;
  // This rank's rows follow those of the ranks before it.
  const Communicator& comm = dd_->comm();
  const std::vector<std::int64_t> counts = comm.allGather(std::vector<std::int64_t>{nRows});
  std::int64_t first = 0, total = 0;
  for (int r = 0; r < comm.size(); ++r) {
    if (r < comm.rank()) first += counts[static_cast<std::size_t>(r)];
    total += counts[static_cast<std::size_t>(r)];
  }
  globalRow_.assign(np, -1);
  for (std::size_t i = 0; i < mine; ++i)
    if (row_[i] >= 0) globalRow_[i] = first + row_[i];
  dd_->refresh(globalRow_);
  laplacian_->coefficients(ctx_, lapCoeff_);
  // The rows as assemble() makes them (the same diagonal regularisation),
  // with global columns; a neighbour without an unknown (free surface) is
  // p = 0 there.
  auto& M = distributed_;
  M.first = first;
  M.global = total;
  M.offsets.assign(1, 0);
  M.columns.clear();
  M.values.clear();
  const scalar dt2 = ctx_.dt * ctx_.dt;
  for (std::size_t i = 0; i < mine; ++i) {
    if (row_[i] < 0) continue;
    scalar diag = 0;
    for (std::size_t k = list_.begin(i); k < list_.end(i); ++k) {
      const scalar a = lapCoeff_[k];
      const auto j = static_cast<std::size_t>(list_.j[k]);
      if (a == 0 || type[j] == dummy) continue;
      diag += a;
      if (globalRow_[j] < 0) continue;
      M.columns.push_back(globalRow_[j]);
      M.values.push_back(-a);
    }
    M.columns.push_back(first + row_[i]);
    M.values.push_back(diag * (1 + 1e-9) + rho_ * alpha_ / dt2 + (diag == 0 ? 1.0 : 0.0));
    M.offsets.push_back(static_cast<std::int64_t>(M.columns.size()));
  }
  b_.resize(nRows);
  source_->rhs(ctx_, row_, b_);
  wall_->addToPressureEquation(ctx_, row_, b_);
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
  ParticleSet& p = case_.particles();
  {
    PhaseTimer::Scope scope(timer_, "assembly");
    surface_->detect(ctx_, surfaceFlag_);
    if (dd_) {
      // The ghosts' number density and free-surface flags are their owners'
      // (a ghost near the halo's edge lacks some neighbours).
      dd_->refresh(p.field<scalar>("n"));
      dd_->refresh(surfaceFlag_);
      assembleDistributed();
    } else {
      assemble();
    }
  }
  auto& pr = p.field<scalar>("p");
  // Warm start from the last pressure.
  x_.resize(b_.size());
  for (std::size_t i = 0; i < row_.size(); ++i)
    if (row_[i] >= 0) x_[row_[i]] = pr[i];
  SolverPerformance perf;
  {
    PhaseTimer::Scope scope(timer_, "linearSolve");
    perf = dd_ ? linearSolver_->solveDistributed(distributed_, b_, x_) : linearSolver_->solve(A_, b_, x_);
  }
  case_.log() << perf << "\n";
  try {
    linearSolver_->check(perf, case_.time().timeIndex());
  } catch (const FatalError& e) {
    if (dd_) throw AgreedError(e.what());  // the residuals are all ranks'
    throw;
  }
  // Closed clusters are found serially only: in parallel such a cluster
  // keeps the regularisation's constant (no free surface anchors it).
  if (!dd_) shiftClosedClusters();
  auto& fs = p.field<label>("freeSurface");
  const std::size_t np = p.size();
  const auto& type = p.types();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    fs[i] = type[i] != ctx_.dummy && surfaceFlag_[i];
    const scalar v = row_[i] >= 0 ? x_[row_[i]] : 0;
    pr[i] = clamp_ && v < 0 ? 0 : v;
  }
  if (dd_) dd_->refresh(pr);
}

SPUME_REGISTER(ParticleSolver, MpsSolver, "mps", "semi-implicit MPS (Koshizuka & Oka 1996), dt <= C l0/u_max")

}  // namespace Spume
