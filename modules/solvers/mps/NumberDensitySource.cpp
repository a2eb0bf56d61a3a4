// sourceTerm numberDensity: b_i = relaxation (rho / dt^2) (n*_i - n0) / n0,
// the original source of Koshizuka & Oka (1996), eq. 23 there. Positive where
// particles are compressed, so a compressed patch gets positive pressure.
#include "MpsOptions.hpp"
#include "dictionary/Keyword.hpp"

namespace Spume {

class NumberDensitySource final : public MpsSourceTerm {
 public:
  static inline const Keyword<scalar> relaxation{
      "relaxation", 0.2, "-", "scales the source (1: Koshizuka & Oka 1996; below 1 damps the period-2 overshoot)",
      Range::above(0, 1)};
  explicit NumberDensitySource(const Dictionary& d) : relaxation_(relaxation.read(d)) {}
  static std::vector<KeywordInfo> keywords() { return {relaxation.info()}; }
  void rhs(const MpsContext& c, const std::vector<label>& row, Eigen::VectorXd& b) const override {
    const auto& n = *c.n;
    const scalar k = relaxation_ * c.rho / (c.dt * c.dt * c.n0N);
    const std::size_t np = row.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i)
      if (row[i] >= 0) b[row[i]] = k * (n[i] - c.n0N);
  }

 private:
  scalar relaxation_;
};

SPUME_REGISTER(MpsSourceTerm, NumberDensitySource, "numberDensity", "(rho/dt^2)(n* - n0)/n0 (Koshizuka & Oka 1996)")

}  // namespace Spume
