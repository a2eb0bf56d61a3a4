#include "QuinticSpline.hpp"

#include <numbers>

#include "SmoothingLength.hpp"

namespace Spume {

namespace {
const Keyword<scalar> hKw = smoothingLengthKeyword(1.0);
}  // namespace

QuinticSpline::QuinticSpline(const Dictionary& dict, int dimension, scalar l0)
    : KernelBase<QuinticSpline>(dimension, l0) {
  const scalar h = hKw.read(dict) * l0;
  invH_ = 1 / h;
  sigma_ = dimension == 2 ? 7 / (478 * std::numbers::pi * h * h) : 3 / (359 * std::numbers::pi * h * h * h);
  radius_ = 3 * h;
}

std::vector<KeywordInfo> QuinticSpline::keywords() { return {hKw.info()}; }

SPUME_REGISTER(Kernel, QuinticSpline, "quinticSpline", "quintic spline, support 3h (Morris et al. 1997)")

}  // namespace Spume
