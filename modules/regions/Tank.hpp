#pragma once
// The walls of an open-top tank around the inner (fluid) space [min, max]:
// the fluid lattice continued outside the floor and the side walls up to
// max.y, wallLayers layers of type wall (in the pressure equation) next to
// the fluid, then dummyLayers of type dummy (number density only).
#include "dictionary/Keyword.hpp"
#include "geometry/Region.hpp"

namespace Spume {

class Tank final : public Region {
 public:
  Tank(const Case& c, const Dictionary& dict, const std::string& name, scalar l0);
  static std::vector<KeywordInfo> keywords();

  void generate(int regionIndex, GeneratedParticles& g) const override;
  std::optional<scalar> volume() const override;

 private:
  static inline const Keyword<Vec3> lowerCorner{
      Keyword<Vec3>::required("min", "m", "lower corner of the inner space (z unused in 2D)")};
  static inline const Keyword<Vec3> upperCorner{
      Keyword<Vec3>::required("max", "m", "upper corner of the inner space; the walls reach up to max.y")};
  static inline const Keyword<label> wallLayers{"wallLayers", 2, "-", "layers of wall particles next to the fluid",
                                                Range::atLeast(1)};
  static inline const Keyword<label> dummyLayers{"dummyLayers", 2, "-", "layers of dummy particles outside the walls",
                                                 Range::nonNegative()};

  Vec3 min_, max_;
  int wallLayers_, dummyLayers_;
};

}  // namespace Spume
