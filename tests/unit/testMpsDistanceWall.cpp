// The MPS distance-function wall (modules/solvers/mps/MpsDistanceFunctionWall)
// on water at rest in a tank with no wall particles
// (tests/cases/mpsDistanceWall2D, tutorials/mps/hydrostatic2D's water): the
// wall weight fills the number density of the particles next to the wall
// to n0, no particle comes nearer the wall than minDistance, and the
// time-averaged pressure at the probes settles to rho g (H - y).
#include <gtest/gtest.h>

#include <cmath>

#include "CaseRun.hpp"
#include "io/TimeDirectory.hpp"

using namespace Spume;
using namespace Spume::test;

namespace {

const scalar rho = 1000, g = 9.81, H = 0.1, l0 = 0.005, W = 0.05;

// Time-averaged value of each probe column over t >= from.
std::vector<scalar> averages(const fs::path& file, scalar from) {
  std::ifstream in(file);
  std::vector<scalar> sum;
  long rows = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    scalar t, v;
    s >> t;
    if (t < from) continue;
    std::size_t k = 0;
    while (s >> v) {
      if (sum.size() <= k) sum.push_back(0);
      sum[k++] += v;
    }
    ++rows;
  }
  for (scalar& v : sum) v /= static_cast<scalar>(rows);
  return sum;
}

}  // namespace

TEST(MpsDistanceWall, WaterAtRestInATankWithoutWallParticles) {
  const fs::path dir = copyCase("mpsDistanceWall2D", "rest", "spumeDistanceWall");
  auto r = runInCase(bin + "spumeGen", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  r = runInCase(bin + "spumeRun", dir, RunOptions::limited(300));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // n0 of the MPS kernel at re = 2.1 l0 in 2D, from the log.
  const std::string tag = "n0 = ";
  const scalar n0 = std::stod(r.out.substr(r.out.find(tag) + tag.size()));
  for (const char* t : {"0.25", "1"}) {
    const ParticleSet p = readTimeDirectory(dir / t);
    ASSERT_EQ(p.size(), 200u);
    const auto& n = p.field<scalar>("n");
    scalar nBottom = 0;
    long bottom = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.positions()[i];
      const scalar d = std::min({x.x(), W - x.x(), x.y()});
      EXPECT_GE(d, 0.25 * l0 * (1 - 1e-6)) << "particle " << p.ids()[i] << " at t = " << t;
      // The bottom row away from the corners: fluid above, wall weight below.
      if (x.y() < 0.75 * l0 && x.x() > 3 * l0 && x.x() < W - 3 * l0) {
        nBottom += n[i];
        ++bottom;
      }
    }
    ASSERT_GT(bottom, 0);
    EXPECT_NEAR(nBottom / bottom / n0, 1, 0.01) << "t = " << t;
  }
  const std::vector<scalar> ys = {0.005, 0.025, 0.05, 0.075};
  const auto p = averages(dir / "postProcessing" / "bottom" / "0" / "p.dat", 0.5);
  ASSERT_EQ(p.size(), ys.size());
  for (std::size_t k = 0; k < ys.size(); ++k)
    EXPECT_NEAR(p[k], rho * g * (H - ys[k]), 0.05 * rho * g * H) << "probe at y = " << ys[k];
}

TEST(MpsDistanceWall, RefusesWallParticles) {
  const fs::path dir = copyCase("mpsDistanceWall2D", "withWalls", "spumeDistanceWall");
  std::ofstream(dir / "system" / "particleDict")
      << "l0 0.005;\nregions\n{\n    water { type fluidBox; min (0 0 0); max (0.05 0.1 0); }\n"
         "    tank { type tank; min (0 0 0); max (0.05 0.13 0); }\n}\n";
  auto r = runInCase(bin + "spumeGen", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  r = runInCase(bin + "spumeRun", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("wall distanceFunction has no wall particles"), std::string::npos) << r.err;
}
