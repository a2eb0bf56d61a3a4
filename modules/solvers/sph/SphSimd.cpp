// Whether forEachPair's rows go through their AVX-512 build (SphPairSimd.hpp):
// where the CPU has AVX-512 (F, DQ, VL, BW) and the environment does not set
// SPUME_SIMD=off. The scalar build is the reference the tests hold the other
// to, and the way round a CPU that reports more than it does.
#include <cstdlib>
#include <cstring>

#include "SphPairLoop.hpp"

namespace Spume::detail {

bool simdPairs() {
#ifdef SPUME_SPH_AVX512
  static const bool cpu = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                          __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
                          __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                          __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
  const char* e = std::getenv("SPUME_SIMD");
  return cpu && !(e && std::strcmp(e, "off") == 0);
#else
  return false;
#endif
}

}  // namespace Spume::detail
