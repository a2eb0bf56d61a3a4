// freeSurface neighbourDistribution: the number-density test, confirmed by
// how one-sided the neighbours are, after the "assessment of free surface
// based on nearly symmetric arrangement" (ASA) of Khayyer, Gotoh & Shao
// (2009, Appl. Ocean Res. 31): a particle with n < beta n0 is on the surface
// only if its neighbours are not nearly symmetric,
//   F_i = |sum_j w_ij r_ij / |r_ij|| / n0 > threshold,
// or if its number density is so low (n < betaSplash n0) that it is a splash
// or a thin jet whatever its arrangement. In a disordered interior n dips
// below 0.97 n0 while F stays small; flagging those particles puts p = 0
// inside the liquid, the main source of the pressure noise in a tank at rest
// (tutorials/mps/hydrostatic2D: instantaneous bottom error 47% with the
// plain test, see the closing note of issue 3).
// On the square lattice with re = 2.1: F = 0 inside, 0.28 at a flat surface,
// 0.17 for a particle missing one nearest neighbour; a disordered interior
// gives F of a few hundredths. The default threshold 0.1 lies between.
#include "MpsOptions.hpp"
#include "dictionary/Keyword.hpp"

namespace Spume {

class NeighbourDistributionSurface final : public MpsFreeSurface {
 public:
  static inline const Keyword<scalar> beta{"beta", 0.97, "-", "candidate surface particle when n < beta n0",
                                           Range::open(0, 1)};
  static inline const Keyword<scalar> threshold{
      "threshold", 0.1, "-", "a candidate is on the surface when |sum w r/|r|| / n0 exceeds this", Range::above(0, 1)};
  static inline const Keyword<scalar> betaSplash{
      "betaSplash", 0.8, "-", "surface whatever the arrangement when n < betaSplash n0 (at most beta)",
      Range::closed(0, 1)};
  explicit NeighbourDistributionSurface(const Dictionary& d)
      : beta_(beta.read(d)), betaSplash_(betaSplash.read(d)), threshold_(threshold.read(d)) {
    if (betaSplash_ > beta_)
      throw FatalIOError("freeSurface: betaSplash must not exceed beta",
                         d.found("betaSplash") ? d.lookupEntry("betaSplash") : d.lookupEntry("beta"));
  }
  static std::vector<KeywordInfo> keywords() { return {beta.info(), threshold.info(), betaSplash.info()}; }
  void detect(const MpsContext& c, std::vector<label>& surface) const override {
    const auto& n = *c.n;
    const auto& L = *c.list;
    const auto& w = *c.wN;
    const std::size_t np = n.size();
    surface.resize(np);
    const scalar limit = beta_ * c.n0N, splash = betaSplash_ * c.n0N;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      if (n[i] >= limit || n[i] < splash) {
        surface[i] = n[i] < splash;
        continue;
      }
      Vec3 f = Vec3::Zero();
      for (std::size_t k = L.begin(i); k < L.end(i); ++k)
        if (L.dist[k] > 0) f += w[k] / L.dist[k] * L.rij[k];
      surface[i] = f.norm() / c.n0N > threshold_;
    }
  }

 private:
  scalar beta_, betaSplash_, threshold_;
};

SPUME_REGISTER(MpsFreeSurface, NeighbourDistributionSurface, "neighbourDistribution",
               "n < beta n0 and one-sided neighbours (ASA, Khayyer, Gotoh & Shao 2009)")

}  // namespace Spume
