#include "particles/NeighbourSearch.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace Spume {

namespace {

// The cell edge is kept this much above the radius so that rounding in the
// cell coordinate can never put two particles closer than the radius into
// cells that are not neighbours.
constexpr scalar cellMargin = 1e-9;

// Cells per particle allowed before cells grow beyond the radius: a box far
// larger than the particle cloud must not cost memory for empty cells.
constexpr long cellsPerParticle = 8;
constexpr long minCellCap = 4096;

// Candidates are tested in blocks of this many; the sorted positions and the
// flags have that much padding.
constexpr label block = 8;

// r_ij is written through a flat pointer.
static_assert(sizeof(Vec3) == 3 * sizeof(scalar));

std::string str(const Vec3& v) {
  std::ostringstream os;
  os.precision(10);
  os << '(' << v[0] << ' ' << v[1] << ' ' << v[2] << ')';
  return os.str();
}

}  // namespace

NeighbourSearch::NeighbourSearch(int dimension, scalar radius) : dim_(dimension), radius_(radius), cellEdge_(radius) {
  if (dimension != 2 && dimension != 3)
    throw FatalError("NeighbourSearch: dimension must be 2 or 3, got " + std::to_string(dimension));
  if (!(radius > 0) || !std::isfinite(radius))
    throw FatalError("NeighbourSearch: the radius must be positive, got " + std::to_string(radius));
}

void NeighbourSearch::setCellEdge(scalar edge) {
  if (!(edge >= radius_) || !std::isfinite(edge))
    throw FatalError("NeighbourSearch: the cell edge must be finite and at least the radius " +
                     std::to_string(radius_) + ", got " + std::to_string(edge));
  cellEdge_ = edge;
}

void NeighbourSearch::setBox(const SearchBox& box) {
  for (int d = 0; d < dim_; ++d) {
    const bool ok = std::isfinite(box.min[d]) && std::isfinite(box.max[d]) &&
                    (box.periodic[d] ? box.max[d] > box.min[d] : box.max[d] >= box.min[d]);
    if (!ok)
      throw FatalError("NeighbourSearch: invalid domain box " + str(box.min) + " " + str(box.max) +
                       (box.periodic[d] ? " (a periodic direction needs max > min)" : ""));
  }
  box_ = box;
  for (int d = dim_; d < 3; ++d) box_.periodic[d] = false;
  haveBox_ = true;
}

std::vector<label> NeighbourSearch::cellOrder() const {
  std::vector<label> perm(sorted_);
  perm.insert(perm.end(), ignored_.begin(), ignored_.end());
  return perm;
}

void NeighbourSearch::build(const std::vector<Vec3>& x, NeighbourList& list) { buildMasked(x, list, nullptr); }

void NeighbourSearch::build(const std::vector<Vec3>& x, NeighbourList& list,
                            const std::vector<unsigned char>& needsRow) {
  if (needsRow.size() != x.size())
    throw FatalError("NeighbourSearch: the row mask has " + std::to_string(needsRow.size()) + " entries for " +
                     std::to_string(x.size()) + " particles");
  buildMasked(x, list, needsRow.data());
}

void NeighbourSearch::buildMasked(const std::vector<Vec3>& x, NeighbourList& list, const unsigned char* needsRow) {
  if (x.size() >= static_cast<std::size_t>(std::numeric_limits<label>::max() / cellsPerParticle))
    throw FatalError("NeighbourSearch: too many particles (" + std::to_string(x.size()) + ")");
  if (dim_ == 2)
    buildDim<2>(x, list, needsRow);
  else
    buildDim<3>(x, list, needsRow);
}

template <int D>
void NeighbourSearch::buildDim(const std::vector<Vec3>& x, NeighbourList& list, const unsigned char* needsRow) {
  const std::size_t n = x.size();
  setupGrid<D>(x);
  bin<D>(x);

  list.radius = radius_;
  list.offsets.resize(n + 1);
  std::size_t* off = list.offsets.data();
  off[0] = 0;
  for (label i : ignored_) off[i + 1] = 0;
  const bool minImage = minImage_[0] || minImage_[1] || minImage_[2];
  if (minImage)
    candidatePass<D, true>(off, needsRow);
  else
    candidatePass<D, false>(off, needsRow);

  // Prefix sum of the row lengths, in two sweeps over one chunk per thread.
  std::vector<std::size_t> partial(omp_get_max_threads() + 1, 0);
#pragma omp parallel
  {
    const std::size_t t = omp_get_thread_num(), nt = omp_get_num_threads();
    const std::size_t b = 1 + n * t / nt, e = 1 + n * (t + 1) / nt;
    std::size_t sum = 0;
    for (std::size_t i = b; i < e; ++i) sum += off[i];
    partial[t + 1] = sum;
#pragma omp barrier
#pragma omp single
    for (std::size_t k = 1; k <= nt; ++k) partial[k] += partial[k - 1];
    std::size_t run = partial[t];
    for (std::size_t i = b; i < e; ++i) {
      run += off[i];
      off[i] = run;
    }
  }

  // Grow with some headroom, so that a pair count that creeps up from step to
  // step does not reallocate every time.
  const std::size_t total = off[n];
  if (total > list.j.capacity()) {
    const std::size_t cap = total + total / 8;
    // Cleared first: the old pairs need no copying.
    list.j.clear();
    list.rij.clear();
    list.dist.clear();
    list.j.reserve(cap);
    if (geometry_) {
      list.rij.reserve(cap);
      list.dist.reserve(cap);
    }
  }
  list.j.resize(total);
  // Without the geometry the list holds the indices only.
  list.rij.resize(geometry_ ? total : 0);
  list.dist.resize(geometry_ ? total : 0);
  if (minImage)
    fillPass<D, true>(list);
  else
    fillPass<D, false>(list);
}

template <int D>
void NeighbourSearch::setupGrid(const std::vector<Vec3>& x) {
  const long n = static_cast<long>(x.size());
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (haveBox_) {
    lo = box_.min;
    hi = box_.max;
  } else if (n > 0) {
    scalar l0 = x[0][0], l1 = x[0][1], l2 = x[0][2], h0 = l0, h1 = l1, h2 = l2;
    long bad = n;
#pragma omp parallel for schedule(static) reduction(min : l0, l1, l2, bad) reduction(max : h0, h1, h2)
    for (long i = 0; i < n; ++i) {
      const Vec3& p = x[i];
      bool finite = true;
      for (int d = 0; d < D; ++d) finite = finite && std::isfinite(p[d]);
      if (!finite) bad = std::min(bad, i);
      l0 = std::min(l0, p[0]);
      h0 = std::max(h0, p[0]);
      l1 = std::min(l1, p[1]);
      h1 = std::max(h1, p[1]);
      if constexpr (D == 3) {
        l2 = std::min(l2, p[2]);
        h2 = std::max(h2, p[2]);
      }
    }
    if (bad < n)
      throw FatalError("NeighbourSearch: particle " + std::to_string(bad) + " has a non-finite position " +
                       str(x[bad]));
    lo = Vec3(l0, l1, l2);
    hi = Vec3(h0, h1, h2);
  }

  const long cap = std::max(cellsPerParticle * n, minCellCap);
  long total = 1;
  for (int d = 0; d < 3; ++d) {
    long nc = 1;
    if (d < D) {
      const scalar cells = std::floor((hi[d] - lo[d]) / (cellEdge_ * (1 + cellMargin)));
      nc = static_cast<long>(std::clamp(cells, scalar(1), scalar(cap)));
    }
    nCells_[d] = nc;
    total *= nc;
  }
  while (total > cap) {
    const scalar f = std::pow(scalar(total) / scalar(cap), scalar(1) / D) * (1 + cellMargin);
    total = 1;
    for (int d = 0; d < D; ++d) {
      nCells_[d] = std::max(1L, static_cast<long>(std::floor(nCells_[d] / f)));
      total *= nCells_[d];
    }
  }
  for (int d = 0; d < 3; ++d) {
    const scalar extent = hi[d] - lo[d];
    origin_[d] = lo[d];
    invEdge_[d] = nCells_[d] > 1 ? nCells_[d] / extent : 0;
    period_[d] = box_.periodic[d] && haveBox_ ? extent : 0;
    minImage_[d] = period_[d] > 0 && nCells_[d] < 3;
  }
}

template <int D>
void NeighbourSearch::bin(const std::vector<Vec3>& x) {
  const long n = static_cast<long>(x.size());
  const long nTot = nCells_[0] * nCells_[1] * nCells_[2];
  const int maxThreads = omp_get_max_threads();
  cellOf_.resize(n);
  histogram_.resize(static_cast<std::size_t>(maxThreads) * nTot);
  cellStart_.resize(nTot + 1);
  const bool checkBox = haveBox_;
  const bool error = outsidePolicy_ == OutsidePolicy::Error;

  // Position used for binning: wrapped into the box in periodic directions.
  // Positions already inside are left bit for bit as they are.
  auto coord = [&](long i, int d) {
    scalar v = x[i][d];
    if (period_[d] > 0 && (v < origin_[d] || v >= origin_[d] + period_[d])) {
      v -= period_[d] * std::floor((v - origin_[d]) / period_[d]);
      if (v < origin_[d] || v >= origin_[d] + period_[d]) v = origin_[d];
    }
    return v;
  };

  // Pass 1: cell of every particle and a histogram per thread chunk.
  long bad = n;
  int nChunks = 1;
#pragma omp parallel num_threads(maxThreads) reduction(min : bad)
  {
#pragma omp single
    nChunks = omp_get_num_threads();
    const int t = omp_get_thread_num();
    label* h = histogram_.data() + static_cast<std::size_t>(t) * nTot;
    std::fill(h, h + nTot, 0);
    const long b = n * t / nChunks, e = n * (t + 1) / nChunks;
    for (long i = b; i < e; ++i) {
      long cell = 0;
      bool inside = true, finite = true;
      for (int d = D - 1; d >= 0; --d) {
        const scalar v = coord(i, d);
        finite = finite && std::isfinite(v);
        if (checkBox && period_[d] == 0) inside = inside && v >= box_.min[d] && v <= box_.max[d];
        // Written so that NaN and huge values (rejected below) never reach the cast.
        const scalar u = (v - origin_[d]) * invEdge_[d];
        const long c = u > 0 ? (u < nCells_[d] - 1 ? static_cast<long>(u) : nCells_[d] - 1) : 0;
        cell = cell * nCells_[d] + c;
      }
      if (!finite || (!inside && error)) {
        bad = std::min(bad, i);
        cellOf_[i] = -1;
      } else if (!inside) {
        cellOf_[i] = -1;
      } else {
        cellOf_[i] = static_cast<label>(cell);
        ++h[cell];
      }
    }
  }
  if (bad < n) {
    const Vec3& p = x[bad];
    bool finite = true;
    for (int d = 0; d < D; ++d) finite = finite && std::isfinite(p[d]);
    if (!finite)
      throw FatalError("NeighbourSearch: particle " + std::to_string(bad) + " has a non-finite position " + str(p));
    throw FatalError("NeighbourSearch: particle " + std::to_string(bad) + " at " + str(p) +
                     " is outside the domain box " + str(box_.min) + " " + str(box_.max));
  }

  // Start of every (cell, chunk) in the sorted order: a stable counting sort.
  label pos = 0;
  for (long c = 0; c < nTot; ++c) {
    cellStart_[c] = pos;
    for (int t = 0; t < nChunks; ++t) {
      label& h = histogram_[static_cast<std::size_t>(t) * nTot + c];
      const label cnt = h;
      h = pos;
      pos += cnt;
    }
  }
  cellStart_[nTot] = pos;
  sorted_.resize(pos);
  for (auto* p : {&px_, &py_, &pz_}) {
    p->resize(D == 3 || p != &pz_ ? pos + block : 0);
    std::fill(p->end() - (p->empty() ? 0 : block), p->end(), scalar(0));
  }

  // Pass 2: scatter indices and positions into cell order.
  bool identity = pos == n;
#pragma omp parallel num_threads(nChunks) reduction(&& : identity)
  for (int t = omp_get_thread_num(); t < nChunks; t += omp_get_num_threads()) {
    label* h = histogram_.data() + static_cast<std::size_t>(t) * nTot;
    const long b = n * t / nChunks, e = n * (t + 1) / nChunks;
    for (long i = b; i < e; ++i) {
      const label cell = cellOf_[i];
      if (cell < 0) continue;
      const label k = h[cell]++;
      identity = identity && k == i;
      sorted_[k] = static_cast<label>(i);
      px_[k] = coord(i, 0);
      py_[k] = coord(i, 1);
      if constexpr (D == 3) pz_[k] = coord(i, 2);
    }
  }
  identity_ = identity;
  ignored_.clear();
  if (pos < n)
    for (long i = 0; i < n; ++i)
      if (cellOf_[i] < 0) ignored_.push_back(static_cast<label>(i));
}

template <int D>
int NeighbourSearch::ranges(long cell, Range* out) const {
  struct Option {
    long cell;
    scalar shift;
  };
  // Neighbouring cells of coordinate c along d, ascending, each with the
  // shift that makes r_ij the minimum image across a periodic face.
  auto options = [&](int d, long c, Option* o) {
    const long nc = nCells_[d];
    int k = 0;
    if (minImage_[d]) {
      for (long cc = 0; cc < nc; ++cc) o[k++] = {cc, 0};
      return k;
    }
    for (long cc = c - 1; cc <= c + 1; ++cc) {
      if (cc >= 0 && cc < nc)
        o[k++] = {cc, 0};
      else if (period_[d] > 0)
        o[k++] = {cc < 0 ? cc + nc : cc - nc, cc < 0 ? -period_[d] : period_[d]};
    }
    // A wrapped cell can come first or last: one rotation restores the order.
    if (k > 1 && o[0].cell > o[1].cell) std::rotate(o, o + 1, o + k);
    if (k > 1 && o[k - 2].cell > o[k - 1].cell) std::rotate(o, o + k - 1, o + k);
    return k;
  };

  const long nx = nCells_[0], ny = nCells_[1];
  Option ox[3], oy[3], oz[3] = {{0, 0}};
  const int kx = options(0, cell % nx, ox);
  const int ky = options(1, (cell / nx) % ny, oy);
  const int kz = D == 3 ? options(2, cell / (nx * ny), oz) : 1;

  int nr = 0;
  for (int z = 0; z < kz; ++z)
    for (int y = 0; y < ky; ++y) {
      const long base = (oz[z].cell * ny + oy[y].cell) * nx;
      // Cells adjacent along x with the same shift are contiguous in the sorted order: one range.
      for (int a = 0; a < kx;) {
        int b = a + 1;
        while (b < kx && ox[b].cell == ox[b - 1].cell + 1 && ox[b].shift == ox[a].shift) ++b;
        const label begin = cellStart_[base + ox[a].cell], end = cellStart_[base + ox[b - 1].cell + 1];
        if (begin < end) out[nr++] = {begin, end, {ox[a].shift, oy[y].shift, oz[z].shift}};
        a = b;
      }
    }
  // Ascending begin gives rows sorted by j when the particles are in cell order.
  for (int a = 1; a < nr; ++a)
    for (int b = a; b > 0 && out[b].begin < out[b - 1].begin; --b) std::swap(out[b], out[b - 1]);
  return nr;
}

namespace {

// The pair loops get an AVX2 clone chosen at load time where the CPU has it
// (4 doubles per instruction instead of 2). AVX2 brings no FMA, so both
// clones round alike and give the same lists.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define SPUME_PAIR_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define SPUME_PAIR_LOOP
#endif

// What the pair loops need, as plain values and pointers.
struct PairGeometry {
  const scalar* X;
  const scalar* Y;
  const scalar* Z;
  scalar r2;
  std::array<scalar, 3> period, invPeriod;
  std::array<bool, 3> fold;
};

PairGeometry geometry(const std::vector<scalar>& x, const std::vector<scalar>& y, const std::vector<scalar>& z,
                      scalar radius, const Vec3& period, const std::array<bool, 3>& fold) {
  PairGeometry g{x.data(), y.data(), z.data(), radius * radius, {}, {}, fold};
  for (int d = 0; d < 3; ++d) {
    g.period[d] = period[d];
    g.invPeriod[d] = period[d] > 0 ? 1 / period[d] : 0;
  }
  return g;
}

inline std::uint64_t byteSwap(std::uint64_t w) {
  std::uint64_t v = 0;
  for (int b = 0; b < 8; ++b) v |= ((w >> (8 * b)) & 0xff) << (8 * (7 - b));
  return v;
}

template <bool MinImage>
inline scalar folded(scalar d, const PairGeometry& g, int dir) {
  if constexpr (MinImage)
    if (g.fold[dir]) return d - g.period[dir] * std::nearbyint(d * g.invPeriod[dir]);
  return d;
}

// Neighbours of the particles [b, e) of one cell among the candidate ranges
// rg: a flag per candidate (the loop that vectorises), then the accepted
// indices gathered without a branch into `found`, which has room for all
// candidates. Returns the number found, self excluded.
template <int D, bool MinImage, class Range>
SPUME_PAIR_LOOP label findNeighbours(const PairGeometry& g, label k, const Range* rg, int nr, const label* first,
                                     label self, unsigned char* flag, label* found) {
  const scalar* __restrict X = g.X;
  const scalar* __restrict Y = g.Y;
  const scalar* __restrict Z = g.Z;
  const scalar r2 = g.r2;
  for (int r = 0; r < nr; ++r) {
    const scalar cx = X[k] - rg[r].shift[0], cy = Y[k] - rg[r].shift[1];
    const scalar cz = D == 3 ? Z[k] - rg[r].shift[2] : 0;
    const label mb = rg[r].begin, me = rg[r].end;
    unsigned char* __restrict f = flag + first[r] - mb;
    // Whole blocks, so that no scalar remainder loop runs: the flags past the
    // range's end are overwritten by the next range, or masked off below.
    for (label m0 = mb; m0 < me; m0 += block) {
      for (label m = m0; m < m0 + block; ++m) {
        const scalar dx = folded<MinImage>(X[m] - cx, g, 0), dy = folded<MinImage>(Y[m] - cy, g, 1);
        scalar d2 = dx * dx + dy * dy;
        if constexpr (D == 3) {
          const scalar dz = folded<MinImage>(Z[m] - cz, g, 2);
          d2 += dz * dz;
        }
        f[m] = d2 < r2;
      }
    }
  }
  flag[self] = 0;
  // Most flags are 0: read them 8 at a time and visit the set ones only.
  const label nq = first[nr];
  label nb = 0;
  int r = 0;
  for (label q0 = 0; q0 < nq; q0 += 8) {
    std::uint64_t w;
    std::memcpy(&w, flag + q0, 8);
    if constexpr (std::endian::native != std::endian::little) w = byteSwap(w);
    if (nq - q0 < 8) w &= ~std::uint64_t(0) >> (8 * (8 - (nq - q0)));
    while (w) {
      const label q = q0 + (std::countr_zero(w) >> 3);
      while (q >= first[r + 1]) ++r;
      found[nb++] = rg[r].begin + (q - first[r]);
      w &= w - 1;
    }
  }
  return nb;
}

struct RowOutput {
  const std::size_t* offsets;
  label* j;
  scalar* rij;
  scalar* dist;
  const label* sorted;
  bool identity;
};

// One pair: r_ij of candidate m of range rg seen from particle k, computed
// exactly as findNeighbours computed it, written at position t of the row.
template <int D, bool MinImage, class Range>
inline void writePair(const PairGeometry& g, label k, label m, const Range& rg, label j, label t, label* __restrict J,
                      scalar* __restrict R, scalar* __restrict Dist) {
  const scalar* __restrict X = g.X;
  const scalar* __restrict Y = g.Y;
  const scalar* __restrict Z = g.Z;
  const scalar dx = folded<MinImage>(X[m] - (X[k] - rg.shift[0]), g, 0);
  const scalar dy = folded<MinImage>(Y[m] - (Y[k] - rg.shift[1]), g, 1);
  scalar d2 = dx * dx + dy * dy, dz = 0;
  if constexpr (D == 3) {
    dz = folded<MinImage>(Z[m] - (Z[k] - rg.shift[2]), g, 2);
    d2 += dz * dz;
  }
  J[t] = j;
  if (!R) return;  // indices only (NeighbourSearch::setGeometry(false))
  R[3 * t] = dx;
  R[3 * t + 1] = dy;
  R[3 * t + 2] = dz;
  Dist[t] = std::sqrt(d2);
}

// Rows of the particles [b, e) of one cell from their neighbours (in sorted
// numbering, ascending) in `found`, each with the shift of the range it lies
// in. Returns the number of pairs consumed from `found`.
template <int D, bool MinImage, class Range>
SPUME_PAIR_LOOP std::size_t writeRows(const PairGeometry& g, label b, label e, const Range* rg, const label* found,
                                      const RowOutput& out, std::uint64_t* key, unsigned char* rangeOf) {
  std::size_t used = 0;
  for (label k = b; k < e; ++k) {
    const label i = out.sorted[k];
    const std::size_t p = out.offsets[i];
    const label nb = static_cast<label>(out.offsets[i + 1] - p);
    const label* fk = found + used;
    used += nb;
    label* __restrict J = out.j + p;
    scalar* __restrict R = out.rij ? out.rij + 3 * p : nullptr;
    scalar* __restrict Dist = out.dist ? out.dist + p : nullptr;
    int r = 0;
    if (out.identity) {
      for (label t = 0; t < nb; ++t) {
        const label m = fk[t];
        while (m >= rg[r].end) ++r;
        writePair<D, MinImage>(g, k, m, rg[r], m, t, J, R, Dist);
      }
      continue;
    }
    // Particles not in cell order: j = sorted[m] does not ascend with m. The
    // row is sorted first, as keys (j, place in found), then written in
    // order, so that nothing is moved twice.
    bool ascending = true;
    for (label t = 0; t < nb; ++t) {
      const label m = fk[t];
      while (m >= rg[r].end) ++r;
      rangeOf[t] = static_cast<unsigned char>(r);
      key[t] = std::uint64_t(out.sorted[m]) << 32 | std::uint32_t(t);
      ascending = ascending && (t == 0 || key[t] > key[t - 1]);
    }
    if (!ascending) std::sort(key, key + nb);
    for (label t = 0; t < nb; ++t) {
      const label q = static_cast<label>(key[t] & 0xffffffffu);
      writePair<D, MinImage>(g, k, fk[q], rg[rangeOf[q]], static_cast<label>(key[t] >> 32), t, J, R, Dist);
    }
  }
  return used;
}

}  // namespace

void NeighbourSearch::makeChunks() {
  const long nTot = nCells_[0] * nCells_[1] * nCells_[2];
  const label nIn = cellStart_[nTot];
  // Several chunks per thread for balance, each about as many particles.
  const long nChunks = std::max(1L, std::min<long>(8L * omp_get_max_threads(), nTot));
  chunkCell_.resize(nChunks + 1);
  chunkCell_[0] = 0;
  for (long ch = 1; ch < nChunks; ++ch) {
    const label target = static_cast<label>(static_cast<long>(nIn) * ch / nChunks);
    const long c = std::lower_bound(cellStart_.begin(), cellStart_.end() - 1, target) - cellStart_.begin();
    chunkCell_[ch] = std::max(chunkCell_[ch - 1], c);
  }
  chunkCell_[nChunks] = nTot;
  if (chunkFound_.size() < static_cast<std::size_t>(nChunks)) chunkFound_.resize(nChunks);
}

template <int D, bool MinImage>
void NeighbourSearch::candidatePass(std::size_t* rowCount, const unsigned char* needsRow) {
  makeChunks();
  const long nChunks = static_cast<long>(chunkCell_.size()) - 1;
  const PairGeometry g = geometry(px_, py_, pz_, radius_, period_, minImage_);
  scratch_.resize(omp_get_max_threads());
#pragma omp parallel
  {
    Scratch& s = scratch_[omp_get_thread_num()];
    Range rg[27];
    label first[28];
#pragma omp for schedule(dynamic, 1)
    for (long ch = 0; ch < nChunks; ++ch) {
      std::vector<label>& found = chunkFound_[ch];
      std::size_t used = 0;
      for (long c = chunkCell_[ch]; c < chunkCell_[ch + 1]; ++c) {
        const label b = cellStart_[c], e = cellStart_[c + 1];
        if (b == e) continue;
        if (needsRow) {
          bool any = false;
          for (label k = b; k < e; ++k) {
            const label i = sorted_[k];
            any = any || needsRow[i];
            rowCount[i + 1] = 0;
          }
          if (!any) continue;
        }
        const int nr = ranges<D>(c, rg);
        first[0] = 0;
        int own = 0;
        for (int r = 0; r < nr; ++r) {
          first[r + 1] = first[r] + rg[r].end - rg[r].begin;
          if (rg[r].begin <= b && b < rg[r].end) own = r;
        }
        const std::size_t candidates = first[nr];
        // Room for the last block and the last 8-byte read of the flags.
        if (s.flag.size() < candidates + 2 * block) s.flag.resize(candidates + 2 * block);
        for (label k = b; k < e; ++k) {
          if (needsRow && !needsRow[sorted_[k]]) continue;
          if (found.size() < used + candidates) found.resize(std::max(2 * found.size(), used + candidates));
          const label self = first[own] + k - rg[own].begin;
          const label nb = findNeighbours<D, MinImage>(g, k, rg, nr, first, self, s.flag.data(), found.data() + used);
          rowCount[sorted_[k] + 1] = nb;
          used += nb;
        }
      }
    }
  }
}

template <int D, bool MinImage>
void NeighbourSearch::fillPass(NeighbourList& list) {
  const long nChunks = static_cast<long>(chunkCell_.size()) - 1;
  const PairGeometry g = geometry(px_, py_, pz_, radius_, period_, minImage_);
  const RowOutput out{list.offsets.data(),
                      list.j.data(),
                      list.rij.empty() ? nullptr : list.rij[0].data(),
                      list.dist.empty() ? nullptr : list.dist.data(),
                      sorted_.data(),
                      identity_};
#pragma omp parallel
  {
    Scratch& s = scratch_[omp_get_thread_num()];
    Range rg[27];
#pragma omp for schedule(dynamic, 1)
    for (long ch = 0; ch < nChunks; ++ch) {
      const label* found = chunkFound_[ch].data();
      for (long c = chunkCell_[ch]; c < chunkCell_[ch + 1]; ++c) {
        const label b = cellStart_[c], e = cellStart_[c + 1];
        if (b == e) continue;
        const int nr = ranges<D>(c, rg);
        std::size_t candidates = 0;
        for (int r = 0; r < nr; ++r) candidates += rg[r].end - rg[r].begin;
        if (!identity_ && s.key.size() < candidates) {
          s.key.resize(candidates);
          s.rangeOf.resize(candidates);
        }
        found += writeRows<D, MinImage>(g, b, e, rg, found, out, s.key.data(), s.rangeOf.data());
      }
    }
  }
}

}  // namespace Spume
