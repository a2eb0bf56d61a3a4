#include "Forces.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "SensorSupport.hpp"
#include "WallExtrapolation.hpp"
#include "dictionary/Keyword.hpp"
#include "models/PhysicalProperties.hpp"
#include "parallel/Communicator.hpp"

namespace Spume {

using sensors::isType;

namespace {

const Keyword<std::vector<word>> typesKw{
    "particleTypes", {"wall", "dummy"}, "-", "the types of the set's particles (the solid's whole depth)"};
const auto boxKw = Keyword<std::vector<Vec3>>::computed("box", "everywhere", "m",
                                                        "((min) (max)): only the set's particles inside this box");
const Keyword<Vec3> cofrKw{"CofR", Vec3::Zero(), "m", "the point the moments are about"};
const Keyword<std::vector<word>> fluidTypesKw{"fluidTypes", {"fluid"}, "-", "the particle types that are the fluid"};
const Keyword<word> fromKw{"pressureFrom",
                           "wallParticles",
                           "the set's pressure: wallParticles (the pressure field of its wallTypes, as the solver "
                           "sets it; other types extrapolated) | fluid (all extrapolated, Adami et al. 2012)",
                           {"wallParticles", "fluid"}};
const Keyword<std::vector<word>> wallTypesKw{
    "wallTypes", {"wall"}, "-", "pressureFrom wallParticles: the types whose pressure is solved"};
const Keyword<scalar> writeIntervalKw{"writeInterval", 0, "s", "a row this often (0: every step)",
                                      Range::nonNegative()};

[[noreturn]] void badEntry(const Dictionary& dict, const char* key, const std::string& message) {
  if (const Entry* e = key ? dict.findEntry(key) : nullptr) throw FatalIOError("forces: " + message, *e);
  throw FatalIOError("forces: " + message, dict);
}

void writeVector(std::ostream& os, const Vec3& v) { os << ' ' << v[0] << ' ' << v[1] << ' ' << v[2]; }

}  // namespace

Forces::Forces(const std::string& name, const Dictionary& dict, Case& c)
    : FunctionObject(name, dict, c), cofr_(cofrKw.read(dict)), rows_(c.time().value(), writeIntervalKw.read(dict)) {
  const ParticleSet& p = c.particles();
  const int dim = p.dimension();
  const scalar l0 = c.particleSpacing();
  if (!(l0 > 0)) badEntry(dict, nullptr, "the particle spacing l0 is unknown (not in the initial state)");

  setType_ = sensors::typeFlags(p, typesKw.read(dict), dict, "particleTypes", "forces");
  fluidType_ = sensors::typeFlags(p, fluidTypesKw.read(dict), dict, "fluidTypes", "forces");
  for (std::size_t t = 0; t < setType_.size(); ++t)
    if (setType_[t] && fluidType_[t])
      badEntry(dict, "particleTypes", "type '" + p.typeNames()[t] + "' is both in the set and the fluid");
  if (dict.found("box")) {
    const auto corners = boxKw.read(dict, {});
    if (corners.size() != 2) badEntry(dict, "box", "box takes two corners ((min) (max))");
    boxMin_ = corners[0].cwiseMin(corners[1]);
    boxMax_ = corners[0].cwiseMax(corners[1]);
    hasBox_ = true;
  }
  const bool fromWall = fromKw.read(dict) == "wallParticles";
  solvedType_ = fromWall ? sensors::typeFlags(p, wallTypesKw.read(dict), dict, "wallTypes", "forces")
                         : std::vector<char>(p.typeNames().size(), 0);

  if (c.hasDict("constant/physicalProperties")) {
    const PhysicalProperties props(c.dict("constant/physicalProperties"));
    g_ = props.g;
    rho_ = props.rho;
    nu_ = props.nu;
  }
  if (!(rho_ > 0) && !p.hasField("rho"))
    badEntry(dict, nullptr, "the fluid's density is unknown: no rho field and no constant/physicalProperties rho");
  if (!p.hasField("p")) badEntry(dict, nullptr, "the particles have no pressure field p");

  const Dictionary kernelDict =
      dict.found("kernel") ? dict.subDict("kernel") : Dictionary::fromString("type wendlandC2; h 1.5;", dict.name());
  kernel_ = Kernel::New(kernelDict, dim, l0);
  if (!kernel_->hasGradient()) badEntry(dict, "kernel", "the kernel has no gradient");
  eta2_ = 0.0025 * kernel_->radius() * kernel_->radius();
  search_ = std::make_unique<NeighbourSearch>(dim, kernel_->radius());

  out_ = openOutput("forces.dat");
  std::ostream& os = *out_;
  os << std::setprecision(12);
  os << "# forces: on the particles of types (";
  const auto types = typesKw.read(dict);
  for (std::size_t k = 0; k < types.size(); ++k) os << (k ? " " : "") << types[k];
  os << ")";
  if (hasBox_) os << " in the box (" << boxMin_.transpose() << ") (" << boxMax_.transpose() << ")";
  os << ", from the fluid; moments about (" << cofr_.transpose() << ")" << (dim == 2 ? ", per m of depth" : "")
     << "\n# the set's pressure: "
     << (fromWall ? "its wall particles' own pressure (others extrapolated)"
                  : "the fluid's, extrapolated (Adami et al. 2012)")
     << "; kernel support " << kernel_->radius() << " m\n";
  os << "# Time Fp_x Fp_y Fp_z Fv_x Fv_y Fv_z Mp_x Mp_y Mp_z Mv_x Mv_y Mv_z\n";
  os.flush();
}

Forces::~Forces() = default;

std::vector<KeywordInfo> Forces::keywords() {
  return {typesKw.info(),
          boxKw.info(),
          cofrKw.info(),
          fluidTypesKw.info(),
          fromKw.info(),
          wallTypesKw.info(),
          writeIntervalKw.info(),
          {"kernel", "{ type wendlandC2; h 1.5; }", "-", "the pair forces' kernel (spumeInfo -family kernel)", ""}};
}

void Forces::compute() {
  const ParticleSet& p = case_.particles();
  const int dim = p.dimension();
  const auto& x = p.positions();
  const auto& type = p.types();
  const auto& pr = p.field<scalar>("p");
  const std::vector<scalar>* rhoField = p.hasField("rho") ? &p.field<scalar>("rho") : nullptr;
  const std::vector<Vec3>* U = p.hasField("U") ? &p.field<Vec3>("U") : nullptr;
  const scalar R = kernel_->radius();
  const Communicator& comm = Communicator::world();

  // The set, and the fluid within R of the set's bounding box (of every
  // rank's set in a parallel run).
  Vec3 lo = Vec3::Constant(std::numeric_limits<scalar>::infinity()), hi = -lo;
  auto inSet = [&](std::size_t i) {
    if (!isType(setType_, type[i])) return false;
    if (!hasBox_) return true;
    for (int d = 0; d < dim; ++d)
      if (x[i][d] < boxMin_[d] || x[i][d] > boxMax_[d]) return false;
    return true;
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!inSet(i)) continue;
    lo = lo.cwiseMin(x[i]);
    hi = hi.cwiseMax(x[i]);
  }
  if (comm.parallel()) {
    comm.min(lo.data(), 3);
    comm.max(hi.data(), 3);
  }
  fp_ = fv_ = mp_ = mv_ = Vec3::Zero();
  if (!(lo[0] <= hi[0])) return;  // an empty set
  lo.array() -= R;
  hi.array() += R;
  // The candidates' values: a parallel run gathers every rank's to every
  // rank (the set and the fluid beside it), which then all compute the same
  // sums, neighbours on other ranks included.
  cx_.clear();
  cType_.clear();
  cP_.clear();
  cRho_.clear();
  cU_.clear();
  isSet_.clear();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool s = inSet(i);
    if (!s) {
      if (!isType(fluidType_, type[i])) continue;
      bool inside = true;
      for (int d = 0; d < dim; ++d) inside = inside && x[i][d] >= lo[d] && x[i][d] <= hi[d];
      if (!inside) continue;
    }
    cx_.push_back(x[i]);
    cType_.push_back(type[i]);
    cP_.push_back(pr[i]);
    cRho_.push_back(rhoField ? (*rhoField)[i] : rho_);
    cU_.push_back(U ? (*U)[i] : Vec3::Zero());
    isSet_.push_back(s ? 1 : 0);
  }
  if (comm.parallel()) {
    cx_ = comm.allGather(cx_);
    cType_ = comm.allGather(cType_);
    cP_ = comm.allGather(cP_);
    cRho_ = comm.allGather(cRho_);
    cU_ = comm.allGather(cU_);
    isSet_ = comm.allGather(isSet_);
  }
  search_->build(cx_, list_, isSet_);

  const scalar l0 = case_.particleSpacing();
  const scalar V = dim == 2 ? l0 * l0 : l0 * l0 * l0;
  for (std::size_t s = 0; s < cx_.size(); ++s) {
    if (!isSet_[s] || list_.begin(s) == list_.end(s)) continue;
    // The set particle's pressure (solved, or the fluid's extrapolated) and
    // its no-slip velocity, mirrored about its own: 2 U_s - the fluid's
    // Shepard average around s (Adami et al. 2012, eq. 22-23).
    WallExtrapolation e;
    Vec3 uf = Vec3::Zero();
    for (std::size_t k = list_.begin(s); k < list_.end(s); ++k) {
      const std::size_t f = static_cast<std::size_t>(list_.j[k]);
      if (!isType(fluidType_, cType_[f])) continue;
      const scalar w = kernel_->w(list_.dist[k]);
      e.add(w, cP_[f], cRho_[f], g_, -list_.rij[k]);
      uf += w * cU_[f];
    }
    if (!e.wet()) continue;
    const scalar ps = isType(solvedType_, cType_[s]) ? cP_[s] : e.pressure();
    const Vec3 us = U ? Vec3(2 * cU_[s] - uf / e.wSum) : Vec3::Zero();
    Vec3 fpS = Vec3::Zero(), fvS = Vec3::Zero();
    for (std::size_t k = list_.begin(s); k < list_.end(s); ++k) {
      const std::size_t f = static_cast<std::size_t>(list_.j[k]);
      if (!isType(fluidType_, cType_[f])) continue;
      const scalar r = list_.dist[k];
      if (!(r > 0)) continue;
      const Vec3 xsf = -list_.rij[k];  // x_s - x_f
      const Vec3 gradW = kernel_->dwdr(r) / r * xsf;
      fpS -= V * V * (cP_[f] + ps) * gradW;
      if (nu_ > 0 && U) fvS += V * V * 2 * cRho_[f] * nu_ * xsf.dot(gradW) / (r * r + eta2_) * (us - cU_[f]);
    }
    fp_ += fpS;
    fv_ += fvS;
    const Vec3 arm = cx_[s] - cofr_;
    mp_ += arm.cross(fpS);
    mv_ += arm.cross(fvS);
  }
  if (dim == 2) {
    fp_[2] = fv_[2] = 0;
    mp_[0] = mp_[1] = mv_[0] = mv_[1] = 0;
  }
}

void Forces::execute() {
  const Time& time = case_.time();
  if (!rows_.due(time)) return;
  compute();
  std::ostream& os = *out_;
  os << time.timeName();
  writeVector(os, fp_);
  writeVector(os, fv_);
  writeVector(os, mp_);
  writeVector(os, mv_);
  os << '\n';
  if (flush_.due()) out_->flush();
}

SPUME_REGISTER(FunctionObject, Forces, "forces",
               "force and moment of the fluid on a set of solid particles: pressure and viscous parts")

}  // namespace Spume
