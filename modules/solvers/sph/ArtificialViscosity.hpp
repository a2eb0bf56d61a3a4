#pragma once
// viscosity artificial: Monaghan's artificial viscosity (Monaghan 1992, Annu.
// Rev. Astron. Astrophys. 30), on approaching pairs only,
//   a_i -= sum_j m_j Pi_ij grad_i W_ij,  Pi_ij = -alpha c0 mu_ij / rho_ij,
//   mu_ij = h u_ij . x_ij / (|x_ij|^2 + 0.01 h^2)  when u_ij . x_ij < 0,
// u_ij = u_i - u_j, x_ij = x_i - x_j, rho_ij the mean density. Boundary
// particles take part with the velocity of the wall model.
#include <type_traits>

#include "SphOptions.hpp"
#include "SphViscousTerm.hpp"
#include "dictionary/Keyword.hpp"

namespace Spume {

class ArtificialViscosity final : public SphViscosity {
 public:
  // Its name in the registry (ArtificialViscosity.cpp) and in the fused evaluations.
  static constexpr const char* registeredName = "artificial";
  static inline const Keyword<scalar> alpha{
      "alpha", 0.02, "-", "artificial viscosity coefficient (0.01 to 0.1 for water)", Range::closed(0, 1)};
  explicit ArtificialViscosity(const Dictionary& d) : alpha_(alpha.read(d)) {}
  static std::vector<KeywordInfo> keywords() { return {alpha.info()}; }

  // The pair term (forEachPair), for this pass and for fused ones.
  struct Term : SphViscousTerm {
    using SphViscousTerm::SphViscousTerm;
    template <int D, class T>
    [[gnu::always_inline]] void pair(const SphSideT<T>& a, const SphSideT<T>& b, const SphPairT<T>& p, SphSumsT<T>& si,
                                     SphSumsT<T>& sj) const {
      T vr = (a.vx - b.vx) * p.dx + (a.vy - b.vy) * p.dy;
      if constexpr (D == 3) vr += (a.vz - b.vz) * p.dz;
      // Approaching pairs only; -m Pi grad W with Pi = -alpha c0 h mu / rho_ij,
      // rho_ij = (rho_i + rho_j)/2. The same for j, with x_ji = -x_ij. One
      // pair at a time, a receding pair skips its division; in SIMD lanes
      // it is masked.
      const T zero{};
      if constexpr (std::is_same_v<T, scalar>)
        if (vr >= 0) return;
      const T s =
          sphSelect(vr < zero, T(sphLane<T>(k) * vr * p.f / ((p.r2 + sphLane<T>(eta2)) * (a.rho + b.rho))), zero);
      si.ax += s * p.dx;
      si.ay += s * p.dy;
      sj.ax -= s * p.dx;
      sj.ay -= s * p.dy;
      if constexpr (D == 3) {
        si.az += s * p.dz;
        sj.az -= s * p.dz;
      }
    }
  };
  Term term(const SphContext& c) const { return Term(c, 2 * alpha_ * c.c0 * c.h * c.mass); }
  void add(const SphContext& c, std::vector<Vec3>& a) const override {
    if (alpha_ == 0) return;
    std::vector<scalar> none;
    forEachPair(c, SphSumsTo::add, a, none, term(c));
  }

 private:
  scalar alpha_;
};

}  // namespace Spume
