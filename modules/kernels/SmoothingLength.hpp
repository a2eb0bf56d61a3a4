#pragma once
// The smoothing length of the SPH kernels, read as h / l0 (keyword `h`).
#include "core/error.hpp"
#include "dictionary/Dictionary.hpp"
#include "registry/Registry.hpp"

namespace Spume {

inline scalar smoothingLength(const Dictionary& dict, scalar l0, scalar defaultRatio) {
  const scalar ratio = dict.getOrDefault<scalar>("h", defaultRatio);
  if (!(ratio > 0)) throw FatalIOError("kernel: h (h / l0) must be positive", dict.file(), dict.line());
  return ratio * l0;
}

inline KeywordInfo smoothingLengthKeyword(const char* defaultRatio) {
  return {"h", defaultRatio, "l0", "smoothing length h / particle spacing l0"};
}

}  // namespace Spume
