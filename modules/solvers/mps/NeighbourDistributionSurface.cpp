// freeSurface neighbourDistribution: the number-density test, plus an
// auxiliary test on how one-sided the neighbours are, which catches particles
// near a surface whose number density is still above beta n0 (after Khayyer,
// Gotoh & Shao 2009, Appl. Ocean Res. 31 and Tsukamoto et al. 2011):
//   F_i = |sum_j w_ij r_ij / |r_ij|| / n0,  surface when F_i > threshold.
// F is 0 inside a uniform fluid and about 0.28 at a flat surface on the
// square lattice with re = 2.1; the default threshold is 0.2.
#include "MpsOptions.hpp"

namespace Spume {

class NeighbourDistributionSurface final : public MpsFreeSurface {
 public:
  explicit NeighbourDistributionSurface(const Dictionary& d)
      : beta_(d.getOrDefault<scalar>("beta", 0.97)), threshold_(d.getOrDefault<scalar>("threshold", 0.2)) {}
  static std::vector<KeywordInfo> keywords() {
    return {{"beta", "0.97", "-", "surface when n < beta n0"},
            {"threshold", "0.2", "-", "also surface when |sum w r/|r|| / n0 exceeds this"}};
  }
  void detect(const MpsContext& c, std::vector<label>& surface) const override {
    const auto& n = *c.n;
    const auto& L = *c.list;
    const auto& w = *c.wN;
    const std::size_t np = n.size();
    surface.resize(np);
    const scalar limit = beta_ * c.n0N;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      if (n[i] < limit) {
        surface[i] = 1;
        continue;
      }
      Vec3 f = Vec3::Zero();
      for (std::size_t k = L.begin(i); k < L.end(i); ++k)
        if (L.dist[k] > 0) f += w[k] / L.dist[k] * L.rij[k];
      surface[i] = f.norm() / c.n0N > threshold_;
    }
  }

 private:
  scalar beta_, threshold_;
};

SPUME_REGISTER(MpsFreeSurface, NeighbourDistributionSurface, "neighbourDistribution",
               "n < beta n0, or one-sided neighbours (after Khayyer et al. 2009)")

}  // namespace Spume
