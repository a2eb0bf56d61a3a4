#pragma once
// densityDiffusion fourtakas: delta-SPH on the dynamic density (Fourtakas,
// Dominguez, Vacondio & Rogers 2019, Comput. Fluids 190): the hydrostatic
// density difference of the pair, rho^H_j - rho^H_i with
//   rho^H = rho0 (1 + rho0 g . (x - x_top) / B)^(1/gamma)
// (the inverse Tait equation of the hydrostatic pressure below the highest
// fluid particle x_top), is taken out of rho_j - rho_i, so a fluid at rest
// feels no diffusion and keeps its hydrostatic pressure.
#include <algorithm>
#include <cmath>
#include <limits>

#include "DensityDiffusionTerm.hpp"

namespace Spume {

class FourtakasDiffusion final : public SphDensityDiffusion {
 public:
  explicit FourtakasDiffusion(const Dictionary& d) : delta_(densityDiffusionDelta(d)) {}
  static std::vector<KeywordInfo> keywords() { return {{"delta", "0.1", "-", "diffusion coefficient"}}; }
  using Term = DensityDiffusionTerm<true>;
  // The hydrostatic density of each particle below the highest fluid
  // particle: one power per particle, not per pair.
  Term term(const SphContext& c) const {
    const auto& x = *c.x;
    const std::size_t np = x.size();
    const Vec3 g = c.g;
    scalar top = -std::numeric_limits<scalar>::max();
#pragma omp parallel for schedule(static) reduction(max : top)
    for (std::size_t i = 0; i < np; ++i)
      if (c.isFluid(i)) top = std::max(top, -g.dot(x[i]));
    const scalar k = c.rho0 / c.B, invGamma = 1 / c.gamma;
    rhoH_.resize(np);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      // Fluid pairs only: walls need none (and no power).
      const scalar s = 1 + k * (g.dot(x[i]) + top);
      rhoH_[i] = c.isFluid(i) ? c.rho0 * std::pow(s > 0 ? s : 0, invGamma) : c.rho0;
    }
    return Term(c, delta_, rhoH_.data());
  }
  void add(const SphContext& c, std::vector<scalar>& drho) const override {
    if (delta_ == 0) return;
    std::vector<Vec3> none;
    forEachPair(c, SphSumsTo::add, none, drho, term(c));
  }

 private:
  scalar delta_;
  mutable std::vector<scalar> rhoH_;
};

}  // namespace Spume
