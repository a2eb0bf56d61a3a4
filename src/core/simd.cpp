#include "core/simd.hpp"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace Spume {

namespace {

bool cpuHasAvx512() {
#ifdef SPUME_AVX512_BUILD
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx2") &&
         __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
#else
  return false;
#endif
}

std::atomic<bool>& allowed() {
  static std::atomic<bool> a = [] {
    const char* e = std::getenv("SPUME_SIMD");
    return !(e && std::strcmp(e, "off") == 0);
  }();
  return a;
}

}  // namespace

bool useAvx512() {
  static const bool cpu = cpuHasAvx512();
  return cpu && allowed().load(std::memory_order_relaxed);
}

void allowAvx512(bool yes) { allowed().store(yes, std::memory_order_relaxed); }

}  // namespace Spume
