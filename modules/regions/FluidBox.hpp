#pragma once
// A box of fluid particles on the lattice anchored at min: particle centres
// min + (i + 1/2) l0 inside [min, max], at rest or moving with one velocity,
// at one pressure or hydrostatic below a free surface.
#include "dictionary/Keyword.hpp"
#include "geometry/Region.hpp"

namespace Spume {

class FluidBox final : public Region {
 public:
  FluidBox(const Case& c, const Dictionary& dict, const std::string& name, scalar l0);
  static std::vector<KeywordInfo> keywords();

  void generate(int regionIndex, GeneratedParticles& g) const override;
  std::optional<scalar> volume() const override;

 private:
  static inline const Keyword<Vec3> lowerCorner{
      Keyword<Vec3>::required("min", "m", "lower corner of the box (z unused in 2D)")};
  static inline const Keyword<Vec3> upperCorner{
      Keyword<Vec3>::required("max", "m", "upper corner of the box (z unused in 2D)")};
  static inline const Keyword<Vec3> velocity{"velocity", Vec3::Zero(), "m/s", "initial velocity of every particle"};
  // The word form is recognised before the number is read (FluidBox.cpp).
  static inline const Keyword<scalar> pressure{
      "pressure", 0, "Pa",
      "a number: the uniform initial pressure; or the word hydrostatic: rho |g| (surfaceLevel - y) above 0, rho "
      "and g from constant/physicalProperties"};
  static inline const Keyword<scalar> surfaceLevel{Keyword<scalar>::computed(
      "surfaceLevel", "max.y", "m", "height of the free surface, read with pressure hydrostatic only")};

  Vec3 min_, max_, U_;
  bool hydrostatic_ = false;
  scalar p0_ = 0;
  scalar rhoG_ = 0;  // rho |g| of the hydrostatic pressure
  scalar surface_ = 0;
};

}  // namespace Spume
