#pragma once
// The no-slip mirror both methods use for viscous terms at walls (SPH's
// adami boundary, MPS's laminar noSlip mirror; Adami, Hu & Adams 2012,
// J. Comput. Phys. 231, eq. 22-23): a wall particle w lends the viscous sums
// the fluid's velocity reflected at the wall,
//   u_w' = 2 u_s - ubar_f,   ubar_f = sum_f W_wf u_f / sum_f W_wf,
// with u_s the wall's velocity at the mirror point, halfway between w and
// the fluid's kernel centroid xbar_f = sum_f W_wf x_f / sum_f W_wf, so that a
// linear profile through the surface is continued into the wall.
//
// A wall particle's own velocity is its body's at x_w. For a wall in rigid
// motion with angular velocity Omega the body's velocity at the mirror point
// is u_w + Omega x (xbar_f - x_w) / 2. Without that term a turning rotor
// lends the velocity of a point l0 to 2 l0 inside itself: about omega l0
// short of the surface's, which slows the whole Taylor-Couette gap (at gap /
// 10, 9 % on the tangential profile, tests/unit/testMovingWalls.cpp).
//
// The field bodyAngularVelocityField holds Omega for the particles of bodies
// in rigid motion (constant/boundaries' movingWall sets it); a case without
// one has no such field and fixed or translating walls need none.
#include <Eigen/Geometry>

#include "core/types.hpp"

namespace Spume {

inline constexpr const char* bodyAngularVelocityField = "Omega";

// u_w' from the wall particle's velocity Uw, its body's angular velocity
// Omega, the offset xbar_f - x_w of the fluid's kernel centroid and the
// fluid's kernel average ubar_f.
inline Vec3 mirroredWallVelocity(const Vec3& Uw, const Vec3& Omega, const Vec3& toFluidCentroid,
                                 const Vec3& fluidMean) {
  return 2 * Uw + Omega.cross(toFluidCentroid) - fluidMean;
}

}  // namespace Spume
