#include "WcsphSolver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "SphPressureTerm.hpp"
#include "dictionary/Keyword.hpp"
#include "geometry/NoSlipMirror.hpp"
#include "models/PhysicalProperties.hpp"
#include "particles/CoincidentParticles.hpp"
#include "registry/selectModel.hpp"

namespace Spume {

namespace {

// constant/physicalProperties (beside PhysicalProperties)
const Keyword<scalar> gammaKw{"gamma", 7, "-", "Tait exponent", Range::positive()};
const Keyword<scalar> backgroundPressureKw{"backgroundPressure", 0, "Pa", "added to the equation of state"};
// system/schemes: the models (each documented by spumeInfo -model NAME) and the pair loop's settings
const Keyword<word> kernelKw{"kernel/type", "wendlandC2", "-", "SPH kernel with h in l0 (spumeInfo -family kernel)"};
const Keyword<word> boundaryKw{"boundary/type", "dynamic", "-",
                               "dynamic (dynamic boundary particles) | adami (Adami et al. 2012)"};
const Keyword<word> diffusionKw{"densityDiffusion/type", "fourtakas", "-",
                                "none | molteni (Molteni & Colagrossi 2009) | fourtakas (2019)"};
const Keyword<word> viscosityKw{"viscosity/type", "artificial", "-",
                                "artificial (Monaghan 1992) | laminar (Morris et al. 1997)"};
const Keyword<word> integrationKw{"timeIntegration/type", "symplectic", "-",
                                  "symplectic | verlet (Euler every eulerInterval steps)"};
const Keyword<scalar> maxDensityVariationKw{"maxDensityVariation", 0.1, "-", "stop when some |rho/rho0 - 1| exceeds it",
                                            Range::above(0, 1)};
const Keyword<scalar> skinKw{"neighbourSkin", 0.3, "kernel radii", "Verlet-list skin: 0 searches every evaluation",
                             Range::closed(0, 1)};
const auto pairMarginKw = Keyword<scalar>::computed(
    "pairMargin", "min(0.05, neighbourSkin)", "kernel radii",
    "margin of the AVX-512 pair loop's own list (0: none), at most neighbourSkin", Range::closed(0, 1));
const Keyword<label> reorderIntervalKw{"reorderInterval", 100, "steps",
                                       "particles sorted by cell every so many steps (0: never)", Range::nonNegative()};
const Keyword<word> pairPrecisionKw{
    "pairPrecision",
    "single",
    "single | double: the AVX-512 pair terms' arithmetic (state, sums and integration stay double)",
    {"single", "double"}};
const Keyword<bool> fusedKw{"fusedPairLoop", true, "-",
                            "one pass over the pairs for pressure, viscosity and diffusion (no: one each)"};

// The drift, in kernel radii, that the halo allows between decompositions:
// the ghosts reach (1 + skin + margin) radii, and the particles migrate when
// some particle has moved half of it.
constexpr scalar haloMarginFraction = 0.3;
// The weight of a boundary particle in the balance of the ranks: its row
// holds its fluid neighbours only, most of them none.
constexpr double boundaryWeight = 0.2;

}  // namespace

WcsphSolver::WcsphSolver(Case& c)
    : ParticleSolver(c), c_(c), search_(c.dimension(), 1.0), orderSearch_(c.dimension(), 1.0) {
  const Dictionary& props = c.dict("constant/physicalProperties");
  ctx_.dim = c.dimension();
  const PhysicalProperties phys(props);
  bodyForces_ = BodyForce::list(props);
  ctx_.rho0 = phys.rho;
  ctx_.nu = phys.nu;
  ctx_.g = phys.g;
  ctx_.c0 = PhysicalProperties::soundSpeed(props, "wcsph");
  ctx_.gamma = gammaKw.read(props);
  ctx_.pb = backgroundPressureKw.read(props);
  ctx_.B = ctx_.c0 * ctx_.c0 * ctx_.rho0 / ctx_.gamma;

  const Dictionary& schemes = c.dict("system/schemes");
  word boundary, diffusion, viscosity, integration;
  boundary_ = selectModel<SphBoundary>(schemes, boundaryKw, &boundary);
  diffusion_ = selectModel<SphDensityDiffusion>(schemes, diffusionKw, &diffusion);
  viscosity_ = selectModel<SphViscosity>(schemes, viscosityKw, &viscosity);
  integration_ = selectModel<SphTimeIntegration>(schemes, integrationKw, &integration);
  // One pass over the pairs for the pressure, the viscosity and the density
  // diffusion where this plugin has it for the pair of models (and the case
  // does not ask for separate passes); each model's own pass otherwise.
  fusedName_ = viscosity + "+" + diffusion;
  if (fusedKw.read(schemes) && SphFusedRates::Table::found(fusedName_))
    fused_ = SphFusedRates::Table::New(fusedName_, schemes.file(), schemes.line(), *viscosity_, *diffusion_);
  xsph_ = XsphCorrection::New(schemes);
  pairTerms_ = selectModels<SphPairTerm>(schemes, "pairTerms");
  for (const auto& t : pairTerms_) pairTermList_.push_back(t.get());
  if (const Dictionary* td = schemes.findDict("pairTerms"))
    for (const auto& e : td->entries()) pairTermNames_ += " + " + e->keyword();
  maxDensityVariation_ = maxDensityVariationKw.read(schemes);
  skin_ = skinKw.read(schemes);
  pairMargin_ = pairMarginKw.read(schemes, std::min<scalar>(0.05, skin_));
  if (pairMargin_ > skin_)
    throw FatalIOError("wcsph: pairMargin must not exceed neighbourSkin (kernel radii)",
                       schemes.lookupEntry("pairMargin"));
  reorderInterval_ = reorderIntervalKw.read(schemes);
  const word precision = pairPrecisionKw.read(schemes);
  loop_.singlePairs = precision == "single";
}

std::vector<KeywordInfo> WcsphSolver::keywords() {
  auto k = PhysicalProperties::keywords();
  const auto c = PhysicalProperties::soundSpeedKeywords();
  k.insert(k.end(), c.begin(), c.end());
  k.insert(k.end(),
           {gammaKw.info(), backgroundPressureKw.info(), kernelKw.info(), boundaryKw.info(), diffusionKw.info(),
            viscosityKw.info(), XsphCorrection::epsilon.info(), integrationKw.info(), maxDensityVariationKw.info(),
            skinKw.info(), pairMarginKw.info(), reorderIntervalKw.info(), pairPrecisionKw.info(), fusedKw.info()});
  return k;
}

void WcsphSolver::initialise() {
  ParticleSet& p = c_.particles();
  ctx_.l0 = c_.particleSpacing();
  if (!(ctx_.l0 > 0)) throw FatalError("wcsph: the particle spacing (state entry particleSpacing) must be positive");
  const Dictionary& schemes = c_.dict("system/schemes");
  if (const Dictionary* kd = schemes.findDict("kernel")) {
    kernel_ = Kernel::New(*kd, ctx_.dim, ctx_.l0);
  } else {
    Dictionary d;
    d.add("type", kernelKw.defaultValue());
    kernel_ = Kernel::New(d, ctx_.dim, ctx_.l0);
  }
  if (!kernel_->hasGradient()) throw FatalError("wcsph: the kernel has no gradient (choose an SPH kernel)");
  ctx_.h = 0.5 * kernel_->radius();
  ctx_.mass = ctx_.rho0 * std::pow(ctx_.l0, ctx_.dim);
  ctx_.fluid = p.typeIndex("fluid");
  p.typeIndex("wall");
  p.typeIndex("dummy");
  search_ = NeighbourSearch(ctx_.dim, (1 + skin_) * kernel_->radius());
  search_.setGeometry(false);  // the pair loops take x_ij from the present positions
  // Both searches bin into the same cells, of an edge that does not depend
  // on the skin up to sphCellSkin: the particles reordered by one are then
  // in the cell order of the other (its fast path: rows that come out sorted
  // need no sort), and the order, with every sum, is the same for any skin
  // up to sphCellSkin. Cells of 1.5 radii instead of 1.3 (the default skin)
  // test more candidates, but the sorted rows more than pay for them.
  const scalar edge = kernel_->radius() * std::max(1 + skin_, 1 + sphCellSkin);
  search_.setCellEdge(edge);
  orderSearch_ = NeighbourSearch(ctx_.dim, kernel_->radius());
  orderSearch_.setCellEdge(edge);
  orderSearch_.setGeometry(false);
  if (const Domain& D = c_.domain(); D.anyPeriodic()) {
    // Pairs across the periodic faces: the searches find them, the pair loops fold x_ij to its
    // minimum image (SphContext::image). A particle outside the box along another direction is the
    // driver's to report.
    D.checkPeriods((1 + skin_) * kernel_->radius(), "wcsph");
    for (auto* s : {&search_, &orderSearch_}) {
      s->setBox({D.min, D.max, D.periodic});
      s->setOutsidePolicy(OutsidePolicy::Ignore);
    }
    const Vec3 L = D.period();
    for (int k = 0; k < 3; ++k) {
      image_.L[k] = L[k];
      image_.inv[k] = L[k] > 0 ? 1 / L[k] : 0;
    }
    periodic_ = true;
  }

  dd_ = c_.decomposition();
  if (dd_) {
    dd_->setWidths((1 + skin_) * kernel_->radius(), haloMarginFraction * kernel_->radius());
    std::vector<double> weights(p.typeNames().size(), boundaryWeight);
    weights[static_cast<std::size_t>(ctx_.fluid)] = 1;
    dd_->setTypeWeights(weights);
  }
  p.addField<Vec3>("U", Vec3::Zero());
  auto& pr = p.addField<scalar>("p", 0);
  const bool restart = p.hasField("rho");
  auto& rho = p.addField<scalar>("rho", ctx_.rho0);
  if (!restart) {
    // The initial pressure (hydrostatic from spumeGen) is the gauge pressure.
    for (std::size_t i = 0; i < p.size(); ++i)
      rho[i] = p.types()[i] == ctx_.fluid ? ctx_.density(pr[i] + ctx_.pb) : ctx_.rho0;
  }
  if (!restarted_) maxAcceleration_ = ctx_.g.norm();
  for (const auto& t : pairTerms_) {
    t->initialise(ctx_, p);
    for (const auto& f : t->reads())
      if (!p.hasField(f))
        throw FatalIOError("pairTerms: a term reads the particle field '" + f + "', which the particles do not hold",
                           c_.dict("system/schemes").subDict("pairTerms"));
  }
  ctx_.pairTerms = pairTermList_.empty() ? nullptr : &pairTermList_;
  // The kernel gradient vanishes at r = 0: a coincident pair would move as
  // one particle of twice the mass, silently.
  checkCoincidentParticles(p, ctx_.dim, ctx_.l0, ctx_.fluid, "wcsph", c_.time().value());
  const LatticeSums s = latticeSums(*kernel_);
  c_.log() << "wcsph: " << (dd_ ? dd_->comm().sum(static_cast<std::int64_t>(p.size())) : std::int64_t(p.size()))
           << " particles, l0 = " << ctx_.l0 << ", h = " << ctx_.h / ctx_.l0 << " l0, c0 = " << ctx_.c0
           << " m/s, B = " << ctx_.B << " Pa, " << s.neighbours << " lattice neighbours, sum V W = " << s.volumeSum
           << ", neighbour skin " << skin_ << " radii, "
           << (fused_ ? "one pass over the pairs (" + fusedName_ + pairTermNames_ + ")"
                      : "a pass over the pairs per model (the first with pressure" + pairTermNames_ + ")")
           << (!detail::simdPairs() ? ", pairs one at a time"
               : loop_.singlePairs  ? ", pairs sixteen at a time (AVX-512, single-precision terms)"
                                    : ", pairs eight at a time (AVX-512)")
           << "\n";
  equationOfState();
  umax_ = maxFluidSpeed();
}

void WcsphSolver::checkDeltaT() const {
  const scalar dt = c_.time().deltaT();
  const scalar limit = ctx_.h / (ctx_.c0 + umax_);
  if (dt > limit) {
    std::ostringstream msg;
    msg << "wcsph: deltaT " << dt << " exceeds the acoustic limit h/(c0 + |u|max) = " << limit << " at step "
        << c_.time().timeIndex() << ", time " << c_.time().value() << " (|u|max = " << umax_
        << " m/s; Tokura eq. 1; c0 = " << ctx_.c0 << " m/s): the explicit step cannot be stable. "
        << "Use adjustTimeStep yes, or deltaT <= " << c_.time().maxCourant() * limit;
    throw FatalError(msg.str());
  }
}

// Particles are sorted by cell every reorderInterval steps, between steps
// (where no integrator holds a half-step state), from a binning of the
// present positions into cells of the kernel's support (not the list's,
// which the skin enlarges): the order, and with it every sum, then depends on
// the step number only, not on when the Verlet list was last rebuilt or on
// its skin, so a restart continues bit for bit.
void WcsphSolver::reorderParticles() {
  ParticleSet& p = c_.particles();
  // Binning only: no particle needs its row for the cell order.
  needsRow_.assign(p.size(), 0);
  orderSearch_.build(p.positions(), list_, needsRow_);
  // Types stay grouped, in the order a restart reads them back: a stable
  // partition of the cell order by type (a counting pass, not a sort).
  const std::vector<label> cells = orderSearch_.cellOrder();
  const auto& type = p.types();
  label types = 0;
  for (const label t : type) types = std::max(types, t + 1);
  std::vector<std::size_t> start(static_cast<std::size_t>(types) + 1, 0);
  for (const label t : type) ++start[static_cast<std::size_t>(t) + 1];
  for (std::size_t t = 0; t < static_cast<std::size_t>(types); ++t) start[t + 1] += start[t];
  std::vector<label> perm(cells.size());
  for (const label k : cells) perm[start[static_cast<std::size_t>(type[k])]++] = k;
  p.reorder(perm);
  pairsValid_ = false;
}

void WcsphSolver::renumbered(const std::vector<label>&) {
  pairsValid_ = false;
  if (dd_) dd_->invalidate();
}

std::size_t WcsphSolver::ownedCount() const { return dd_ ? dd_->owned() : c_.particles().size(); }

void WcsphSolver::refreshGhosts() {
  if (!dd_ || ghostsFresh_) return;
  PhaseTimer::Scope scope(timer_, "halo");
  dd_->refreshGhosts(c_.particles());
  ghostsFresh_ = true;
  pairsCurrent_ = false;  // the ghosts have moved
}

void WcsphSolver::updateNeighbours() {
  interactions_ = 0;
  const bool reorder = reorderInterval_ > 0 && steps_ > 0 && steps_ % reorderInterval_ == 0;
  if (dd_) {
    // The particles hold no ghosts between steps. When some particle may
    // leave the halo's reach within this step (2 |u|max dt: the step's two
    // evaluations), they go to the ranks that now own them, sorted by cell
    // there, and the halo is built anew; the ghosts then join the owned
    // particles for the step.
    ParticleSet& p = c_.particles();
    PhaseTimer::Scope scope(timer_, "halo");
    if (reorder || dd_->rebuildDue(p, 2 * umax_ * c_.time().deltaT())) {
      dd_->migrate(p);
      reorderParticles();
      dd_->buildHalo(p);
      pairsValid_ = false;
    }
    dd_->appendGhosts(p);
    ghostsFresh_ = true;
    pairsCurrent_ = false;
  } else if (reorder) {
    PhaseTimer::Scope scope(timer_, "neighbours");
    reorderParticles();
  }
  ensurePairs();
}

std::vector<std::string> WcsphSolver::writeFields() const {
  std::vector<std::string> f{"U", "p", "rho"};
  for (const auto& s : integration_->stateFields()) f.push_back(s);
  for (const auto& t : pairTerms_)
    for (const auto& s : t->stateFields()) f.push_back(s);
  return f;
}

namespace {
std::string exact(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}
}  // namespace

// What the next step needs besides the particle fields: the step count (the
// reordering cadence) and the last acceleration (the body-force limit of the
// time step).
void WcsphSolver::writeState(Dictionary& d) const {
  d.add("steps", std::to_string(steps_));
  d.add("maxAcceleration", exact(dd_ ? dd_->comm().max(maxAcceleration_) : maxAcceleration_));
  integration_->writeState(d);
}

void WcsphSolver::readState(const Dictionary& d) {
  static const Keyword<long> stepsKw{"steps", 0, "-", "steps run (the reordering cadence)", Range::nonNegative()};
  static const Keyword<scalar> maxAccelerationKw{"maxAcceleration", 0, "m/s^2", "the last step's largest acceleration",
                                                 Range::nonNegative()};
  steps_ = stepsKw.read(d);
  maxAcceleration_ = maxAccelerationKw.read(d);
  restarted_ = d.found("maxAcceleration");
  integration_->readState(d);
}

// pairsCurrent_: the list was checked (or built) at the present positions.
// Only the time integrator moves particles, after an evaluation of the rates
// (computeRates clears it); removals and reorderings clear pairsValid_.
void WcsphSolver::ensurePairs() {
  if (pairsValid_ && pairsCurrent_) return;
  PhaseTimer::Scope scope(timer_, "neighbours");
  if (!pairsValid_ || maxDisplacement() > 0.5 * skin_ * kernel_->radius()) buildPairs();
  pairsCurrent_ = true;
}

// As ensurePairs, with the largest squared displacement of a fluid particle
// since the list was built already known (from a pass of the caller's).
void WcsphSolver::ensurePairs(scalar d2) {
  if (pairsValid_ && pairsCurrent_) return;
  PhaseTimer::Scope scope(timer_, "neighbours");
  if (boundaryMoves_ && pairsValid_) d2 = std::max(d2, boundaryDisplacement2(xBuilt_));
  if (!pairsValid_ || std::sqrt(d2) > 0.5 * skin_ * kernel_->radius()) buildPairs();
  pairsCurrent_ = true;
}

scalar WcsphSolver::maxDisplacement() const {
  const auto& x = c_.particles().positions();
  const std::size_t np = x.size();
  const bool all = boundaryMoves_;
  // Ghosts move with their owners.
  const std::size_t ghosts = ownedCount();
  scalar d2 = 0;
#pragma omp parallel for schedule(static) reduction(max : d2)
  for (std::size_t i = 0; i < np; ++i)
    if (all || moves_[i] || i >= ghosts) d2 = std::max(d2, moved2(x[i], xBuilt_[i]));
  return std::sqrt(d2);
}

// The largest squared displacement of a particle the solver does not move
// since the positions `since` (of the same particles).
scalar WcsphSolver::boundaryDisplacement2(const std::vector<Vec3>& since) const {
  const auto& x = c_.particles().positions();
  const std::size_t np = x.size();
  if (since.size() != np || moves_.size() != np) return std::numeric_limits<scalar>::infinity();
  scalar d2 = 0;
#pragma omp parallel for schedule(static) reduction(max : d2)
  for (std::size_t i = 0; i < np; ++i)
    if (!moves_[i]) d2 = std::max(d2, moved2(x[i], since[i]));
  return d2;
}

// Rows from the search's (which has the fluid rows only): a fluid row its
// neighbours, a boundary row its fluid neighbours; with `above`, only the
// entries above the row's own index (the half list: each pair once). In
// parallel and deterministically: each thread takes a contiguous range of
// fluid rows and counts (then writes) what it gives each boundary row in a
// column of its own, and a boundary row holds the threads' parts in thread
// order, so its neighbours ascend whatever the thread count. longest: the
// longest row, if longer.
void WcsphSolver::transposeRows(PairIndex& out, bool above, std::size_t& longest) {
  const std::size_t np = needsRow_.size();
  const unsigned char* needs = needsRow_.data();
  const std::size_t nt = static_cast<std::size_t>(omp_get_max_threads());
  fill_.assign(nt * np, 0);
  out.offsets.resize(np + 1);
  std::size_t* off = out.offsets.data();
  const label* lj = list_.j.data();
  const std::size_t* loff = list_.offsets.data();
  // Ghosts (a parallel run's, from index `ghosts` on) are another rank's to
  // evaluate: a pair of two ghosts stays out of both lists, and a ghost
  // fluid row keeps only what it gives an owned boundary row (its own
  // entries are all ghosts in the half list, above its index).
  const std::size_t ghosts = ownedCount();
  const auto keep = [ghosts](std::size_t i, std::size_t j) { return i < ghosts || j < ghosts; };
  // The first entry of fluid row i that the row takes (the rows ascend).
  const auto first = [&](std::size_t i) {
    return above
               ? static_cast<std::size_t>(std::upper_bound(lj + loff[i], lj + loff[i + 1], static_cast<label>(i)) - lj)
               : loff[i];
  };
  const int threads = static_cast<int>(nt);
#pragma omp parallel num_threads(threads) reduction(max : longest)
  {
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t n = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t r0 = np * t / n, r1 = np * (t + 1) / n;
    std::size_t* mine = fill_.data() + t * np;
    // Boundary rows take the entries of fluid rows below them (above) or all.
    for (std::size_t i = r0; i < r1; ++i) {
      if (!needs[i]) continue;
      for (std::size_t k = loff[i]; k < loff[i + 1]; ++k) {
        const label j = lj[k];
        if (!needs[j] && (!above || static_cast<std::size_t>(j) < i) && keep(i, static_cast<std::size_t>(j))) ++mine[j];
      }
    }
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      if (needs[i]) {
        off[i + 1] = i < ghosts ? loff[i + 1] - first(i) : 0;
      } else {
        std::size_t run = 0;
        for (std::size_t q = 0; q < n; ++q) {
          const std::size_t c = fill_[q * np + i];
          fill_[q * np + i] = run;
          run += c;
        }
        off[i + 1] = run;
      }
      longest = std::max(longest, off[i + 1]);
    }
#pragma omp single
    {
      off[0] = 0;
      for (std::size_t i = 0; i < np; ++i) off[i + 1] += off[i];
      detail::resizeWithHeadroom(out.j, off[np]);
    }
    label* oj = out.j.data();
    for (std::size_t i = r0; i < r1; ++i) {
      if (!needs[i]) continue;
      if (i < ghosts) std::copy(lj + first(i), lj + loff[i + 1], oj + off[i]);
      for (std::size_t k = loff[i]; k < loff[i + 1]; ++k) {
        const label j = lj[k];
        if (!needs[j] && (!above || static_cast<std::size_t>(j) < i) && keep(i, static_cast<std::size_t>(j)))
          oj[off[j] + mine[j]++] = static_cast<label>(i);
      }
    }
  }
}

// Boundary particles interact only with the fluid (every model skips
// boundary-boundary pairs), so those pairs stay out of the list: in 3D most
// pairs are of walls.
void WcsphSolver::buildPairs() {
  ParticleSet& p = c_.particles();
  const auto& x = p.positions();
  const auto& type = p.types();
  const label fluid = ctx_.fluid;
  const std::size_t np = x.size();
  // The search finds the rows of fluid particles only (boundary-boundary
  // pairs are never looked at); the rows of boundary particles, their fluid
  // neighbours, follow by transposition, in increasing order as searched.
  needsRow_.resize(np);
  unsigned char* needs = needsRow_.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) needs[i] = type[i] == fluid;
  search_.build(x, list_, needsRow_);
  std::size_t longest = 0;
  transposeRows(half_, true, longest);
  // The full list only for models that read whole rows (XSPH, a wall model
  // that says so).
  fullValid_ = boundary_->readsRows() || xsph_ ||
               std::any_of(pairTerms_.begin(), pairTerms_.end(), [](const auto& t) { return t->wantsRows(); });
  if (fullValid_) transposeRows(pairs_, false, longest);
  loop_.longestRow = longest;
  buildSphBlocks(half_, type, fluid, blocks_);
  xBuilt_ = x;
  moves_.resize(np);
  evolves_.resize(np);
  const bool boundaryDensity = boundary_->evolvesDensity();
  // Ghosts (from ownedCount() on) are another rank's to move.
  const std::size_t owned = ownedCount();
  for (std::size_t i = 0; i < np; ++i) {
    moves_[i] = type[i] == fluid && i < owned;
    evolves_[i] = i < owned && (moves_[i] || boundaryDensity);
  }
  pairsValid_ = true;
  tightValid_ = false;  // its slots were the old blocks'
  ++builds_;
}

void WcsphSolver::explicitStep() { integration_->step(*this, c_.time().deltaT()); }

void WcsphSolver::postSolve() {
  // The written pressure goes with the final density; in the same pass the
  // largest density variation, the fastest fluid particle and the largest
  // displacement since the pair list was built.
  ParticleSet& p = c_.particles();
  const auto& rho = p.field<scalar>("rho");
  auto& pr = p.field<scalar>("p");
  const auto& U = p.field<Vec3>("U");
  const auto& type = p.types();
  const std::size_t np = p.size();
  const bool boundaryDensity = boundary_->evolvesDensity();
  const auto& x = p.positions();
  // The ghosts take their owners' final values (for the boundary model's
  // update below), and count in the pair list's check, not in the limits.
  ghostsFresh_ = false;
  refreshGhosts();
  const std::size_t owned = ownedCount();
  const bool check = pairsValid_ && !pairsCurrent_ && xBuilt_.size() == np;
  scalar largest = 0, u2 = 0, d2 = 0;
#pragma omp parallel reduction(max : largest, u2, d2)
  ctx_.forThreadRanges(np, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      const bool fluid = type[i] == ctx_.fluid;
      if (fluid || boundaryDensity) pr[i] = ctx_.pressure(rho[i]);
      if (!fluid) continue;
      if (i >= owned) {
        if (check) d2 = std::max(d2, moved2(x[i], xBuilt_[i]));
        continue;
      }
      // NaN counts as over any limit.
      const scalar e = std::abs(rho[i] / ctx_.rho0 - 1);
      largest = std::max(largest, std::isfinite(e) ? e : std::numeric_limits<scalar>::infinity());
      u2 = std::max(u2, U[i].squaredNorm());
      if (check) d2 = std::max(d2, moved2(x[i], xBuilt_[i]));
    }
  });
  ensurePairs(d2);
  boundary_->update(ctx_, p.field<scalar>("rho"), pr, Uv_);
  if (dd_) {
    dd_->removeGhosts(p);
    largest = dd_->comm().max(largest);
    u2 = dd_->comm().max(u2);
  }
  checkDensity(largest);
  umax_ = std::sqrt(u2);
  ++steps_;
}

// The AVX-512 rows' tight list (SphTightList), rebuilt from the Verlet list
// when that was rebuilt or some fluid particle has moved half the margin
// (d2t: the largest squared displacement since the last build).
void WcsphSolver::ensureTightList(scalar d2t) {
  loop_.tight = nullptr;
  if (pairMargin_ <= 0) return;
  const scalar radius = kernel_->radius();
  if (boundaryMoves_ && tightValid_) d2t = std::max(d2t, boundaryDisplacement2(xTight_));
  if (!tightValid_ || std::sqrt(d2t) > 0.5 * pairMargin_ * radius) {
    PhaseTimer::Scope scope(timer_, "neighbours");
    if (!detail::buildTightList(ctx_, (1 + pairMargin_) * radius, tight_)) return;
    xTight_ = c_.particles().positions();
    tightValid_ = true;
    ++tightBuilds_;
  }
  loop_.tight = &tight_;
}

void WcsphSolver::equationOfState() {
  ParticleSet& p = c_.particles();
  const auto& rho = p.field<scalar>("rho");
  auto& pr = p.field<scalar>("p");
  const auto& type = p.types();
  const std::size_t np = p.size();
  const bool boundaryDensity = boundary_->evolvesDensity();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i)
    if (type[i] == ctx_.fluid || boundaryDensity) pr[i] = ctx_.pressure(rho[i]);
  bindContext();
}

void WcsphSolver::bindContext() {
  ParticleSet& p = c_.particles();
  const bool own = boundary_->viscousVelocityIsVelocity();
  Uv_.resize(own ? 0 : p.size());
  ctx_.pairs = fullValid_ ? &pairs_ : nullptr;
  ctx_.halfPairs = &half_;
  loop_.blocks = &blocks_;
  ctx_.loop = &loop_;
  ctx_.moves = &moves_;
  ctx_.evolves = &evolves_;
  ctx_.kernel = kernel_.get();
  ctx_.type = &p.types();
  ctx_.x = &p.positions();
  ctx_.image = periodic_ ? &image_ : nullptr;
  ctx_.U = &p.field<Vec3>("U");
  ctx_.rho = &p.field<scalar>("rho");
  ctx_.p = &p.field<scalar>("p");
  ctx_.Omega = p.hasField(bodyAngularVelocityField) ? &p.field<Vec3>(bodyAngularVelocityField) : nullptr;
  ctx_.Uv = own ? &p.field<Vec3>("U") : &Uv_;
}

void WcsphSolver::computeRates() {
  refreshGhosts();
  ghostsFresh_ = false;  // the integrator moves the owned particles next
  ParticleSet& p = c_.particles();
  const std::size_t np = p.size();
  const auto& U = p.field<Vec3>("U");
  // One pass over the particles before the pairs: the equation of state,
  // the viscous velocity starts as the velocity, the XSPH correction (when
  // on) as zero, the fluid's extent along g, and how far a fluid particle has moved since
  // the pair list was built (when that is to be checked).
  scalar d2 = 0, d2t = 0, top = -std::numeric_limits<scalar>::max(), bottom = std::numeric_limits<scalar>::max();
  {
    PhaseTimer::Scope scope(timer_, "forces");
    const auto& rho = p.field<scalar>("rho");
    auto& pr = p.field<scalar>("p");
    const auto& x = p.positions();
    const auto& type = p.types();
    const bool boundaryDensity = boundary_->evolvesDensity();
    const bool check = pairsValid_ && !pairsCurrent_ && xBuilt_.size() == np;
    const bool checkTight = tightValid_ && xTight_.size() == np;
    const bool copyU = !boundary_->viscousVelocityIsVelocity();
    const bool xsph = xsph_ != nullptr;
    const Vec3 g = ctx_.g;
    Uv_.resize(copyU ? np : 0);
    dxdt_.resize(xsph ? np : 0);
#pragma omp parallel reduction(max : d2, d2t, top) reduction(min : bottom)
    ctx_.forThreadRanges(np, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t i = lo; i < hi; ++i) {
        const bool fluid = type[i] == ctx_.fluid;
        if (fluid || boundaryDensity) pr[i] = ctx_.pressure(rho[i]);
        if (copyU) Uv_[i] = U[i];
        if (xsph) dxdt_[i] = Vec3::Zero();
        if (!fluid) continue;
        const scalar h = -g.dot(x[i]);
        top = std::max(top, h);
        bottom = std::min(bottom, h);
        if (check) d2 = std::max(d2, moved2(x[i], xBuilt_[i]));
        if (checkTight) d2t = std::max(d2t, moved2(x[i], xTight_[i]));
      }
    });
  }
  if (dd_) {
    // The fluid's extent is the whole fluid's (density diffusion's
    // hydrostatic reference).
    top = dd_->comm().max(top);
    bottom = dd_->comm().min(bottom);
  }
  ensurePairs(d2);
  bindContext();
  ensureTightList(d2t);
  PhaseTimer::Scope scope(timer_, "forces");
  ctx_.fluidTop = top;
  ctx_.fluidBottom = bottom;
  boundary_->update(ctx_, p.field<scalar>("rho"), p.field<scalar>("p"), Uv_);
  if (dd_ && !boundary_->updatesEachParticleAlone()) {
    // A ghost wall near the halo's edge lacks some of its fluid neighbours:
    // its values are its owner's.
    PhaseTimer::Scope halo(timer_, "halo");
    dd_->refresh(p.field<scalar>("rho"));
    dd_->refresh(p.field<scalar>("p"));
    if (!Uv_.empty()) dd_->refresh(Uv_);
  }
  preparePairTerms();
  const PressureContinuityTerm own;
  scalar a2 = 0;
  if (fused_) {
    const SphPassResult r = fused_->evaluate(ctx_, own, dUdt_, drhodt_);
    interactions_ += r.interactions;
    a2 = r.maxAcceleration2;
  } else {
    interactions_ += forEachPair(ctx_, SphSumsTo::set, dUdt_, drhodt_, own).interactions;
    viscosity_->add(ctx_, dUdt_);
    diffusion_->add(ctx_, drhodt_);
    // The largest acceleration once the models have added theirs.
#pragma omp parallel for schedule(static) reduction(max : a2)
    for (std::size_t i = 0; i < np; ++i)
      if (moves_[i]) a2 = std::max(a2, dUdt_[i].squaredNorm());
  }
  if (!bodyForces_.empty()) {
    // The scene's accelerations, at the start of the step.
    addBodyForces(bodyForces_, c_.time().value() - c_.time().deltaT(), p.positions(), moves_, dUdt_);
    a2 = 0;
    for (std::size_t i = 0; i < np; ++i)
      if (moves_[i]) a2 = std::max(a2, dUdt_[i].squaredNorm());
  }
  if (xsph_) xsph_->add(ctx_, dxdt_);
  maxAcceleration_ = std::sqrt(a2);
  // The integrator moves the particles next.
  pairsCurrent_ = false;
}

namespace {
// A term's rows() as forEachRow runs terms (SphPairLoop.hpp).
struct PairTermRows {
  SphPairTerm& term;
  const SphContext& c;
  bool wants(std::size_t) const { return true; }
  bool needsW() const { return term.needsW(); }
  template <int D>
  void row(const SphRow& r) {
    term.rows(
        c, SphPairChunk{r.i, r.n, r.j, r.dx, r.dy, D == 3 ? r.dz : nullptr, r.r2, term.needsW() ? r.w : nullptr, r.f});
  }
};
}  // namespace

void WcsphSolver::preparePairTerms() {
  ParticleSet& p = c_.particles();
  for (const auto& t : pairTerms_) {
    t->prepare(ctx_, p);
    if (t->wantsRows()) {
      PairTermRows rows{*t, ctx_};
      forEachRow(ctx_, rows);
    }
  }
}

scalar WcsphSolver::maxFluidSpeed() const {
  const ParticleSet& p = c_.particles();
  const auto& U = p.field<Vec3>("U");
  const auto& type = p.types();
  const std::size_t np = p.size();
  scalar u2 = 0;
#pragma omp parallel for schedule(static) reduction(max : u2)
  for (std::size_t i = 0; i < np; ++i)
    if (type[i] == ctx_.fluid) u2 = std::max(u2, U[i].squaredNorm());
  return std::sqrt(dd_ ? dd_->comm().max(u2) : u2);
}

// largest: the largest |rho/rho0 - 1| over the fluid (postSolve's pass);
// the particle is looked for only when it is needed.
void WcsphSolver::checkDensity(scalar largest) {
  const ParticleSet& p = c_.particles();
  const auto& rho = p.field<scalar>("rho");
  const auto& type = p.types();
  const std::size_t np = p.size();
  scalar worst = largest;
  std::size_t at = 0;
  bool found = false;
  for (std::size_t i = 0; i < np && largest > 0.01; ++i) {
    if (type[i] != ctx_.fluid) continue;
    const scalar e = std::abs(rho[i] / ctx_.rho0 - 1);
    if (e == largest || !std::isfinite(e)) {
      worst = e;
      at = i;
      found = true;
      break;
    }
  }
  const scalar t = c_.time().value();
  // In parallel `largest` is the whole run's; the rank holding the particle names it.
  if (!(worst <= maxDensityVariation_)) {
    std::ostringstream msg;
    if (found) {
      const Vec3& x = p.positions()[at];
      msg << "wcsph: at time " << t << " the density of fluid particle " << p.ids()[at] << " at (" << x.x() << ' '
          << x.y() << ' ' << x.z() << ") is " << 100 * worst << "% off rho0, over maxDensityVariation "
          << 100 * maxDensityVariation_ << "%: the sound speed c0 = " << ctx_.c0
          << " m/s is too low for this flow (raise soundSpeed or maxVelocity), or the time step too large";
    }
    Communicator::world().throwFirst(msg.str());
  }
  if (worst > 0.01 && !densityWarned_) {
    densityWarned_ = true;
    c_.log() << "wcsph: warning: at time " << t << " the density varies by " << 100 * worst
             << "% (over 1%): the sound speed c0 = " << ctx_.c0 << " m/s may be low for this flow\n";
  }
}

scalar WcsphSolver::stableDeltaT() const {
  const scalar C = c_.time().maxCourant();
  const scalar h = ctx_.h;
  // Acoustic (Tokura eq. 1) and body-force limits (Monaghan 1992).
  scalar dt = C * h / (ctx_.c0 + umax_);
  if (maxAcceleration_ > 0) dt = std::min(dt, C * std::sqrt(h / maxAcceleration_));
  for (const auto& t : pairTerms_) dt = std::min(dt, t->deltaTLimit(ctx_));
  return std::min(dt, viscosity_->deltaTLimit(ctx_));
}

void WcsphSolver::report(std::ostream& os) const {
  os << "wcsph: " << builds_ << " neighbour searches in " << steps_ << " steps (skin " << skin_ << " kernel radii)";
  if (tightBuilds_ > 0) os << ", " << tightBuilds_ << " builds of the pair loop's list (margin " << pairMargin_ << ")";
  os << "\n";
  timer_.print(os, steps_);
}

scalar WcsphSolver::courantNumber() const { return umax_ * c_.time().deltaT() / ctx_.l0; }

SPUME_REGISTER(ParticleSolver, WcsphSolver, "wcsph",
               "weakly compressible SPH: continuity, Tait equation of state, dt <= C h/(c0 + |u|)")

}  // namespace Spume
