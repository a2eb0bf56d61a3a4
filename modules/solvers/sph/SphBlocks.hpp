#pragma once
// The row blocks of forEachPair (SphPairLoop.hpp) and where each puts its
// sums: the rows of the half list cut into a fixed number of contiguous
// blocks of about equal work, each adding its pairs' sums into slots of its
// own, which a reduction then adds up particle by particle in block order.
//
// Why: the blocks can then go to whichever thread is free (dynamic
// scheduling: on a shared machine one core is often a third slower than the
// other, and a static split makes the fast one wait), and the result still
// depends on nothing but the particle order and types: not on the thread
// count, the schedule, or when the list was built.
//
// A block has one slot for each particle its rows or their neighbours reach,
// in increasing particle index: the list carries each entry's slot, and each
// particle the list of its slots (its cover), in block order. The particles
// are in cell order, so a block of rows reaches a band of the fluid around
// its own rows and the stretches of wall next to it: all blocks' slots come
// to 1.2 times the particles in the 27 k 2D dam break (32 blocks) and 0.9
// times in the 26 k 3D one (mostly walls, of which the fluid reaches few). Windows of the
// numbering, tried first, spanned most of the 3D walls from every block.
#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "SphContext.hpp"
#include "core/types.hpp"
#include "particles/NeighbourList.hpp"

namespace Spume {

// Slots at the end of each block that no particle owns: the AVX-512 rows
// point their padding lanes there, one a lane (eight in SphPairSimd.hpp,
// sixteen in SphPairSingle.hpp), so that the zeros those lanes add do not
// queue behind each other on the row's own slot (nor land on another
// block's slots). Never read.
inline constexpr std::size_t sphSpareSlots = 16;

struct SphBlocks {
  std::vector<std::size_t> rows;  // block b: rows [rows[b], rows[b+1])
  // The first fluid row and one past the last (fluidBegin = fluidEnd = np
  // without fluid).
  std::size_t fluidBegin = 0, fluidEnd = 0;
  // Block b's slots: [offset[b], offset[b+1]) of the shared sum buffer, the
  // last sphSpareSlots of them spare.
  std::vector<std::size_t> offset;
  std::vector<label> slot;     // the slot of each entry of the half list (its j)
  std::vector<label> rowSlot;  // the slot of each row's own particle (its block's)
  // The slots of particle k, in block order: cover[coverStart[k] ..
  // coverStart[k+1]).
  std::vector<std::size_t> coverStart;
  std::vector<label> cover;
  // Scratch of the build: a block's particles, the fluid rows before a row.
  std::vector<std::vector<label>> reached;
  std::vector<std::size_t> work;

  std::size_t count() const { return rows.empty() ? 0 : rows.size() - 1; }
  std::size_t slots() const { return offset.empty() ? 0 : offset.back(); }
  // The first of the blocks that thread t of n owns in the pair loop (it
  // runs them first: forEachPairD); t = n gives count().
  std::size_t firstBlock(std::size_t t, std::size_t n) const { return count() * t / n; }
  // The particles of thread t of n in a per-particle pass, three ranges
  // [first, second): the rows of the blocks it owns from the first to the
  // last fluid row, so that the data of its pairs are in its cache (the
  // blocks hold equal numbers of fluid rows), and an equal part of the
  // particles before the first fluid row and of those after the last (the
  // boundary particles, whose rows are empty: they would all go to the
  // first or the last thread's blocks). np: the particles; blocks of
  // another numbering (not yet built) give an equal split. Static halves of
  // the particles would reach past a thread's blocks into pairs the other
  // thread ran, and the blocks' rows alone would give every boundary
  // particle to one thread: both leave one thread waiting for the other
  // (doc/benchmarks.md).
  using Ranges = SphParticleRanges;
  Ranges share(std::size_t t, std::size_t n, std::size_t np) const {
    if (count() == 0 || rows.back() != np) return {{{np * t / n, np * (t + 1) / n}, {np, np}, {np, np}}};
    const std::size_t head = fluidBegin, tail = np - fluidEnd;
    return {{{head * t / n, head * (t + 1) / n},
             {std::max(rows[firstBlock(t, n)], fluidBegin), std::min(rows[firstBlock(t + 1, n)], fluidEnd)},
             {fluidEnd + tail * t / n, fluidEnd + tail * (t + 1) / n}}};
  }
};

// The AVX-512 rows' own list (SphPairSimd.hpp: buildTightList): the pairs of
// the half list within the support plus a margin at the positions of its
// build, valid until some particle has moved half the margin since. The
// Verlet list's skin is for the cost of a search (a rebuild every tens of
// steps); this margin is for the cost of the support test each evaluation
// (fewer pairs outside the support to test), and a rebuild from the Verlet
// list is a pass over the pairs. The rows are padded to a multiple of eight
// entries with the row's own particle, which the rows leave out: the pairs
// inside the support, and so every sum, are those of the Verlet list to the
// last bit.
struct SphTightList {
  std::vector<std::size_t> offsets;  // np + 1
  std::vector<label> j, slot;        // as the half list and SphBlocks::slot
  // Scratch of the build: each block's entries.
  std::vector<std::vector<label>> blockJ, blockSlot;
};

namespace detail {

// A list that grows gets some headroom: a fresh allocation costs a page
// fault per page on first touch (about 10 ms for a few MB on a virtual
// machine), and pair counts creep up from build to build.
template <class V>
void resizeWithHeadroom(V& v, std::size_t n) {
  if (n > v.capacity()) {
    v.clear();
    v.reserve(n + n / 8);
  }
  v.resize(n);
}

// The rows of block t of n: a contiguous block holding about 1/n of the
// work, fixed by the block count. work[i] is the work of the rows before i
// (np + 1 entries, increasing).
inline std::pair<std::size_t, std::size_t> rowBlock(const std::size_t* work, std::size_t np, std::size_t t,
                                                    std::size_t n) {
  const std::size_t total = work[np];
  const auto at = [&](std::size_t u) {
    if (u >= n) return np;
    const std::size_t target = total * u / n;
    return static_cast<std::size_t>(std::lower_bound(work, work + np, target) - work);
  };
  return {t == 0 ? 0 : at(t), at(t + 1)};
}

}  // namespace detail

// How many blocks at most: fixed by the particles (never by the thread
// count), enough to balance two to eight threads dynamically, not so many
// that their slots overlap much.
inline constexpr std::size_t sphMaxBlocks = 32;

// The blocks of the half list `half` for particles of the types `type`.
// The blocks hold about equal numbers of the rows of fluid particles (type
// `fluid`), whose rows hold the pairs: they are fixed by the particle order
// and types alone, not by the list (which depends on when it was built, its
// skin's pairs and all), so neither is the order of the additions: a restart
// continues bit for bit, whenever the list is rebuilt.
void buildSphBlocks(const PairIndex& half, const std::vector<label>& type, label fluid, SphBlocks& out);

// What forEachPair keeps besides the lists of SphContext: the blocks of the
// half list, the AVX-512 rows' tight list (or null: they then read the half
// list), whether those rows compute in single precision (pairPrecision
// single, SphPairSingle.hpp; double otherwise, and always in the scalar
// rows), and the longest row of either list (the row buffers' size).
struct SphPairLoopState {
  const SphBlocks* blocks = nullptr;
  const SphTightList* tight = nullptr;
  bool singlePairs = false;
  std::size_t longestRow = 0;
};

}  // namespace Spume
