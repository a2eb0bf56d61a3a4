#include "geometry/Motion.hpp"

namespace Spume {

std::unique_ptr<Motion> Motion::New(const Dictionary& dict, const GeometrySource& src) {
  return Table::New(dict, "type", dict, src);
}

RigidTransform rotationAbout(const Vec3& origin, const Vec3& unitAxis, scalar angle) {
  RigidTransform t;
  t.R = Eigen::AngleAxis<scalar>(angle, unitAxis).toRotationMatrix();
  t.c = origin - t.R * origin;
  return t;
}

}  // namespace Spume
