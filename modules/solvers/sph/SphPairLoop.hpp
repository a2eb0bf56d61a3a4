#pragma once
// The pair loops of wcsph.
//
// forEachPair: the loop of the rates. Every pair once (the half list, j > i),
// its terms adding to both particles: what they add to i (si) and to j (sj)
// follows from the symmetry of the pair (grad_j W_ji = -grad_i W_ij), so each
// pair's separation, kernel value and term is computed once for both. A pair
// term of this loop reads only what the loop gives it, the two particles'
// state (SphSide: velocity, viscous velocity, rho, 1/rho, m p/rho^2, the
// fourtakas rhoH, the fluid flag) and the pair (SphPair: x_ij, r^2, w'/r),
// and is written once for a scalar pair and for a vector of pairs:
//
//   struct Term {
//     template <int D, class T>   // T: scalar, or eight in SIMD lanes
//     void pair(const SphSideT<T>& i, const SphSideT<T>& j, const SphPairT<T>& p,
//               SphSumsT<T>& si, SphSumsT<T>& sj) const;
//   };
//
// so it may branch on T = scalar only, and selects (sphSelect) otherwise. A
// term with a member rhoH (per-particle hydrostatic densities) has them
// gathered too.
//
// The sums are accelerations (ax, ay, az) and density rates over m rho (r):
// dU_i/dt = sum a (+ g), drho_i/dt = m rho_i sum r. The rows go in a fixed
// number of contiguous blocks (SphBlocks.hpp); each thread runs its own
// share of them first (the particles its per-particle passes touched, in its
// cache), then helps with what is left of the others'; each block adds into
// slots of its own, and the slots of each
// particle are summed in block order at the end: no races, a slow core holds
// no one back, and the result does not depend on the thread count or the
// schedule (SphRun.ResultsDoNotDependOnTheThreadCount). Given several terms
// (the pressure term, a viscosity and a density diffusion: SphFusedRates),
// the pairs are gathered once for all: the fused evaluation of the rates. One
// term alone is a model's own pass.
//
// Two builds of the rows: one pair at a time (pairRowsScalar, any CPU), and
// eight at a time in AVX-512 (pairRowsAvx512, SphPairSimd.hpp), taken at run
// time where the CPU has it (core/simd.hpp; SPUME_SIMD=off keeps the first).
// They differ in the order of additions only (SphRun.Avx512PairsEqualTheScalarPairs).
//
// forEachRow: every row whole (the full list, each pair in both rows), for
// models that read the kernel's w or work on one side only (XSPH, the wall
// pressure of adami). For each particle i it gathers the row of the
// Verlet list into local arrays (L1-resident): the neighbours j inside the
// kernel's support (the skin's pairs dropped), x_ij = x_i - x_j component by
// component, r^2, and the kernel's w (when a term asks for it) and w'/r from
// one virtual call per row. Then every term given to it works through the
// row, one after the other:
//
//   struct Term {
//     bool wants(std::size_t i) const;             // does row i concern it?
//     bool needsW() const;                         // does it read row.w?
//     template <int D> void row(const SphRow& r);  // sum over r, write for r.i
//   };
//
// Each row's sums are its own, so the result does not depend on the thread
// count. Rows go to the threads in contiguous blocks of about equal work
// (rowBlock).
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "SphBlocks.hpp"
#include "SphContext.hpp"
#include "SphPairTerm.hpp"
#include "SphRecords.hpp"
#include "core/error.hpp"
#include "numerics/Kernel.hpp"

namespace Spume {

struct SphRow {
  std::size_t i = 0;
  std::size_t n = 0;  // pairs inside the support
  // Per pair k < n: neighbour, x_ij components (z only in 3D), r^2, w, w'/r.
  label* j = nullptr;
  label* slot = nullptr;  // forEachPair's AVX-512 rows: where j's sums go
  scalar *dx = nullptr, *dy = nullptr, *dz = nullptr, *r2 = nullptr, *w = nullptr, *f = nullptr;
};

namespace detail {

// Per-thread storage of one row; sized for the longest row.
struct SphRowBuffer {
  std::vector<label> j, slot;
  std::vector<scalar> dx, dy, dz, r2, w, f;
  void reserve(std::size_t n) {
    if (j.size() >= n) return;
    for (auto* v : {&dx, &dy, &dz, &r2, &w, &f}) v->resize(n);
    j.resize(n);
    slot.resize(n);
  }
  SphRow row() {
    SphRow r;
    r.j = j.data();
    r.slot = slot.data();
    r.dx = dx.data();
    r.dy = dy.data();
    r.dz = dz.data();
    r.r2 = r2.data();
    r.w = w.data();
    r.f = f.data();
    return r;
  }
};

// By pairs (the row offsets; rows differ in length: those of wall particles
// are short).
inline std::pair<std::size_t, std::size_t> rowBlock(const PairIndex& L, int t, int n) {
  return rowBlock(L.offsets.data(), L.particles(), static_cast<std::size_t>(t), static_cast<std::size_t>(n));
}

// The neighbours j in [jb, je) of particle i that lie inside the support,
// with x_ij (at its minimum image where there are periodic directions) and
// r^2, into r's arrays; returns how many. Every pair is written, the count
// moves on only inside the support (no branch to mispredict).
template <int D>
inline std::size_t gatherRow(const Vec3* x, std::size_t i, const label* jb, const label* je, scalar r2max,
                             const SphRow& r, const label* slots = nullptr, const SphImage* image = nullptr) {
  const scalar xi = x[i].x(), yi = x[i].y(), zi = x[i].z();
  std::size_t n = 0;
  for (const label* k = jb; k < je; ++k) {
    const label j = *k;
    scalar ddx = xi - x[j].x(), ddy = yi - x[j].y();
    if (image) {
      ddx = SphImage::fold(ddx, image->L[0], image->inv[0]);
      ddy = SphImage::fold(ddy, image->L[1], image->inv[1]);
    }
    scalar d2 = ddx * ddx + ddy * ddy;
    r.j[n] = j;
    if (slots) r.slot[n] = slots[k - jb];
    r.dx[n] = ddx;
    r.dy[n] = ddy;
    if constexpr (D == 3) {
      scalar ddz = zi - x[j].z();
      if (image) ddz = SphImage::fold(ddz, image->L[2], image->inv[2]);
      d2 += ddz * ddz;
      r.dz[n] = ddz;
    }
    r.r2[n] = d2;
    n += d2 < r2max;
  }
  return n;
}

inline SphRowBuffer& rowBuffer() {
  static thread_local SphRowBuffer b;
  return b;
}

template <int D, class... Terms>
std::size_t forEachRowD(const SphContext& c, Terms&... terms) {
  const PairIndex& L = *c.pairs;
  const Vec3* x = c.x->data();
  const std::size_t* off = L.offsets.data();
  const label* jp = L.j.data();
  const scalar r2max = c.kernel->radius() * c.kernel->radius();
  const bool needsW = (terms.needsW() || ...);
  std::size_t inside = 0;
#pragma omp parallel reduction(+ : inside)
  {
    SphRowBuffer& buffer = rowBuffer();
    buffer.reserve(c.loop->longestRow);
    SphRow r = buffer.row();
    const auto [lo, hi] = rowBlock(L, omp_get_thread_num(), omp_get_num_threads());
    for (std::size_t i = lo; i < hi; ++i) {
      if (!(terms.wants(i) || ...)) continue;
      const std::size_t n = gatherRow<D>(x, i, jp + off[i], jp + off[i + 1], r2max, r, nullptr, c.image);
      r.i = i;
      r.n = n;
      c.kernel->values(r.r2, n, needsW ? r.w : nullptr, r.f);
      inside += n;
      ((terms.wants(i) ? terms.template row<D>(r) : void()), ...);
    }
  }
  return inside;
}

}  // namespace detail

// Runs the terms over every row some term wants; returns the pairs inside
// the support of those rows.
template <class... Terms>
std::size_t forEachRow(const SphContext& c, Terms&... terms) {
  // The solver keeps the full list only for models that say they read rows
  // (SphBoundary::readsRows, XSPH).
  if (!c.pairs) throw FatalError("wcsph: a model reads whole rows of pairs without saying so (SphBoundary::readsRows)");
  return c.dim == 3 ? detail::forEachRowD<3>(c, terms...) : detail::forEachRowD<2>(c, terms...);
}

// What a pair term sees of a pair (i < j, T = scalar, or a SIMD vector of
// pairs): x_ij = x_i - x_j, r^2, f = w'(r)/r,
template <class T>
struct SphPairT {
  T dx, dy, dz, r2, f;
};
// of each particle: SphSideT (SphRecords.hpp),
// and what it adds up for a particle: acceleration and density rate over m rho.
template <class T>
struct SphSumsT {
  T ax{}, ay{}, az{}, r{};
};
using SphPair = SphPairT<scalar>;
using SphSide = SphSideT<scalar>;
// One cache line holds two; the AVX-512 loop adds a pair's four sums to j
// in one 32-byte operation.
struct alignas(32) SphSums : SphSumsT<scalar> {};
static_assert(sizeof(SphSums) == 4 * sizeof(scalar));

// A constant of a term in the precision of T: itself for a scalar, in every
// lane for a SIMD vector (a vector of floats takes no double).
template <class T>
[[gnu::always_inline]] inline T sphLane(scalar x) {
  if constexpr (std::is_arithmetic_v<T>)
    return T(x);
  else
    return T{} + static_cast<std::remove_cvref_t<decltype(std::declval<T>()[0])>>(x);
}

// a where the mask holds, b elsewhere (a SIMD lane mask, or a bool).
template <class M, class T>
inline T sphSelect(const M& mask, const T& a, const T& b) {
  return mask ? a : b;
}

// How forEachPair's sums land in dUdt and drhodt: set (the first pass of an
// evaluation: moving particles get the sums plus g, the rest zero; evolving
// densities m rho r, the rest zero) or add (the sums added where they apply).
enum class SphSumsTo { set, add };

// What a pass of forEachPair reports: the neighbour relations inside the
// support (twice the pairs: the interactions, counted as the full list would)
// and, after a set pass, the largest |dU/dt|^2 of a moving particle (what
// later passes add is not in it).
struct SphPassResult {
  std::size_t interactions = 0;
  scalar maxAcceleration2 = 0;
};

namespace detail {

// The slots of forEachPair's blocks (SphBlocks): written by the blocks, read
// by the reduction, which leaves them zero; kept from call to call (no
// allocation a call, and all zero between calls: a grown buffer is padded
// with zeros).
inline std::vector<SphSums>& blockSums() {
  static std::vector<SphSums> s;
  return s;
}
// The same in single precision, for the single-precision rows
// (SphPairSingle.hpp): four floats a slot.
struct alignas(16) SphSumsF {
  float ax, ay, az, r;
};
inline std::vector<SphSumsF>& blockSumsF() {
  static std::vector<SphSumsF> s;
  return s;
}

// A thread's share of forEachPair's blocks: the next one to take and the
// end; a cache line each.
struct alignas(64) BlockShare {
  std::atomic<std::size_t> next{0};
  std::size_t end = 0;
};
// At least n shares, kept from call to call (each thread sets its own);
// called outside the parallel region.
inline BlockShare* blockShares(int n) {
  static std::vector<BlockShare> s;
  if (s.size() < static_cast<std::size_t>(n)) s = std::vector<BlockShare>(static_cast<std::size_t>(n));
  return s.data();
}

// The hydrostatic densities some term reads (fourtakas), or null.
template <class Term>
const scalar* hydrostaticOf(const Term& t) {
  if constexpr (requires { t.rhoH; })
    return t.rhoH;
  else
    return nullptr;
}

// The records of doubles of every particle from the state the terms read
// (SphRecords.hpp), for the scalar rows and the AVX-512 double ones (whose
// simdRecords inlines it into a function compiled for AVX-512).
template <int D>
[[gnu::always_inline]] inline void writeDoubleRecords(const SphContext& c, const SphState& st) {
  SphRecords& R = doubleRecordStore();
  const std::size_t np = c.x->size();
  R.a.resize(np);
  R.b.resize(D == 3 ? np : 0);
  SphRecordA* A = R.a.data();
  SphRecordB* B = R.b.data();
#pragma omp parallel
  for (const auto& [lo, hi] : sphThreadRanges(c.loop, static_cast<std::size_t>(omp_get_thread_num()),
                                              static_cast<std::size_t>(omp_get_num_threads()), np))
    for (std::size_t k = lo; k < hi; ++k) packRecord<D, scalar, 4>(st, k, A[k].v, D == 3 ? B[k].v : nullptr);
}
template <int D>
void scalarRecords(const SphContext& c, const SphState& st) {
  writeDoubleRecords<D>(c, st);
}

// What a pass over the rows of the half list reads of it and of the
// blocks, once a call.
struct SphHalfRows {
  const label *slot, *rowSlot, *j;
  const std::size_t* off;
  const Vec3* x;
  const SphImage* image;
  scalar r2max;
  explicit SphHalfRows(const SphContext& c)
      : slot(c.loop->blocks->slot.data()),
        rowSlot(c.loop->blocks->rowSlot.data()),
        j(c.halfPairs->j.data()),
        off(c.halfPairs->offsets.data()),
        x(c.x->data()),
        image(c.image),
        r2max(c.kernel->radius() * c.kernel->radius()) {}
  // Row i's pairs inside the support into r (gatherRow), with their slots.
  template <int D>
  std::size_t gather(std::size_t i, const SphRow& r) const {
    return gatherRow<D>(x, i, j + off[i], j + off[i + 1], r2max, r, slot + off[i], image);
  }
};

// to += s, in the precision of the slot (double or float).
template <int D, class Slot, class Sums>
[[gnu::always_inline]] inline void accumulate(Slot& to, const Sums& s) {
  using T = std::remove_reference_t<decltype(to.ax)>;
  to.ax += static_cast<T>(s.ax);
  to.ay += static_cast<T>(s.ay);
  if constexpr (D == 3) to.az += static_cast<T>(s.az);
  to.r += static_cast<T>(s.r);
}

// The rows [lo, hi) of the half list (a block of SphBlocks) through the
// terms, one pair at a time; the sums into the block's slots in S. Returns
// the pairs inside the support.
template <int D, class... Terms>
std::size_t pairRowsScalar(const SphContext& c, std::size_t lo, std::size_t hi, SphRow& r, SphSums* S,
                           const Terms&... terms) {
  const SphRecords& R = doubleRecordStore();
  const SphRecordA* A = R.a.data();
  const SphRecordB* B = R.b.data();
  const auto side = [&](std::size_t k) {
    const SphRecordSlots<D> g{A[k], D == 3 ? B + k : nullptr};
    return SPUME_SPH_SIDE_FROM_SLOTS(scalar, g);
  };
  const SphHalfRows h(c);
  std::size_t inside = 0;
  for (std::size_t i = lo; i < hi; ++i) {
    const std::size_t m = h.gather<D>(i, r);
    if (m == 0) continue;
    c.kernel->values(r.r2, m, nullptr, r.f);
    inside += m;
    const SphSide a = side(i);
    SphSumsT<scalar> si;
    for (std::size_t q = 0; q < m; ++q) {
      const label j = r.j[q];
      const SphPair p{r.dx[q], r.dy[q], D == 3 ? r.dz[q] : scalar(0), r.r2[q], r.f[q]};
      const SphSide b = side(static_cast<std::size_t>(j));
      SphSumsT<scalar> sj;
      (terms.template pair<D>(a, b, p, si, sj), ...);
      accumulate<D>(S[r.slot[q]], sj);
    }
    accumulate<D>(S[h.rowSlot[i]], si);
  }
  return inside;
}

// The pair terms of other plugins (SphPairTerm.hpp) over the rows [lo, hi)
// of a block, after the block's built-in rows: each row gathered again in
// double precision, one virtual call a term and a row, and the sums into the
// same slots (S: double or float), in the same order whatever the build.
template <int D, class Slot>
void pairTermRows(const SphContext& c, std::size_t lo, std::size_t hi, SphRow& r, Slot* S) {
  const std::vector<const SphPairTerm*>& terms = *c.pairTerms;
  const SphHalfRows h(c);
  bool needsW = false;
  for (const SphPairTerm* t : terms) needsW = needsW || t->needsW();
  static thread_local std::vector<SphTermSum> sj;
  if (sj.size() < c.loop->longestRow) sj.resize(c.loop->longestRow);

  for (std::size_t i = lo; i < hi; ++i) {
    const std::size_t m = h.gather<D>(i, r);
    if (m == 0) continue;
    c.kernel->values(r.r2, m, needsW ? r.w : nullptr, r.f);
    const SphPairChunk chunk{i, m, r.j, r.dx, r.dy, D == 3 ? r.dz : nullptr, r.r2, needsW ? r.w : nullptr, r.f};
    std::fill(sj.begin(), sj.begin() + static_cast<long>(m), SphTermSum{});
    SphTermSum si;
    for (const SphPairTerm* t : terms) t->pairs(c, chunk, si, sj.data());
    for (std::size_t q = 0; q < m; ++q) accumulate<D>(S[r.slot[q]], sj[q]);
    accumulate<D>(S[h.rowSlot[i]], si);
  }
}

}  // namespace detail
}  // namespace Spume

#include "SphPairSimd.hpp"

namespace Spume {
namespace detail {

template <int D, class... Terms>
SphPassResult forEachPairD(const SphContext& c, SphSumsTo mode, std::vector<Vec3>& dUdt, std::vector<scalar>& drhodt,
                           const Terms&... terms) {
  const PairIndex& L = *c.halfPairs;
  const SphBlocks& K = *c.loop->blocks;
  const std::size_t np = L.particles();
  if (mode == SphSumsTo::set) {
    dUdt.resize(np);
    drhodt.resize(np);
  }
  // In add mode an empty vector takes no sums.
  const bool toU = dUdt.size() == np, toRho = drhodt.size() == np;
  const scalar* rhoH = nullptr;
  ((rhoH = rhoH ? rhoH : hydrostaticOf(terms)), ...);
  SphState st(c, rhoH);
  const bool simd = simdPairs(), single = simd && c.loop->singlePairs;
  if (single)
    singleRecords<D>(c, st);
  else if (simd)
    simdRecords<D>(c, st);
  else
    scalarRecords<D>(c, st);
  std::vector<SphSums>& slots = blockSums();
  std::vector<SphSumsF>& slotsF = blockSumsF();
  if (!single && slots.size() < K.slots()) slots.resize(K.slots() + K.slots() / 8);
  if (single && slotsF.size() < K.slots()) slotsF.resize(K.slots() + K.slots() / 8);
  SphSums* S = slots.data();
  SphSumsF* SF = slotsF.data();
  std::size_t inside = 0;
  scalar a2 = 0;
  BlockShare* share = blockShares(omp_get_max_threads());
  // Other plugins' terms join the first pass of an evaluation.
  const bool withPairTerms = mode == SphSumsTo::set && c.pairTerms && !c.pairTerms->empty();
#pragma omp parallel reduction(+ : inside) reduction(max : a2)
  {
    SphRowBuffer& buffer = rowBuffer();
    buffer.reserve(simdBatch + c.loop->longestRow + 2 * simdLanes);
    SphRow r = buffer.row();
    // Each block adds its pairs' sums into its slots (zero from the last
    // call's reduction). Thread t owns a contiguous share of the blocks and
    // runs it first, then takes what is left of the others' (blockShares):
    // a slow core is helped, and the blocks stay with the thread whose
    // per-particle passes touched their particles (its cache).
    const int t = omp_get_thread_num(), n = omp_get_num_threads();
    const auto ut = static_cast<std::size_t>(t), un = static_cast<std::size_t>(n);
    share[t].next.store(K.firstBlock(ut, un), std::memory_order_relaxed);
    share[t].end = K.firstBlock(ut + 1, un);
#pragma omp barrier
    for (int q = 0; q < n; ++q) {
      BlockShare& from = share[(t + q) % n];
      for (std::size_t b; (b = from.next.fetch_add(1, std::memory_order_relaxed)) < from.end;) {
        const std::size_t lo = K.rows[b], hi = K.rows[b + 1];
        const label spare = static_cast<label>(K.offset[b + 1] - sphSpareSlots);
        inside += single ? pairRowsSingle<D>(c, lo, hi, SF, spare, terms...)
                  : simd ? pairRowsSimd<D>(c, lo, hi, r, S, spare, terms...)
                         : pairRowsScalar<D>(c, lo, hi, r, S, terms...);
        if (withPairTerms) {
          if (single)
            pairTermRows<D>(c, lo, hi, r, SF);
          else
            pairTermRows<D>(c, lo, hi, r, S);
        }
      }
    }
#pragma omp barrier
    // The sums of each particle, its slots in block order (the same order
    // whatever the threads and the schedule): the particles of the thread's
    // own blocks and its part of the rest (SphBlocks::share).
    const SphBlocks::Ranges mine = K.share(ut, un, np);
    const std::size_t* cs = K.coverStart.data();
    const label* cover = K.cover.data();
    const std::vector<char>& moves = *c.moves;
    const std::vector<char>& evolves = *c.evolves;
    const scalar* rho = c.rho->data();
    const scalar mass = c.mass;
    const Vec3 g = c.g;
    for (const auto& [c0, c1] : mine)
      for (std::size_t i = c0; i < c1; ++i) {
        SphSums s{};
        // Each slot is read once, and left zero for the next call.
        if (single) {
          for (std::size_t q = cs[i]; q < cs[i + 1]; ++q) {
            SphSumsF& v = SF[cover[q]];
            s.ax += scalar(v.ax);
            s.ay += scalar(v.ay);
            if constexpr (D == 3) s.az += scalar(v.az);
            s.r += scalar(v.r);
            v = SphSumsF{};
          }
        } else {
          for (std::size_t q = cs[i]; q < cs[i + 1]; ++q) {
            SphSums& v = S[cover[q]];
            s.ax += v.ax;
            s.ay += v.ay;
            if constexpr (D == 3) s.az += v.az;
            s.r += v.r;
            v = SphSums{};
          }
        }
        const Vec3 a(s.ax, s.ay, D == 3 ? s.az : scalar(0));
        if (mode == SphSumsTo::set) {
          dUdt[i] = moves[i] ? Vec3(a + g) : Vec3::Zero();
          if (moves[i]) a2 = std::max(a2, dUdt[i].squaredNorm());
          drhodt[i] = evolves[i] ? mass * rho[i] * s.r : 0;
        } else {
          if (toU && moves[i]) dUdt[i] += a;
          if (toRho && evolves[i]) drhodt[i] += mass * rho[i] * s.r;
        }
      }
  }
  // Each pair is two neighbour relations (i of j and j of i).
  return {2 * inside, a2};
}

}  // namespace detail

// Runs the pair terms over the half list; the sums go to dUdt and drhodt as
// `mode` says (SphPassResult: what it reports).
template <class... Terms>
SphPassResult forEachPair(const SphContext& c, SphSumsTo mode, std::vector<Vec3>& dUdt, std::vector<scalar>& drhodt,
                          const Terms&... terms) {
  return c.dim == 3 ? detail::forEachPairD<3>(c, mode, dUdt, drhodt, terms...)
                    : detail::forEachPairD<2>(c, mode, dUdt, drhodt, terms...);
}

}  // namespace Spume
