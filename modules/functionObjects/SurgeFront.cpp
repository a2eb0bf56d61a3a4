#include "SurgeFront.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "SensorSupport.hpp"
#include "core/selectIndices.hpp"
#include "dictionary/Keyword.hpp"
#include "parallel/Communicator.hpp"

namespace Spume {

using sensors::vectorText;

namespace {

constexpr scalar nan = std::numeric_limits<scalar>::quiet_NaN();

const Keyword<Vec3> directionKw{"direction", Vec3(1, 0, 0), "-", "direction in which the front advances (normalised)"};
const Keyword<Vec3> originKw{"origin", Vec3::Zero(), "m",
                             "point the front is measured from along direction (the wall behind the column)"};
const Keyword<Vec3> floorNormalKw{"floorNormal", Vec3(0, 1, 0), "-", "upward normal of the floor (normalised)"};
const Keyword<scalar> floorLevelKw{"floorLevel", 0, "m", "floor position along floorNormal"};
const Keyword<scalar> bandHeightKw{"bandHeight", 2, "l0", "height above the floor within which fluid particles count",
                                   Range::positive()};
const Keyword<label> minNeighboursKw{"minNeighbours", 2, "-",
                                     "other fluid particles within 1.5 l0 a particle needs to count (0: all)",
                                     Range::nonNegative()};
const auto columnWidthKw = Keyword<scalar>::computed(
    "columnWidth", "none", "m", "initial column width a; if given, adds Z = front/a and T = t sqrt(2 g/a)",
    Range::positive());
const Keyword<label> writeEveryKw{"writeEvery", 1, "steps", "write a row every this many time steps",
                                  Range::atLeast(1)};

Vec3 unitVector(const Dictionary& dict, const Keyword<Vec3>& k) {
  const Vec3 v = k.read(dict);
  if (v.norm() == 0)
    throw FatalIOError(std::string("surgeFront: ") + k.name() + " must not be the zero vector",
                       dict.lookupEntry(k.name()));
  return v.normalized();
}

// |g| from `g 9.81;` or from a vector `g (0 -9.81 0);` as physicalProperties holds it.
scalar gravityMagnitude(const Entry& e) {
  const auto& t = e.tokens();
  const scalar g = !t.empty() && t[0].isPunctuation('(') ? Dictionary::convert<Vec3>(e).norm()
                                                         : std::abs(Dictionary::convert<scalar>(e));
  if (!(g > 0 && std::isfinite(g))) throw FatalIOError("surgeFront: g must be finite and not zero", e);
  return g;
}

// Row values: "nan" spelt the same on every platform (never "-nan").
void writeValue(std::ostream& os, scalar v) {
  if (std::isnan(v))
    os << " nan";
  else
    os << ' ' << v;
}

}  // namespace

SurgeFront::SurgeFront(const std::string& name, const Dictionary& dict, Case& c)
    : FunctionObject(name, dict, c),
      direction_(unitVector(dict, directionKw)),
      origin_(originKw.read(dict)),
      floorNormal_(unitVector(dict, floorNormalKw)),
      floorLevel_(floorLevelKw.read(dict)),
      l0_(c.particleSpacing()),
      bandHeight_(bandHeightKw.read(dict)),
      minNeighbours_(minNeighboursKw.read(dict)),
      writeEvery_(writeEveryKw.read(dict)),
      front_(nan) {
  if (std::abs(direction_.dot(floorNormal_)) > 1e-6) {
    const Entry& e = dict.lookupEntry(dict.found("direction") ? "direction" : "floorNormal");
    throw FatalIOError("surgeFront: direction must lie in the floor (perpendicular to floorNormal)", e);
  }
  if (!(l0_ > 0))
    throw FatalIOError("surgeFront '" + name + "': the particle spacing l0 is unknown (not in the initial state)",
                       dict);
  if (dict.found("columnWidth")) {
    columnWidth_ = columnWidthKw.read(dict, 0);
    if (const Entry* e = dict.findEntry("g")) {
      g_ = gravityMagnitude(*e);
    } else if (const Entry* e = c.hasDict("constant/physicalProperties")
                                    ? c.dict("constant/physicalProperties").findEntry("g")
                                    : nullptr) {
      g_ = gravityMagnitude(*e);
    } else {
      const Entry& w = dict.lookupEntry("columnWidth");
      throw FatalIOError(
          "surgeFront: columnWidth needs g for T = t sqrt(2 g/a): give g here or in "
          "constant/physicalProperties",
          w);
    }
  }

  openOutput(out_, "surgeFront.dat");
  out_ << std::setprecision(10);
  out_ << "# surgeFront: leading edge of the fluid on the floor (Martin & Moyce 1952)\n"
       << "# front = max (x - origin).direction + l0/2 over fluid particles less than " << bandHeight_
       << " l0 above the floor with at least " << minNeighbours_ << " fluid neighbours within 1.5 l0\n"
       << "# direction " << vectorText(direction_) << " origin " << vectorText(origin_) << " floorNormal "
       << vectorText(floorNormal_) << " floorLevel " << floorLevel_ << " l0 " << l0_ << "\n";
  if (columnWidth_ > 0) out_ << "# Z = front/a, T = t sqrt(2 g/a) with a " << columnWidth_ << " g " << g_ << "\n";
  out_ << "# nan: no fluid particle on the floor\n";
  out_ << (columnWidth_ > 0 ? "# Time front Z T\n" : "# Time front\n");
  out_.flush();
}

std::vector<KeywordInfo> SurgeFront::keywords() {
  // g is a number or a vector (as physicalProperties holds it): read by
  // gravityMagnitude, documented here.
  return {directionKw.info(),   originKw.info(),
          floorNormalKw.info(), floorLevelKw.info(),
          bandHeightKw.info(),  minNeighboursKw.info(),
          columnWidthKw.info(), {"g", "physicalProperties g", "m/s^2", "gravity magnitude (or vector) for T", "!= 0"},
          writeEveryKw.info()};
}

scalar SurgeFront::measure() {
  const auto& p = case_.particles();
  const label fluid = p.findType("fluid");
  if (fluid < 0) return nan;
  const auto& x = p.positions();
  const auto& type = p.types();
  const scalar band = bandHeight_ * l0_, reach = 1.5 * l0_;

  // Neighbours of a particle in the band lie below band + reach: only those
  // particles are gathered (a few layers along the floor).
  // First their indices (selectIndices: on all threads, without a branch;
  // most particles are above), then their records.
  static_assert(sizeof(Vec3) == 3 * sizeof(scalar));
  const scalar* xs = x.empty() ? nullptr : x[0].data();
  const scalar nx = floorNormal_.x(), ny = floorNormal_.y(), nz = floorNormal_.z();
  // (A reach higher: the exact test below decides, whatever the rounding.)
  const scalar top = floorLevel_ + band + 2 * reach;
  const std::size_t n = selectIndices(p.size(), low_, [&](std::size_t i) {
    return (type[i] == fluid) & (nx * xs[3 * i] + ny * xs[3 * i + 1] + nz * xs[3 * i + 2] < top);
  });
  const label* low = low_.data();
  // The particles near the floor, of every rank in a parallel run (a few
  // layers along the floor): a front particle's neighbours may be another's.
  lowX_.resize(n);
  for (std::size_t k = 0; k < n; ++k) lowX_[k] = x[static_cast<std::size_t>(low[k])];
  if (const Communicator& comm = Communicator::world(); comm.parallel()) lowX_ = comm.allGather(lowX_);
  near_.clear();
  for (std::size_t k = 0; k < lowX_.size(); ++k) {
    const scalar h = floorNormal_.dot(lowX_[k]) - floorLevel_;
    if (h >= band + reach) continue;
    near_.push_back({direction_.dot(lowX_[k] - origin_), static_cast<label>(k), h < band});
  }

  if (minNeighbours_ == 0) {
    scalar s = -std::numeric_limits<scalar>::infinity();
    for (const Near& n : near_)
      if (n.inBand) s = std::max(s, n.s);
    return std::isinf(s) ? nan : s + 0.5 * l0_;
  }

  // Band particles from the front backwards (ties in s broken by index, so
  // the result never depends on the order found), taken off a heap one at a
  // time: the first one or two are usually the answer, and a heap costs a
  // pass where a sort of the whole band took most of this function's time.
  const auto behind = [&](label a, label b) {
    const Near &u = near_[static_cast<std::size_t>(a)], &v = near_[static_cast<std::size_t>(b)];
    return u.s < v.s || (u.s == v.s && u.i > v.i);
  };
  band_.clear();
  for (std::size_t k = 0; k < near_.size(); ++k)
    if (near_[k].inBand) band_.push_back(static_cast<label>(k));
  std::make_heap(band_.begin(), band_.end(), behind);
  const scalar reach2 = reach * reach;
  while (!band_.empty()) {
    std::pop_heap(band_.begin(), band_.end(), behind);
    const Near& c = near_[static_cast<std::size_t>(band_.back())];
    band_.pop_back();
    const Vec3& xc = lowX_[static_cast<std::size_t>(c.i)];
    label count = 0;
    for (std::size_t j = 0; j < near_.size() && count < minNeighbours_; ++j)
      count += near_[j].i != c.i && (lowX_[static_cast<std::size_t>(near_[j].i)] - xc).squaredNorm() < reach2;
    if (count >= minNeighbours_) return c.s + 0.5 * l0_;
  }
  return nan;
}

void SurgeFront::execute() {
  const Time& time = case_.time();
  if (time.timeIndex() % writeEvery_ != 0) return;
  front_ = measure();
  out_ << time.timeName();
  writeValue(out_, front_);
  if (columnWidth_ > 0) {
    writeValue(out_, front_ / columnWidth_);
    writeValue(out_, time.value() * std::sqrt(2 * g_ / columnWidth_));
  }
  out_ << '\n';
  if (flush_.due()) out_.flush();
}

SPUME_REGISTER(FunctionObject, SurgeFront, "surgeFront", "leading edge of the fluid on the floor (dam break)")

}  // namespace Spume
