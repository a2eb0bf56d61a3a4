#pragma once
// The fluid's pressure extrapolated to a point q of a wall at rest, the wall
// pressure of Adami, Hu & Adams 2012 (J. Comput. Phys. 231, 7057-7075,
// eq. 27):
//
//   p(q) = sum_f w_f (p_f + rho_f g . (q - x_f)) / sum_f w_f
//
// over the fluid particles f near q, with weights w_f of the caller's
// choosing. On a hydrostatic field each term is the pressure at q itself,
// whatever the weights. Shared by wallPressure and forces.
#include "core/types.hpp"

namespace Spume {

struct WallExtrapolation {
  scalar wSum = 0, wp = 0;
  // d = q - x_f
  void add(scalar w, scalar pf, scalar rhof, const Vec3& g, const Vec3& d) {
    wSum += w;
    wp += w * (pf + rhof * g.dot(d));
  }
  // Some fluid within reach of q.
  bool wet() const { return wSum > 0; }
  scalar pressure() const { return wSum > 0 ? wp / wSum : 0; }
};

}  // namespace Spume
