#pragma once
// The start of the linear and rotating motions: from rest to full speed by
// a linear ramp over rampTime T (0: at once). rate(t) is the fraction of
// the speed at time t (t / T during the ramp, then 1; 0 before time 0),
// distance(t) its integral from time 0 (t^2 / (2T), then t - T/2).
#include "core/types.hpp"

namespace Spume {

struct LinearRamp {
  scalar T = 0;
  scalar rate(scalar t) const {
    if (t <= 0) return 0;
    return T > 0 && t < T ? t / T : 1;
  }
  scalar distance(scalar t) const {
    if (t <= 0) return 0;
    return T > 0 && t < T ? 0.5 * t * t / T : t - 0.5 * T;
  }
};

}  // namespace Spume
