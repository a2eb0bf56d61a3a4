#pragma once
// The pair loops of wcsph.
//
// forEachPair: the loop of the rates. Every pair once (the half list, j > i),
// its terms adding to both particles: what they add to i (si) and to j (sj)
// follows from the symmetry of the pair (grad_j W_ji = -grad_i W_ij), so each
// pair's separation, kernel value and term is computed once for both. A pair
// term of this loop:
//
//   struct Term {
//     struct I { ... };                  // what it reads of i, once a row
//     I load(std::size_t i) const;
//     template <int D> void pair(const I&, const SphPair&, SphSums& si, SphSums& sj) const;
//   };
//
// The sums are accelerations (ax, ay, az) and density rates over m rho (r):
// dU_i/dt = sum a (+ g), drho_i/dt = m rho_i sum r. Each thread adds the j
// side into arrays of its own, summed in thread order at the end: no races,
// and the same result for the same thread count (not across thread counts:
// the order of additions changes). Given several terms (the pressure term,
// a viscosity and a density diffusion: SphFusedRates), the pairs are gathered
// once for all: the fused evaluation of the rates. One term alone is a
// model's own pass.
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
// count. Rows go to the threads in contiguous blocks of about equal pair
// counts (rowBlock).
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <tuple>
#include <vector>

#include "SphContext.hpp"
#include "numerics/Kernel.hpp"

namespace Spume {

struct SphRow {
  std::size_t i = 0;
  std::size_t n = 0;  // pairs inside the support
  // Per pair k < n: neighbour, x_ij components (z only in 3D), r^2, w, w'/r.
  label* j = nullptr;
  scalar *dx = nullptr, *dy = nullptr, *dz = nullptr, *r2 = nullptr, *w = nullptr, *f = nullptr;
};

namespace detail {

// Per-thread storage of one row; sized for the longest row.
struct SphRowBuffer {
  std::vector<label> j;
  std::vector<scalar> dx, dy, dz, r2, w, f;
  void reserve(std::size_t n) {
    if (j.size() >= n) return;
    for (auto* v : {&dx, &dy, &dz, &r2, &w, &f}) v->resize(n);
    j.resize(n);
  }
  SphRow row() {
    SphRow r;
    r.j = j.data();
    r.dx = dx.data();
    r.dy = dy.data();
    r.dz = dz.data();
    r.r2 = r2.data();
    r.w = w.data();
    r.f = f.data();
    return r;
  }
};

// The rows of thread t of n: a contiguous block holding about 1/n of the
// pairs (rows differ in length: those of wall particles are short), fixed by
// the thread count.
inline std::pair<std::size_t, std::size_t> rowBlock(const PairIndex& L, int t, int n) {
  const std::size_t np = L.particles(), total = L.pairs();
  const auto at = [&](int u) {
    if (u >= n) return np;
    const std::size_t target = total * static_cast<std::size_t>(u) / static_cast<std::size_t>(n);
    return static_cast<std::size_t>(std::lower_bound(L.offsets.begin(), L.offsets.begin() + np, target) -
                                    L.offsets.begin());
  };
  return {t == 0 ? 0 : at(t), at(t + 1)};
}

inline constexpr int blocksPerThread = 8;

// The neighbours j in [jb, je) of particle i that lie inside the support,
// with x_ij and r^2, into r's arrays; returns how many. Every pair is
// written, the count moves on only inside the support (no branch to
// mispredict).
template <int D>
inline std::size_t gatherRow(const Vec3* x, std::size_t i, const label* jb, const label* je, scalar r2max,
                             const SphRow& r) {
  const scalar xi = x[i].x(), yi = x[i].y(), zi = x[i].z();
  std::size_t n = 0;
  for (const label* k = jb; k < je; ++k) {
    const label j = *k;
    const scalar ddx = xi - x[j].x(), ddy = yi - x[j].y();
    scalar d2 = ddx * ddx + ddy * ddy;
    r.j[n] = j;
    r.dx[n] = ddx;
    r.dy[n] = ddy;
    if constexpr (D == 3) {
      const scalar ddz = zi - x[j].z();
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
    buffer.reserve(c.longestRow);
    SphRow r = buffer.row();
    const auto [lo, hi] = rowBlock(L, omp_get_thread_num(), omp_get_num_threads());
    for (std::size_t i = lo; i < hi; ++i) {
      if (!(terms.wants(i) || ...)) continue;
      const std::size_t n = gatherRow<D>(x, i, jp + off[i], jp + off[i + 1], r2max, r);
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
  return c.dim == 3 ? detail::forEachRowD<3>(c, terms...) : detail::forEachRowD<2>(c, terms...);
}

// One pair of the half list: i < j, x_ij = x_i - x_j, f = w'(r)/r.
struct SphPair {
  std::size_t i;
  label j;
  scalar dx, dy, dz, r2, f;
};

// What the pair terms add up for one particle (see forEachPair).
struct SphSums {
  scalar ax = 0, ay = 0, az = 0, r = 0;
};

// How forEachPair's sums land in dUdt and drhodt: set (the first pass of an
// evaluation: moving particles get the sums plus g, the rest zero; evolving
// densities m rho r, the rest zero) or add (the sums added where they apply).
enum class SphSumsTo { set, add };

namespace detail {

// One thread's j-side sums, structure of arrays.
struct SphSumArrays {
  // Per particle: the sums of the rates (the acceleration's components, the
  // density rate's r), side by side: one cache line a neighbour.
  std::vector<SphSums> s;
  void zero(std::size_t n) { s.assign(n, SphSums{}); }
};

inline SphSumArrays& threadSums() {
  static thread_local SphSumArrays s;
  return s;
}

template <int D, class... Terms>
std::size_t forEachPairD(const SphContext& c, SphSumsTo mode, std::vector<Vec3>& dUdt, std::vector<scalar>& drhodt,
                         const Terms&... terms) {
  const PairIndex& L = *c.halfPairs;
  const std::size_t np = L.particles();
  const Vec3* x = c.x->data();
  const std::size_t* off = L.offsets.data();
  const label* jp = L.j.data();
  const scalar r2max = c.kernel->radius() * c.kernel->radius();
  if (mode == SphSumsTo::set) {
    dUdt.resize(np);
    drhodt.resize(np);
  }
  // In add mode an empty vector takes no sums.
  const bool toU = dUdt.size() == np, toRho = drhodt.size() == np;
  const int nt = omp_get_max_threads();
  // The threads' sums, found by thread number (kept: no allocation a call).
  static thread_local std::vector<SphSumArrays*> table;
  table.assign(nt, nullptr);
  SphSumArrays** sums = table.data();  // the calling thread's table, for all threads
  std::size_t inside = 0;
#pragma omp parallel num_threads(nt) reduction(+ : inside)
  {
    const int t = omp_get_thread_num(), n = omp_get_num_threads();
    SphRowBuffer& buffer = rowBuffer();
    buffer.reserve(c.longestRow);
    SphRow r = buffer.row();
    SphSumArrays& mine = threadSums();
    mine.zero(np);
    sums[t] = &mine;
    SphSums* S = mine.s.data();
    // Blocks of rows dealt out in turn (the density of pairs varies over
    // the domain), fixed by the thread count.
    for (int block = t; block < n * blocksPerThread; block += n) {
      const auto [lo, hi] = rowBlock(L, block, n * blocksPerThread);
      for (std::size_t i = lo; i < hi; ++i) {
        const std::size_t m = gatherRow<D>(x, i, jp + off[i], jp + off[i + 1], r2max, r);
        if (m == 0) continue;
        c.kernel->values(r.r2, m, nullptr, r.f);
        inside += m;
        const auto is = std::make_tuple(terms.load(i)...);
        SphSums si;
        for (std::size_t q = 0; q < m; ++q) {
          const label j = r.j[q];
          const SphPair p{i, j, r.dx[q], r.dy[q], D == 3 ? r.dz[q] : scalar(0), r.r2[q], r.f[q]};
          SphSums sj;
          std::apply([&](const auto&... iv) { (terms.template pair<D>(iv, p, si, sj), ...); }, is);
          SphSums& t = S[j];
          t.ax += sj.ax;
          t.ay += sj.ay;
          if constexpr (D == 3) t.az += sj.az;
          t.r += sj.r;
        }
        SphSums& t = S[i];
        t.ax += si.ax;
        t.ay += si.ay;
        if constexpr (D == 3) t.az += si.az;
        t.r += si.r;
      }
    }
#pragma omp barrier
    // The sums, in thread order.
    const std::vector<char>& moves = *c.moves;
    const std::vector<char>& evolves = *c.evolves;
    const scalar* rho = c.rho->data();
    const scalar mass = c.mass;
    const Vec3 g = c.g;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      Vec3 a = Vec3::Zero();
      scalar rr = 0;
      for (int u = 0; u < n; ++u) {
        const SphSums& t = sums[u]->s[i];
        a += Vec3(t.ax, t.ay, t.az);
        rr += t.r;
      }
      if (mode == SphSumsTo::set) {
        dUdt[i] = moves[i] ? Vec3(a + g) : Vec3::Zero();
        drhodt[i] = evolves[i] ? mass * rho[i] * rr : 0;
      } else {
        if (toU && moves[i]) dUdt[i] += a;
        if (toRho && evolves[i]) drhodt[i] += mass * rho[i] * rr;
      }
    }
  }
  // Each pair is two neighbour relations (i of j and j of i).
  return 2 * inside;
}

}  // namespace detail

// Runs the pair terms over the half list; the sums go to dUdt and drhodt as
// `mode` says. Returns the neighbour relations inside the support (twice the
// pairs): the interactions, counted as the full list would.
template <class... Terms>
std::size_t forEachPair(const SphContext& c, SphSumsTo mode, std::vector<Vec3>& dUdt, std::vector<scalar>& drhodt,
                        const Terms&... terms) {
  return c.dim == 3 ? detail::forEachPairD<3>(c, mode, dUdt, drhodt, terms...)
                    : detail::forEachPairD<2>(c, mode, dUdt, drhodt, terms...);
}

}  // namespace Spume
