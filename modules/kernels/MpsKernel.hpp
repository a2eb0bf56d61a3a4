#pragma once
// The MPS weight function w(r) = re/r - 1 for r < re, 0 beyond
// (Koshizuka & Oka 1996, Nucl. Sci. Eng. 123; Tokura eq. 5). It is singular
// at r = 0, which is what keeps particles apart; distances below
// minDistance*l0 are evaluated at minDistance*l0, so coincident particles get
// a large but finite weight, never a division by zero. Used without a
// gradient (MPS operators eq. 7a-c need only w).
#include "numerics/Kernel.hpp"

namespace Spume {

class MpsKernel final : public KernelBase<MpsKernel> {
 public:
  MpsKernel(const Dictionary& dict, int dimension, scalar l0);
  static std::vector<KeywordInfo> keywords();

  bool hasGradient() const override { return false; }
  scalar wImpl(scalar r) const { return r < re_ ? re_ / (r > rMin_ ? r : rMin_) - 1 : 0; }
  scalar dwdrImpl(scalar r) const { return r < re_ && r > rMin_ ? -re_ / (r * r) : 0; }

 private:
  scalar re_, rMin_;
};

}  // namespace Spume
