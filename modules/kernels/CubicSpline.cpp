#include "CubicSpline.hpp"

#include <cmath>
#include <numbers>

#include "SmoothingLength.hpp"

namespace Spume {

namespace {
const Keyword<scalar> hKw = smoothingLengthKeyword(1.2);
}  // namespace

CubicSpline::CubicSpline(const Dictionary& dict, int dimension, scalar l0) : KernelBase<CubicSpline>(dimension, l0) {
  const scalar h = hKw.read(dict) * l0;
  invH_ = 1 / h;
  sigma_ = dimension == 2 ? 10 / (7 * std::numbers::pi * h * h) : 1 / (std::numbers::pi * h * h * h);
  radius_ = 2 * h;
}

std::vector<KeywordInfo> CubicSpline::keywords() { return {hKw.info()}; }

SPUME_REGISTER(Kernel, CubicSpline, "cubicSpline", "cubic B-spline, support 2h, as in LS-DYNA (Tokura eq. 8)")

}  // namespace Spume
