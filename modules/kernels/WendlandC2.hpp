#pragma once
// Wendland C2 kernel (Wendland 1995, Adv. Comput. Math. 4), q = r/h, support 2h:
//   w = sigma (1 - q/2)^4 (2q + 1),
// sigma = 7 / (4 pi h^2) in 2D, 21 / (16 pi h^3) in 3D. No pairing
// instability; recommended for water (DualSPHysics' default).
#include <algorithm>
#include <cmath>

#include "numerics/Kernel.hpp"

namespace Spume {

class WendlandC2 final : public KernelBase<WendlandC2> {
 public:
  WendlandC2(const Dictionary& dict, int dimension, scalar l0);
  static std::vector<KeywordInfo> keywords();

  scalar wImpl(scalar r) const {
    const scalar q = r * invH_;
    if (q >= 2) return 0;
    const scalar a = 1 - 0.5 * q;
    return sigma_ * a * a * a * a * (2 * q + 1);
  }
  scalar dwdrImpl(scalar r) const {
    const scalar q = r * invH_;
    if (q >= 2) return 0;
    const scalar a = 1 - 0.5 * q;
    return -5 * sigma_ * invH_ * q * a * a * a;
  }
  // w'(r)/r without a division: the q of w' cancels the r.
  scalar fImpl(scalar r) const {
    const scalar q = r * invH_;
    if (q >= 2) return 0;
    const scalar a = 1 - 0.5 * q;
    return -5 * sigma_ * invH_ * invH_ * a * a * a;
  }
  // The row call without branches, so that the compiler vectorises it (the
  // pair loops of wcsph spend their kernel time here): a = max(1 - q/2, 0) as
  // (t + |t|)/2, exact; at r = 0, f is its limit -5 sigma/h^2. An AVX-512
  // build of it runs where the CPU has that (core/simd.hpp).
  template <class T>
  [[gnu::always_inline]] void rowValues(const T* r2, std::size_t n, T* w, T* f) const {
    const T cf = T(-5 * sigma_ * invH_ * invH_), invH = T(invH_), sigma = T(sigma_), half = T(0.5), one = T(1);
    if (w) {
#pragma omp simd
      for (std::size_t k = 0; k < n; ++k) {
        const T q = std::sqrt(r2[k]) * invH, t = one - half * q, a = half * (t + std::fabs(t)), a2 = a * a;
        w[k] = sigma * a2 * a2 * (T(2) * q + one);
      }
    }
#pragma omp simd
    for (std::size_t k = 0; k < n; ++k) {
      const T q = std::sqrt(r2[k]) * invH, t = one - half * q, a = half * (t + std::fabs(t));
      f[k] = cf * a * a * a;
    }
  }

 private:
  scalar invH_, sigma_;
};

}  // namespace Spume
