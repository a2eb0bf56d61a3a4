#include "MpsKernel.hpp"

#include "dictionary/Keyword.hpp"

namespace Spume {

namespace {
const Keyword<scalar> reKw{"re", 2.1, "l0", "influence radius re / particle spacing l0", Range::above(1)};
const Keyword<scalar> minDistanceKw{"minDistance", 0.01, "l0",
                                    "distances below this are evaluated here (caps the r -> 0 singularity)",
                                    Range::positive()};
}  // namespace

MpsKernel::MpsKernel(const Dictionary& dict, int dimension, scalar l0)
    : KernelBase<MpsKernel>(dimension, l0), re_(reKw.read(dict) * l0), rMin_(minDistanceKw.read(dict) * l0) {
  if (rMin_ >= re_)
    // (re > 1 >= the default: only a given minDistance gets here)
    throw FatalIOError("mps kernel: minDistance must be below re", dict.lookupEntry("minDistance"));
  radius_ = re_;
}

std::vector<KeywordInfo> MpsKernel::keywords() { return {reKw.info(), minDistanceKw.info()}; }

SPUME_REGISTER(Kernel, MpsKernel, "mps", "MPS weight w = re/r - 1 (Koshizuka & Oka 1996; Tokura eq. 5)")

}  // namespace Spume
