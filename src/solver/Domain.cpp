#include "solver/Domain.hpp"

#include <cmath>

#include "core/error.hpp"

namespace Spume {

namespace {
const auto minKw = Keyword<Vec3>::required("domain/min", "m", "lower corner of the domain (optional domain { })");
const auto maxKw = Keyword<Vec3>::required("domain/max", "m", "upper corner of the domain");
const Keyword<word> outsideKw{"domain/outside",
                              "error",
                              "a particle outside the domain along a non-periodic direction: error (stop) | remove",
                              {"error", "remove"}};
const Keyword<std::vector<word>> periodicKw{
    "domain/periodic", {}, "-", "directions along which the domain is periodic, (x y z) or a part"};
}  // namespace

std::vector<KeywordInfo> Domain::keywords() {
  return {minKw.info(), maxKw.info(), outsideKw.info(), periodicKw.info()};
}

Domain Domain::read(const Dictionary& cd, int dimension) {
  Domain d;
  const Dictionary* dict = cd.findDict("domain");
  if (!dict) return d;
  d.defined = true;
  d.min = minKw.read(cd);
  d.max = maxKw.read(cd);
  d.removeOutside = outsideKw.read(cd) == "remove";
  if (dict->found("periodic")) {
    const Entry* e = &dict->lookupEntry("periodic");
    for (const word& w : periodicKw.readEntry(*e)) {
      const int k = w == "x" ? 0 : w == "y" ? 1 : w == "z" ? 2 : -1;
      if (k < 0) throw FatalIOError("domain: periodic directions are x, y or z, not '" + w + "'", *e);
      if (k >= dimension)
        throw FatalIOError("domain: periodic '" + w + "' in a case of dimensions " + std::to_string(dimension), *e);
      if (!(d.max[k] > d.min[k])) throw FatalIOError("domain: periodic '" + w + "' needs max > min along it", *e);
      d.periodic[k] = true;
    }
  }
  for (int k = 0; k < dimension; ++k)
    if (!(d.max[k] >= d.min[k]))
      throw FatalIOError("domain: max is below min along " + std::string(1, "xyz"[k]), dict->lookupEntry("max"));
  return d;
}

Vec3 Domain::period() const {
  Vec3 L = Vec3::Zero();
  for (int k = 0; k < 3; ++k)
    if (periodic[k]) L[k] = max[k] - min[k];
  return L;
}

Vec3 Domain::wrapped(Vec3 x) const {
  for (int k = 0; k < 3; ++k) {
    if (!periodic[k]) continue;
    const scalar L = max[k] - min[k];
    x[k] -= L * std::floor((x[k] - min[k]) / L);
    if (x[k] >= max[k]) x[k] = min[k];  // round-off of a point just below min
  }
  return x;
}

void Domain::checkPeriods(scalar radius, const std::string& who) const {
  for (int k = 0; k < 3; ++k)
    if (periodic[k] && max[k] - min[k] < 2 * radius)
      throw FatalError(who + ": the periodic domain is " + std::to_string(max[k] - min[k]) + " m long along " +
                       std::string(1, "xyz"[k]) + ", less than two interaction radii (2 x " + std::to_string(radius) +
                       " m): lengthen it in system/controlDict domain { }");
}

Vec3 Domain::minimumImage(Vec3 d) const {
  for (int k = 0; k < 3; ++k) {
    if (!periodic[k]) continue;
    const scalar L = max[k] - min[k];
    d[k] -= L * std::nearbyint(d[k] / L);
  }
  return d;
}

}  // namespace Spume
