#pragma once
// The AVX-512 build of forEachPair's rows (SphPairLoop.hpp): eight pairs of
// a row at a time through the same pair terms, instantiated with T = __m512d.
//
// Why not let the compiler vectorise the scalar loop: the j data would come
// through gathers, which on this kind of CPU load no faster than one element
// a cycle, and a row has 10-20 pairs. Here each particle's state is one
// 64-byte record (ux uy uz vx vy vz rho P) and one 32-byte record (1/rho
// rhoH fluid 0), written once an evaluation; eight records load as eight
// vectors and a transposition in registers turns them into eight lanes of
// each field. The j sums go back the same way: four fields transposed into
// eight 32-byte sums, each added to its particle (in lane order, so lanes
// that share a particle add up correctly).
//
// A row is padded to a multiple of eight with pairs of i with itself at zero
// separation (j = i, x_ij = 0, r^2 = 0): every term carries x_ij, r^2 or
// u_i - u_i, so they add exactly zero.
//
// The functions carry the target attribute; the CPU is asked at run time
// (simdPairs), so a build runs on any x86-64 and takes AVX-512 where it is.
#include <cstddef>
#include <vector>

#include "SphContext.hpp"
#include "core/simd.hpp"

#ifdef SPUME_AVX512_BUILD
#include <immintrin.h>
#endif

namespace Spume::detail {

// Pairs a vector of the AVX-512 rows, and the padding of every row.
inline constexpr std::size_t simdLanes = 8;
// A batch of rows holds at most simdBatchRows rows and ends once it has
// simdBatch pairs or more (its buffer: simdBatch plus the longest padded row).
inline constexpr std::size_t simdBatch = 256, simdBatchRows = 64;

// Whether the rows go through the AVX-512 build (core/simd.hpp).
inline bool simdPairs() { return useAvx512(); }

struct alignas(64) SphRecordA {
  scalar v[8];  // ux uy uz vx vy vz rho P
};
struct alignas(32) SphRecordB {
  scalar v[4];  // 1/rho rhoH fluid 0
};
struct SphRecords {
  std::vector<SphRecordA> a;
  std::vector<SphRecordB> b;
};
// Written by the calling thread before the rows run, read by all.
inline SphRecords& simdRecordStore() {
  static SphRecords r;
  return r;
}

// The records of every particle from the state the terms read.
template <class State>
void simdRecords(const SphContext& c, const State& st) {
  SphRecords& R = simdRecordStore();
  const std::size_t np = c.x->size();
  R.a.resize(np);
  R.b.resize(np);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < np; ++k) {
    const auto s = st.side(k);
    R.a[k] = {{s.ux, s.uy, s.uz, s.vx, s.vy, s.vz, s.rho, s.P}};
    R.b[k] = {{s.invRho, s.rhoH, s.fluid, 0}};
  }
}

#ifdef SPUME_AVX512_BUILD

// In-register transpositions: rows of records in, a vector per field out.
SPUME_AVX512_TARGET [[gnu::always_inline]] inline void transpose8(__m512d r[8]) {
  const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  const __m512d t0 = _mm512_unpacklo_pd(r[0], r[1]), t1 = _mm512_unpackhi_pd(r[0], r[1]);
  const __m512d t2 = _mm512_unpacklo_pd(r[2], r[3]), t3 = _mm512_unpackhi_pd(r[2], r[3]);
  const __m512d t4 = _mm512_unpacklo_pd(r[4], r[5]), t5 = _mm512_unpackhi_pd(r[4], r[5]);
  const __m512d t6 = _mm512_unpacklo_pd(r[6], r[7]), t7 = _mm512_unpackhi_pd(r[6], r[7]);
  const __m512d u0 = _mm512_permutex2var_pd(t0, lo, t2), u1 = _mm512_permutex2var_pd(t0, hi, t2);
  const __m512d u2 = _mm512_permutex2var_pd(t1, lo, t3), u3 = _mm512_permutex2var_pd(t1, hi, t3);
  const __m512d u4 = _mm512_permutex2var_pd(t4, lo, t6), u5 = _mm512_permutex2var_pd(t4, hi, t6);
  const __m512d u6 = _mm512_permutex2var_pd(t5, lo, t7), u7 = _mm512_permutex2var_pd(t5, hi, t7);
  r[0] = _mm512_shuffle_f64x2(u0, u4, 0x44);
  r[4] = _mm512_shuffle_f64x2(u0, u4, 0xEE);
  r[2] = _mm512_shuffle_f64x2(u1, u5, 0x44);
  r[6] = _mm512_shuffle_f64x2(u1, u5, 0xEE);
  r[1] = _mm512_shuffle_f64x2(u2, u6, 0x44);
  r[5] = _mm512_shuffle_f64x2(u2, u6, 0xEE);
  r[3] = _mm512_shuffle_f64x2(u3, u7, 0x44);
  r[7] = _mm512_shuffle_f64x2(u3, u7, 0xEE);
}

// Eight rows of four (r) to four fields of eight (f).
SPUME_AVX512_TARGET [[gnu::always_inline]] inline void transpose4(const __m256d r[8], __m512d f[4]) {
  const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  const __m512d z0 = _mm512_insertf64x4(_mm512_castpd256_pd512(r[0]), r[4], 1);
  const __m512d z1 = _mm512_insertf64x4(_mm512_castpd256_pd512(r[1]), r[5], 1);
  const __m512d z2 = _mm512_insertf64x4(_mm512_castpd256_pd512(r[2]), r[6], 1);
  const __m512d z3 = _mm512_insertf64x4(_mm512_castpd256_pd512(r[3]), r[7], 1);
  const __m512d t0 = _mm512_unpacklo_pd(z0, z1), t1 = _mm512_unpackhi_pd(z0, z1);
  const __m512d t2 = _mm512_unpacklo_pd(z2, z3), t3 = _mm512_unpackhi_pd(z2, z3);
  f[0] = _mm512_permutex2var_pd(t0, lo, t2);
  f[2] = _mm512_permutex2var_pd(t0, hi, t2);
  f[1] = _mm512_permutex2var_pd(t1, lo, t3);
  f[3] = _mm512_permutex2var_pd(t1, hi, t3);
}

// Adds lane l of (ax, ay, az, r) to S[j[l]], lanes in order.
SPUME_AVX512_TARGET [[gnu::always_inline]] inline void addSums(SphSums* S, const label* j, __m512d ax, __m512d ay,
                                                              __m512d az, __m512d rr) {
  const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  const __m512d t0 = _mm512_unpacklo_pd(ax, ay), t1 = _mm512_unpackhi_pd(ax, ay);
  const __m512d t2 = _mm512_unpacklo_pd(az, rr), t3 = _mm512_unpackhi_pd(az, rr);
  const __m512d w0 = _mm512_permutex2var_pd(t0, lo, t2);  // lanes 0 | 4
  const __m512d w1 = _mm512_permutex2var_pd(t0, hi, t2);  // lanes 2 | 6
  const __m512d w2 = _mm512_permutex2var_pd(t1, lo, t3);  // lanes 1 | 5
  const __m512d w3 = _mm512_permutex2var_pd(t1, hi, t3);  // lanes 3 | 7
  const __m256d s[8] = {_mm512_castpd512_pd256(w0),       _mm512_castpd512_pd256(w2),
                        _mm512_castpd512_pd256(w1),       _mm512_castpd512_pd256(w3),
                        _mm512_extractf64x4_pd(w0, 1),    _mm512_extractf64x4_pd(w2, 1),
                        _mm512_extractf64x4_pd(w1, 1),    _mm512_extractf64x4_pd(w3, 1)};
  for (int l = 0; l < 8; ++l) {
    scalar* t = &S[j[l]].ax;
    _mm256_store_pd(t, _mm256_add_pd(_mm256_load_pd(t), s[l]));
  }
}

// The rows [lo, hi) of the half list through the terms, eight pairs at a
// time; the j sums into S, the i sums too. Returns the pairs inside the
// support.
template <int D, class... Terms>
SPUME_AVX512_TARGET std::size_t pairRowsAvx512(const SphContext& c, std::size_t lo, std::size_t hi, SphRow& r,
                                               SphSums* S, const Terms&... terms) {
  using V = __m512d;
  const PairIndex& L = *c.halfPairs;
  const Vec3* x = c.x->data();
  const std::size_t* off = L.offsets.data();
  const label* jp = L.j.data();
  const scalar r2max = c.kernel->radius() * c.kernel->radius();
  const SphRecords& R = simdRecordStore();
  const SphRecordA* A = R.a.data();
  const SphRecordB* B = R.b.data();
  std::size_t inside = 0;
  // Rows go in batches of about simdBatch pairs: their pairs side by side,
  // each row padded, then one call of the kernel for the batch (a long
  // vector loop instead of a short one a row), then the terms row by row.
  std::size_t rowStart[simdBatchRows + 1];
  for (std::size_t i0 = lo; i0 < hi;) {
    std::size_t rows = 0, o = 0, i = i0;
    for (; i < hi && rows < simdBatchRows && o < simdBatch; ++i) {
      SphRow at = r;
      at.j += o;
      at.dx += o;
      at.dy += o;
      at.dz += o;
      at.r2 += o;
      const std::size_t m = gatherRow<D>(x, i, jp + off[i], jp + off[i + 1], r2max, at);
      inside += m;
      const std::size_t mp = (m + simdLanes - 1) / simdLanes * simdLanes;
      for (std::size_t q = m; q < mp; ++q) {
        at.j[q] = static_cast<label>(i);
        at.dx[q] = at.dy[q] = at.dz[q] = at.r2[q] = 0;
      }
      rowStart[rows++] = o;
      o += mp;
    }
    rowStart[rows] = o;
    c.kernel->values(r.r2, o, nullptr, r.f);
    for (std::size_t k = 0; k < rows; ++k) {
      const std::size_t row = i0 + k;
      if (rowStart[k] == rowStart[k + 1]) continue;
      const scalar* ai = A[row].v;
      const scalar* bi = B[row].v;
      const SphSideT<V> a{_mm512_set1_pd(ai[0]), _mm512_set1_pd(ai[1]), _mm512_set1_pd(ai[2]),
                          _mm512_set1_pd(ai[3]), _mm512_set1_pd(ai[4]), _mm512_set1_pd(ai[5]),
                          _mm512_set1_pd(ai[6]), _mm512_set1_pd(bi[0]), _mm512_set1_pd(ai[7]),
                          _mm512_set1_pd(bi[1]), _mm512_set1_pd(bi[2])};
      SphSumsT<V> si{_mm512_setzero_pd(), _mm512_setzero_pd(), _mm512_setzero_pd(), _mm512_setzero_pd()};
      for (std::size_t q = rowStart[k]; q < rowStart[k + 1]; q += simdLanes) {
        const label* j = r.j + q;
        V ra[8];
        __m256d rb[8];
        for (int l = 0; l < 8; ++l) {
          ra[l] = _mm512_load_pd(A[j[l]].v);
          rb[l] = _mm256_load_pd(B[j[l]].v);
        }
        transpose8(ra);
        V fb[4];
        transpose4(rb, fb);
        const SphSideT<V> b{ra[0], ra[1], ra[2], ra[3], ra[4], ra[5], ra[6], fb[0], ra[7], fb[1], fb[2]};
        const SphPairT<V> p{_mm512_loadu_pd(r.dx + q), _mm512_loadu_pd(r.dy + q),
                            D == 3 ? _mm512_loadu_pd(r.dz + q) : _mm512_setzero_pd(), _mm512_loadu_pd(r.r2 + q),
                            _mm512_loadu_pd(r.f + q)};
        SphSumsT<V> sj{_mm512_setzero_pd(), _mm512_setzero_pd(), _mm512_setzero_pd(), _mm512_setzero_pd()};
        (terms.template pair<D>(a, b, p, si, sj), ...);
        addSums(S, j, sj.ax, sj.ay, sj.az, sj.r);
      }
      SphSums& t = S[row];
      t.ax += _mm512_reduce_add_pd(si.ax);
      t.ay += _mm512_reduce_add_pd(si.ay);
      if constexpr (D == 3) t.az += _mm512_reduce_add_pd(si.az);
      t.r += _mm512_reduce_add_pd(si.r);
    }
    i0 = i;
  }
  return inside;
}

template <int D, class... Terms>
std::size_t pairRowsSimd(const SphContext& c, std::size_t lo, std::size_t hi, SphRow& r, SphSums* S,
                         const Terms&... terms) {
  return pairRowsAvx512<D>(c, lo, hi, r, S, terms...);
}

#else

// No AVX-512 build here: simdPairs() is false, this is never called.
template <int D, class... Terms>
std::size_t pairRowsSimd(const SphContext&, std::size_t, std::size_t, SphRow&, SphSums*, const Terms&...) {
  return 0;
}

#endif

}  // namespace Spume::detail
