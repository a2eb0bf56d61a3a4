#pragma once
// The initial velocity and pressure a region gives its particles, read from
// the region's dictionary:
//
//   velocity (0.1 0 0);          // default at rest
//   pressure 1e3;                // uniform, default 0
//   pressure hydrostatic;        // rho |g| (surfaceLevel - y) above 0,
//   surfaceLevel 0.3;            //   rho and g from constant/physicalProperties
#include "dictionary/Keyword.hpp"

namespace Spume {

class Case;

class InitialState {
 public:
  // top: the region's highest point, the free surface when surfaceLevel is absent.
  InitialState(const Case& c, const Dictionary& dict, scalar top);
  static std::vector<KeywordInfo> keywords();

  const Vec3& velocity() const { return U_; }
  scalar pressure(const Vec3& x) const;

 private:
  static inline const Keyword<Vec3> velocityKw{"velocity", Vec3::Zero(), "m/s", "initial velocity of every particle"};
  // The word form is recognised before the number is read (InitialState.cpp).
  static inline const Keyword<scalar> pressureKw{
      "pressure", 0, "Pa",
      "a number: the uniform initial pressure; or the word hydrostatic: rho |g| (surfaceLevel - y) above 0, rho "
      "and g from constant/physicalProperties"};
  static inline const Keyword<scalar> surfaceLevelKw{Keyword<scalar>::computed(
      "surfaceLevel", "the region's top", "m", "height of the free surface, read with pressure hydrostatic only")};

  Vec3 U_;
  bool hydrostatic_ = false;
  scalar p0_ = 0;
  scalar rhoG_ = 0;  // rho |g| of the hydrostatic pressure
  scalar surface_ = 0;
};

}  // namespace Spume
