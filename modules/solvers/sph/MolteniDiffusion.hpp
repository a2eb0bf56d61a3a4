#pragma once
// densityDiffusion molteni: delta-SPH (Molteni & Colagrossi 2009, Comput.
// Phys. Commun. 180), psi_ij = 2 (rho_j - rho_i) r_ij / |r_ij|^2. Damps the
// high-frequency pressure noise of the continuity equation; under gravity it
// also diffuses the hydrostatic density gradient, which fourtakas avoids.
#include "DensityDiffusionTerm.hpp"

namespace Spume {

class MolteniDiffusion final : public DeltaSphDiffusion<MolteniDiffusion> {
 public:
  // Its name in the registry (MolteniDiffusion.cpp) and in the fused evaluations.
  static constexpr const char* registeredName = "molteni";
  using DeltaSphDiffusion::DeltaSphDiffusion;
  using Term = DensityDiffusionTerm<false>;
  Term term(const SphContext& c) const { return Term(c, delta_, nullptr); }
};

}  // namespace Spume
