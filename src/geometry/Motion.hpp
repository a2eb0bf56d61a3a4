#pragma once
// A prescribed rigid motion: where a moving wall, and the solid that marks
// it, is at time t. Chosen by `type` from libgeometry.so (spumeInfo -family
// motion), reading its own dictionary:
//
//   motion { type linear;   velocity (0.5 0 0); rampTime 0.1; }
//   motion { type rotating; origin (0 0 0); axis (0 0 1); omega 2.5; rampTime 0.05; }
//   motion { type table;    file "constant/pistonMotion.dat"; }      // t dx dy dz per line
//
// The body's point that is at x0 at time 0 is at R(t) x0 + c(t) at time t,
// and moves at velocity(x, t) = dc/dt + W(t) x (x - c(t)) there. Before time
// 0 the body is at rest where it is at time 0. In 2D every motion stays in
// the x-y plane (a rotation is about z).
#include <Eigen/Geometry>
#include <memory>

#include "geometry/Solid.hpp"

namespace Spume {

using Mat3 = Eigen::Matrix<scalar, 3, 3>;

// x = R x0 + c.
struct RigidTransform {
  Mat3 R = Mat3::Identity();
  Vec3 c = Vec3::Zero();
  Vec3 operator()(const Vec3& x0) const { return R * x0 + c; }
  // x0 from x.
  Vec3 inverse(const Vec3& x) const { return R.transpose() * (x - c); }
};

class Motion {
 public:
  static constexpr const char* familyName = "motion";
  static constexpr const char* pluginName = "geometry";
  using Table = RunTimeSelectionTable<Motion, const Dictionary&, const GeometrySource&>;

  static std::unique_ptr<Motion> New(const Dictionary& dict, const GeometrySource& src);

  virtual ~Motion() = default;
  // Where the body is at time t, relative to where it is at time 0.
  virtual RigidTransform at(scalar t) const = 0;
  // Velocity of translation dc/dt and angular velocity W at time t.
  virtual Vec3 translationVelocity(scalar t) const = 0;
  virtual Vec3 angularVelocity(scalar t) const = 0;
  // The body's velocity field at time t, for many points at once.
  struct VelocityField {
    Vec3 V, W, c;
    Vec3 operator()(const Vec3& x) const { return V + W.cross(x - c); }
  };
  VelocityField velocityField(scalar t) const { return {translationVelocity(t), angularVelocity(t), at(t).c}; }
  // Velocity at time t of the body's point that is at x then.
  Vec3 velocity(const Vec3& x, scalar t) const { return velocityField(t)(x); }
};

// A rotation about a unit axis through origin by angle: x -> origin + Q (x - origin).
RigidTransform rotationAbout(const Vec3& origin, const Vec3& unitAxis, scalar angle);

}  // namespace Spume
