// gradient corrected: the momentum-conserving gradient of Khayyer & Gotoh
// (2008, Coastal Eng. 55), antisymmetric in i and j:
//   grad p_i = (d/n0) sum_j ((p_i + p_j) - (pmin_i + pmin_j)) r_ij / |r_ij|^2 w_ij.
#include "MpsOptions.hpp"

namespace Spume {

class CorrectedGradient final : public MpsGradient {
 public:
  explicit CorrectedGradient(const Dictionary&) {}
  void gradient(const MpsContext& c, const std::vector<scalar>& p, std::vector<Vec3>& grad) const override {
    const auto& L = *c.list;
    const auto& w = *c.wG;
    const auto& type = *c.type;
    const std::size_t np = p.size();
    std::vector<scalar> pmin(np);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      scalar m = p[i];
      for (std::size_t k = L.begin(i); k < L.end(i); ++k)
        if (w[k] > 0 && type[L.j[k]] != c.dummy) m = std::min(m, p[L.j[k]]);
      pmin[i] = m;
    }
    grad.resize(np);
    const scalar scale = c.dim / c.n0G;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      grad[i].setZero();
      if (type[i] != c.fluid) continue;
      Vec3 g = Vec3::Zero();
      for (std::size_t k = L.begin(i); k < L.end(i); ++k) {
        const label j = L.j[k];
        const scalar r = L.dist[k];
        if (w[k] == 0 || r <= 0 || type[j] == c.dummy) continue;
        g += ((p[i] + p[j]) - (pmin[i] + pmin[j])) / (r * r) * w[k] * L.rij[k];
      }
      grad[i] = scale * g;
    }
  }
};

SPUME_REGISTER(MpsGradient, CorrectedGradient, "corrected", "momentum-conserving gradient (Khayyer & Gotoh 2008)")

}  // namespace Spume
