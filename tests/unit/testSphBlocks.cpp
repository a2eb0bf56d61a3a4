// The row blocks of the SPH solver's pair loop, as buildSphBlocks
// (modules/solvers/sph/SphBlocks.hpp) cuts them from a half list, and the
// particles each thread takes in the per-particle passes (SphBlocks::share).
// The blocks must cover the rows in order with equal numbers of fluid rows,
// be fixed by the particle types alone (not by the list or the thread
// count), give each particle a block reaches one slot of that block in
// particle order and each particle the list of its slots in block order.
// Every particle must go to exactly one thread, whatever the thread count
// and wherever the fluid lies in the numbering, and a thread's fluid must lie
// in the rows of the pair blocks it owns.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "../../modules/solvers/sph/SphBlocks.hpp"

namespace {

using Spume::label;
using Spume::PairIndex;
using Spume::SphBlocks;

constexpr label fluid = 0, wall = 1;

// np particles, those of [fluidBegin, fluidEnd) fluid, the others wall.
std::vector<label> typesOf(std::size_t np, std::size_t fluidBegin, std::size_t fluidEnd) {
  std::vector<label> type(np, wall);
  std::fill(type.begin() + fluidBegin, type.begin() + fluidEnd, fluid);
  return type;
}

// The half list of a chain of particles, each the neighbour of those up to
// `width` places along: each pair once, in the row of its lower index, the
// neighbours ascending, no pair of two walls (as the solver builds it).
PairIndex halfList(const std::vector<label>& type, std::size_t width) {
  const std::size_t np = type.size();
  PairIndex h;
  h.offsets.assign(1, 0);
  for (std::size_t i = 0; i < np; ++i) {
    for (std::size_t j = i + 1; j < std::min(np, i + width + 1); ++j)
      if (type[i] == fluid || type[j] == fluid) h.j.push_back(static_cast<label>(j));
    h.offsets.push_back(h.j.size());
  }
  return h;
}

SphBlocks build(const PairIndex& half, const std::vector<label>& type) {
  SphBlocks k;
  Spume::buildSphBlocks(half, type, fluid, k);
  return k;
}

// What the header documents of the blocks of `half`.
void expectBlocksOf(const SphBlocks& k, const PairIndex& half, const std::vector<label>& type) {
  const std::size_t np = type.size(), nb = k.count();
  // Contiguous blocks from the first row to the last, in order.
  ASSERT_GE(nb, 1u);
  ASSERT_LE(nb, Spume::sphMaxBlocks);
  ASSERT_EQ(k.rows.front(), 0u);
  ASSERT_EQ(k.rows.back(), np);
  ASSERT_TRUE(std::is_sorted(k.rows.begin(), k.rows.end()));
  // Equal numbers of fluid rows (at most one apart).
  std::vector<std::size_t> fluidRows;
  for (std::size_t b = 0; b < nb; ++b)
    fluidRows.push_back(
        static_cast<std::size_t>(std::count(type.begin() + k.rows[b], type.begin() + k.rows[b + 1], fluid)));
  const auto [fewest, most] = std::minmax_element(fluidRows.begin(), fluidRows.end());
  EXPECT_LE(*most - *fewest, 1u) << "fluid rows of the blocks";
  // The first fluid row and one past the last, np without fluid.
  const auto first = std::find(type.begin(), type.end(), fluid);
  const auto last = std::find(type.rbegin(), type.rend(), fluid);
  EXPECT_EQ(k.fluidBegin, first == type.end() ? np : static_cast<std::size_t>(first - type.begin()));
  EXPECT_EQ(k.fluidEnd, first == type.end() ? np : static_cast<std::size_t>(type.rend() - last));

  ASSERT_EQ(k.offset.size(), nb + 1);
  ASSERT_EQ(k.offset.front(), 0u);
  ASSERT_EQ(k.slot.size(), half.pairs());
  ASSERT_EQ(k.rowSlot.size(), np);
  ASSERT_EQ(k.coverStart.size(), np + 1);
  ASSERT_EQ(k.coverStart.front(), 0u);
  ASSERT_GE(k.cover.size(), k.coverStart.back());
  // The slot of each particle in each block that reaches it: the own
  // particle of each of its rows that has pairs, and their neighbours.
  std::vector<std::map<label, label>> slotOf(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    SCOPED_TRACE(testing::Message() << "block " << b << " of " << nb);
    ASSERT_GE(k.offset[b + 1], k.offset[b] + Spume::sphSpareSlots);
    const auto reach = [&](label particle, label s) {
      const auto at = slotOf[b].emplace(particle, s).first;
      EXPECT_EQ(at->second, s) << "particle " << particle << " has two slots";
    };
    for (std::size_t i = k.rows[b]; i < k.rows[b + 1]; ++i) {
      if (half.begin(i) < half.end(i)) reach(static_cast<label>(i), k.rowSlot[i]);
      for (std::size_t q = half.begin(i); q < half.end(i); ++q) reach(half.j[q], k.slot[q]);
    }
    // One slot for each such particle, in increasing particle index, then
    // the spare ones.
    ASSERT_EQ(k.offset[b + 1] - k.offset[b], slotOf[b].size() + Spume::sphSpareSlots);
    std::size_t s = k.offset[b];
    for (const auto& [particle, at] : slotOf[b]) EXPECT_EQ(at, static_cast<label>(s++)) << "particle " << particle;
  }
  EXPECT_EQ(k.slots(), k.offset.back());
  // Each particle's cover: its slots in block order.
  for (std::size_t i = 0; i < np; ++i) {
    std::vector<label> expected;
    for (std::size_t b = 0; b < nb; ++b)
      if (const auto at = slotOf[b].find(static_cast<label>(i)); at != slotOf[b].end()) expected.push_back(at->second);
    ASSERT_LE(k.coverStart[i], k.coverStart[i + 1]);
    EXPECT_EQ(std::vector<label>(k.cover.begin() + k.coverStart[i], k.cover.begin() + k.coverStart[i + 1]), expected)
        << "cover of particle " << i;
  }
}

void expectSameBlocks(const SphBlocks& a, const SphBlocks& b) {
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_EQ(a.fluidBegin, b.fluidBegin);
  EXPECT_EQ(a.fluidEnd, b.fluidEnd);
}

// Each particle of [0, np) in exactly one range of one thread.
void expectPartition(const SphBlocks& k, std::size_t np, std::size_t n) {
  std::vector<int> owner(np, -1);
  for (std::size_t t = 0; t < n; ++t)
    for (const auto& [lo, hi] : k.share(t, n, np))
      for (std::size_t i = lo; i < hi; ++i) {
        ASSERT_LT(i, np);
        EXPECT_EQ(owner[i], -1) << "particle " << i << " of threads " << owner[i] << " and " << t << " of " << n;
        owner[i] = static_cast<int>(t);
      }
  EXPECT_EQ(std::count(owner.begin(), owner.end(), -1), 0) << n << " threads";
}

// Fluid first (the dam breaks), last, in the middle, all, none, in tenths
// of the particles; the particle counts give one block, several, and the
// most there can be.
const std::vector<std::pair<std::size_t, std::size_t>> fluids = {{0, 7}, {3, 10}, {2, 8}, {0, 10}, {0, 0}};
const std::vector<std::size_t> particleCounts = {100, 1000, 4000};

}  // namespace

TEST(SphBlocks, BlocksCoverTheRowsAndGiveEachReachedParticleASlot) {
  std::vector<std::size_t> counts;
  for (const std::size_t np : particleCounts)
    for (const auto& [fb, fe] : fluids) {
      const std::vector<label> type = typesOf(np, np * fb / 10, np * fe / 10);
      SCOPED_TRACE(testing::Message() << np << " particles, fluid [" << np * fb / 10 << ", " << np * fe / 10 << ")");
      const PairIndex half = halfList(type, 3);
      const SphBlocks k = build(half, type);
      expectBlocksOf(k, half, type);
      counts.push_back(k.count());
      // Fixed by the particle types, not by the list: a longer one (a larger
      // skin) gives the same blocks.
      const PairIndex wider = halfList(type, 7);
      const SphBlocks w = build(wider, type);
      expectSameBlocks(k, w);
      expectBlocksOf(w, wider, type);
      // Nor by the thread count of the build.
      const int threads = omp_get_max_threads();
      omp_set_num_threads(3);
      const SphBlocks t = build(half, type);
      omp_set_num_threads(threads);
      expectSameBlocks(k, t);
      EXPECT_EQ(k.offset, t.offset);
      EXPECT_EQ(k.slot, t.slot);
      EXPECT_EQ(k.rowSlot, t.rowSlot);
      EXPECT_EQ(k.coverStart, t.coverStart);
      EXPECT_EQ(std::vector<label>(k.cover.begin(), k.cover.begin() + k.coverStart.back()),
                std::vector<label>(t.cover.begin(), t.cover.begin() + t.coverStart.back()));
    }
  // The cases span one block, several and the most.
  EXPECT_EQ(*std::min_element(counts.begin(), counts.end()), 1u);
  EXPECT_EQ(*std::max_element(counts.begin(), counts.end()), Spume::sphMaxBlocks);
  EXPECT_TRUE(
      std::any_of(counts.begin(), counts.end(), [](std::size_t c) { return c > 1 && c < Spume::sphMaxBlocks; }));
}

TEST(SphBlocks, ThreadSharesPartitionTheParticles) {
  for (const std::size_t np : particleCounts)
    for (const auto& [fb, fe] : fluids) {
      const std::vector<label> type = typesOf(np, np * fb / 10, np * fe / 10);
      const SphBlocks k = build(halfList(type, 3), type);
      for (std::size_t n = 1; n <= 9; ++n) {
        SCOPED_TRACE(testing::Message() << np << " particles, fluid [" << np * fb / 10 << ", " << np * fe / 10 << "), "
                                        << k.count() << " blocks, " << n << " threads");
        expectPartition(k, np, n);
        // A thread's fluid is in its own blocks' rows; the boundary
        // particles are split evenly (at most one apart).
        std::size_t fewest = np, most = 0;
        for (std::size_t t = 0; t < n; ++t) {
          const SphBlocks::Ranges r = k.share(t, n, np);
          if (r[1].first < r[1].second) {
            EXPECT_GE(r[1].first, k.rows[k.firstBlock(t, n)]);
            EXPECT_LE(r[1].second, k.rows[k.firstBlock(t + 1, n)]);
          }
          const std::size_t walls = (r[0].second - r[0].first) + (r[2].second - r[2].first);
          fewest = std::min(fewest, walls);
          most = std::max(most, walls);
        }
        EXPECT_LE(most - fewest, 2u);
      }
    }
}

TEST(SphBlocks, ThreadSharesBeforeTheBlocksAreBuiltAreEqualHalves) {
  SphBlocks none;
  expectPartition(none, 1001, 2);
  EXPECT_EQ(none.share(0, 2, 1001)[0], std::make_pair(std::size_t(0), std::size_t(500)));
  // Blocks of another numbering (fewer particles) are not used either.
  const std::vector<label> type = typesOf(800, 0, 600);
  const SphBlocks other = build(halfList(type, 3), type);
  expectPartition(other, 1000, 3);
  EXPECT_EQ(other.share(2, 3, 1000)[0], std::make_pair(std::size_t(666), std::size_t(1000)));
}
