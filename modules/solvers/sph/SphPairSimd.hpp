#pragma once
// The AVX-512 build of forEachPair's rows (SphPairLoop.hpp, which includes
// this file): eight pairs of a row at a time through the same pair terms,
// instantiated with T = eight doubles (SphV8).
//
// Why not let the compiler vectorise the scalar loop: the j data would come
// through gathers, which on this kind of CPU load no faster than one element
// every two cycles, and a row has 10-20 pairs. Here each particle's state is
// written once an evaluation into records (SphRecords.hpp); eight
// records load as eight vectors and a transposition in registers turns them
// into eight lanes of each field. The j sums go back the same way: four
// fields transposed into eight 32-byte sums, each added to its particle (in
// lane order, so lanes that share a particle add up correctly).
//
// A row is padded to a multiple of eight with pairs of i with itself at zero
// separation (j = i, x_ij = 0, r^2 = 0): every term carries x_ij, r^2 or
// u_i - u_i, so they add exactly zero, and they add it to spare slots of the
// block, one a lane (not to i's own, where each would wait for the one
// before: a store-to-load chain). The rows of a batch are compacted
// (inside the support) side by side and the kernel evaluated for the batch
// in one call.
//
// The functions carry the target attribute; the CPU is asked at run time
// (simdPairs), so a build runs on any x86-64 and takes AVX-512 where it is.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "SphContext.hpp"
#include "core/simd.hpp"

#ifdef SPUME_AVX512_BUILD
// GCC 12's AVX-512 header warns of its own _mm512_undefined_pd at every use
// (GCC bug 105593): not ours to fix, and silenced for the header alone.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#endif

namespace Spume::detail {

#ifdef SPUME_AVX512_BUILD
// Eight doubles: the lanes of the terms (__m512d without its may_alias
// attribute, which a template argument drops).
typedef double SphV8 __attribute__((vector_size(64)));
#endif

// Pairs a vector of the AVX-512 rows, and the padding of every row.
inline constexpr std::size_t simdLanes = 8;
// A batch of rows holds at most simdBatchRows rows and ends once it has
// simdBatch pairs or more (its buffer: simdBatch plus the longest padded row).
inline constexpr std::size_t simdBatch = 256, simdBatchRows = 64;

// Whether the rows go through the AVX-512 build (core/simd.hpp).
inline bool simdPairs() { return useAvx512(); }

// The records of every particle (SphRecords.hpp), compiled for AVX-512.
template <int D>
SPUME_AVX512_TARGET void simdRecords(const SphContext& c, const SphState& st) {
  writeDoubleRecords<D>(c, st);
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

// Adds lane l of (ax, ay, az, r) to S[slot[l]], lanes in order.
SPUME_AVX512_TARGET [[gnu::always_inline]] inline void addSums(SphSums* S, const label* slot, __m512d ax, __m512d ay,
                                                               __m512d az, __m512d rr) {
  const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13);
  const __m512i hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  const __m512d t0 = _mm512_unpacklo_pd(ax, ay), t1 = _mm512_unpackhi_pd(ax, ay);
  const __m512d t2 = _mm512_unpacklo_pd(az, rr), t3 = _mm512_unpackhi_pd(az, rr);
  const __m512d w0 = _mm512_permutex2var_pd(t0, lo, t2);  // lanes 0 | 4
  const __m512d w1 = _mm512_permutex2var_pd(t0, hi, t2);  // lanes 2 | 6
  const __m512d w2 = _mm512_permutex2var_pd(t1, lo, t3);  // lanes 1 | 5
  const __m512d w3 = _mm512_permutex2var_pd(t1, hi, t3);  // lanes 3 | 7
  const __m256d s[8] = {_mm512_castpd512_pd256(w0),    _mm512_castpd512_pd256(w2),    _mm512_castpd512_pd256(w1),
                        _mm512_castpd512_pd256(w3),    _mm512_extractf64x4_pd(w0, 1), _mm512_extractf64x4_pd(w2, 1),
                        _mm512_extractf64x4_pd(w1, 1), _mm512_extractf64x4_pd(w3, 1)};
  for (int l = 0; l < 8; ++l) {
    scalar* t = &S[slot[l]].ax;
    _mm256_store_pd(t, _mm256_add_pd(_mm256_load_pd(t), s[l]));
  }
}

// Adds (sum of ax's lanes, of ay's, of az's, of rr's) to the sums at t: the
// four reductions in one (eight operations, not four times six).
SPUME_AVX512_TARGET [[gnu::always_inline]] inline void addLaneSums(SphSums& t, __m512d ax, __m512d ay, __m512d az,
                                                                   __m512d rr) {
  const __m512d a = _mm512_add_pd(_mm512_unpacklo_pd(ax, ay), _mm512_unpackhi_pd(ax, ay));
  const __m512d b = _mm512_add_pd(_mm512_unpacklo_pd(az, rr), _mm512_unpackhi_pd(az, rr));
  const __m512d c = _mm512_permutex2var_pd(a, _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11), b);
  const __m512d d = _mm512_permutex2var_pd(a, _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15), b);
  const __m512d e = _mm512_add_pd(c, d);
  const __m256d f = _mm256_add_pd(_mm512_castpd512_pd256(e), _mm512_extractf64x4_pd(e, 1));
  _mm256_store_pd(&t.ax, _mm256_add_pd(_mm256_load_pd(&t.ax), f));
}

// gatherRow (SphPairLoop.hpp) eight neighbours at a time: positions by
// masked loads, transposed; the pairs inside the support compressed into r's
// arrays (which have room for eight past the row), with their slots (sb: the
// slots of jb's entries). Returns how many. Padded: the row [jb, je) is a
// multiple of eight long, its padding entries i itself (SphTightList), left
// out. image: the periodic directions' fold (SphContext::image), or null.
SPUME_AVX512_TARGET [[gnu::always_inline]] inline __m512d foldImage(__m512d d, scalar L, scalar inv) {
  const __m512d k =
      _mm512_roundscale_pd(_mm512_mul_pd(d, _mm512_set1_pd(inv)), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  return _mm512_fnmadd_pd(_mm512_set1_pd(L), k, d);
}

template <int D, bool Padded = false>
SPUME_AVX512_TARGET [[gnu::always_inline]] inline std::size_t compressRow(const Vec3* X, std::size_t i, const label* jb,
                                                                          const label* je, const label* sb,
                                                                          scalar r2max, const SphRow& r,
                                                                          const SphImage* image = nullptr) {
  const __m512d xi = _mm512_set1_pd(X[i].x()), yi = _mm512_set1_pd(X[i].y()), zi = _mm512_set1_pd(X[i].z());
  const __m512d limit = _mm512_set1_pd(r2max);
  const __m256i self = _mm256_set1_epi32(static_cast<int>(i));
  std::size_t n = 0;
  label tail[8], tailSlot[8];
  for (const label* k = jb; k < je; k += 8, sb += 8) {
    const std::size_t left = static_cast<std::size_t>(je - k);
    const label* jj = k;
    const label* ss = sb;
    __mmask8 valid = 0xFF;
    if (!Padded && left < 8) {
      // The last lanes: particle 0 (a valid index: the list is not read past
      // its end), masked out.
      valid = static_cast<__mmask8>((1u << left) - 1);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(tail), _mm256_maskz_loadu_epi32(valid, k));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(tailSlot), _mm256_maskz_loadu_epi32(valid, sb));
      jj = tail;
      ss = tailSlot;
    }
    __m256d xr[8];
    // x y z of each (a masked load: the last particle's fourth double is
    // not read).
    for (int l = 0; l < 8; ++l) xr[l] = _mm256_maskz_loadu_pd(0x7, X[jj[l]].data());
    __m512d f[4];
    transpose4(xr, f);
    __m512d dx = _mm512_sub_pd(xi, f[0]), dy = _mm512_sub_pd(yi, f[1]);
    __m512d dz = D == 3 ? _mm512_sub_pd(zi, f[2]) : _mm512_setzero_pd();
    if (image) {
      dx = foldImage(dx, image->L[0], image->inv[0]);
      dy = foldImage(dy, image->L[1], image->inv[1]);
      if constexpr (D == 3) dz = foldImage(dz, image->L[2], image->inv[2]);
    }
    __m512d d2 = _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx));
    if constexpr (D == 3) d2 = _mm512_fmadd_pd(dz, dz, d2);
    const __m256i jv = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(jj));
    if constexpr (Padded) valid = _mm256_cmpneq_epi32_mask(jv, self);
    const __mmask8 in = _mm512_mask_cmp_pd_mask(valid, d2, limit, _CMP_LT_OQ);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(r.j + n), _mm256_maskz_compress_epi32(in, jv));
    const __m256i sv = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ss));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(r.slot + n), _mm256_maskz_compress_epi32(in, sv));
    _mm512_storeu_pd(r.dx + n, _mm512_maskz_compress_pd(in, dx));
    _mm512_storeu_pd(r.dy + n, _mm512_maskz_compress_pd(in, dy));
    if constexpr (D == 3) _mm512_storeu_pd(r.dz + n, _mm512_maskz_compress_pd(in, dz));
    _mm512_storeu_pd(r.r2 + n, _mm512_maskz_compress_pd(in, d2));
    n += static_cast<std::size_t>(__builtin_popcount(in));
  }
  return n;
}

// Slots of records in the lanes of a vector (SphRecords.hpp:
// SPUME_SPH_SIDE_FROM_SLOTS): those of one particle in every lane (i's
// side), or of a vector's worth of particles transposed. Lanes gives the
// terms' type T, the register type V and zero, abs and flag in it: eight
// doubles here, sixteen floats in SphPairSingle.hpp.
template <int D, class Lanes>
struct SphLaneSlots {
  using T = typename Lanes::T;
  const typename Lanes::V* a;  // record A's slots
  const typename Lanes::V* b;  // record B's (3D)
  template <SphSlot S>
  SPUME_AVX512_TARGET [[gnu::always_inline]] T slot() const {
    constexpr int ia = slotInA<D, S>(), ib = slotInB<D, S>();
    if constexpr (ia >= 0)
      return a[ia];
    else if constexpr (ib >= 0)
      return b[ib];
    else
      return Lanes::zero();
  }
  SPUME_AVX512_TARGET [[gnu::always_inline]] static T abs(T v) { return Lanes::abs(v); }
  SPUME_AVX512_TARGET [[gnu::always_inline]] static T flag(T v) { return Lanes::flag(v); }
};

struct SphDoubleLanes {
  using T = SphV8;
  using V = __m512d;
  SPUME_AVX512_TARGET [[gnu::always_inline]] static T zero() { return _mm512_setzero_pd(); }
  SPUME_AVX512_TARGET [[gnu::always_inline]] static T abs(T v) { return _mm512_abs_pd(v); }
  SPUME_AVX512_TARGET [[gnu::always_inline]] static T flag(T v) {
    return _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(v, _mm512_setzero_pd(), _CMP_GT_OQ), _mm512_set1_pd(1.0));
  }
};

// The side of particle i in every lane.
template <int D>
SPUME_AVX512_TARGET [[gnu::always_inline]] inline SphSideT<SphV8> broadcastSide(const SphRecordA& a,
                                                                                const SphRecordB* b) {
  __m512d va[8], vb[4];
  for (int k = 0; k < 8; ++k) va[k] = _mm512_set1_pd(a.v[k]);
  if constexpr (D == 3)
    for (int k = 0; k < 4; ++k) vb[k] = _mm512_set1_pd(b->v[k]);
  const SphLaneSlots<D, SphDoubleLanes> g{va, vb};
  return SPUME_SPH_SIDE_FROM_SLOTS(SphV8, g);
}

// The sides of particles j[0..7], one a lane.
template <int D>
SPUME_AVX512_TARGET [[gnu::always_inline]] inline SphSideT<SphV8> loadSides(const SphRecordA* A, const SphRecordB* B,
                                                                            const label* j) {
  __m512d a[8], b[4];
  for (int l = 0; l < 8; ++l) a[l] = _mm512_load_pd(A[j[l]].v);
  transpose8(a);
  if constexpr (D == 3) {
    __m256d rb[8];
    for (int l = 0; l < 8; ++l) rb[l] = _mm256_load_pd(B[j[l]].v);
    transpose4(rb, b);
  }
  const SphLaneSlots<D, SphDoubleLanes> g{a, b};
  return SPUME_SPH_SIDE_FROM_SLOTS(SphV8, g);
}

// The rows [lo, hi) of the half list (a block of SphBlocks) through the
// terms, eight pairs at a time; the sums into the block's slots in S, those
// of padding lane l into spare + l. Returns the pairs inside the support.
template <int D, class... Terms>
SPUME_AVX512_TARGET std::size_t pairRowsAvx512(const SphContext& c, std::size_t lo, std::size_t hi, SphRow& r,
                                               SphSums* S, label spare, const Terms&... terms) {
  using V = SphV8;
  const label* slot = c.loop->blocks->slot.data();
  const label* rowSlot = c.loop->blocks->rowSlot.data();
  // The rows of the tight list where there is one (the same pairs inside
  // the support, fewer outside).
  const std::size_t* toff = c.loop->tight ? c.loop->tight->offsets.data() : nullptr;
  const label* tj = c.loop->tight ? c.loop->tight->j.data() : nullptr;
  const label* tslot = c.loop->tight ? c.loop->tight->slot.data() : nullptr;
  const PairIndex& L = *c.halfPairs;
  const std::size_t* off = L.offsets.data();
  const label* jp = L.j.data();
  const scalar r2max = c.kernel->radius() * c.kernel->radius();
  const SphRecords& R = doubleRecordStore();
  const SphRecordA* A = R.a.data();
  const SphRecordB* B = R.b.data();
  const Vec3* X = c.x->data();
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
      at.slot += o;
      at.dx += o;
      at.dy += o;
      at.dz += o;
      at.r2 += o;
      const std::size_t m =
          tj ? compressRow<D, true>(X, i, tj + toff[i], tj + toff[i + 1], tslot + toff[i], r2max, at, c.image)
             : compressRow<D>(X, i, jp + off[i], jp + off[i + 1], slot + off[i], r2max, at, c.image);
      inside += m;
      const std::size_t mp = (m + simdLanes - 1) / simdLanes * simdLanes;
      for (std::size_t q = m; q < mp; ++q) {
        at.j[q] = static_cast<label>(i);
        at.slot[q] = spare + static_cast<label>(q % simdLanes);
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
      const SphSideT<V> a = broadcastSide<D>(A[row], B + (D == 3 ? row : 0));
      SphSumsT<V> si{_mm512_setzero_pd(), _mm512_setzero_pd(), _mm512_setzero_pd(), _mm512_setzero_pd()};
      for (std::size_t q = rowStart[k]; q < rowStart[k + 1]; q += simdLanes) {
        const label* j = r.j + q;
        const SphSideT<V> b = loadSides<D>(A, B, j);
        const SphPairT<V> p{_mm512_loadu_pd(r.dx + q), _mm512_loadu_pd(r.dy + q),
                            D == 3 ? _mm512_loadu_pd(r.dz + q) : _mm512_setzero_pd(), _mm512_loadu_pd(r.r2 + q),
                            _mm512_loadu_pd(r.f + q)};
        SphSumsT<V> sj{_mm512_setzero_pd(), _mm512_setzero_pd(), _mm512_setzero_pd(), _mm512_setzero_pd()};
        (terms.template pair<D>(a, b, p, si, sj), ...);
        addSums(S, r.slot + q, sj.ax, sj.ay, sj.az, sj.r);
      }
      addLaneSums(S[rowSlot[row]], si.ax, si.ay, si.az, si.r);
    }
    i0 = i;
  }
  return inside;
}

template <int D, class... Terms>
std::size_t pairRowsSimd(const SphContext& c, std::size_t lo, std::size_t hi, SphRow& r, SphSums* S, label spare,
                         const Terms&... terms) {
  return pairRowsAvx512<D>(c, lo, hi, r, S, spare, terms...);
}

// The tight list of c's half list within radius, at the present positions:
// each block's rows compacted into a buffer of the block's, then the buffers
// side by side.
template <int D>
SPUME_AVX512_TARGET void buildTightListAvx512(const SphContext& c, scalar radius, SphTightList& T) {
  const PairIndex& L = *c.halfPairs;
  const SphBlocks& K = *c.loop->blocks;
  const std::size_t np = L.particles();
  const std::size_t nb = K.count();
  const std::size_t* off = L.offsets.data();
  const label* jp = L.j.data();
  const label* slot = K.slot.data();
  const Vec3* X = c.x->data();
  const scalar r2 = radius * radius;
  T.offsets.resize(np + 1);
  T.blockJ.resize(nb);
  T.blockSlot.resize(nb);
  std::size_t* to = T.offsets.data();
  to[0] = 0;
#pragma omp parallel
  {
    SphRowBuffer& buffer = rowBuffer();
    buffer.reserve(simdBatch + c.loop->longestRow + 2 * simdLanes);
    const SphRow r = buffer.row();
#pragma omp for schedule(dynamic, 1)
    for (std::size_t b = 0; b < nb; ++b) {
      // The block's buffers through vectors of the thread's own (storage
      // swapped in and out): those of neighbouring blocks share cache lines.
      std::vector<label> bj, bs;
      bj.swap(T.blockJ[b]);
      bs.swap(T.blockSlot[b]);
      bj.clear();
      bs.clear();
      for (std::size_t i = K.rows[b]; i < K.rows[b + 1]; ++i) {
        const std::size_t m = compressRow<D>(X, i, jp + off[i], jp + off[i + 1], slot + off[i], r2, r, c.image);
        const std::size_t mp = (m + simdLanes - 1) / simdLanes * simdLanes;
        to[i + 1] = mp;
        bj.insert(bj.end(), r.j, r.j + m);
        bj.insert(bj.end(), mp - m, static_cast<label>(i));
        bs.insert(bs.end(), r.slot, r.slot + m);
        bs.insert(bs.end(), mp - m, label(0));
      }
      bj.swap(T.blockJ[b]);
      bs.swap(T.blockSlot[b]);
    }
#pragma omp single
    {
      for (std::size_t i = 0; i < np; ++i) to[i + 1] += to[i];
      resizeWithHeadroom(T.j, to[np]);
      resizeWithHeadroom(T.slot, to[np]);
    }
#pragma omp for schedule(dynamic, 1)
    for (std::size_t b = 0; b < nb; ++b) {
      std::copy(T.blockJ[b].begin(), T.blockJ[b].end(), T.j.begin() + static_cast<long>(to[K.rows[b]]));
      std::copy(T.blockSlot[b].begin(), T.blockSlot[b].end(), T.slot.begin() + static_cast<long>(to[K.rows[b]]));
    }
  }
}

// Builds T where the rows run in AVX-512; false (T untouched) where not.
inline bool buildTightList(const SphContext& c, scalar radius, SphTightList& T) {
  if (!simdPairs()) return false;
  if (c.dim == 3)
    buildTightListAvx512<3>(c, radius, T);
  else
    buildTightListAvx512<2>(c, radius, T);
  return true;
}

}  // namespace Spume::detail

#include "SphPairSingle.hpp"

namespace Spume::detail {

#else

inline bool buildTightList(const SphContext&, scalar, SphTightList&) { return false; }

// No AVX-512 build here: the single-precision rows are never called either.
template <int D>
void singleRecords(const SphContext&, const SphState&) {}
template <int D, class... Terms>
std::size_t pairRowsSingle(const SphContext&, std::size_t, std::size_t, SphSumsF*, label, const Terms&...) {
  return 0;
}

// No AVX-512 build here: simdPairs() is false, this is never called.
template <int D, class... Terms>
std::size_t pairRowsSimd(const SphContext&, std::size_t, std::size_t, SphRow&, SphSums*, label, const Terms&...) {
  return 0;
}

#endif

}  // namespace Spume::detail
