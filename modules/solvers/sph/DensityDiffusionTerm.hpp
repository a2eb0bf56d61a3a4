#pragma once
// The delta-SPH diffusive term shared by the molteni and fourtakas models:
//   drho_i += delta h c0 sum_j psi_ij . grad_i W_ij m_j / rho_j,
//   psi_ij = 2 (rho_j - rho_i - (rhoH_j - rhoH_i)) r_ij / (|r_ij|^2 + 0.01 h^2),
// over fluid neighbours only (boundary densities are a wall model's business).
// rhoH_j - rhoH_i is the part of rho_j - rho_i that gravity alone explains
// (none for Molteni & Colagrossi: rhoH null).
#include "SphOptions.hpp"
#include "SphPairLoop.hpp"
#include "dictionary/Keyword.hpp"

namespace Spume {

// The pair term (forEachPair); Hydrostatic: rhoH is given. In the units of
// the sums (drho/dt over m rho_i) the term is antisymmetric:
//   r_i += 2 delta h c0 (rho_i - rho_j + rhoH_j - rhoH_i) f r^2 / (rho_i rho_j (r^2 + 0.01 h^2)),
// r_j the opposite.
template <bool Hydrostatic>
struct DensityDiffusionTerm {
  scalar coeff, eta2;
  const scalar* rhoH;  // per particle (forEachPair gathers it into SphSide::rhoH)
  DensityDiffusionTerm(const SphContext& c, scalar delta, const scalar* hydrostatic)
      : coeff(2 * delta * c.h * c.c0), eta2(0.01 * c.h * c.h), rhoH(hydrostatic) {}
  template <int D, class T>
  [[gnu::always_inline]] void pair(const SphSideT<T>& a, const SphSideT<T>& b, const SphPairT<T>& p, SphSumsT<T>& si,
                                   SphSumsT<T>& sj) const {
    // rho_j - rho_i - (rhoH_j - rhoH_i) as the difference of rho - rhoH
    // (SphSide::rhoE; rhoH = rho0 without Hydrostatic): in double the same
    // number (every difference of two densities within a factor two of each
    // other is exact), in single precision far more accurate.
    const T d = b.rhoE - a.rhoE;
    // r_ij . grad_i W = -f |x_ij|^2 (positive); fluid pairs only (the
    // fluid flags are 1 or 0: no branch).
    const T t =
        sphLane<T>(coeff) * d * p.f * p.r2 * a.invRho * b.invRho / (p.r2 + sphLane<T>(eta2)) * (a.fluid * b.fluid);
    si.r -= t;
    sj.r += t;
  }
};

// The delta-SPH models (molteni, fourtakas): the coefficient delta and their
// own pass; Derived gives term(c), the pair term above.
template <class Derived>
class DeltaSphDiffusion : public SphDensityDiffusion {
 public:
  static inline const Keyword<scalar> delta{"delta", 0.1, "-", "diffusion coefficient", Range::closed(0, 1)};
  explicit DeltaSphDiffusion(const Dictionary& d) : delta_(delta.read(d)) {}
  static std::vector<KeywordInfo> keywords() { return {delta.info()}; }
  void add(const SphContext& c, std::vector<scalar>& drho) const override {
    if (delta_ == 0) return;
    std::vector<Vec3> none;
    forEachPair(c, SphSumsTo::add, none, drho, static_cast<const Derived&>(*this).term(c));
  }

 protected:
  scalar delta_;
};

}  // namespace Spume
