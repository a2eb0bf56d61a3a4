// freeSurface numberDensity: a particle is on the free surface when its
// number density falls below beta n0 (Koshizuka & Oka 1996; beta = 0.97 is
// their value).
#include "MpsOptions.hpp"

namespace Spume {

class NumberDensitySurface final : public MpsFreeSurface {
 public:
  explicit NumberDensitySurface(const Dictionary& d) : beta_(d.getOrDefault<scalar>("beta", 0.97)) {
    if (!(beta_ > 0 && beta_ < 1)) throw FatalIOError("freeSurface: beta must lie in (0, 1)", d.file(), d.line());
  }
  static std::vector<KeywordInfo> keywords() {
    return {{"beta", "0.97", "-", "surface when n < beta n0 (Koshizuka & Oka 1996)"}};
  }
  void detect(const MpsContext& c, std::vector<label>& surface) const override {
    const auto& n = *c.n;
    surface.resize(n.size());
    const scalar limit = beta_ * c.n0N;
    for (std::size_t i = 0; i < n.size(); ++i) surface[i] = n[i] < limit;
  }

 private:
  scalar beta_;
};

SPUME_REGISTER(MpsFreeSurface, NumberDensitySurface, "numberDensity", "n < beta n0 (Koshizuka & Oka 1996)")

}  // namespace Spume
