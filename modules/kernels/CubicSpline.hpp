#pragma once
// Cubic B-spline kernel as in LS-DYNA's SPH (Monaghan & Lattanzio 1985;
// Tokura eq. 8), q = r/h, support 2h:
//   w = sigma (1 - 3/2 q^2 + 3/4 q^3)  for 0 <= q <= 1,
//   w = sigma/4 (2 - q)^3              for 1 < q <= 2,
// sigma = 10 / (7 pi h^2) in 2D, 1 / (pi h^3) in 3D.
#include <algorithm>
#include <cmath>
#include <limits>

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
  //   w = sigma (a^3/4 - b^3),
  //   w'/r = sigma/h^2 (-3 + 9/4 q) for q < 1, -3/4 sigma/h^2 a^2 / q beyond
  // (selected per lane: the single difference (3 b^2 - 3/4 a^2)/q loses
  // digits as q goes to 0, most in single precision); at q = 0, f is its
  // limit -3 sigma/h^2. An AVX-512 build of it runs where the CPU has that
  // (core/simd.hpp).
  template <class T>
  [[gnu::always_inline]] void rowValues(const T* r2, std::size_t n, T* w, T* f) const {
    const T invH = T(invH_), sigma = T(sigma_), cf = T(sigma_ * invH_ * invH_), half = T(0.5), one = T(1), two = T(2);
    const T tiny = std::numeric_limits<T>::min();  // q is never 0 where it divides
    if (w) {
#pragma omp simd
      for (std::size_t k = 0; k < n; ++k) {
        const T q = std::sqrt(r2[k]) * invH, ta = two - q, tb = one - q;
        const T a = half * (ta + std::fabs(ta)), b = half * (tb + std::fabs(tb));
        w[k] = sigma * (T(0.25) * a * a * a - b * b * b);
      }
    }
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) {
      const T q = std::sqrt(r2[k]) * invH, ta = two - q, a = half * (ta + std::fabs(ta));
      const T inner = T(-3) + T(2.25) * q, outer = T(-0.75) * a * a / std::max(q, tiny);
      f[k] = cf * (q < one ? inner : outer);
    }
  }

 private:
  scalar invH_, sigma_;
};

}  // namespace Spume
