// motion rotating: a rotation about a fixed axis through origin at a
// constant angular velocity omega (rad/s, right-handed about axis), reached
// from rest by a linear ramp over rampTime (0: at once). The angle at time
// t is omega int_0^t s, with s the fraction of omega (t / rampTime during
// the ramp, then 1). In 2D the axis is z.
#include "LinearRamp.hpp"
#include "dictionary/Keyword.hpp"
#include "geometry/Motion.hpp"

namespace Spume {
namespace {

class RotatingMotion final : public Motion {
 public:
  RotatingMotion(const Dictionary& dict, const GeometrySource& src)
      : origin_(origin.read(dict)), axis_(axis.read(dict)), omega_(omega.read(dict)), ramp_{rampTime.read(dict)} {
    if (src.dimension == 2) {
      if (dict.found(axis.name()) && (axis_.x() != 0 || axis_.y() != 0))
        throw FatalIOError("rotating: a 2D case rotates about z; axis must be (0 0 1)", dict.lookupEntry(axis.name()));
      origin_.z() = 0;
      axis_ = Vec3::UnitZ();
    }
    const scalar n = axis_.norm();
    if (!(n > 0)) throw FatalIOError("rotating: the axis has no length", dict.lookupEntry(axis.name()));
    axis_ /= n;
  }
  static std::vector<KeywordInfo> keywords() { return {origin.info(), axis.info(), omega.info(), rampTime.info()}; }

  RigidTransform at(scalar t) const override { return rotationAbout(origin_, axis_, omega_ * ramp_.distance(t)); }
  // c = origin - R origin, so dc/dt = -W x (R origin).
  Vec3 translationVelocity(scalar t) const override { return -angularVelocity(t).cross(at(t).R * origin_); }
  Vec3 angularVelocity(scalar t) const override { return omega_ * ramp_.rate(t) * axis_; }

 private:
  static inline const Keyword<Vec3> origin{Keyword<Vec3>::required("origin", "m", "a point on the axis")};
  static inline const Keyword<Vec3> axis{"axis", Vec3::UnitZ(), "-", "direction of the axis (2D: z)"};
  static inline const Keyword<scalar> omega{
      Keyword<scalar>::required("omega", "rad/s", "angular velocity, right-handed about the axis")};
  static inline const Keyword<scalar> rampTime{"rampTime", 0, "s", "time from rest to omega, a linear ramp from time 0",
                                               Range::nonNegative()};

  Vec3 origin_, axis_;
  scalar omega_;
  LinearRamp ramp_;
};

}  // namespace

SPUME_REGISTER(Motion, RotatingMotion, "rotating", "a rotation about a fixed axis, with a linear ramp from rest")

}  // namespace Spume
