// motion linear: a translation at a constant velocity, reached from rest by
// a linear ramp over rampTime (0: at once). With s(t) the fraction of the
// velocity (t / rampTime during the ramp, then 1), c(t) = U int_0^t s.
#include "LinearRamp.hpp"
#include "dictionary/Keyword.hpp"
#include "geometry/Motion.hpp"

namespace Spume {
namespace {

class LinearMotion final : public Motion {
 public:
  LinearMotion(const Dictionary& dict, const GeometrySource& src)
      : U_(velocity.read(dict)), ramp_{rampTime.read(dict)} {
    if (src.dimension == 2) U_.z() = 0;
  }
  static std::vector<KeywordInfo> keywords() { return {velocity.info(), rampTime.info()}; }

  RigidTransform at(scalar t) const override {
    RigidTransform x;
    x.c = ramp_.distance(t) * U_;
    return x;
  }
  Vec3 translationVelocity(scalar t) const override { return ramp_.rate(t) * U_; }
  Vec3 angularVelocity(scalar) const override { return Vec3::Zero(); }

 private:
  static inline const Keyword<Vec3> velocity{Keyword<Vec3>::required("velocity", "m/s", "velocity of the body")};
  static inline const Keyword<scalar> rampTime{
      "rampTime", 0, "s", "time from rest to the velocity, a linear ramp from time 0", Range::nonNegative()};

  Vec3 U_;
  LinearRamp ramp_;
};

}  // namespace

SPUME_REGISTER(Motion, LinearMotion, "linear", "a translation at a constant velocity, with a linear ramp from rest")

}  // namespace Spume
