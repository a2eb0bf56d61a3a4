#include "geometry/InitialState.hpp"

#include <algorithm>

#include "models/PhysicalProperties.hpp"
#include "solver/Case.hpp"

namespace Spume {

InitialState::InitialState(const Case& c, const Dictionary& dict, scalar top) : U_(velocityKw.read(dict)) {
  const Entry* e = dict.findEntry(pressureKw.name());
  if (!e) return;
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
    surface_ = surfaceLevelKw.read(dict, top);
  } else {
    p0_ = pressureKw.readEntry(*e);
  }
}

std::vector<KeywordInfo> InitialState::keywords() {
  return {velocityKw.info(), pressureKw.info(), surfaceLevelKw.info()};
}

scalar InitialState::pressure(const Vec3& x) const {
  return hydrostatic_ ? rhoG_ * std::max<scalar>(0, surface_ - x.y()) : p0_;
}

}  // namespace Spume
