#pragma once
// The single-precision AVX-512 rows of forEachPair (pairPrecision single in
// system/schemes, the default where the CPU has AVX-512): sixteen pairs of a
// row at a time through the same pair terms, instantiated with T = sixteen
// floats (SphF16). Included by SphPairSimd.hpp in its AVX-512 build.
//
// What is single: the pair terms, that is the particles' state as the terms
// read it (records of floats, SphRecordF), the separations x_ij, r^2 and w'/r
// of each pair (the kernel's valuesF) and the terms' arithmetic, and the
// slots of the blocks' sums (SphSumsF: each a sum over one block's pairs of
// a particle). What stays double: the positions and the support test (the
// same pairs as in double), the sum of a particle's slots, the state and the
// time integration. The density differences of the diffusion are taken of
// rho - rhoH (SphSide::rhoE), which is small, so that single precision keeps
// them to its full relative accuracy. DualSPHysics computes its whole step in
// single precision. Against double after 1,500 steps of the 2D dam break:
// positions differ by about 1e-9 of their range, velocities by 6e-8,
// densities by 5e-7 of their departure from rho0
// (SphRun.SinglePrecisionPairsAgreeWithDouble).
//
// The rows are not compacted: each chunk of sixteen entries of a row of the
// list (the tight list where there is one) goes through the terms whole, its
// lanes outside the support with w'/r = 0, which makes every term exactly
// zero (each carries f). A chunk costs the same whether its pairs are in the
// support or not, but a row of up to sixteen entries (the tight list's rows
// in 2D hold about fifteen) takes one pass through the terms instead of the
// compaction and two vectors of eight.
//
// The order of the additions stays that of the pairs inside the support,
// whichever entries outside it the list holds (so the results do not depend
// on pairMargin or neighbourSkin, and a restart continues bit for bit): what
// a pair adds to j goes to j's slot on its own (adding exact zeros changes
// nothing), and what the pairs add to i is compressed to the front, lanes
// inside the support in their order, and summed by a fixed tree: at once for
// a row of one chunk (most rows), from the row's part of a buffer once the
// batch of rows is done for longer ones.
#include <cstdint>
#include <vector>

namespace Spume::detail {

// Sixteen floats: the lanes of the terms.
typedef float SphF16 __attribute__((vector_size(64)));

// Pairs a vector of the single-precision rows.
inline constexpr std::size_t singleLanes = 16;

// A particle's state in float records, laid out as SphRecords.hpp declares:
// A, and in 3D B (its unused slots zero).
struct alignas(32) SphRecordF {
  float v[8];
};
struct SphRecordsF {
  std::vector<SphRecordF> a, b;
};
inline SphRecordsF& singleRecordStore() {
  static SphRecordsF r;
  return r;
}

template <int D>
SPUME_AVX512_TARGET void singleRecords(const SphContext& c, const SphState& st) {
  SphRecordsF& R = singleRecordStore();
  const std::size_t np = c.x->size();
  R.a.resize(np);
  R.b.resize(D == 3 ? np : 0);
  SphRecordF* A = R.a.data();
  SphRecordF* B = R.b.data();
#pragma omp parallel
  for (const auto& [lo, hi] : sphThreadRanges(c.loop, static_cast<std::size_t>(omp_get_thread_num()),
                                              static_cast<std::size_t>(omp_get_num_threads()), np))
    for (std::size_t k = lo; k < hi; ++k) packRecord<D, float, 8>(st, k, A[k].v, D == 3 ? B[k].v : nullptr);
}

// Sixteen records of eight floats, r[k] = (record of lane k | of lane k + 8),
// to eight fields of sixteen lanes: an 8 x 8 transposition in each half.
SPUME_AVX512_TARGET [[gnu::always_inline]] inline void transpose16x8(__m512 r[8]) {
  const __m512 t0 = _mm512_unpacklo_ps(r[0], r[1]), t1 = _mm512_unpackhi_ps(r[0], r[1]);
  const __m512 t2 = _mm512_unpacklo_ps(r[2], r[3]), t3 = _mm512_unpackhi_ps(r[2], r[3]);
  const __m512 t4 = _mm512_unpacklo_ps(r[4], r[5]), t5 = _mm512_unpackhi_ps(r[4], r[5]);
  const __m512 t6 = _mm512_unpacklo_ps(r[6], r[7]), t7 = _mm512_unpackhi_ps(r[6], r[7]);
  const __m512 s0 = _mm512_shuffle_ps(t0, t2, 0x44), s1 = _mm512_shuffle_ps(t0, t2, 0xEE);
  const __m512 s2 = _mm512_shuffle_ps(t1, t3, 0x44), s3 = _mm512_shuffle_ps(t1, t3, 0xEE);
  const __m512 s4 = _mm512_shuffle_ps(t4, t6, 0x44), s5 = _mm512_shuffle_ps(t4, t6, 0xEE);
  const __m512 s6 = _mm512_shuffle_ps(t5, t7, 0x44), s7 = _mm512_shuffle_ps(t5, t7, 0xEE);
  const __m512i lo = _mm512_setr_epi32(0, 1, 2, 3, 16, 17, 18, 19, 8, 9, 10, 11, 24, 25, 26, 27);
  const __m512i hi = _mm512_setr_epi32(4, 5, 6, 7, 20, 21, 22, 23, 12, 13, 14, 15, 28, 29, 30, 31);
  r[0] = _mm512_permutex2var_ps(s0, lo, s4);
  r[1] = _mm512_permutex2var_ps(s1, lo, s5);
  r[2] = _mm512_permutex2var_ps(s2, lo, s6);
  r[3] = _mm512_permutex2var_ps(s3, lo, s7);
  r[4] = _mm512_permutex2var_ps(s0, hi, s4);
  r[5] = _mm512_permutex2var_ps(s1, hi, s5);
  r[6] = _mm512_permutex2var_ps(s2, hi, s6);
  r[7] = _mm512_permutex2var_ps(s3, hi, s7);
}

// The records of lanes j[0..15] as r[k] = (record j[k] | record j[k + 8]).
SPUME_AVX512_TARGET [[gnu::always_inline]] inline void loadRecordsF(const SphRecordF* R, const label* j, __m512 r[8]) {
  for (int k = 0; k < 8; ++k)
    r[k] = _mm512_insertf32x8(_mm512_castps256_ps512(_mm256_load_ps(R[j[k]].v)), _mm256_load_ps(R[j[k + 8]].v), 1);
}

// Sixteen floats as SphLaneSlots (SphPairSimd.hpp) reads them.
struct SphFloatLanes {
  using T = SphF16;
  using V = __m512;
  SPUME_AVX512_TARGET [[gnu::always_inline]] static T zero() { return _mm512_setzero_ps(); }
  SPUME_AVX512_TARGET [[gnu::always_inline]] static T abs(T v) { return _mm512_abs_ps(v); }
  SPUME_AVX512_TARGET [[gnu::always_inline]] static T flag(T v) {
    return _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(v, _mm512_setzero_ps(), _CMP_GT_OQ), _mm512_set1_ps(1.0f));
  }
};

// The sides of particles j[0..15], one a lane.
template <int D>
SPUME_AVX512_TARGET [[gnu::always_inline]] inline SphSideT<SphF16> loadSidesF(const SphRecordF* A, const SphRecordF* B,
                                                                              const label* j) {
  __m512 a[8], b[2];
  loadRecordsF(A, j, a);
  transpose16x8(a);
  if constexpr (D == 3) {
    // B: the slots the layout uses (the first stages of transpose16x8).
    static_assert(SphLayout<3>::b.size() == 2);
    __m512 r[8];
    loadRecordsF(B, j, r);
    const __m512 t0 = _mm512_unpacklo_ps(r[0], r[1]), t2 = _mm512_unpacklo_ps(r[2], r[3]);
    const __m512 t4 = _mm512_unpacklo_ps(r[4], r[5]), t6 = _mm512_unpacklo_ps(r[6], r[7]);
    const __m512i lo = _mm512_setr_epi32(0, 1, 2, 3, 16, 17, 18, 19, 8, 9, 10, 11, 24, 25, 26, 27);
    b[0] = _mm512_permutex2var_ps(_mm512_shuffle_ps(t0, t2, 0x44), lo, _mm512_shuffle_ps(t4, t6, 0x44));
    b[1] = _mm512_permutex2var_ps(_mm512_shuffle_ps(t0, t2, 0xEE), lo, _mm512_shuffle_ps(t4, t6, 0xEE));
  }
  const SphLaneSlots<D, SphFloatLanes> g{a, b};
  return SPUME_SPH_SIDE_FROM_SLOTS(SphF16, g);
}

// The side of particle i in every lane.
template <int D>
SPUME_AVX512_TARGET [[gnu::always_inline]] inline SphSideT<SphF16> broadcastSideF(const SphRecordF& a,
                                                                                  const SphRecordF* b) {
  __m512 va[8], vb[2];
  for (int k = 0; k < 8; ++k) va[k] = _mm512_set1_ps(a.v[k]);
  if constexpr (D == 3)
    for (int k = 0; k < 2; ++k) vb[k] = _mm512_set1_ps(b->v[k]);
  const SphLaneSlots<D, SphFloatLanes> g{va, vb};
  return SPUME_SPH_SIDE_FROM_SLOTS(SphF16, g);
}

// The sixteen lanes of (ax, ay, az, r) as sixteen quads: q[l] = lane l of each.
SPUME_AVX512_TARGET [[gnu::always_inline]] inline void laneQuads(__m512 ax, __m512 ay, __m512 az, __m512 rr,
                                                                 __m128 q[16]) {
  const __m512 t0 = _mm512_unpacklo_ps(ax, ay), t1 = _mm512_unpackhi_ps(ax, ay);
  const __m512 t2 = _mm512_unpacklo_ps(az, rr), t3 = _mm512_unpackhi_ps(az, rr);
  // w[k]: lanes k, k + 4, k + 8, k + 12, in its four quarters.
  const __m512 w[4] = {_mm512_shuffle_ps(t0, t2, 0x44), _mm512_shuffle_ps(t0, t2, 0xEE),
                       _mm512_shuffle_ps(t1, t3, 0x44), _mm512_shuffle_ps(t1, t3, 0xEE)};
  for (int k = 0; k < 4; ++k) {
    q[k] = _mm512_castps512_ps128(w[k]);
    q[k + 4] = _mm512_extractf32x4_ps(w[k], 1);
    q[k + 8] = _mm512_extractf32x4_ps(w[k], 2);
    q[k + 12] = _mm512_extractf32x4_ps(w[k], 3);
  }
}

// Adds lane l of (ax, ay, az, r) to S[slot[l]], lanes in order.
SPUME_AVX512_TARGET [[gnu::always_inline]] inline void addSumsF(SphSumsF* S, const label* slot, __m512 ax, __m512 ay,
                                                                __m512 az, __m512 rr) {
  __m128 q[16];
  laneQuads(ax, ay, az, rr, q);
  for (int l = 0; l < 16; ++l) {
    float* t = &S[slot[l]].ax;
    _mm_store_ps(t, _mm_add_ps(_mm_load_ps(t), q[l]));
  }
}

// Adds (sum of ax's lanes, of ay's, of az's, of rr's), each by the same
// fixed tree, to the sums at t.
SPUME_AVX512_TARGET [[gnu::always_inline]] inline void addLaneSumsF(SphSumsF& t, __m512 ax, __m512 ay, __m512 az,
                                                                    __m512 rr) {
  const __m512 a = _mm512_add_ps(_mm512_unpacklo_ps(ax, ay), _mm512_unpackhi_ps(ax, ay));
  const __m512 b = _mm512_add_ps(_mm512_unpacklo_ps(az, rr), _mm512_unpackhi_ps(az, rr));
  // Each 128-bit quarter: (ax, ay, az, r) summed over its four lanes.
  const __m512 c = _mm512_add_ps(_mm512_shuffle_ps(a, b, 0x44), _mm512_shuffle_ps(a, b, 0xEE));
  const __m256 d = _mm256_add_ps(_mm512_castps512_ps256(c), _mm512_extractf32x8_ps(c, 1));
  const __m128 e = _mm_add_ps(_mm256_castps256_ps128(d), _mm256_extractf128_ps(d, 1));
  _mm_store_ps(&t.ax, _mm_add_ps(_mm_load_ps(&t.ax), e));
}

// Sixteen doubles, two vectors of eight, as sixteen floats.
SPUME_AVX512_TARGET [[gnu::always_inline]] inline __m512 toFloats(__m512d a, __m512d b) {
  return _mm512_insertf32x8(_mm512_castps256_ps512(_mm512_cvtpd_ps(a)), _mm512_cvtpd_ps(b), 1);
}

// A thread's buffers of a batch of rows: per entry of the list (in chunks of
// sixteen) its particle and slot, x_ij, r^2 and w'/r, and per chunk the
// lanes inside the support.
struct SphSingleBuffer {
  std::vector<label> j, slot;
  std::vector<float> dx, dy, dz, r2, f;
  std::vector<std::uint16_t> in;
  std::vector<float> own;  // four fields of `entries` each
  void reserve(std::size_t entries) {
    if (j.size() < entries) {
      for (auto* v : {&j, &slot}) v->resize(entries);
      for (auto* v : {&dx, &dy, &dz, &r2, &f}) v->resize(entries);
      in.resize(entries / singleLanes + 1);
      own.resize(4 * entries);
    }
  }
};
inline SphSingleBuffer& singleBuffer() {
  static thread_local SphSingleBuffer b;
  return b;
}

// The rows [lo, hi) of the half list (a block of SphBlocks) through the
// terms, sixteen entries at a time in single precision; the sums into the
// block's slots in S, those of lanes that are no pair (past a row's end, a
// tight list's padding) into spare + l. Returns the pairs inside the support.
template <int D, class... Terms>
SPUME_AVX512_TARGET std::size_t pairRowsSingle(const SphContext& c, std::size_t lo, std::size_t hi, SphSumsF* S,
                                               label spare, const Terms&... terms) {
  using V = SphF16;
  const label* rowSlot = c.loop->blocks->rowSlot.data();
  // The tight list where there is one, else the half list.
  const std::size_t* off = c.loop->tight ? c.loop->tight->offsets.data() : c.halfPairs->offsets.data();
  const label* jp = c.loop->tight ? c.loop->tight->j.data() : c.halfPairs->j.data();
  const label* sp = c.loop->tight ? c.loop->tight->slot.data() : c.loop->blocks->slot.data();
  const scalar r2max = c.kernel->radius() * c.kernel->radius();
  const SphRecordsF& R = singleRecordStore();
  const SphRecordF* A = R.a.data();
  const SphRecordF* B = R.b.data();
  const Vec3* X = c.x->data();
  const SphImage* image = c.image;
  SphSingleBuffer& buf = singleBuffer();
  const std::size_t rowRoom = (c.loop->longestRow + singleLanes - 1) / singleLanes * singleLanes + singleLanes;
  const std::size_t entries = simdBatch + rowRoom;
  buf.reserve(entries);
  // The buffers' storage once (not through buf at every use: its address is
  // the thread's, which the compiler would look up again after each store).
  label *const bj = buf.j.data(), *const bslot = buf.slot.data();
  float *const bdx = buf.dx.data(), *const bdy = buf.dy.data(), *const bdz = buf.dz.data();
  float *const br2 = buf.r2.data(), *const bf = buf.f.data();
  std::uint16_t* const bin = buf.in.data();
  float* const own = buf.own.data();
  const __m512d limit = _mm512_set1_pd(r2max);
  const __m512i spareLanes = _mm512_add_epi32(_mm512_set1_epi32(spare),
                                              _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15));
  std::size_t inside = 0;
  std::size_t rowStart[simdBatchRows + 1], rowInside[simdBatchRows];
  for (std::size_t i0 = lo; i0 < hi;) {
    // The batch's entries, chunk by chunk: the support test and x_ij.
    std::size_t rows = 0, o = 0, i = i0;
    for (; i < hi && rows < simdBatchRows && o < simdBatch; ++i) {
      rowStart[rows++] = o;
      const __m512d xi = _mm512_set1_pd(X[i].x()), yi = _mm512_set1_pd(X[i].y()), zi = _mm512_set1_pd(X[i].z());
      const __m512i iv = _mm512_set1_epi32(static_cast<int>(i));
      const label* je = jp + off[i + 1];
      const label* sb = sp + off[i];
      for (const label* k = jp + off[i]; k < je; k += singleLanes, sb += singleLanes, o += singleLanes) {
        const std::size_t left = static_cast<std::size_t>(je - k);
        const __mmask16 live = left >= singleLanes ? __mmask16(0xFFFF) : static_cast<__mmask16>((1u << left) - 1);
        __m512i jv = _mm512_maskz_loadu_epi32(live, k);
        __m512i sv = _mm512_maskz_loadu_epi32(live, sb);
        // Lanes that are no pair: past the row's end, or i itself.
        const __mmask16 none = static_cast<__mmask16>(_mm512_cmpeq_epi32_mask(jv, iv) | static_cast<__mmask16>(~live));
        jv = _mm512_mask_blend_epi32(none, jv, iv);
        sv = _mm512_mask_blend_epi32(none, sv, spareLanes);
        _mm512_storeu_si512(bj + o, jv);
        _mm512_storeu_si512(bslot + o, sv);
        // The particles' positions by the list's own indices (those just
        // stored would come back through store forwarding, which a vector
        // store to scalar loads defeats); lanes past the row's end read i.
        const label* jj = k;
        label tail[singleLanes];
        if (left < singleLanes) {
          for (std::size_t l = 0; l < singleLanes; ++l) tail[l] = l < left ? k[l] : static_cast<label>(i);
          jj = tail;
        }
        __m512d half[2][3];
        for (int h = 0; h < 2; ++h) {
          __m256d xr[8];
          for (int l = 0; l < 8; ++l) xr[l] = _mm256_maskz_loadu_pd(0x7, X[jj[8 * h + l]].data());
          __m512d fld[4];
          transpose4(xr, fld);
          half[h][0] = _mm512_sub_pd(xi, fld[0]);
          half[h][1] = _mm512_sub_pd(yi, fld[1]);
          half[h][2] = D == 3 ? _mm512_sub_pd(zi, fld[2]) : _mm512_setzero_pd();
          if (image) {
            half[h][0] = foldImage(half[h][0], image->L[0], image->inv[0]);
            half[h][1] = foldImage(half[h][1], image->L[1], image->inv[1]);
            if constexpr (D == 3) half[h][2] = foldImage(half[h][2], image->L[2], image->inv[2]);
          }
        }
        __mmask16 in = 0;
        __m512d d2[2];
        for (int h = 0; h < 2; ++h) {
          d2[h] = _mm512_fmadd_pd(half[h][1], half[h][1], _mm512_mul_pd(half[h][0], half[h][0]));
          if constexpr (D == 3) d2[h] = _mm512_fmadd_pd(half[h][2], half[h][2], d2[h]);
          in = static_cast<__mmask16>(in | (_mm512_cmp_pd_mask(d2[h], limit, _CMP_LT_OQ) << (8 * h)));
        }
        _mm512_storeu_ps(br2 + o, toFloats(d2[0], d2[1]));
        in = static_cast<__mmask16>(in & ~none);
        bin[o / singleLanes] = in;
        _mm512_storeu_ps(bdx + o, toFloats(half[0][0], half[1][0]));
        _mm512_storeu_ps(bdy + o, toFloats(half[0][1], half[1][1]));
        if constexpr (D == 3) _mm512_storeu_ps(bdz + o, toFloats(half[0][2], half[1][2]));
      }
    }
    rowStart[rows] = o;
    // w'/r of the batch in one call (outside the support: masked below).
    c.kernel->valuesF(br2, o, bf);
    for (std::size_t k = 0; k < rows; ++k) {
      const std::size_t row = i0 + k;
      rowInside[k] = 0;
      if (rowStart[k] == rowStart[k + 1]) continue;
      const SphSideT<V> a = broadcastSideF<D>(A[row], B + (D == 3 ? row : 0));
      // A row of one chunk (most of them) sums its own compressed lanes at
      // once; the others go through the buffer. The same tree either way.
      const bool oneChunk = rowStart[k + 1] - rowStart[k] == singleLanes;
      std::size_t n = 0;
      for (std::size_t q = rowStart[k]; q < rowStart[k + 1]; q += singleLanes) {
        const __mmask16 in = bin[q / singleLanes];
        if (in == 0) continue;
        const SphSideT<V> b = loadSidesF<D>(A, B, bj + q);
        const SphPairT<V> p{_mm512_loadu_ps(bdx + q), _mm512_loadu_ps(bdy + q),
                            D == 3 ? _mm512_loadu_ps(bdz + q) : _mm512_setzero_ps(), _mm512_loadu_ps(br2 + q),
                            _mm512_maskz_loadu_ps(in, bf + q)};
        SphSumsT<V> si{_mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps()};
        SphSumsT<V> sj{_mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps()};
        (terms.template pair<D>(a, b, p, si, sj), ...);
        addSumsF(S, bslot + q, sj.ax, sj.ay, sj.az, sj.r);
        // i's sums of the pairs inside the support, compressed to the
        // front in their order.
        const __m512 cx = _mm512_maskz_compress_ps(in, si.ax), cy = _mm512_maskz_compress_ps(in, si.ay);
        const __m512 cz = D == 3 ? _mm512_maskz_compress_ps(in, si.az) : _mm512_setzero_ps();
        const __m512 cr = _mm512_maskz_compress_ps(in, si.r);
        n += static_cast<std::size_t>(__builtin_popcount(in));
        if (oneChunk) {
          // As the sum below would take them: zero plus the lanes.
          const __m512 z = _mm512_setzero_ps();
          addLaneSumsF(S[rowSlot[row]], _mm512_add_ps(z, cx), _mm512_add_ps(z, cy), _mm512_add_ps(z, cz),
                       _mm512_add_ps(z, cr));
        } else {
          // To the row's part of the buffer, after its earlier chunks'.
          float* o = own + rowStart[k] + n - static_cast<std::size_t>(__builtin_popcount(in));
          _mm512_storeu_ps(o, cx);
          _mm512_storeu_ps(o + entries, cy);
          if constexpr (D == 3) _mm512_storeu_ps(o + 2 * entries, cz);
          _mm512_storeu_ps(o + 3 * entries, cr);
        }
      }
      rowInside[k] = oneChunk ? 0 : n;
      inside += n;
    }
    // The sums of the other rows' own particles, once the batch's stores are
    // done (read back at once they would wait for them): the pairs inside
    // the support in their order, by the same tree whatever else the list
    // held. (No row after i in the batch adds to i's slot: their pairs are
    // with particles after them.)
    for (std::size_t k = 0; k < rows; ++k) {
      const std::size_t n = rowInside[k];
      if (n == 0) continue;
      const float* o = own + rowStart[k];
      __m512 ax = _mm512_setzero_ps(), ay = ax, az = ax, ar = ax;
      for (std::size_t q = 0; q < n; q += singleLanes) {
        const __mmask16 m = n - q >= singleLanes ? __mmask16(0xFFFF) : static_cast<__mmask16>((1u << (n - q)) - 1);
        ax = _mm512_add_ps(ax, _mm512_maskz_loadu_ps(m, o + q));
        ay = _mm512_add_ps(ay, _mm512_maskz_loadu_ps(m, o + entries + q));
        if constexpr (D == 3) az = _mm512_add_ps(az, _mm512_maskz_loadu_ps(m, o + 2 * entries + q));
        ar = _mm512_add_ps(ar, _mm512_maskz_loadu_ps(m, o + 3 * entries + q));
      }
      addLaneSumsF(S[rowSlot[i0 + k]], ax, ay, az, ar);
    }
    i0 = i;
  }
  return inside;
}

}  // namespace Spume::detail
