#include "ExplicitMpsSolver.hpp"

#include <sstream>

#include "models/PhysicalProperties.hpp"
#include "registry/selectModel.hpp"

namespace Spume {

namespace {
// Only written out (the pressure follows from n alone): the plain
// number-density test, beta 0.97 (Koshizuka & Oka 1996).
const Keyword<word> surfaceKw{"freeSurface/type", "numberDensity", "-",
                              "the particles flagged freeSurface in the output: numberDensity (n < beta n0) | "
                              "neighbourDistribution"};
}  // namespace

ExplicitMpsSolver::ExplicitMpsSolver(Case& c) : MpsBase(c) {
  c_ = PhysicalProperties::soundSpeed(c.dict("constant/physicalProperties"), "explicitMps");
  surface_ = selectModel<MpsFreeSurface>(c.dict("system/schemes"), surfaceKw);
}

std::vector<KeywordInfo> ExplicitMpsSolver::keywords() {
  auto k = MpsBase::keywords();
  const auto c = PhysicalProperties::soundSpeedKeywords();
  k.insert(k.end(), c.begin(), c.end());
  k.push_back(surfaceKw.info());
  return k;
}

// Beyond dt = l0 / c the explicit equation of state amplifies every pressure
// wave: a fixed deltaT ten times over ran to the end with speeds of 1e4 m/s.
void ExplicitMpsSolver::checkDeltaT() const {
  const Time& time = case_.time();
  const scalar limit = l0_ / c_;
  if (time.deltaT() > limit) {
    std::ostringstream msg;
    msg << "explicitMps: deltaT " << time.deltaT() << " exceeds the acoustic limit l0 / c = " << limit << " at step "
        << time.timeIndex() << ", time " << time.value() << " (Tokura eq. 1; c = " << c_
        << " m/s): the explicit step cannot be stable. Use adjustTimeStep yes with maxCourant <= 1, or deltaT <= "
        << time.maxCourant() * limit;
    throw FatalError(msg.str());
  }
  MpsBase::checkDeltaT();
}

void ExplicitMpsSolver::pressureStep() {
  searchAndWeigh();
  ParticleSet& p = case_.particles();
  const auto& n = p.field<scalar>("n");
  const auto& type = p.types();
  auto& pr = p.field<scalar>("p");
  auto& fs = p.field<label>("freeSurface");
  const scalar k = c_ * c_ * rho_ / ctx_.n0N;
  const std::size_t np = p.size();
  surface_->detect(ctx_, surfaceFlag_);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < np; ++i) {
    const scalar v = type[i] == ctx_.dummy ? 0 : k * (n[i] - ctx_.n0N);
    pr[i] = v > 0 ? v : 0;
    fs[i] = type[i] != ctx_.dummy && surfaceFlag_[i];
  }
  // A ghost near the halo's edge lacks some of its neighbours: its pressure
  // is its owner's.
  if (dd_) dd_->refresh(pr);
}

SPUME_REGISTER(ParticleSolver, ExplicitMpsSolver, "explicitMps",
               "weakly compressible explicit MPS (Oochi et al. 2010; Shakibaeinia & Jin 2010), dt <= C l0/c")

}  // namespace Spume
