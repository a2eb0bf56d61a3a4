#include "MpsBase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "dictionary/Keyword.hpp"
#include "geometry/NoSlipMirror.hpp"
#include "models/PhysicalProperties.hpp"
#include "particles/CoincidentParticles.hpp"
#include "registry/selectModel.hpp"

namespace Spume {

namespace {
// The drift, in l0, that the halo allows between decompositions.
constexpr scalar haloMargin = 2;
// A boundary particle's weight in the balance of the ranks.
constexpr double boundaryWeight = 0.3;

std::unique_ptr<Kernel> kernelWithRadius(const Dictionary& kernelDict, scalar re, int dim, scalar l0) {
  Dictionary d = kernelDict;
  d.remove("re");
  d.add("re", std::to_string(re));
  kernelDict.lookupEntry("type");  // the copy is what is read; the original counts as used
  return Kernel::New(d, dim, l0);
}

const Keyword<scalar> radiusNKw{"radii/numberDensity", 2.1, "l0",
                                "radius of the number density (eq. 6) and the source term", Range::above(1, 10)};
const Keyword<scalar> radiusGKw{"radii/gradient", 2.1, "l0",
                                "radius of the gradient (eq. 7a, 11) and divergence (eq. 7b)", Range::above(1, 10)};
const Keyword<scalar> radiusLKw{"radii/laplacian", 3.1, "l0", "radius of the Laplacian (eq. 7c): viscosity and PPE",
                                Range::above(1, 10)};
const Keyword<word> kernelKw{"kernel/type", "mps", "-",
                             "the weight function of every radius (spumeInfo -family kernel)"};
const Keyword<word> gradientKw{"gradient/type", "corrected", "-",
                               "standard (local minimum pressure) | corrected (Khayyer & Gotoh 2008)"};
const Keyword<word> laplacianKw{"laplacian/type", "standard", "-",
                                "standard (eq. 7c) | higherOrder (Khayyer & Gotoh 2010, 2012)"};
const Keyword<word> wallKw{"wall/type", "particles", "-", "the wall model: particles (wall and dummy particles)"};
const Keyword<word> viscosityKw{"viscosity/type", "laminar", "-", "the viscous acceleration: laminar (eq. 7c, nu)"};
const Keyword<label> reorderIntervalKw{"reorderInterval", 20, "steps",
                                       "sort the particles by cell every this many steps", Range::atLeast(1)};
const Keyword<scalar> accelerationCourantKw{"accelerationCourant", 0.05, "-", "body-force limit dt <= Ca sqrt(l0/|g|)",
                                            Range::above(0, 1)};
const Keyword<scalar> collisionCoeffKw{"collision/coefficient", 0.2, "-",
                                       "optional collision { }: restitution-like coefficient of approaching pairs",
                                       Range::closed(0, 1)};
const Keyword<scalar> collisionDistanceKw{"collision/distance", 0.85, "l0", "pairs closer than this collide",
                                          Range::above(0, 1)};

}  // namespace

scalar MpsBase::maxRadius(const Case& c) {
  const Dictionary& s = c.dict("system/schemes");
  return std::max({radiusNKw.read(s), radiusGKw.read(s), radiusLKw.read(s)});
}

MpsBase::MpsBase(Case& c) : ParticleSolver(c), dim_(c.dimension()), search_(c.dimension(), 1.0) {
  const PhysicalProperties phys(c.dict("constant/physicalProperties"));
  bodyForces_ = BodyForce::list(c.dict("constant/physicalProperties"));
  rho_ = phys.rho;
  nu_ = phys.nu;
  g_ = phys.g;
  const Dictionary& schemes = c.dict("system/schemes");
  gradient_ = selectModel<MpsGradient>(schemes, gradientKw);
  laplacian_ = selectModel<MpsLaplacian>(schemes, laplacianKw);
  wall_ = selectModel<MpsWall>(schemes, wallKw);
  viscosity_ = selectModel<MpsViscosity>(schemes, viscosityKw);
  forces_ = selectModels<MpsForce>(schemes, "forces");
  accelerationCourant_ = accelerationCourantKw.read(schemes);
  reorderInterval_ = reorderIntervalKw.read(schemes);
  if (schemes.isDict("collision")) {
    collisionCoeff_ = collisionCoeffKw.read(schemes);
    collisionDistance_ = collisionDistanceKw.read(schemes);
  }
}

std::vector<KeywordInfo> MpsBase::keywords() {
  auto k = PhysicalProperties::keywords();
  k.insert(k.end(), {kernelKw.info(), radiusNKw.info(), radiusGKw.info(), radiusLKw.info(), gradientKw.info(),
                     laplacianKw.info(), reorderIntervalKw.info(), accelerationCourantKw.info(), wallKw.info(),
                     viscosityKw.info(), collisionCoeffKw.info(), collisionDistanceKw.info()});
  k.push_back({"forces", "none", "-", "name { type ...; } (spumeInfo -family mpsForce)", ""});
  return k;
}

void MpsBase::initialise() {
  Case& c = case_;
  l0_ = c.particleSpacing();
  if (!(l0_ > 0)) throw FatalError("mps: the particle spacing (state entry particleSpacing) must be positive");
  const Dictionary& schemes = c.dict("system/schemes");
  const Dictionary& kd = schemes.subDict("kernel");
  kN_ = kernelWithRadius(kd, radiusNKw.read(schemes), dim_, l0_);
  kG_ = kernelWithRadius(kd, radiusGKw.read(schemes), dim_, l0_);
  kL_ = kernelWithRadius(kd, radiusLKw.read(schemes), dim_, l0_);
  search_ = NeighbourSearch(dim_, maxRadius(c) * l0_);
  if (const Domain& D = c.domain(); D.anyPeriodic()) {
    // Pairs across the periodic faces at their minimum image, in every operator (they read r_ij from
    // the list). A particle outside the box along another direction is the driver's to report.
    D.checkPeriods(maxRadius(c) * l0_, "mps");
    search_.setBox({D.min, D.max, D.periodic});
    search_.setOutsidePolicy(OutsidePolicy::Ignore);
  }
  const LatticeSums sN = latticeSums(*kN_), sG = latticeSums(*kG_), sL = latticeSums(*kL_);
  ParticleSet& p = c.particles();
  ctx_.dim = dim_;
  ctx_.l0 = l0_;
  ctx_.rho = rho_;
  ctx_.nu = nu_;
  ctx_.g = g_;
  ctx_.reN = kN_->radius();
  ctx_.reG = kG_->radius();
  ctx_.reL = kL_->radius();
  ctx_.kernelN = kN_.get();
  ctx_.kernelG = kG_.get();
  ctx_.kernelL = kL_.get();
  ctx_.caseDir = c.path();
  ctx_.n0N = sN.n0;
  ctx_.n0G = sG.n0;
  ctx_.n0L = sL.n0;
  ctx_.lambdaL = sL.lambda;
  ctx_.neighbours0 = sN.neighbours;
  wall_->assignTypes(p, ctx_);
  dd_ = c.decomposition();
  if (dd_) {
    ctx_.refreshGhosts = [this](std::vector<Vec3>& v) { dd_->refresh(v); };
    dd_->setWidths(maxRadius(c) * l0_, haloMargin * l0_);
    std::vector<double> weights(p.typeNames().size(), boundaryWeight);
    weights[static_cast<std::size_t>(ctx_.fluid)] = 1;
    dd_->setTypeWeights(weights);
  }
  p.addField<Vec3>("U", Vec3::Zero());
  p.addField<scalar>("p", 0);
  p.addField<scalar>("n", 0);
  p.addField<label>("freeSurface", 0);
  // A coincident pair has no direction for the pressure gradient or the
  // collision model, and the weight re/r - 1 is capped: its huge number
  // density blows the neighbours away within two steps (1e10 m/s,
  // tests/unit/testStability.cpp).
  checkCoincidentParticles(p, dim_, l0_, ctx_.fluid, "MPS", c.time().value());
  c.log() << "MPS lattice constants (" << dim_ << "D, l0 = " << l0_ << "): n0 = " << sN.n0 << " (re " << ctx_.reN / l0_
          << "), n0 = " << sG.n0 << " (re " << ctx_.reG / l0_ << "), n0 = " << sL.n0 << ", lambda = " << sL.lambda
          << " (re " << ctx_.reL / l0_ << ")\n";
}

// A step that carries a particle more than l0 (Courant number over 1, a
// fixed deltaT or maxCourant > 1) is refused: the particle passes its
// neighbours between two searches, the pressure equation never sees the
// collision, and the run would go on with speeds of 1e3 m/s and more (a
// fixed deltaT ten times the limit in tests/unit/testStability.cpp). The
// adaptive step with maxCourant <= 1 never gets here.
void MpsBase::checkDeltaT() const {
  const Time& time = case_.time();
  const ParticleSet& p = case_.particles();
  const auto& U = p.field<Vec3>("U");
  const auto& type = p.types();
  std::size_t fastest = p.size();
  scalar umax = 0;
  for (std::size_t i = 0; i < owned(); ++i)
    if (type[i] == ctx_.fluid && U[i].norm() > umax) {
      umax = U[i].norm();
      fastest = i;
    }
  const scalar dt = time.deltaT();
  // In parallel the fastest particle of all ranks; its rank names it.
  const scalar fastestOfAll = dd_ ? dd_->comm().max(umax) : umax;
  if (fastestOfAll * dt <= l0_) return;
  if (umax < fastestOfAll) {
    Communicator::world().throwFirst("");  // another rank's particle
    return;
  }
  const Vec3& x = p.positions()[fastest];
  std::ostringstream msg;
  msg << "MPS: deltaT " << dt << " exceeds the Courant limit at step " << time.timeIndex() << ", time " << time.value()
      << ": fluid particle " << p.ids()[fastest] << " at (" << x.x() << ' ' << x.y() << ' ' << x.z() << ") moves at "
      << umax << " m/s, u dt / l0 = " << umax * dt / l0_
      << " > 1 (Tokura eq. 2). Use adjustTimeStep yes with maxCourant <= 1, or deltaT <= "
      << time.maxCourant() * l0_ / umax;
  Communicator::world().throwFirst(msg.str());
}

void MpsBase::renumbered(const std::vector<label>&) {
  if (dd_) dd_->invalidate();
}

void MpsBase::searchAndWeigh() {
  PhaseTimer::Scope scope(timer_, "neighbours");
  ParticleSet& p = case_.particles();
  // Dummies only add to the number density of others: no row of their own
  // (their n is left 0), which saves about half of the pairs of a tank.
  const auto& type = p.types();
  std::vector<unsigned char> needsRow(type.size());
  for (std::size_t i = 0; i < type.size(); ++i) needsRow[i] = type[i] != ctx_.dummy;
  search_.build(p.positions(), list_, needsRow);
  kN_->weights(list_, wN_);
  kG_->weights(list_, wG_);
  kL_->weights(list_, wL_);
  auto& n = p.field<scalar>("n");
  const std::size_t np = p.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    scalar s = 0;
    for (std::size_t k = list_.begin(i); k < list_.end(i); ++k) s += wN_[k];
    n[i] = s;
  }
  ctx_.list = &list_;
  ctx_.x = &p.positions();
  ctx_.type = &p.types();
  wall_->addNumberDensity(ctx_, n);
  ctx_.wN = &wN_;
  ctx_.wG = &wG_;
  ctx_.wL = &wL_;
  ctx_.type = &p.types();
  ctx_.n = &n;
  interactions_ += list_.pairs();
}

void MpsBase::updateNeighbours() {
  ++steps_;
  interactions_ = 0;
  ctx_.dt = case_.time().deltaT();
  ctx_.time = case_.time().value();
  // Every reorderInterval steps the particles are sorted by cell, keeping
  // the types grouped as the reader gives them (so a restart sees the same
  // order), for cache locality and the neighbour search's fast path.
  const bool reorder = case_.time().timeIndex() % reorderInterval_ == 1;
  const auto sortByCell = [&] {
    PhaseTimer::Scope scope(timer_, "reorder");
    std::vector<label> perm = search_.cellOrder();
    const auto& type = case_.particles().types();
    std::stable_sort(perm.begin(), perm.end(), [&](label a, label b) { return type[a] < type[b]; });
    case_.particles().reorder(perm);
  };
  if (dd_) {
    // The particles hold no ghosts between steps. When some particle may
    // leave the halo's reach within this step (the prediction and the
    // correction, each about |u|max dt), or a sort is due, they migrate (and
    // are sorted, from a binning of the owned ones) and the halo is built
    // anew; the ghosts then join for the step.
    ParticleSet& p = case_.particles();
    PhaseTimer::Scope scope(timer_, "halo");
    const scalar reserve = 2 * dd_->comm().max(maxFluidSpeed()) * ctx_.dt;
    if (reorder || dd_->rebuildDue(p, reserve)) {
      dd_->migrate(p);
      if (reorder) {
        search_.build(p.positions(), list_, std::vector<unsigned char>(p.size(), 0));
        sortByCell();
      }
      dd_->buildHalo(p);
    }
    dd_->appendGhosts(p);
  }
  searchAndWeigh();
  if (!dd_ && reorder) {
    sortByCell();
    searchAndWeigh();  // in the new order
  }
  nStart_ = case_.particles().field<scalar>("n");
  ctx_.nStart = &nStart_;
}

void MpsBase::explicitStep() {
  PhaseTimer::Scope scope(timer_, "explicit");
  ParticleSet& p = case_.particles();
  auto& x = p.positions();
  auto& U = p.field<Vec3>("U");
  const auto& type = p.types();
  const scalar dt = ctx_.dt;
  const label fluid = ctx_.fluid;
  const std::size_t np = p.size();
  ctx_.Uk = &U;
  ctx_.Omega = p.hasField(bodyAngularVelocityField) ? &p.field<Vec3>(bodyAngularVelocityField) : nullptr;
  // The forces first: their largest acceleration enters the body-force
  // limit of the next step (stableDeltaT).
  accel_.assign(np, Vec3::Zero());
  if (!forces_.empty() || !bodyForces_.empty()) {
    for (const auto& f : forces_) f->addAcceleration(ctx_, accel_);
    moves_.resize(np);
    for (std::size_t i = 0; i < np; ++i) moves_[i] = type[i] == fluid;
    // The scene's accelerations at the start of the step.
    addBodyForces(bodyForces_, case_.time().value() - dt, x, moves_, accel_);
    scalar a2 = 0;
    for (std::size_t i = 0; i < np; ++i)
      if (type[i] == fluid) a2 = std::max(a2, accel_[i].squaredNorm());
    maxForceAcceleration_ = std::sqrt(a2);
  }
  viscosity_->addAcceleration(ctx_, accel_);
  wall_->addAcceleration(ctx_, accel_);
  Ustar_.resize(np);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) Ustar_[i] = type[i] == fluid ? Vec3(U[i] + dt * (accel_[i] + g_)) : U[i];
  if (collisionCoeff_ > 0) collide();
  const std::size_t mine = owned();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < mine; ++i)
    if (type[i] == fluid) x[i] += dt * Ustar_[i];
  if (dd_) {
    PhaseTimer::Scope halo(timer_, "halo");
    dd_->refresh(Ustar_);
    dd_->refresh(x);
  }
  ctx_.U = &Ustar_;
}

// Koshizuka et al. (1998) collision model: approaching pairs closer than
// distance*l0 exchange the approaching part of their relative velocity,
// scaled by (1 + coefficient)/2, conserving momentum.
void MpsBase::collide() {
  const auto& type = case_.particles().types();
  const label fluid = ctx_.fluid;
  const scalar dmin = collisionDistance_ * l0_;
  const std::size_t np = Ustar_.size();
  auto& dU = collisionDU_;
  dU.assign(np, Vec3::Zero());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    if (type[i] != fluid) continue;
    for (std::size_t k = list_.begin(i); k < list_.end(i); ++k) {
      const scalar r = list_.dist[k];
      if (r >= dmin || r <= 0) continue;
      const label j = list_.j[k];
      const Vec3 e = list_.rij[k] / r;
      const scalar approach = (Ustar_[i] - Ustar_[j]).dot(e);
      if (approach <= 0) continue;
      // Half to each of two equal masses; a wall takes none (fixed).
      const scalar share = type[j] == fluid ? 0.5 : 1.0;
      dU[i] -= share * (1 + collisionCoeff_) * approach * e;
    }
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) Ustar_[i] += dU[i];
}

void MpsBase::correct() {
  PhaseTimer::Scope scope(timer_, "correction");
  ParticleSet& p = case_.particles();
  auto& x = p.positions();
  auto& U = p.field<Vec3>("U");
  const auto& pr = p.field<scalar>("p");
  const auto& type = p.types();
  gradient_->gradient(ctx_, pr, gradP_);
  wall_->addPressureGradient(ctx_, pr, gradP_);
  const scalar dt = ctx_.dt;
  const label fluid = ctx_.fluid;
  const std::size_t np = owned();  // ghosts are their owners' to move
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    if (type[i] != fluid) continue;
    const Vec3 du = -dt / rho_ * gradP_[i];
    U[i] = Ustar_[i] + du;
    x[i] += dt * du;
  }
  wall_->constrain(ctx_, x, U);
}

void MpsBase::postSolve() {
  if (dd_) dd_->removeGhosts(case_.particles());
}

scalar MpsBase::maxFluidSpeed() const {
  const auto& p = case_.particles();
  const auto& U = p.field<Vec3>("U");
  const auto& type = p.types();
  scalar umax = 0;
  for (std::size_t i = 0; i < owned(); ++i)
    if (type[i] == ctx_.fluid) umax = std::max(umax, U[i].norm());
  return umax;
}

scalar MpsBase::stableDeltaT() const {
  const scalar C = case_.time().maxCourant();
  const scalar umax = maxFluidSpeed();
  scalar dt = std::numeric_limits<scalar>::max();
  if (umax > 0) dt = C * l0_ / umax;
  // Body-force limit dt <= Ca sqrt(l0 / |g|): the compression gravity makes
  // in one step (g dt^2 / l0 = Ca^2) must stay well below the free-surface
  // threshold. Measured on tutorials/mps/hydrostatic2D: Ca = 0.2 diverges
  // within 0.2 s, Ca = 0.05 runs stably.
  const scalar a = std::max(g_.norm(), maxForceAcceleration_);
  if (a > 0) dt = std::min(dt, accelerationCourant_ * std::sqrt(l0_ / a));
  dt = std::min({dt, viscosity_->deltaTLimit(ctx_), wall_->deltaTLimit(ctx_)});
  for (const auto& f : forces_) dt = std::min(dt, f->deltaTLimit(ctx_));
  return std::min(dt, extraDeltaTLimit());
}

scalar MpsBase::courantNumber() const { return maxFluidSpeed() * case_.time().deltaT() / l0_; }

}  // namespace Spume
