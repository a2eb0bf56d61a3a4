// laplacian standard: eq. 7c, <lap phi>_i = (2d / (lambda n0)) sum_j (phi_j - phi_i) w_ij.
#include "MpsOptions.hpp"

namespace Spume {

class StandardLaplacian final : public MpsLaplacian {
 public:
  explicit StandardLaplacian(const Dictionary&) {}
  void coefficients(const MpsContext& c, std::vector<scalar>& a) const override {
    const auto& w = *c.wL;
    a.resize(w.size());
    const scalar scale = 2.0 * c.dim / (c.lambdaL * c.n0L);
    const std::size_t n = w.size();
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) a[k] = scale * w[k];
  }
};

SPUME_REGISTER(MpsLaplacian, StandardLaplacian, "standard", "2d/(lambda n0) sum (phi_j - phi_i) w (eq. 7c)")

}  // namespace Spume
