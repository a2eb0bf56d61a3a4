// gradient standard: eq. 11 with the local minimum pressure (Koshizuka & Oka
// 1996): grad p_i = (d/n0) sum_j (p_j - pmin_i) r_ij / |r_ij|^2 w_ij, over
// fluid and wall neighbours; subtracting the minimum keeps every pair
// repulsive, which is what stabilises the original method.
#include "LocalMinimumGradient.hpp"
#include "MpsOptions.hpp"

namespace Spume {

class StandardGradient final : public MpsGradient {
 public:
  explicit StandardGradient(const Dictionary&) {}
  void gradient(const MpsContext& c, const std::vector<scalar>& p, std::vector<Vec3>& grad) const override {
    localMinimumGradient(c, p, grad, [](scalar, scalar pj, scalar pmin) { return pj - pmin; });
  }
};

SPUME_REGISTER(MpsGradient, StandardGradient, "standard",
               "eq. 11 with the local minimum pressure (Koshizuka & Oka 1996)")

}  // namespace Spume
