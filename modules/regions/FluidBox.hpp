#pragma once
// A box of fluid particles on the lattice anchored at min: particle centres
// min + (i + 1/2) l0 inside [min, max], at rest or moving with one velocity,
// at one pressure or hydrostatic below a free surface.
#include "dictionary/Keyword.hpp"
#include "geometry/InitialState.hpp"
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
  Vec3 min_, max_;
  InitialState state_;
};

}  // namespace Spume
