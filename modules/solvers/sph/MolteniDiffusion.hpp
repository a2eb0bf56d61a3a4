#pragma once
// densityDiffusion molteni: delta-SPH (Molteni & Colagrossi 2009, Comput.
// Phys. Commun. 180), psi_ij = 2 (rho_j - rho_i) r_ij / |r_ij|^2. Damps the
// high-frequency pressure noise of the continuity equation; under gravity it
// also diffuses the hydrostatic density gradient, which fourtakas avoids.
#include "DensityDiffusionTerm.hpp"

namespace Spume {

class MolteniDiffusion final : public SphDensityDiffusion {
 public:
  explicit MolteniDiffusion(const Dictionary& d) : delta_(densityDiffusionDelta(d)) {}
  static std::vector<KeywordInfo> keywords() { return {{"delta", "0.1", "-", "diffusion coefficient"}}; }
  using Term = DensityDiffusionTerm<false>;
  Term term(const SphContext& c) const { return Term(c, delta_, nullptr); }
  void add(const SphContext& c, std::vector<scalar>& drho) const override {
    if (delta_ == 0) return;
    std::vector<Vec3> none;
    forEachPair(c, SphSumsTo::add, none, drho, term(c));
  }

 private:
  scalar delta_;
};

}  // namespace Spume
