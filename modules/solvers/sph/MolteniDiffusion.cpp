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
  void add(const SphContext& c, std::vector<scalar>& drho) const override {
    addDensityDiffusion(c, delta_, drho, [](std::size_t, label) { return 0.0; });
  }

 private:
  scalar delta_;
};

SPUME_REGISTER(SphDensityDiffusion, MolteniDiffusion, "molteni", "delta-SPH (Molteni & Colagrossi 2009)")

}  // namespace Spume
