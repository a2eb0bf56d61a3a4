#pragma once
// constant/physicalProperties as every solver reads it: the fluid's density,
// kinematic viscosity and gravity, and, for the weakly compressible methods
// (explicitMps, wcsph), the numerical sound speed. Read once here, so that a
// case switches method without renaming a keyword and every solver checks the
// values alike.
#include <vector>

#include "dictionary/Dictionary.hpp"
#include "registry/Registry.hpp"

namespace Spume {

struct PhysicalProperties {
  scalar rho = 0;  // density (wcsph: the reference density rho0)
  scalar nu = 0;   // kinematic viscosity
  Vec3 g = Vec3::Zero();

  explicit PhysicalProperties(const Dictionary& props);
  static std::vector<KeywordInfo> keywords();

  // The sound speed c: soundSpeed, or 10 maxVelocity (a Mach number of 0.1,
  // density variations of about 1 %); FatalIOError naming `solver` when the
  // case gives neither.
  static scalar soundSpeed(const Dictionary& props, const char* solver);
  static std::vector<KeywordInfo> soundSpeedKeywords();
};

}  // namespace Spume
