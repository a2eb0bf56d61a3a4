#include "FluidBox.hpp"

#include <algorithm>

#include "geometry/Lattice.hpp"
#include "models/PhysicalProperties.hpp"
#include "solver/Case.hpp"

namespace Spume {

FluidBox::FluidBox(const Case& c, const Dictionary& dict, const std::string& name, scalar l0)
    : Region(c, dict, name, l0), min_(lowerCorner.read(dict)), max_(upperCorner.read(dict)), U_(velocity.read(dict)) {
  if (const Entry* e = dict.findEntry(pressure.name())) {
    const auto& t = e->tokens();
    if (!e->isDict() && t.size() == 1 && t[0].kind == Token::Kind::Word) {
      if (t[0].text != "hydrostatic")
        throw FatalIOError("keyword 'pressure' in dictionary '" + dict.name() +
                               "': expected a number or hydrostatic, found '" + t[0].text + "'",
                           *e);
      hydrostatic_ = true;
      // Gravity is taken along -y: the depth is measured in y.
      const PhysicalProperties phys(c.dict("constant/physicalProperties"));
      rhoG_ = phys.rho * phys.g.norm();
      surface_ = surfaceLevel.read(dict, max_.y());
    } else {
      p0_ = pressure.readEntry(*e);
    }
  }
}

std::vector<KeywordInfo> FluidBox::keywords() {
  return {lowerCorner.info(), upperCorner.info(), velocity.info(), pressure.info(), surfaceLevel.info()};
}

void FluidBox::generate(int regionIndex, GeneratedParticles& g) const {
  const std::vector<Vec3> lattice = boxLattice(min_, max_, spacing(), dimension());
  if (lattice.empty())
    throw FatalIOError(
        "region '" + name() + "': the fluidBox holds no particle (max - min must be at least l0 along every axis)",
        dict());
  for (const Vec3& x : lattice)
    g.add(x, U_, hydrostatic_ ? rhoG_ * std::max<scalar>(0, surface_ - x.y()) : p0_, "fluid", regionIndex);
}

std::optional<scalar> FluidBox::volume() const {
  const Vec3 size = max_ - min_;
  return dimension() == 3 ? size.x() * size.y() * size.z() : size.x() * size.y();
}

SPUME_REGISTER(Region, FluidBox, "fluidBox", "a box of fluid particles, at one pressure or hydrostatic")

}  // namespace Spume
