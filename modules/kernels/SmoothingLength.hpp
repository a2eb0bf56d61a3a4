#pragma once
// The smoothing length of the SPH kernels, read as h / l0 (keyword `h`),
// whose default each kernel chooses.
#include "dictionary/Keyword.hpp"

namespace Spume {

inline Keyword<scalar> smoothingLengthKeyword(scalar defaultRatio) {
  return {"h", defaultRatio, "l0", "smoothing length h / particle spacing l0", Range::positive()};
}

}  // namespace Spume
