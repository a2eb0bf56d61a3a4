// Neighbour search against brute force: random and lattice particles (on cell
// boundaries), edge cases, boxes, periodic directions, thread-count
// determinism and the cell order.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "core/error.hpp"
#include "particles/NeighbourSearch.hpp"

using namespace Spume;

namespace {

struct Pair {
  label j;
  Vec3 rij;
};

// O(n^2) reference: every j != i with |x_j - x_i| < radius, the minimum image
// in periodic directions; outside particles (ignored) have no pairs.
std::vector<std::vector<Pair>> bruteForce(const std::vector<Vec3>& x, int dim, scalar radius,
                                          const SearchBox* box = nullptr) {
  const std::size_t n = x.size();
  std::vector<char> inside(n, 1);
  if (box)
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < dim; ++d)
        if (!box->periodic[d] && (x[i][d] < box->min[d] || x[i][d] > box->max[d])) inside[i] = 0;
  std::vector<std::vector<Pair>> rows(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!inside[i]) continue;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || !inside[j]) continue;
      Vec3 r = Vec3::Zero();
      scalar d2 = 0;
      for (int d = 0; d < dim; ++d) {
        r[d] = x[j][d] - x[i][d];
        if (box && box->periodic[d]) {
          const scalar L = box->max[d] - box->min[d];
          r[d] -= L * std::nearbyint(r[d] / L);
        }
        d2 += r[d] * r[d];
      }
      if (d2 < radius * radius) rows[i].push_back({static_cast<label>(j), r});
    }
  }
  return rows;
}

// The list equals the reference: same rows, j ascending, r_ij and |r_ij| to
// `tol` (0: bit for bit).
void expectMatches(const NeighbourList& list, const std::vector<std::vector<Pair>>& ref, scalar tol) {
  ASSERT_EQ(list.particles(), ref.size());
  ASSERT_EQ(list.offsets.front(), 0u);
  ASSERT_EQ(list.offsets.back(), list.pairs());
  ASSERT_EQ(list.rij.size(), list.pairs());
  ASSERT_EQ(list.dist.size(), list.pairs());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    ASSERT_EQ(list.end(i) - list.begin(i), ref[i].size()) << "row " << i;
    for (std::size_t k = list.begin(i), q = 0; k < list.end(i); ++k, ++q) {
      ASSERT_EQ(list.j[k], ref[i][q].j) << "row " << i;
      for (int d = 0; d < 3; ++d) ASSERT_NEAR(list.rij[k][d], ref[i][q].rij[d], tol) << "row " << i;
      ASSERT_NEAR(list.dist[k], ref[i][q].rij.norm(), tol + 1e-15) << "row " << i;
      ASSERT_LT(list.dist[k], list.radius);
    }
  }
}

std::vector<Vec3> randomParticles(std::size_t n, int dim, const Vec3& lo, const Vec3& hi, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<scalar> u(0, 1);
  std::vector<Vec3> x(n, Vec3::Zero());
  for (auto& p : x)
    for (int d = 0; d < dim; ++d) p[d] = lo[d] + (hi[d] - lo[d]) * u(gen);
  return x;
}

// Lattice of spacing h with m points per direction: positions k*h, exact when h is a power of two.
std::vector<Vec3> lattice(int dim, int m, scalar h) {
  std::vector<Vec3> x;
  for (int k = 0; k < (dim == 3 ? m : 1); ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) x.emplace_back(i * h, j * h, dim == 3 ? k * h : 0);
  return x;
}

std::string errorOf(NeighbourSearch& search, const std::vector<Vec3>& x) {
  NeighbourList list;
  try {
    search.build(x, list);
  } catch (const FatalError& e) {
    return e.what();
  }
  return "";
}

class Dimensions : public ::testing::TestWithParam<int> {};

}  // namespace

TEST_P(Dimensions, RandomParticlesMatchBruteForce) {
  const int dim = GetParam();
  const scalar radius = dim == 2 ? 0.05 : 0.15;
  const auto x = randomParticles(dim == 2 ? 3000 : 2500, dim, Vec3(-0.3, 0.1, 0.2), Vec3(0.7, 1.4, 1.1), 7);
  NeighbourSearch search(dim, radius);
  NeighbourList list;
  search.build(x, list);
  EXPECT_GT(list.pairs(), 10 * x.size());
  expectMatches(list, bruteForce(x, dim, radius), 0);
}

TEST_P(Dimensions, RandomParticlesInABox) {
  const int dim = GetParam();
  const scalar radius = 0.12;
  auto x = randomParticles(1500, dim, Vec3::Zero(), Vec3::Ones(), 8);
  x[3] = Vec3(1, 1, dim == 3 ? 1 : 0);  // on the faces: inside
  x[4] = Vec3::Zero();
  SearchBox box;
  box.min = Vec3(0, 0, 0);
  box.max = Vec3(1, 1, dim == 3 ? 1 : 0);
  NeighbourSearch search(dim, radius);
  search.setBox(box);
  NeighbourList list;
  search.build(x, list);
  expectMatches(list, bruteForce(x, dim, radius, &box), 0);
}

TEST_P(Dimensions, LatticeOnCellBoundaries) {
  const int dim = GetParam();
  // Spacing = radius: every position is a multiple of the radius and so lies
  // on a cell face; neighbours at exactly the radius are excluded (strict).
  {
    const auto x = lattice(dim, 8, 0.25);
    NeighbourSearch search(dim, 0.25);
    NeighbourList list;
    search.build(x, list);
    EXPECT_EQ(list.pairs(), 0u);
    expectMatches(list, bruteForce(x, dim, 0.25), 0);
  }
  // Spacing = radius / 2: 8 (2D) or 26 (3D) neighbours inside, the ones at 2
  // spacings are at exactly the radius.
  {
    const int m = dim == 2 ? 12 : 8;
    const auto x = lattice(dim, m, 0.125);
    NeighbourSearch search(dim, 0.25);
    NeighbourList list;
    search.build(x, list);
    expectMatches(list, bruteForce(x, dim, 0.25), 0);
    const std::size_t centre = dim == 2 ? 5 * m + 5 : (4 * m + 4) * m + 4;
    EXPECT_EQ(list.end(centre) - list.begin(centre), dim == 2 ? 8u : 26u);
  }
  // Inexact spacing 0.1 with radius 0.1 and 0.2: still bit for bit the brute force.
  for (const scalar radius : {0.1, 0.2}) {
    const auto x = lattice(dim, dim == 2 ? 15 : 7, 0.1);
    NeighbourSearch search(dim, radius);
    NeighbourList list;
    search.build(x, list);
    expectMatches(list, bruteForce(x, dim, radius), 0);
  }
}

TEST_P(Dimensions, ZeroAndOneParticle) {
  const int dim = GetParam();
  NeighbourSearch search(dim, 0.1);
  NeighbourList list;
  search.build({}, list);
  EXPECT_EQ(list.particles(), 0u);
  EXPECT_EQ(list.pairs(), 0u);
  ASSERT_EQ(list.offsets.size(), 1u);
  EXPECT_TRUE(search.cellOrder().empty());

  search.build({Vec3(0.3, 0.4, 0.5)}, list);
  EXPECT_EQ(list.particles(), 1u);
  EXPECT_EQ(list.pairs(), 0u);
  EXPECT_EQ(search.cellOrder(), std::vector<label>{0});
}

TEST_P(Dimensions, CoincidentParticlesAreNeighbours) {
  const int dim = GetParam();
  const Vec3 p(0.5, 0.5, dim == 3 ? 0.5 : 0);
  const std::vector<Vec3> x{p, Vec3(0.52, 0.5, 0), p, p, Vec3(0.9, 0.9, 0)};
  NeighbourSearch search(dim, 0.1);
  NeighbourList list;
  search.build(x, list);
  expectMatches(list, bruteForce(x, dim, 0.1), 0);
  ASSERT_EQ(list.end(0) - list.begin(0), dim == 2 ? 3u : 2u);
  EXPECT_EQ(list.j[list.begin(0)], dim == 2 ? 1 : 2);
  EXPECT_EQ(list.dist[list.end(0) - 1], 0.0);
  EXPECT_EQ(list.end(4) - list.begin(4), 0u);
}

TEST_P(Dimensions, PeriodicDirections) {
  const int dim = GetParam();
  const scalar radius = 0.11;
  SearchBox box;
  box.min = Vec3(-0.5, 0.0, 0.25);
  box.max = Vec3(0.5, 0.75, dim == 3 ? 1.0 : 0.25);
  auto x = randomParticles(dim == 2 ? 1500 : 2000, dim, box.min, box.max, 11);
  for (int mask = 1; mask < (1 << dim); ++mask) {
    for (int d = 0; d < 3; ++d) box.periodic[d] = (mask >> d) & 1;
    NeighbourSearch search(dim, radius);
    search.setBox(box);
    NeighbourList list;
    search.build(x, list);
    SCOPED_TRACE("periodic mask " + std::to_string(mask));
    expectMatches(list, bruteForce(x, dim, radius, &box), 1e-12);
    // Some pairs are neighbours only across a periodic face.
    std::size_t across = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t k = list.begin(i); k < list.end(i); ++k)
        across += list.dist[k] < (x[list.j[k]] - x[i]).norm() - 1e-9;
    EXPECT_GT(across, 0u);
  }
}

TEST_P(Dimensions, PeriodicPositionsOutsideTheBoxAreWrapped) {
  const int dim = GetParam();
  SearchBox box;
  box.max = Vec3(1, 1, dim == 3 ? 1 : 0);
  box.periodic = {true, true, dim == 3};
  auto x = randomParticles(800, dim, box.min, box.max, 12);
  auto shifted = x;
  for (std::size_t i = 0; i < x.size(); i += 3) shifted[i][0] += (i % 2 ? 3.0 : -2.0);
  for (std::size_t i = 1; i < x.size(); i += 5) shifted[i][1] -= 1.0;
  NeighbourSearch search(dim, 0.13);
  search.setBox(box);
  NeighbourList a, b;
  search.build(x, a);
  search.build(shifted, b);
  expectMatches(b, bruteForce(x, dim, 0.13, &box), 1e-12);
  ASSERT_EQ(a.offsets, b.offsets);
  EXPECT_EQ(a.j, b.j);
}

TEST_P(Dimensions, SmallPeriodicBoxes) {
  const int dim = GetParam();
  // Boxes of 2.5, 1.5 and 0.8 radii: fewer than 3 cells across, down to a
  // particle's own image being closer than the radius (never a neighbour).
  for (const scalar L : {2.5, 1.5, 0.8}) {
    SearchBox box;
    box.max = Vec3(L, 4.0, dim == 3 ? L : 0);
    box.periodic = {true, false, dim == 3};
    const auto x = randomParticles(300, dim, box.min, box.max, 13);
    NeighbourSearch search(dim, 1.0);
    search.setBox(box);
    NeighbourList list;
    search.build(x, list);
    SCOPED_TRACE("L = " + std::to_string(L));
    expectMatches(list, bruteForce(x, dim, 1.0, &box), 1e-12);
  }
}

TEST_P(Dimensions, PeriodicLatticeOnCellBoundaries) {
  const int dim = GetParam();
  // 8 lattice points of spacing 0.125 per period 1, radius 0.25: every point on
  // a cell face, neighbours across the faces as inside.
  const auto x = lattice(dim, 8, 0.125);
  SearchBox box;
  box.max = Vec3(1, 1, dim == 3 ? 1 : 0);
  box.periodic = {true, true, dim == 3};
  NeighbourSearch search(dim, 0.25);
  search.setBox(box);
  NeighbourList list;
  search.build(x, list);
  expectMatches(list, bruteForce(x, dim, 0.25, &box), 0);
  for (std::size_t i = 0; i < x.size(); ++i) ASSERT_EQ(list.end(i) - list.begin(i), dim == 2 ? 8u : 26u);
}

TEST_P(Dimensions, OutsideTheBox) {
  const int dim = GetParam();
  SearchBox box;
  box.max = Vec3(1, 1, dim == 3 ? 1 : 0);
  auto x = randomParticles(40, dim, box.min, box.max, 14);
  x[17] = Vec3(1.2, 3.4, 0);
  x[23] = Vec3(-0.5, 0.5, 0);
  NeighbourSearch search(dim, 0.3);
  search.setBox(box);
  const std::string expected = dim == 2 ? "particle 17 at (1.2 3.4 0) is outside the domain box (0 0 0) (1 1 0)"
                                        : "particle 17 at (1.2 3.4 0) is outside the domain box (0 0 0) (1 1 1)";
  EXPECT_NE(errorOf(search, x).find(expected), std::string::npos) << errorOf(search, x);

  // Ignore: no neighbours for them, and no one sees them.
  search.setOutsidePolicy(OutsidePolicy::Ignore);
  NeighbourList list;
  search.build(x, list);
  expectMatches(list, bruteForce(x, dim, 0.3, &box), 0);
  EXPECT_EQ(list.end(17) - list.begin(17), 0u);
  EXPECT_EQ(std::count(list.j.begin(), list.j.end(), 23), 0);
  EXPECT_GT(list.pairs(), 0u);
  const auto perm = search.cellOrder();
  ASSERT_EQ(perm.size(), x.size());
  EXPECT_EQ(perm[perm.size() - 2], 17);
  EXPECT_EQ(perm.back(), 23);
}

TEST_P(Dimensions, NonFinitePositionsNameTheParticle) {
  const int dim = GetParam();
  auto x = randomParticles(20, dim, Vec3::Zero(), Vec3::Ones(), 15);
  x[5][1] = std::numeric_limits<scalar>::quiet_NaN();
  x[9][0] = std::numeric_limits<scalar>::infinity();
  NeighbourSearch search(dim, 0.3);
  EXPECT_NE(errorOf(search, x).find("particle 5 has a non-finite position (0."), std::string::npos)
      << errorOf(search, x);
  SearchBox box;
  box.max = Vec3::Ones();
  box.periodic = {true, false, false};
  search.setBox(box);
  search.setOutsidePolicy(OutsidePolicy::Ignore);
  EXPECT_NE(errorOf(search, x).find("particle 5 has a non-finite position"), std::string::npos);
  x[5][1] = 0.5;
  EXPECT_NE(errorOf(search, x).find("particle 9 has a non-finite position (inf"), std::string::npos);
}

TEST_P(Dimensions, SameResultOnOneAndTwoThreads) {
  const int dim = GetParam();
  const int saved = omp_get_max_threads();
  auto x = randomParticles(dim == 2 ? 20000 : 15000, dim, Vec3::Zero(), Vec3::Ones(), 16);
  SearchBox box;
  box.max = Vec3::Ones();
  box.periodic = {true, false, true};
  for (const bool periodic : {false, true}) {
    NeighbourSearch search(dim, dim == 2 ? 0.02 : 0.06);
    if (periodic) search.setBox(box);
    NeighbourList one, two;
    omp_set_num_threads(1);
    search.build(x, one);
    const auto order1 = search.cellOrder();
    omp_set_num_threads(2);
    search.build(x, two);
    omp_set_num_threads(saved);
    EXPECT_GT(one.pairs(), 5 * x.size());
    EXPECT_EQ(one.offsets, two.offsets);
    EXPECT_EQ(one.j, two.j);
    EXPECT_EQ(one.rij, two.rij);
    EXPECT_EQ(one.dist, two.dist);
    EXPECT_EQ(order1, search.cellOrder());
  }
}

TEST_P(Dimensions, CellOrderGroupsParticlesByCell) {
  const int dim = GetParam();
  SearchBox box;
  box.max = Vec3(1, 2, dim == 3 ? 1 : 0);
  auto x = randomParticles(3000, dim, box.min, box.max, 17);
  NeighbourSearch search(dim, 0.1);
  search.setBox(box);
  NeighbourList list;
  search.build(x, list);
  const auto perm = search.cellOrder();
  const auto cells = search.cells();
  EXPECT_EQ(cells[0], 9);  // 1 / 0.1 cells, rounded down to keep the edge >= radius
  EXPECT_EQ(cells[1], 19);
  EXPECT_EQ(cells[2], dim == 3 ? 9 : 1);

  // A permutation...
  ASSERT_EQ(perm.size(), x.size());
  std::vector<char> seen(x.size(), 0);
  for (label p : perm) {
    ASSERT_TRUE(p >= 0 && p < static_cast<label>(x.size()));
    ASSERT_FALSE(seen[p]);
    seen[p] = 1;
  }
  // ...that visits the cells in order, each once.
  auto cellOf = [&](const Vec3& p) {
    long c = 0;
    for (int d = dim - 1; d >= 0; --d)
      c = c * cells[d] + std::min<long>(static_cast<long>(p[d] / (box.max[d] / cells[d])), cells[d] - 1);
    return c;
  };
  for (std::size_t k = 1; k < perm.size(); ++k) ASSERT_LE(cellOf(x[perm[k - 1]]), cellOf(x[perm[k]]));

  // Reordered particles give the same pairs, renumbered, and are their own cell order.
  std::vector<Vec3> y(x.size());
  std::vector<label> inverse(x.size());
  for (std::size_t k = 0; k < perm.size(); ++k) {
    y[k] = x[perm[k]];
    inverse[perm[k]] = static_cast<label>(k);
  }
  NeighbourList sortedList;
  search.build(y, sortedList);
  std::vector<label> identity(x.size());
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_EQ(search.cellOrder(), identity);
  expectMatches(sortedList, bruteForce(y, dim, 0.1, &box), 0);
  for (std::size_t k = 0; k < perm.size(); ++k)
    ASSERT_EQ(sortedList.end(inverse[k]) - sortedList.begin(inverse[k]), list.end(k) - list.begin(k));
}

// Cells larger than the radius: the same pairs, and two searches of
// different radii with the same edge share their cells, so that the cell
// order of one is the other's (wcsph's reordering and its Verlet search).
TEST_P(Dimensions, CellEdgeAboveTheRadius) {
  const int dim = GetParam();
  SearchBox box;
  box.max = Vec3(1, 2, dim == 3 ? 1 : 0);
  const auto x = randomParticles(3000, dim, box.min, box.max, 23);
  NeighbourSearch wide(dim, 0.1), narrow(dim, 0.07);
  wide.setBox(box);
  narrow.setBox(box);
  wide.setCellEdge(0.15);
  narrow.setCellEdge(0.15);
  EXPECT_EQ(wide.cellEdge(), 0.15);
  NeighbourList a, b;
  wide.build(x, a);
  narrow.build(x, b);
  expectMatches(a, bruteForce(x, dim, 0.1, &box), 0);
  expectMatches(b, bruteForce(x, dim, 0.07, &box), 0);
  EXPECT_EQ(wide.cells()[0], 6);  // 1 / 0.15, rounded down
  EXPECT_EQ(narrow.cells(), wide.cells());
  EXPECT_EQ(narrow.cellOrder(), wide.cellOrder());
  // An edge below the radius cannot find every pair: refused.
  EXPECT_THROW(wide.setCellEdge(0.09), FatalError);
  EXPECT_THROW(wide.setCellEdge(std::numeric_limits<scalar>::quiet_NaN()), FatalError);
}

TEST_P(Dimensions, ListMemoryIsReused) {
  const int dim = GetParam();
  auto x = randomParticles(2000, dim, Vec3::Zero(), Vec3::Ones(), 18);
  NeighbourSearch search(dim, 0.1);
  NeighbourList list;
  search.build(x, list);
  const auto* j = list.j.data();
  const auto* rij = list.rij.data();
  const auto* dist = list.dist.data();
  for (auto& p : x) p[0] += 1e-3;
  search.build(x, list);
  EXPECT_EQ(list.j.data(), j);
  EXPECT_EQ(list.rij.data(), rij);
  EXPECT_EQ(list.dist.data(), dist);
  expectMatches(list, bruteForce(x, dim, 0.1), 0);
}

// Rows only where the mask says so; the particles without a row are still
// found as neighbours of the others. Both the fast path (cell order) and
// rows that need sorting (random order), with and without periodic faces.
TEST_P(Dimensions, RowMaskMatchesBruteForce) {
  const int dim = GetParam();
  const scalar radius = dim == 2 ? 0.06 : 0.15;
  SearchBox box;
  box.max = Vec3(1, 0.8, dim == 3 ? 0.9 : 0);
  box.periodic = {true, false, dim == 3};
  const auto random = randomParticles(dim == 2 ? 3000 : 2500, dim, box.min, box.max, 21);
  std::mt19937 gen(22);
  std::vector<unsigned char> mask(random.size());
  for (auto& m : mask) m = gen() % 3 != 0;
  for (const bool periodic : {false, true})
    for (const bool cellOrdered : {false, true}) {
      NeighbourSearch search(dim, radius);
      if (periodic) search.setBox(box);
      NeighbourList full, masked;
      search.build(random, full);
      std::vector<Vec3> x = random;
      if (cellOrdered) {
        const auto perm = search.cellOrder();
        for (std::size_t k = 0; k < perm.size(); ++k) x[k] = random[perm[k]];
        search.build(x, full);
      }
      search.build(x, masked, mask);
      auto ref = bruteForce(x, dim, radius, periodic ? &box : nullptr);
      std::size_t seenByOthers = 0;
      for (std::size_t i = 0; i < ref.size(); ++i) {
        if (!mask[i]) ref[i].clear();
        for (const Pair& q : ref[i]) seenByOthers += !mask[q.j];
      }
      EXPECT_GT(seenByOthers, x.size());
      SCOPED_TRACE(std::string(periodic ? "periodic, " : "") + (cellOrdered ? "cell order" : "random order"));
      expectMatches(masked, ref, periodic ? 1e-12 : 0);  // an image is (x_j + L) - x_i here, x_j - x_i + L there
      // A row kept is the row of the unmasked build, bit for bit.
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (!mask[i]) continue;
        ASSERT_EQ(masked.end(i) - masked.begin(i), full.end(i) - full.begin(i));
        for (std::size_t k = masked.begin(i), f = full.begin(i); k < masked.end(i); ++k, ++f) {
          ASSERT_EQ(masked.j[k], full.j[f]);
          ASSERT_EQ(masked.rij[k], full.rij[f]);
          ASSERT_EQ(masked.dist[k], full.dist[f]);
        }
      }
    }
}

// setGeometry(false): the same rows (j, offsets), masked or not, periodic or
// not, in cell order or not, with rij and dist left empty.
TEST_P(Dimensions, IndicesOnlyGiveTheSameRows) {
  const int dim = GetParam();
  const scalar radius = dim == 2 ? 0.06 : 0.15;
  SearchBox box;
  box.max = Vec3(1, 0.8, dim == 3 ? 0.9 : 0);
  box.periodic = {true, false, dim == 3};
  const auto random = randomParticles(dim == 2 ? 3000 : 2500, dim, box.min, box.max, 23);
  std::vector<unsigned char> mask(random.size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = i % 3 != 0;
  for (const bool periodic : {false, true})
    for (const bool masked : {false, true}) {
      SCOPED_TRACE(std::string(periodic ? "periodic" : "bounded") + (masked ? ", masked" : ""));
      NeighbourSearch withGeometry(dim, radius), indicesOnly(dim, radius);
      indicesOnly.setGeometry(false);
      if (periodic) {
        withGeometry.setBox(box);
        indicesOnly.setBox(box);
      }
      NeighbourList a, b;
      for (int pass = 0; pass < 2; ++pass) {  // the second: in cell order
        std::vector<Vec3> x = random;
        if (pass == 1) {
          const auto perm = withGeometry.cellOrder();
          for (std::size_t k = 0; k < perm.size(); ++k) x[k] = random[perm[k]];
        }
        if (masked) {
          withGeometry.build(x, a, mask);
          indicesOnly.build(x, b, mask);
        } else {
          withGeometry.build(x, a);
          indicesOnly.build(x, b);
        }
        EXPECT_GT(a.pairs(), x.size());
        EXPECT_EQ(a.offsets, b.offsets);
        EXPECT_EQ(a.j, b.j);
        EXPECT_EQ(a.rij.size(), a.pairs());
        EXPECT_TRUE(b.rij.empty());
        EXPECT_TRUE(b.dist.empty());
      }
    }
}

TEST_P(Dimensions, RowMaskSameOnOneAndTwoThreads) {
  const int dim = GetParam();
  const int saved = omp_get_max_threads();
  const auto x = randomParticles(dim == 2 ? 20000 : 15000, dim, Vec3::Zero(), Vec3::Ones(), 23);
  // Whole regions without rows, as the dummy layers of a tank.
  std::vector<unsigned char> mask(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) mask[i] = x[i][0] > 0.3 || (i % 5 == 0);
  NeighbourSearch search(dim, dim == 2 ? 0.02 : 0.06);
  NeighbourList one, two;
  omp_set_num_threads(1);
  search.build(x, one, mask);
  omp_set_num_threads(2);
  search.build(x, two, mask);
  omp_set_num_threads(saved);
  EXPECT_GT(one.pairs(), 3 * x.size());
  EXPECT_EQ(one.offsets, two.offsets);
  EXPECT_EQ(one.j, two.j);
  EXPECT_EQ(one.rij, two.rij);
  EXPECT_EQ(one.dist, two.dist);
}

TEST_P(Dimensions, RowMaskAllOrNothing) {
  const int dim = GetParam();
  auto x = randomParticles(1500, dim, Vec3::Zero(), Vec3::Ones(), 24);
  NeighbourSearch search(dim, 0.12);
  NeighbourList full, all, none;
  search.build(x, full);
  search.build(x, all, std::vector<unsigned char>(x.size(), 1));
  EXPECT_GT(full.pairs(), 2 * x.size());
  EXPECT_EQ(all.offsets, full.offsets);
  EXPECT_EQ(all.j, full.j);
  EXPECT_EQ(all.rij, full.rij);
  search.build(x, none, std::vector<unsigned char>(x.size(), 0));
  EXPECT_EQ(none.pairs(), 0u);
  EXPECT_EQ(none.offsets, std::vector<std::size_t>(x.size() + 1, 0));
  // The mask is still honoured for particles outside the box (they are ignored).
  SearchBox box;
  box.max = Vec3(0.5, 1, dim == 3 ? 1 : 0);
  search.setBox(box);
  search.setOutsidePolicy(OutsidePolicy::Ignore);
  std::vector<unsigned char> mask(x.size(), 1);
  for (std::size_t i = 0; i < x.size(); i += 2) mask[i] = 0;
  search.build(x, all, mask);
  auto ref = bruteForce(x, dim, 0.12, &box);
  for (std::size_t i = 0; i < x.size(); i += 2) ref[i].clear();
  expectMatches(all, ref, 0);
  EXPECT_THROW(search.build(x, all, std::vector<unsigned char>(x.size() - 1, 1)), FatalError);
}

INSTANTIATE_TEST_SUITE_P(NeighbourSearch, Dimensions, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "D"; });

TEST(NeighbourSearch, HugeBoxKeepsTheCellCountBounded) {
  SearchBox box;
  box.min = Vec3(-1e6, -1e6, -1e6);
  box.max = Vec3(1e6, 1e6, 1e6);
  auto x = randomParticles(500, 3, Vec3::Zero(), Vec3::Ones(), 19);
  NeighbourSearch search(3, 0.2);
  search.setBox(box);
  NeighbourList list;
  search.build(x, list);
  const auto c = search.cells();
  EXPECT_LE(c[0] * c[1] * c[2], 8 * 500 + 4096);
  expectMatches(list, bruteForce(x, 3, 0.2, &box), 0);
}

TEST(NeighbourSearch, InvalidArguments) {
  EXPECT_THROW(NeighbourSearch(1, 0.1), FatalError);
  EXPECT_THROW(NeighbourSearch(2, 0.0), FatalError);
  NeighbourSearch search(2, 0.1);
  SearchBox box;
  box.max = Vec3(1, 0, 0);
  box.periodic = {false, true, false};
  EXPECT_THROW(search.setBox(box), FatalError);
  EXPECT_EQ(search.dimension(), 2);
  EXPECT_EQ(search.radius(), 0.1);
}
