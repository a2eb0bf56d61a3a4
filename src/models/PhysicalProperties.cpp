#include "models/PhysicalProperties.hpp"

#include "dictionary/Keyword.hpp"

namespace Spume {

namespace {
const auto rhoKw =
    Keyword<scalar>::required("rho", "kg/m^3", "density (wcsph: reference density rho0)", Range::positive());
const Keyword<scalar> nuKw{"nu", 0, "m^2/s", "kinematic viscosity", Range::nonNegative()};
const Keyword<Vec3> gKw{"g", Vec3::Zero(), "m/s^2", "gravity"};
const auto soundSpeedKw = Keyword<scalar>::computed(
    "soundSpeed", "10 maxVelocity", "m/s", "numerical sound speed c of the equation of state", Range::positive());
const auto maxVelocityKw =
    Keyword<scalar>::computed("maxVelocity", "(soundSpeed)", "m/s",
                              "expected largest flow speed (c = 10 maxVelocity without soundSpeed)", Range::positive());
}  // namespace

PhysicalProperties::PhysicalProperties(const Dictionary& props)
    : rho(rhoKw.read(props)), nu(nuKw.read(props)), g(gKw.read(props)) {}

std::vector<KeywordInfo> PhysicalProperties::keywords() {
  return {rhoKw.info(),
          nuKw.info(),
          gKw.info(),
          {"bodyForces", "none", "-", "name { type uniform|oscillating; ... } (spumeInfo -family bodyForce)", ""}};
}

scalar PhysicalProperties::soundSpeed(const Dictionary& props, const char* solver) {
  if (props.found("soundSpeed")) return soundSpeedKw.read(props, 0);
  if (props.found("maxVelocity")) return 10 * maxVelocityKw.read(props, 0);
  throw FatalIOError(std::string(solver) + " needs soundSpeed, or maxVelocity (then c = 10 maxVelocity)", props);
}

std::vector<KeywordInfo> PhysicalProperties::soundSpeedKeywords() {
  return {soundSpeedKw.info(), maxVelocityKw.info()};
}

}  // namespace Spume
