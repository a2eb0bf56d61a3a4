// bodyForce uniform: a constant acceleration of the whole fluid, besides g
// (a mean pressure gradient driving a periodic channel: a = -(1/rho) dp/dx).
#include "dictionary/Keyword.hpp"
#include "models/BodyForce.hpp"

namespace Spume {

class UniformAcceleration final : public BodyForce {
 public:
  static inline const auto acceleration =
      Keyword<Vec3>::required("acceleration", "m/s^2", "the acceleration of every fluid particle");
  explicit UniformAcceleration(const Dictionary& d) : a_(acceleration.read(d)) {}
  static std::vector<KeywordInfo> keywords() { return {acceleration.info()}; }
  void add(scalar, const std::vector<Vec3>& x, const std::vector<char>& moves, std::vector<Vec3>& a) const override {
    for (std::size_t i = 0; i < x.size(); ++i)
      if (moves[i]) a[i] += a_;
  }

 private:
  Vec3 a_;
};

SPUME_REGISTER(BodyForce, UniformAcceleration, "uniform", "a constant acceleration of the fluid")

}  // namespace Spume
