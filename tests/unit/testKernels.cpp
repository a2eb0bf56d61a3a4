// Kernels: SPH normalisation and symmetry on a lattice, compact support,
// gradient against a finite difference, and the MPS lattice constants against
// tests/data/latticeConstants.csv (computed here from the lattice, compared
// with the table).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/simd.hpp"
#include "numerics/Kernel.hpp"
#include "particles/NeighbourSearch.hpp"

using namespace Spume;

namespace {

std::unique_ptr<Kernel> makeKernel(const std::string& type, int dim, scalar l0, const std::string& extra = "") {
  Dictionary d = Dictionary::fromString("type " + type + "; " + extra);
  return Kernel::New(d, dim, l0);
}

// Every registered kernel (libkernels.so, loaded through the registry), or
// those with a gradient (the SPH kernels): a new kernel is tested here
// without editing a list.
std::vector<std::string> kernels(bool withGradient) {
  Kernel::Table::lookup("mps");
  std::vector<std::string> names;
  for (const auto& n : Kernel::Table::family().modelNames())
    if (!withGradient || makeKernel(n, 2, 0.1)->hasGradient()) names.push_back(n);
  return names;
}
// Asked for inside the tests (not at static initialisation: a kernel
// plugin that cannot load then fails a test, not the test listing).
const std::vector<std::string>& sphKernels() {
  static const auto names = kernels(true);
  return names;
}
const std::vector<std::string>& allKernels() {
  static const auto names = kernels(false);
  return names;
}

}  // namespace

TEST(Kernels, TheRegistryHoldsTheShippedKernels) {
  EXPECT_GE(sphKernels().size(), 3u);
  EXPECT_EQ(allKernels().size(), sphKernels().size() + 1);  // and mps, which has no gradient
}

TEST(Kernels, SphKernelsSumToOneOnALattice) {
  for (int dim : {2, 3})
    for (const std::string& type : sphKernels())
      for (const char* h : {"", "h 1.5;", "h 2.0;"}) {  // the default, then wider
        auto k = makeKernel(type, dim, 0.01, h);
        const LatticeSums s = latticeSums(*k);
        EXPECT_NEAR(s.volumeSum, 1.0, 0.01) << type << " " << dim << "D " << h;
        EXPECT_NEAR(s.firstMoment.norm(), 0.0, 1e-12) << type << " " << dim << "D";
      }
}

TEST(Kernels, CompactSupportAndPositivity) {
  for (int dim : {2, 3})
    for (const std::string& type : allKernels()) {
      auto k = makeKernel(type, dim, 0.1);
      const scalar R = k->radius();
      EXPECT_GT(R, 0.1) << type;
      EXPECT_EQ(k->w(R), 0.0) << type;
      EXPECT_EQ(k->w(1.5 * R), 0.0) << type;
      EXPECT_GT(k->w(0.99 * R), 0.0) << type;
      for (int i = 1; i < 100; ++i) EXPECT_GE(k->w(R * i / 100.0), 0.0) << type;
    }
}

TEST(Kernels, DerivativeMatchesFiniteDifference) {
  for (int dim : {2, 3})
    for (const std::string& type : sphKernels()) {
      auto k = makeKernel(type, dim, 0.1);
      for (int i = 1; i < 50; ++i) {
        const scalar r = k->radius() * i / 50.0, e = 1e-7;
        const scalar fd = (k->w(r + e) - k->w(r - e)) / (2 * e);
        EXPECT_NEAR(k->dwdr(r), fd, 1e-5 * (1 + std::abs(fd))) << type << " r=" << r;
      }
    }
}

TEST(Kernels, ListCallsMatchSingleEvaluationsAndAreAntisymmetric) {
  // A jittered lattice; weights symmetric in i,j, gradients antisymmetric.
  std::vector<Vec3> x;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      x.emplace_back(0.1 * i + 0.013 * std::sin(7.0 * i + j), 0.1 * j + 0.01 * std::cos(3.0 * j - i), 0);
  for (const std::string& type : sphKernels()) {
    auto k = makeKernel(type, 2, 0.1);
    NeighbourSearch search(2, k->radius());
    NeighbourList list;
    search.build(x, list);
    std::vector<scalar> w;
    std::vector<Vec3> gw;
    k->weights(list, w);
    k->gradients(list, gw);
    ASSERT_EQ(w.size(), list.pairs());
    for (std::size_t i = 0; i < list.particles(); ++i)
      for (std::size_t a = list.begin(i); a < list.end(i); ++a) {
        EXPECT_DOUBLE_EQ(w[a], k->w(list.dist[a]));
        const std::size_t j = list.j[a];
        for (std::size_t b = list.begin(j); b < list.end(j); ++b)
          if (static_cast<std::size_t>(list.j[b]) == i) {
            EXPECT_DOUBLE_EQ(w[a], w[b]);
            EXPECT_NEAR((gw[a] + gw[b]).norm(), 0.0, 1e-9 * gw[a].norm() + 1e-12);
          }
        // grad_i W points from i towards j: W falls as x_i moves away from x_j.
        if (list.dist[a] > 0) {
          EXPECT_GE(gw[a].dot(list.rij[a]), 0.0);
        }
      }
  }
}

// Runs check(kernel, r2) for every SPH kernel in 2D and 3D, in both builds
// of the row calls: the AVX-512 one where the CPU has it (the default) and
// the baseline one (allowAvx512(false)); r2: squared distances from 0 to 1.3
// support radii, the radius itself included.
template <class Check>
void forEachSphKernelBuild(const Check& check) {
  const bool haveAvx512 = useAvx512();
  if (!haveAvx512) std::cout << "[ SKIPPED  ] the AVX-512 row calls: no AVX-512 here (or SPUME_SIMD=off)\n";
  for (const bool avx512 : {true, false}) {
    if (avx512 && !haveAvx512) continue;
    for (const std::string& type : sphKernels())
      for (int dim : {2, 3}) {
        allowAvx512(avx512);
        SCOPED_TRACE(type + " " + std::to_string(dim) + "D" + (avx512 ? " AVX-512" : ""));
        auto k = makeKernel(type, dim, 0.1);
        std::vector<scalar> r2;
        for (int a = 0; a <= 130; ++a) r2.push_back(std::pow(a / 100.0 * k->radius(), 2));
        check(*k, r2);
        allowAvx512(haveAvx512);
      }
  }
}

// values (the row call of wcsph's pair loops): from squared distances
// inside, at and beyond the support, w and f = w'/r are the single
// evaluations (the kernels' own branch-free forms included), zero beyond the
// support; at r = 0, f is finite (0 or its limit).
TEST(Kernels, RowValuesMatchTheSingleEvaluations) {
  forEachSphKernelBuild([](const Kernel& k, const std::vector<scalar>& r2) {
    const scalar R = k.radius();
    std::vector<scalar> w(r2.size(), -1), f(r2.size(), -1), f2(r2.size(), -1);
    k.values(r2.data(), r2.size(), w.data(), f.data());
    k.values(r2.data(), r2.size(), nullptr, f2.data());
    for (std::size_t a = 0; a < r2.size(); ++a) {
      const scalar r = std::sqrt(r2[a]);
      EXPECT_NEAR(w[a], k.w(r), 1e-12 * k.w(0)) << "r/R = " << r / R;
      EXPECT_EQ(f[a], f2[a]);
      if (r >= R) {
        EXPECT_EQ(w[a], 0.0);
        EXPECT_EQ(f[a], 0.0);
      } else if (r > 0) {
        EXPECT_NEAR(f[a], k.dwdr(r) / r, 1e-9 * std::abs(k.dwdr(r) / r) + 1e-12) << "r/R = " << r / R;
      } else {
        EXPECT_TRUE(std::isfinite(f[a]));
      }
    }
  });
}

// valuesF (the single-precision row call of wcsph's pairPrecision single):
// f within float rounding of the double row call for every SPH kernel (own
// float forms and the fallback through double), 0 beyond the support and
// finite at r = 0.
TEST(Kernels, SinglePrecisionRowValuesMatchTheDoubleOnes) {
  forEachSphKernelBuild([](const Kernel& k, const std::vector<scalar>& r2d) {
    const scalar R = k.radius();
    std::vector<float> r2f;
    for (const scalar v : r2d) r2f.push_back(static_cast<float>(v));
    std::vector<scalar> r2(r2f.begin(), r2f.end()), f(r2.size(), -1);
    std::vector<float> ff(r2.size(), -1);
    k.values(r2.data(), r2.size(), nullptr, f.data());
    k.valuesF(r2f.data(), r2f.size(), ff.data());
    scalar largest = 0;
    for (const scalar v : f) largest = std::max(largest, std::abs(v));
    for (std::size_t a = 0; a < r2.size(); ++a) {
      const scalar r = std::sqrt(r2[a]);
      ASSERT_TRUE(std::isfinite(ff[a])) << "r/R = " << r / R;
      if (r >= R) {
        EXPECT_EQ(ff[a], 0.0f) << "r/R = " << r / R;
      }
      // Single precision near the support's edge, where f goes to zero:
      // relative to the largest |f|.
      EXPECT_NEAR(ff[a], f[a], 1e-6 * largest) << "r/R = " << r / R;
    }
  });
}

TEST(Kernels, MpsKernelIsFiniteAtZeroDistance) {
  auto k = makeKernel("mps", 2, 0.1);
  EXPECT_TRUE(std::isfinite(k->w(0.0)));
  EXPECT_GT(k->w(0.0), k->w(0.05));
  EXPECT_FALSE(k->hasGradient());
  NeighbourList list;
  list.offsets = {0, 1, 2};
  list.j = {1, 0};
  list.rij = {Vec3::Zero(), Vec3::Zero()};
  list.dist = {0.0, 0.0};
  std::vector<scalar> w;
  k->weights(list, w);
  EXPECT_TRUE(std::isfinite(w[0]));
}

TEST(Kernels, MpsLatticeConstantsMatchTheTable) {
  std::ifstream in(SPUME_TEST_DATA_DIR "/latticeConstants.csv");
  ASSERT_TRUE(in) << "latticeConstants.csv missing";
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("dimensions", 0) == 0) continue;
    std::stringstream ss(line);
    std::string f[5];
    for (auto& s : f) std::getline(ss, s, ',');
    const int dim = std::stoi(f[0]);
    const double re = std::stod(f[1]), n0 = std::stod(f[2]), lambda = std::stod(f[3]);
    const long nb = std::stol(f[4]);
    const scalar l0 = 0.025;
    auto k = makeKernel("mps", dim, l0, "re " + f[1] + ";");
    const LatticeSums s = latticeSums(*k);
    EXPECT_NEAR(s.n0, n0, 1e-5) << dim << "D re=" << re;
    EXPECT_NEAR(s.lambda / (l0 * l0), lambda, 1e-5) << dim << "D re=" << re;
    EXPECT_EQ(s.neighbours, nb) << dim << "D re=" << re;
    ++rows;
  }
  EXPECT_EQ(rows, 8);
}

TEST(Kernels, UnknownKernelNamesTheClosestAndTheLine) {
  Dictionary d = Dictionary::fromString("\n\ntype  wendlandC3;\n", "system/schemes");
  try {
    Kernel::New(d, 2, 0.1);
    FAIL() << "no error";
  } catch (const FatalIOError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown kernel 'wendlandC3'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean 'wendlandC2'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("registered: cubicSpline mps quinticSpline wendlandC2"), std::string::npos) << msg;
    EXPECT_EQ(e.line(), 3);
  }
}

TEST(Kernels, BadParametersAreLocatedErrors) {
  EXPECT_THROW(makeKernel("mps", 2, 0.1, "re 0.5;"), FatalIOError);
  EXPECT_THROW(makeKernel("wendlandC2", 2, 0.1, "h -1;"), FatalIOError);
}
