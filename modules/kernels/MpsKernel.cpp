#include "MpsKernel.hpp"

namespace Spume {

MpsKernel::MpsKernel(const Dictionary& dict, int dimension, scalar l0)
    : KernelBase<MpsKernel>(dimension, l0),
      re_(dict.getOrDefault<scalar>("re", 2.1) * l0),
      rMin_(dict.getOrDefault<scalar>("minDistance", 0.01) * l0) {
  if (re_ <= l0) throw FatalIOError("mps kernel: re must exceed 1 (in units of l0)", dict.file(), dict.line());
  if (rMin_ <= 0 || rMin_ >= re_)
    throw FatalIOError("mps kernel: minDistance must lie in (0, re)", dict.file(), dict.line());
  radius_ = re_;
}

std::vector<KeywordInfo> MpsKernel::keywords() {
  return {{"re", "2.1", "l0", "influence radius re / particle spacing l0"},
          {"minDistance", "0.01", "l0", "distances below this are evaluated here (caps the r -> 0 singularity)"}};
}

SPUME_REGISTER(Kernel, MpsKernel, "mps", "MPS weight w = re/r - 1 (Koshizuka & Oka 1996; Tokura eq. 5)")

}  // namespace Spume
