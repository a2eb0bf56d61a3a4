#include "Tank.hpp"

#include "geometry/Lattice.hpp"

namespace Spume {

Tank::Tank(const Case& c, const Dictionary& dict, const std::string& name, scalar l0)
    : Region(c, dict, name, l0),
      min_(lowerCorner.read(dict)),
      max_(upperCorner.read(dict)),
      wallLayers_(wallLayers.read(dict)),
      dummyLayers_(dummyLayers.read(dict)) {
  const Vec3 size = max_ - min_;
  if (!(size.x() > 0 && size.y() > 0 && (dimension() == 2 || size.z() > 0)))
    throw FatalIOError("region '" + name + "': the tank's max must exceed its min along every axis", dict);
}

std::vector<KeywordInfo> Tank::keywords() {
  return {lowerCorner.info(), upperCorner.info(), wallLayers.info(), dummyLayers.info()};
}

void Tank::generate(int regionIndex, GeneratedParticles& g) const {
  warnIfNotWholeSpacings(min_, max_, "tank's inner space");
  for (const auto& pt : tankLattice(min_, max_, spacing(), dimension(), wallLayers_ + dummyLayers_, maxParticles()))
    g.add(pt.x, Vec3::Zero(), 0, pt.layer <= wallLayers_ ? "wall" : "dummy", regionIndex);
}

// The walls as the dictionary draws them: layers x l0 thick around the inner
// space, below it and on every side, up to max.y.
std::optional<scalar> Tank::volume() const {
  const scalar t = (wallLayers_ + dummyLayers_) * spacing();
  const Vec3 inner = max_ - min_;
  if (dimension() == 2) return (inner.x() + 2 * t) * (inner.y() + t) - inner.x() * inner.y();
  return (inner.x() + 2 * t) * (inner.y() + t) * (inner.z() + 2 * t) - inner.x() * inner.y() * inner.z();
}

SPUME_REGISTER(Region, Tank, "tank", "walls of an open-top tank: wall layers, then dummy layers")

}  // namespace Spume
