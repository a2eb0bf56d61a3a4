#include "WendlandC2.hpp"

#include <numbers>

#include "SmoothingLength.hpp"

namespace Spume {

namespace {
const Keyword<scalar> hKw = smoothingLengthKeyword(1.5);
}  // namespace

WendlandC2::WendlandC2(const Dictionary& dict, int dimension, scalar l0) : KernelBase<WendlandC2>(dimension, l0) {
  const scalar h = hKw.read(dict) * l0;
  invH_ = 1 / h;
  sigma_ = dimension == 2 ? 7 / (4 * std::numbers::pi * h * h) : 21 / (16 * std::numbers::pi * h * h * h);
  radius_ = 2 * h;
}

std::vector<KeywordInfo> WendlandC2::keywords() { return {hKw.info()}; }

SPUME_REGISTER(Kernel, WendlandC2, "wendlandC2", "Wendland C2, support 2h (Wendland 1995); recommended for water")

}  // namespace Spume
