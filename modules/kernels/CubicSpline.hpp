#pragma once
// Cubic B-spline kernel as in LS-DYNA's SPH (Monaghan & Lattanzio 1985;
// Tokura eq. 8), q = r/h, support 2h:
//   w = sigma (1 - 3/2 q^2 + 3/4 q^3)  for 0 <= q <= 1,
//   w = sigma/4 (2 - q)^3              for 1 < q <= 2,
// sigma = 10 / (7 pi h^2) in 2D, 1 / (pi h^3) in 3D.
#include "numerics/Kernel.hpp"

namespace Spume {

class CubicSpline final : public KernelBase<CubicSpline> {
 public:
  CubicSpline(const Dictionary& dict, int dimension, scalar l0);
  static std::vector<KeywordInfo> keywords();

  scalar wImpl(scalar r) const {
    const scalar q = r * invH_;
    if (q < 1) return sigma_ * (1 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2) return 0.25 * sigma_ * (2 - q) * (2 - q) * (2 - q);
    return 0;
  }
  scalar dwdrImpl(scalar r) const {
    const scalar q = r * invH_;
    if (q < 1) return sigma_ * invH_ * (-3 * q + 2.25 * q * q);
    if (q < 2) return -0.75 * sigma_ * invH_ * (2 - q) * (2 - q);
    return 0;
  }

 private:
  scalar invH_, sigma_;
};

}  // namespace Spume
