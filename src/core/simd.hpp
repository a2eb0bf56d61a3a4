#pragma once
// Run-time choice of an instruction set. A build runs on any x86-64 (the
// compiler's baseline, SSE2); a hot loop may carry a second build of itself
// for AVX-512, marked SPUME_AVX512_TARGET, and take it where useAvx512()
// says so:
//
//   SPUME_AVX512_TARGET void loopAvx512(...) { loopBody(...); }  // body always_inline
//   void loop(...) { if (useAvx512()) return loopAvx512(...); loopBody(...); }
//
// Only the marked function (and what is inlined into it) gets AVX-512 code,
// so nothing else of the build depends on the CPU.
#if defined(__x86_64__) && defined(__GNUC__)
#define SPUME_AVX512_BUILD 1
#define SPUME_AVX512_TARGET __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw,avx2,fma,bmi,bmi2")))
#else
#define SPUME_AVX512_TARGET
#endif

namespace Spume {

// True where the CPU (and the operating system) runs AVX-512 F, DQ, VL and
// BW, unless the environment set SPUME_SIMD=off at start-up or
// allowAvx512(false) was called: the baseline build is the reference the
// tests hold the other to, and the way round a CPU that reports more than
// it does. Cheap enough for every row of a loop.
bool useAvx512();
void allowAvx512(bool yes);

}  // namespace Spume
