// gradient corrected: the symmetric pressure sum of Khayyer & Gotoh (2008,
// Coastal Eng. 55), which makes the pair forces nearly antisymmetric
// (momentum conserving), with i's local minimum pressure as the reference:
//   grad p_i = (d/n0) sum_j (p_i + p_j - 2 pmin_i) r_ij / |r_ij|^2 w_ij.
// Taking the neighbours' own minima (pmin_i + pmin_j) instead would make the
// gradient of a linear field vanish on a regular lattice (the minima shift
// with the field), which the unit test of this operator rules out.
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
        g += (p[i] + p[j] - 2 * pmin[i]) / (r * r) * w[k] * L.rij[k];
      }
      grad[i] = scale * g;
    }
  }
};

SPUME_REGISTER(MpsGradient, CorrectedGradient, "corrected", "momentum-conserving gradient (Khayyer & Gotoh 2008)")

}  // namespace Spume
