#pragma once
// densityDiffusion fourtakas: delta-SPH on the dynamic density (Fourtakas,
// Dominguez, Vacondio & Rogers 2019, Comput. Fluids 190): the hydrostatic
// density difference of the pair, rho^H_j - rho^H_i with
//   rho^H = rho0 (1 + rho0 g . (x - x_top) / B)^(1/gamma)
// (the inverse Tait equation of the hydrostatic pressure below the highest
// fluid particle x_top), is taken out of rho_j - rho_i, so a fluid at rest
// feels no diffusion and keeps its hydrostatic pressure.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "DensityDiffusionTerm.hpp"
#include "core/simd.hpp"

namespace Spume {

class FourtakasDiffusion final : public DeltaSphDiffusion<FourtakasDiffusion> {
 public:
  // Its name in the registry (FourtakasDiffusion.cpp) and in the fused evaluations.
  static constexpr const char* registeredName = "fourtakas";
  using DeltaSphDiffusion::DeltaSphDiffusion;
  using Term = DensityDiffusionTerm<true>;
  // The hydrostatic density of each particle below the highest fluid
  // particle: one power per particle, not per pair.
  Term term(const SphContext& c) const {
    if (c.image)
      for (int k = 0; k < 3; ++k)
        if (c.image->L[k] != 0 && c.g[k] != 0)
          throw FatalError(std::string("densityDiffusion fourtakas: gravity along the periodic direction ") + "xyz"[k] +
                           ": the hydrostatic density would jump at the periodic face (use molteni, or drive the "
                           "flow with constant/physicalProperties bodyForces)");
    const auto& x = *c.x;
    const std::size_t np = x.size();
    const Vec3 g = c.g;
    // The highest and the lowest fluid particle along -g.
    const scalar top = c.fluidTop, bottom = c.fluidBottom;
    const scalar k = c.rho0 / c.B, invGamma = 1 / c.gamma;
    rhoH_.resize(np);
    const scalar rho0 = c.rho0;
    const label* type = c.type->data();
    const label fluid = c.fluid;
    const scalar gx = g.x(), gy = g.y(), gz = g.z();
    const scalar* xs = x.data()->data();
    // (1 + e)^(1/gamma), e = k g . (x - x_top) in [k g . (x_bottom - x_top), 0]:
    // by its binomial series to e^9 when |e| <= 0.02 for every particle (the
    // usual case: e = gamma g depth / c0^2; the first term left out is below
    // 0.02^10 = 1e-17), in one branch-free loop that vectorises; with
    // std::pow otherwise (a power per particle and evaluation costs about 7%
    // of a step).
    if (!(k * (top - bottom) <= 0.02)) {
#pragma omp parallel
      c.forThreadRanges(np, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t i = lo; i < hi; ++i) {
          const scalar e = k * (gx * xs[3 * i] + gy * xs[3 * i + 1] + gz * xs[3 * i + 2] + top);
          rhoH_[i] = type[i] == fluid ? rho0 * std::pow(1 + e > 0 ? 1 + e : 0, invGamma) : rho0;
        }
      });
      return Term(c, delta_, rhoH_.data());
    }
    Series s{{}, k, top, gx, gy, gz, rho0, xs, type, fluid, rhoH_.data()};
    s.binomial[0] = 1;
    for (int n = 1; n < 10; ++n) s.binomial[n] = s.binomial[n - 1] * (invGamma - (n - 1)) / n;
    const bool avx512 = useAvx512();
#pragma omp parallel
    {
      // The thread's ranges, in AVX-512 where the CPU has it (eight
      // particles a vector).
      c.forThreadRanges(np, [&](std::size_t lo, std::size_t hi) {
        if (avx512)
          s.rangeAvx512(lo, hi);
        else
          s.range(lo, hi);
      });
    }
    return Term(c, delta_, rhoH_.data());
  }

 private:
  // The series for particles [lo, hi); walls take rho0 (fluid pairs only).
  struct Series {
    std::array<scalar, 10> binomial;
    scalar k, top, gx, gy, gz, rho0;
    const scalar* xs;
    const label* type;
    label fluid;
    scalar* out;
    [[gnu::always_inline]] void range(std::size_t lo, std::size_t hi) const {
      for (std::size_t i = lo; i < hi; ++i) {
        const scalar e = k * (gx * xs[3 * i] + gy * xs[3 * i + 1] + gz * xs[3 * i + 2] + top);
        scalar sum = binomial[9];
        for (int n = 8; n >= 0; --n) sum = sum * e + binomial[n];
        out[i] = type[i] == fluid ? rho0 * sum : rho0;
      }
    }
    SPUME_AVX512_TARGET void rangeAvx512(std::size_t lo, std::size_t hi) const { range(lo, hi); }
  };

  mutable std::vector<scalar> rhoH_;
};

}  // namespace Spume
