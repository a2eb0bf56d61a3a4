// ParticleSet::copyFrom: the run's snapshot of the last checked state is
// copied into the storage it already has; selectIndices (core).
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>

#include "core/selectIndices.hpp"
#include "particles/ParticleSet.hpp"

using namespace Spume;

namespace {

ParticleSet filled(std::size_t n, scalar shift) {
  ParticleSet p(2);
  p.typeIndex("fluid");
  p.addField<scalar>("rho", 1000);
  p.addField<Vec3>("U");
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.positions()[i] = Vec3(scalar(i) + shift, 0, 0);
    p.field<scalar>("rho")[i] = 1000 + scalar(i) + shift;
    p.ids()[i] = static_cast<globalId>(i);
  }
  return p;
}

}  // namespace

TEST(ParticleSet, CopyFromReusesTheStorageOfFieldsItHas) {
  const ParticleSet a = filled(100, 0.5);
  ParticleSet b = filled(100, 7);
  const Vec3* x = b.positions().data();
  const scalar* rho = b.field<scalar>("rho").data();
  b.copyFrom(a);
  EXPECT_EQ(b.positions().data(), x);
  EXPECT_EQ(b.field<scalar>("rho").data(), rho);
  EXPECT_EQ(b.positions(), a.positions());
  EXPECT_EQ(b.field<scalar>("rho"), a.field<scalar>("rho"));
  EXPECT_EQ(b.ids(), a.ids());
  EXPECT_EQ(b.size(), a.size());
  EXPECT_EQ(b.typeNames(), a.typeNames());
  // Fewer particles: still a copy.
  const ParticleSet c = filled(60, 2);
  b.copyFrom(c);
  EXPECT_EQ(b.size(), 60u);
  EXPECT_EQ(b.positions(), c.positions());
}

TEST(ParticleSet, CopyFromOtherFieldsIsAWholeCopy) {
  ParticleSet a = filled(10, 0);
  a.addField<scalar>("p", 3);
  ParticleSet b = filled(20, 1);
  b.copyFrom(a);
  EXPECT_TRUE(b.hasField("p"));
  EXPECT_EQ(b.size(), 10u);
  EXPECT_EQ(b.field<scalar>("p"), a.field<scalar>("p"));
  EXPECT_EQ(b.positions(), a.positions());
  ParticleSet d = filled(5, 0);
  d.copyFrom(filled(5, 0));  // no field "p": removed by the copy
  a.copyFrom(d);
  EXPECT_FALSE(a.hasField("p"));
  EXPECT_EQ(a.positions(), d.positions());
}

// selectIndices (core/selectIndices.hpp): the same indices, in the same
// increasing order, on any number of threads, for selections dense, sparse,
// empty and full.
TEST(SelectIndices, GivesTheIndicesInOrderOnAnyThreadCount) {
  const std::size_t n = 10007;
  const auto sparse = [](std::size_t i) { return i % 97 == 3 || i == 10006; };
  const auto dense = [](std::size_t i) { return (i * 7919) % 5 != 0; };
  const auto none = [](std::size_t) { return false; };
  const auto all = [](std::size_t) { return true; };
  const int threads = omp_get_max_threads();
  for (const int t : {1, 2, 3, 7}) {
    omp_set_num_threads(t);
    std::vector<label> out;
    const auto check = [&](const auto& keep) {
      std::vector<label> expected;
      for (std::size_t i = 0; i < n; ++i)
        if (keep(i)) expected.push_back(static_cast<label>(i));
      const std::size_t m = selectIndices(n, out, keep);
      ASSERT_EQ(m, expected.size()) << t << " threads";
      EXPECT_TRUE(std::equal(expected.begin(), expected.end(), out.begin())) << t << " threads";
    };
    check(sparse);
    check(dense);
    check(none);
    check(all);
    EXPECT_EQ(selectIndices(0, out, all), 0u);
  }
  omp_set_num_threads(threads);
}
