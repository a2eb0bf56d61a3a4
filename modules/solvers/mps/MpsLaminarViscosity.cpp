// viscosity laminar: the Newtonian viscous term with the Laplacian model of
// Koshizuka & Oka (1996), Tokura eq. 7c,
//   a_i = nu 2d / (lambda n0) sum_j w_L(r_ij) (u_j - u_i),
// nu from constant/physicalProperties. Wall particles take part with their
// own velocity (zero for a fixed wall: no slip); dummies do not. Explicit:
// dt <= 0.2 l0^2 / nu (Koshizuka & Oka 1996).
#include "MpsOptions.hpp"

namespace Spume {

class MpsLaminarViscosity final : public MpsViscosity {
 public:
  explicit MpsLaminarViscosity(const Dictionary&) {}
  void addAcceleration(const MpsContext& c, std::vector<Vec3>& a) const override {
    if (c.nu == 0) return;
    const auto& L = *c.list;
    const auto& w = *c.wL;
    const auto& U = *c.Uk;
    const auto& type = *c.type;
    const label fluid = c.fluid, dummy = c.dummy;
    const scalar k = c.nu * (2.0 * c.dim / (c.lambdaL * c.n0L));
    const std::size_t np = type.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      if (type[i] != fluid) continue;
      Vec3 lap = Vec3::Zero();
      for (std::size_t q = L.begin(i); q < L.end(i); ++q) {
        const label j = L.j[q];
        if (type[j] != dummy) lap += w[q] * (U[j] - U[i]);
      }
      a[i] += k * lap;
    }
  }
  scalar deltaTLimit(const MpsContext& c) const override {
    return c.nu > 0 ? 0.2 * c.l0 * c.l0 / c.nu : std::numeric_limits<scalar>::max();
  }
};

SPUME_REGISTER(MpsViscosity, MpsLaminarViscosity, "laminar",
               "Newtonian, nu of physicalProperties, Laplacian model (Koshizuka & Oka 1996, Tokura eq. 7c)")

}  // namespace Spume
