#pragma once
// Quintic spline kernel (Morris, Fox & Zhu 1997, J. Comput. Phys. 136),
// q = r/h, support 3h:
//   w = sigma [(3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5], each term only while positive,
// sigma = 7 / (478 pi h^2) in 2D, 3 / (359 pi h^3) in 3D.
#include "numerics/Kernel.hpp"

namespace Spume {

class QuinticSpline final : public KernelBase<QuinticSpline> {
 public:
  QuinticSpline(const Dictionary& dict, int dimension, scalar l0);
  static std::vector<KeywordInfo> keywords();

  scalar wImpl(scalar r) const {
    const scalar q = r * invH_;
    if (q >= 3) return 0;
    scalar s = p5(3 - q);
    if (q < 2) s -= 6 * p5(2 - q);
    if (q < 1) s += 15 * p5(1 - q);
    return sigma_ * s;
  }
  scalar dwdrImpl(scalar r) const {
    const scalar q = r * invH_;
    if (q >= 3) return 0;
    scalar s = -5 * p4(3 - q);
    if (q < 2) s += 30 * p4(2 - q);
    if (q < 1) s -= 75 * p4(1 - q);
    return sigma_ * invH_ * s;
  }

 private:
  static scalar p4(scalar a) { return a * a * a * a; }
  static scalar p5(scalar a) { return a * a * a * a * a; }
  scalar invH_, sigma_;
};

}  // namespace Spume
