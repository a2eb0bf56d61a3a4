#pragma once
// Cubic B-spline kernel as in LS-DYNA's SPH (Monaghan & Lattanzio 1985;
// Tokura eq. 8), q = r/h, support 2h:
//   w = sigma (1 - 3/2 q^2 + 3/4 q^3)  for 0 <= q <= 1,
//   w = sigma/4 (2 - q)^3              for 1 < q <= 2,
// sigma = 10 / (7 pi h^2) in 2D, 1 / (pi h^3) in 3D.
#include <algorithm>
#include <cmath>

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
  // The row call without branches, so that the compiler vectorises it:
  // with a = max(2 - q, 0) and b = max(1 - q, 0) (each as (t + |t|)/2),
  //   w = sigma (a^3/4 - b^3),  w'/r = sigma/h^2 (3 b^2 - 3/4 a^2) / q;
  // at q = 0 the numerator is exactly 0 and q is replaced by a tiny number,
  // so f = 0 there. An AVX-512 build of it runs where the CPU has that
  // (core/simd.hpp).
  [[gnu::always_inline]] void rowValues(const scalar* r2, std::size_t n, scalar* w, scalar* f) const {
    const scalar invH = invH_, sigma = sigma_, cf = sigma_ * invH_ * invH_;
    if (w) {
#pragma omp simd
      for (std::size_t k = 0; k < n; ++k) {
        const scalar q = std::sqrt(r2[k]) * invH, ta = 2 - q, tb = 1 - q;
        const scalar a = 0.5 * (ta + std::fabs(ta)), b = 0.5 * (tb + std::fabs(tb));
        w[k] = sigma * (0.25 * a * a * a - b * b * b);
      }
    }
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) {
      const scalar q = std::sqrt(r2[k]) * invH, ta = 2 - q, tb = 1 - q;
      const scalar a = 0.5 * (ta + std::fabs(ta)), b = 0.5 * (tb + std::fabs(tb));
      f[k] = cf * (3 * b * b - 0.75 * a * a) / std::max(q, scalar(1e-300));
    }
  }

 private:
  scalar invH_, sigma_;
};

}  // namespace Spume
