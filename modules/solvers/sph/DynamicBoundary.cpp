// boundary dynamic: dynamic boundary particles (Crespo, Gomez-Gesteira &
// Dalrymple 2007, CMC 5; the DualSPHysics default). Wall and dummy particles
// carry a density from the continuity equation with their fluid neighbours
// and a pressure from the equation of state, and do not move. Their density
// is kept at or above rho0, as DualSPHysics does, so that walls never attract
// the fluid.
#include "SphOptions.hpp"

namespace Spume {

class DynamicBoundary final : public SphBoundary {
 public:
  explicit DynamicBoundary(const Dictionary&) {}
  bool evolvesDensity() const override { return true; }
  // Walls at rest with their own (zero) velocity in the viscous terms.
  bool viscousVelocityIsVelocity() const override { return true; }
  bool updatesEachParticleAlone() const override { return true; }
  void update(const SphContext& c, std::vector<scalar>& rho, std::vector<scalar>& p,
              std::vector<Vec3>&) const override {
    const std::size_t np = rho.size();
#pragma omp parallel
    c.forThreadRanges(np, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t i = lo; i < hi; ++i) {
        if (c.isFluid(i)) continue;
        if (rho[i] < c.rho0) rho[i] = c.rho0;
        p[i] = c.pressure(rho[i]);
      }
    });
  }
};

SPUME_REGISTER(SphBoundary, DynamicBoundary, "dynamic",
               "dynamic boundary particles: density from continuity, fixed (Crespo et al. 2007)")

}  // namespace Spume
