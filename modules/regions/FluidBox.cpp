#include "FluidBox.hpp"

#include <algorithm>

#include "geometry/Lattice.hpp"
#include "solver/Case.hpp"

namespace Spume {

FluidBox::FluidBox(const Case& c, const Dictionary& dict, const std::string& name, scalar l0)
    : Region(c, dict, name, l0),
      min_(lowerCorner.read(dict)),
      max_(upperCorner.read(dict)),
      state_(c, dict, max_.y()) {}

std::vector<KeywordInfo> FluidBox::keywords() {
  std::vector<KeywordInfo> k{lowerCorner.info(), upperCorner.info()};
  for (auto& i : InitialState::keywords()) k.push_back(i);
  return k;
}

void FluidBox::generate(int regionIndex, GeneratedParticles& g) const {
  warnIfNotWholeSpacings(min_, max_, "fluidBox");
  const std::vector<Vec3> lattice = boxLattice(min_, max_, spacing(), dimension(), maxParticles());
  if (lattice.empty())
    throw FatalIOError(
        "region '" + name() + "': the fluidBox holds no particle (max - min must be at least l0 along every axis)",
        dict());
  for (const Vec3& x : lattice) g.add(x, state_.velocity(), state_.pressure(x), "fluid", regionIndex);
}

std::optional<scalar> FluidBox::volume() const {
  const Vec3 size = max_ - min_;
  return dimension() == 3 ? size.x() * size.y() * size.z() : size.x() * size.y();
}

SPUME_REGISTER(Region, FluidBox, "fluidBox", "a box of fluid particles, at one pressure or hydrostatic")

}  // namespace Spume
