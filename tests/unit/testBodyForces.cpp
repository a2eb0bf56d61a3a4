// Body forces (modules/bodyForces, constant/physicalProperties bodyForces)
// are the same physics for both methods: each solver adds them to the
// fluid's acceleration. Checked against the velocity they must add.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "CaseRun.hpp"
#include "io/TimeDirectory.hpp"

using namespace Spume;
using namespace Spume::test;

namespace {

RunResult runCase(const std::string& app, const fs::path& c) {
  RunOptions o;
  o.mergeStderr = true;
  o.timeLimit = 120;
  return runInCase(bin + app, c, o);
}

ParticleSet latest(const fs::path& c) { return readTimeDirectory(c / listTimeDirectories(c).back().name); }

// The mean x velocity of the fluid particles that pass `keep`.
template <class F>
scalar meanUx(const ParticleSet& p, F keep) {
  const label fluid = p.findType("fluid");
  const auto& U = p.field<Vec3>("U");
  scalar s = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.types()[i] == fluid && keep(p.positions()[i])) {
      s += U[i].x();
      ++n;
    }
  EXPECT_GT(n, 20u);
  return s / static_cast<scalar>(n);
}

void runBoth(const fs::path& ref, const fs::path& forced) {
  for (const auto& c : {ref, forced}) {
    ASSERT_EQ(runCase("spumeGen", c).code, 0);
    const RunResult r = runCase("spumeRun", c);
    ASSERT_EQ(r.code, 0) << r.out;
  }
}

}  // namespace

// mps: the dam-break column of tests/cases/stabilityMps2D without its tank,
// falling for a quarter period of a = A sin(2 pi f t), f = 5 Hz, A = 20
// m/s^2 along x: it gains A (1 - cos(2 pi f T)) / (2 pi f) = 0.637 m/s at
// T = 0.05 s over the same fall without it.
TEST(BodyForces, MpsOscillatingAccelerationGivesItsIntegral) {
  const auto column = [](const std::string& name) {
    const fs::path c = copyCase("stabilityMps2D", name, "spumeBodyForces");
    setEntry(c / "system/controlDict", "endTime", "0.05");
    std::ofstream(c / "system/particleDict")
        << "l0 0.005715;\nregions { water { type fluidBox; min (0 0 0); max (0.05715 0.1143 0); } }\n";
    return c;
  };
  const fs::path ref = column("mpsReference"), shaken = column("mpsShaken");
  std::ofstream(shaken / "constant/physicalProperties", std::ios::app)
      << "bodyForces { shake { type oscillating; amplitude (20 0 0); frequency 5; } }\n";
  runBoth(ref, shaken);
  const scalar omega = 2 * std::numbers::pi * 5;
  const scalar expected = 20 * (1 - std::cos(omega * 0.05)) / omega;
  const auto all = [](const Vec3&) { return true; };
  // The force is taken at the start of each step: an error of about half a
  // step's change (dt about 1e-3 s here).
  EXPECT_NEAR(meanUx(latest(shaken), all) - meanUx(latest(ref), all), expected, 0.03 * expected);
  fs::remove_all(ref.parent_path());
}

// wcsph: the hydrostatic tank of tests/cases/sphHydrostatic2D, ten fixed
// steps of 1e-5 s with 50 m/s^2 along x: the interior (farther than the
// kernel's support from the walls and the surface; pressure waves travel
// c0 t = 1.4 mm) gains 5e-3 m/s.
TEST(BodyForces, SphUniformAccelerationGivesItsIntegral) {
  const auto tank = [](const std::string& name) {
    const fs::path c = copyCase("sphHydrostatic2D", name, "spumeBodyForces");
    setEntry(c / "system/controlDict", "adjustTimeStep", "no");
    setEntry(c / "system/controlDict", "endTime", "1e-4");
    setEntry(c / "system/controlDict", "writeInterval", "1e-4");
    return c;
  };
  const fs::path ref = tank("sphReference"), pushed = tank("sphPushed");
  std::ofstream(pushed / "constant/physicalProperties", std::ios::app)
      << "bodyForces { push { type uniform; acceleration (50 0 0); } }\n";
  runBoth(ref, pushed);
  const auto interior = [](const Vec3& x) { return x.x() > 0.016 && x.x() < 0.034 && x.y() > 0.016 && x.y() < 0.084; };
  EXPECT_NEAR(meanUx(latest(pushed), interior) - meanUx(latest(ref), interior), 50 * 1e-4, 0.03 * 50 * 1e-4);
  fs::remove_all(ref.parent_path());
}

// A misspelt model is refused where it is written, naming what was meant.
TEST(BodyForces, AnUnknownBodyForceIsALocatedError) {
  const fs::path c = copyCase("sphHydrostatic2D", "unknownForce", "spumeBodyForces");
  std::ofstream(c / "constant/physicalProperties", std::ios::app)
      << "bodyForces { push { type unifrom; acceleration (1 0 0); } }\n";
  ASSERT_EQ(runCase("spumeGen", c).code, 0);
  const RunResult r = runCase("spumeRun", c);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("did you mean 'uniform'?"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("constant/physicalProperties"), std::string::npos) << r.out;
  fs::remove_all(c.parent_path());
}
