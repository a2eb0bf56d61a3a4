// densityDiffusion none: the plain continuity equation.
#include "SphOptions.hpp"

namespace Spume {

class NoDensityDiffusion final : public SphDensityDiffusion {
 public:
  explicit NoDensityDiffusion(const Dictionary&) {}
  void add(const SphContext&, std::vector<scalar>&) const override {}
};

SPUME_REGISTER(SphDensityDiffusion, NoDensityDiffusion, "none", "no density diffusion")

}  // namespace Spume
