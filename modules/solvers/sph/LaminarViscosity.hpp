#pragma once
// viscosity laminar: the laminar viscous term of Morris, Fox & Zhu (1997, J.
// Comput. Phys. 136) with the kinematic viscosity nu of physicalProperties,
//   a_i += sum_j m_j (mu_i + mu_j) / (rho_i rho_j) x_ij . grad_i W_ij / (|x_ij|^2 + eta^2) u_ij,
// mu = rho nu. Walls take part with the velocity of the wall model (no slip
// for adami). Explicit: dt <= 0.125 h^2 / nu.
//
// eta (in h) only keeps the term finite as r -> 0 (x_ij . grad W / r^2 is
// finite there for these kernels); Morris et al.'s 0.1 h, the default,
// weakens the nearest pairs by eta^2 / (r^2 + eta^2): 2 % at r = l0, h = 1.5
// l0, which a Poiseuille flow shows as a profile 2 % too fast. 0.01 h takes
// that bias to 0.02 %.
#include <cmath>
#include <limits>

#include "SphOptions.hpp"
#include "SphViscousTerm.hpp"
#include "dictionary/Keyword.hpp"

namespace Spume {

class LaminarViscosity final : public SphViscosity {
 public:
  // Its name in the registry (LaminarViscosity.cpp) and in the fused evaluations.
  static constexpr const char* registeredName = "laminar";
  static inline const Keyword<scalar> etaKw{"eta", 0.1, "h", "the regularisation eta of 1 / (r^2 + eta^2)",
                                            Range::above(0, 1)};
  // eta^2 in h^2; the default as 0.01 exactly (0.1 * 0.1 is not, in double).
  explicit LaminarViscosity(const Dictionary& d) : eta2_(d.found(etaKw.name()) ? std::pow(etaKw.read(d), 2) : 0.01) {}
  static std::vector<KeywordInfo> keywords() { return {etaKw.info()}; }

  // The pair term (forEachPair), for this pass and for fused ones.
  struct Term : SphViscousTerm {
    using SphViscousTerm::SphViscousTerm;
    template <int D, class T>
    [[gnu::always_inline]] void pair(const SphSideT<T>& a, const SphSideT<T>& b, const SphPairT<T>& p, SphSumsT<T>& si,
                                     SphSumsT<T>& sj) const {
      // x_ij . grad_i W = f |x_ij|^2 (negative); symmetric in i and j, the
      // velocity difference antisymmetric. (rho_i + rho_j)/(rho_i rho_j).
      const T s = sphLane<T>(k) * (a.rho + b.rho) * a.invRho * b.invRho * p.f * p.r2 / (p.r2 + sphLane<T>(eta2));
      const T ux = s * (a.vx - b.vx), uy = s * (a.vy - b.vy);
      si.ax += ux;
      si.ay += uy;
      sj.ax -= ux;
      sj.ay -= uy;
      if constexpr (D == 3) {
        const T uz = s * (a.vz - b.vz);
        si.az += uz;
        sj.az -= uz;
      }
    }
  };
  Term term(const SphContext& c) const { return Term(c, c.mass * c.nu, eta2_); }
  void add(const SphContext& c, std::vector<Vec3>& a) const override {
    if (c.nu == 0) return;
    std::vector<scalar> none;
    forEachPair(c, SphSumsTo::add, a, none, term(c));
  }
  scalar deltaTLimit(const SphContext& c) const override {
    return c.nu > 0 ? 0.125 * c.h * c.h / c.nu : std::numeric_limits<scalar>::max();
  }

 private:
  scalar eta2_;
};

}  // namespace Spume
