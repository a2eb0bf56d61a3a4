#include "WaterGauge.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "SensorSupport.hpp"
#include "dictionary/Keyword.hpp"
#include "models/PhysicalProperties.hpp"
#include "parallel/Communicator.hpp"

namespace Spume {

using sensors::vectorText;

namespace {

const auto positionKw = Keyword<Vec3>::required("position", "m", "the station's foot: a point on the floor");
const auto upKw = Keyword<Vec3>::computed("up", "-g", "-", "the gauge's vertical (normalised)");
const Keyword<scalar> widthKw{"width", 2, "l0", "the footprint: a strip (2D) or a square in plan (3D) of this width",
                              Range::atLeast(1)};
const Keyword<std::vector<word>> fluidTypesKw{"fluidTypes", {"fluid"}, "-", "the particle types that are the fluid"};
const Keyword<scalar> writeIntervalKw{"writeInterval", 0, "s", "a row this often (0: every step)",
                                      Range::nonNegative()};

[[noreturn]] void badEntry(const Dictionary& dict, const char* key, const std::string& message) {
  if (const Entry* e = key ? dict.findEntry(key) : nullptr) throw FatalIOError("waterGauge: " + message, *e);
  throw FatalIOError("waterGauge: " + message, dict);
}

// The length of [a - l0/2, a + l0/2] inside [-w/2, w/2].
scalar overlap(scalar a, scalar l0, scalar w) {
  return std::max<scalar>(0, std::min(a + l0 / 2, w / 2) - std::max(a - l0 / 2, -w / 2));
}

}  // namespace

WaterGauge::WaterGauge(const std::string& name, const Dictionary& dict, Case& c)
    : FunctionObject(name, dict, c), foot_(positionKw.read(dict)), rows_(c.time().value(), writeIntervalKw.read(dict)) {
  const ParticleSet& p = c.particles();
  const int dim = p.dimension();
  const scalar l0 = c.particleSpacing();
  if (!(l0 > 0)) badEntry(dict, nullptr, "the particle spacing l0 is unknown (not in the initial state)");
  width_ = widthKw.read(dict) * l0;

  Vec3 g = Vec3::Zero();
  if (c.hasDict("constant/physicalProperties")) g = PhysicalProperties(c.dict("constant/physicalProperties")).g;
  if (!dict.found("up") && !(g.norm() > 0))
    badEntry(dict, nullptr, "the case has no gravity to say which way is up: give up (x y z)");
  up_ = upKw.read(dict, -g);
  if (dim == 2) {
    foot_[2] = 0;
    up_[2] = 0;
  }
  if (!(up_.norm() > 0)) badEntry(dict, "up", "up must not be the zero vector (nor along z in 2D)");
  up_.normalize();
  if (dim == 2) {
    across1_ = Vec3(up_[1], -up_[0], 0);
    across2_ = Vec3::Zero();
  } else {
    across1_ = (std::abs(up_[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)).cross(up_).normalized();
    across2_ = up_.cross(across1_);
  }

  fluidType_ = sensors::typeFlags(p, fluidTypesKw.read(dict), dict, "fluidTypes", "waterGauge");

  out_ = openOutput("waterGauge.dat");
  std::ostream& os = *out_;
  os << std::setprecision(12);
  os << "# waterGauge: the depth above " << vectorText(foot_) << " along " << vectorText(up_) << ", from the fluid in "
     << (dim == 2 ? "a strip " : "a square ") << width_ << " m wide (" << width_ / l0 << " l0)\n";
  os << "# h: the depth from the fluid's volume (each particle's l0 cell, the part inside the footprint); hTop: the "
        "top of the highest particle; particles: in the footprint\n";
  os << "# Time h hTop particles\n";
  sample();
  os << c.time().timeName() << ' ' << depth_ << ' ' << top_ << ' ' << count_ << '\n';
  os.flush();
}

std::vector<KeywordInfo> WaterGauge::keywords() {
  return {positionKw.info(), upKw.info(), widthKw.info(), fluidTypesKw.info(), writeIntervalKw.info()};
}

void WaterGauge::sample() {
  const ParticleSet& p = case_.particles();
  const int dim = p.dimension();
  const scalar l0 = case_.particleSpacing();
  const auto& x = p.positions();
  const auto& type = p.types();
  const scalar reach = width_ / 2 + l0 / 2;
  scalar volume = 0, top = 0;
  label count = 0;
#pragma omp parallel for schedule(static) reduction(+ : volume, count) reduction(max : top)
  for (std::size_t i = 0; i < p.size(); ++i) {
    const label t = type[i];
    if (t < 0 || static_cast<std::size_t>(t) >= fluidType_.size() || !fluidType_[t]) continue;
    const Vec3 d = x[i] - foot_;
    const scalar a = d.dot(across1_), b = dim == 3 ? d.dot(across2_) : 0;
    if (std::abs(a) >= reach || std::abs(b) >= reach) continue;
    const scalar h = d.dot(up_);
    if (h < 0) continue;  // below the foot: not over this floor
    const scalar share = overlap(a, l0, width_) * (dim == 3 ? overlap(b, l0, width_) : 1);
    if (!(share > 0)) continue;
    volume += share * l0;
    ++count;
    top = std::max(top, h + l0 / 2);
  }
  if (const Communicator& comm = Communicator::world(); comm.parallel()) {
    volume = comm.sum(volume);
    count = static_cast<label>(comm.sum(static_cast<std::int64_t>(count)));
    top = comm.max(top);
  }
  depth_ = volume / (dim == 3 ? width_ * width_ : width_);
  top_ = top;
  count_ = count;
}

void WaterGauge::execute() {
  const Time& time = case_.time();
  if (!rows_.due(time)) return;
  sample();
  *out_ << time.timeName() << ' ' << depth_ << ' ' << top_ << ' ' << count_ << '\n';
  if (flush_.due()) out_->flush();
}

SPUME_REGISTER(FunctionObject, WaterGauge, "waterGauge",
               "water depth at a station from the fluid's volume (a flying sheet is not the level)")

}  // namespace Spume
