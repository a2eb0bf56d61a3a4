// bodyForce oscillating: the inertial acceleration of a tank shaken along a
// line, x_tank(t) = X sin(2 pi f t): in the tank's frame the fluid feels
//   a(t) = (2 pi f)^2 X sin(2 pi f t),
// given here as its amplitude A = (2 pi f)^2 X and the frequency f (sloshing).
#include <cmath>
#include <numbers>

#include "dictionary/Keyword.hpp"
#include "models/BodyForce.hpp"

namespace Spume {

class OscillatingAcceleration final : public BodyForce {
 public:
  static inline const auto amplitude =
      Keyword<Vec3>::required("amplitude", "m/s^2", "the acceleration's amplitude A (direction and size)");
  static inline const auto frequency =
      Keyword<scalar>::required("frequency", "1/s", "the frequency f of the oscillation", Range::positive());
  static inline const Keyword<scalar> phase{"phase", 0, "rad", "added to 2 pi f t"};
  explicit OscillatingAcceleration(const Dictionary& d)
      : A_(amplitude.read(d)), omega_(2 * std::numbers::pi * frequency.read(d)), phase_(phase.read(d)) {}
  static std::vector<KeywordInfo> keywords() { return {amplitude.info(), frequency.info(), phase.info()}; }
  void add(scalar t, const std::vector<Vec3>& x, const std::vector<char>& moves, std::vector<Vec3>& a) const override {
    const Vec3 at = std::sin(omega_ * t + phase_) * A_;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (moves[i]) a[i] += at;
  }

 private:
  Vec3 A_;
  scalar omega_, phase_;
};

SPUME_REGISTER(BodyForce, OscillatingAcceleration, "oscillating", "A sin(2 pi f t + phase): a tank shaken on a line")

}  // namespace Spume
