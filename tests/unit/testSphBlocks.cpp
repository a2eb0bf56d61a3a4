// SphBlocks::share (modules/solvers/sph/SphBlocks.hpp): the particles each
// thread takes in the SPH solver's per-particle passes. Every particle must
// go to exactly one thread, whatever the thread count and wherever the fluid
// lies in the numbering, and a thread's fluid must lie in the rows of the
// pair blocks it owns.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "../../modules/solvers/sph/SphBlocks.hpp"

namespace {

using Spume::SphBlocks;

// Blocks of equal numbers of fluid rows over np particles whose fluid is
// [fluidBegin, fluidEnd), as buildSphBlocks cuts them (the first block from
// 0, the last to np).
SphBlocks blocksOf(std::size_t np, std::size_t fluidBegin, std::size_t fluidEnd, std::size_t nb) {
  SphBlocks k;
  k.rows.resize(nb + 1);
  const std::size_t nf = fluidEnd - fluidBegin;
  for (std::size_t b = 0; b < nb; ++b) k.rows[b] = b == 0 ? 0 : fluidBegin + nf * b / nb;
  k.rows[nb] = np;
  k.fluidBegin = nf ? fluidBegin : np;
  k.fluidEnd = nf ? fluidEnd : np;
  return k;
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

}  // namespace

TEST(SphBlocks, ThreadSharesPartitionTheParticles) {
  const std::size_t np = 1000;
  // Fluid first (the dam breaks), last, in the middle, all, none.
  const std::vector<std::pair<std::size_t, std::size_t>> fluids = {
      {0, 700}, {300, 1000}, {200, 800}, {0, 1000}, {0, 0}};
  for (const auto& [fb, fe] : fluids)
    for (const std::size_t nb : {1, 7, 32})
      for (std::size_t n = 1; n <= 9; ++n) {
        SCOPED_TRACE(testing::Message() << "fluid [" << fb << ", " << fe << "), " << nb << " blocks");
        const SphBlocks k = blocksOf(np, fb, fe, nb);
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

TEST(SphBlocks, ThreadSharesBeforeTheBlocksAreBuiltAreEqualHalves) {
  SphBlocks none;
  expectPartition(none, 1001, 2);
  EXPECT_EQ(none.share(0, 2, 1001)[0], std::make_pair(std::size_t(0), std::size_t(500)));
  // Blocks of another numbering (fewer particles) are not used either.
  const SphBlocks other = blocksOf(800, 0, 600, 8);
  expectPartition(other, 1000, 3);
  EXPECT_EQ(other.share(2, 3, 1000)[0], std::make_pair(std::size_t(666), std::size_t(1000)));
}
