// freeSurface numberDensity: a particle is on the free surface when its
// number density falls below beta n0 (Koshizuka & Oka 1996; beta = 0.97 is
// their value).
#include "MpsOptions.hpp"
#include "dictionary/Keyword.hpp"

namespace Spume {

class NumberDensitySurface final : public MpsFreeSurface {
 public:
  static inline const Keyword<scalar> beta{"beta", 0.97, "-", "surface when n < beta n0 (Koshizuka & Oka 1996)",
                                           Range::open(0, 1)};
  explicit NumberDensitySurface(const Dictionary& d) : beta_(beta.read(d)) {}
  static std::vector<KeywordInfo> keywords() { return {beta.info()}; }
  void detect(const MpsContext& c, std::vector<label>& surface) const override {
    const auto& n = *c.n;
    surface.resize(n.size());
    const scalar limit = beta_ * c.n0N;
    const std::size_t np = n.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) surface[i] = n[i] < limit;
  }

 private:
  scalar beta_;
};

SPUME_REGISTER(MpsFreeSurface, NumberDensitySurface, "numberDensity", "n < beta n0 (Koshizuka & Oka 1996)")

}  // namespace Spume
