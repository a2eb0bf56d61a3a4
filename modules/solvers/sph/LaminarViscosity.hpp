#pragma once
// viscosity laminar: the laminar viscous term of Morris, Fox & Zhu (1997, J.
// Comput. Phys. 136) with the kinematic viscosity nu of physicalProperties,
//   a_i += sum_j m_j (mu_i + mu_j) / (rho_i rho_j) x_ij . grad_i W_ij / (|x_ij|^2 + 0.01 h^2) u_ij,
// mu = rho nu. Walls take part with the velocity of the wall model (no slip
// for adami). Explicit: dt <= 0.125 h^2 / nu.
#include <limits>

#include "SphOptions.hpp"
#include "SphViscousTerm.hpp"

namespace Spume {

class LaminarViscosity final : public SphViscosity {
 public:
  explicit LaminarViscosity(const Dictionary&) {}

  // The pair term (forEachPair), for this pass and for fused ones.
  struct Term : SphViscousTerm {
    using SphViscousTerm::SphViscousTerm;
    template <int D>
    void pair(const I& a, const SphPair& p, SphSums& si, SphSums& sj) const {
      const label j = p.j;
      // x_ij . grad_i W = f |x_ij|^2 (negative); symmetric in i and j, the
      // velocity difference antisymmetric.
      const scalar s = k * (a.rho + rho[j]) / (a.rho * rho[j]) * p.f * p.r2 / (p.r2 + eta2);
      const scalar ux = s * (a.ux - Uv[3 * j]), uy = s * (a.uy - Uv[3 * j + 1]);
      si.ax += ux;
      si.ay += uy;
      sj.ax -= ux;
      sj.ay -= uy;
      if constexpr (D == 3) {
        const scalar uz = s * (a.uz - Uv[3 * j + 2]);
        si.az += uz;
        sj.az -= uz;
      }
    }
  };
  Term term(const SphContext& c) const { return Term(c, c.mass * c.nu); }
  void add(const SphContext& c, std::vector<Vec3>& a) const override {
    if (c.nu == 0) return;
    std::vector<scalar> none;
    forEachPair(c, SphSumsTo::add, a, none, term(c));
  }
  scalar deltaTLimit(const SphContext& c) const override {
    return c.nu > 0 ? 0.125 * c.h * c.h / c.nu : std::numeric_limits<scalar>::max();
  }
};

}  // namespace Spume
