// wcsph is open to pair terms of other plugins: those of
// tests/plugins/TestSphTerms.cpp (built against the solver's family headers
// only, loaded through controlDict's libs) join the solver's own pass over
// the pairs in every build of the rows, change the run as their physics
// says, and their acceleration enters the time-step limit.
#include <gtest/gtest.h>

#include <fstream>

#include "CaseRun.hpp"
#include "core/simd.hpp"
#include "io/TimeDirectory.hpp"

using namespace Spume;
using namespace Spume::test;

namespace {

RunResult runWithTestPlugins(const std::string& app, const fs::path& c, const std::string& env = "") {
  RunOptions o;
  o.mergeStderr = true;
  o.timeLimit = 120;
  o.env = env;
  o.pluginPath = pluginDir + ":" + testPluginDir;
  return runInCase(bin + app, c, o);
}

ParticleSet latest(const fs::path& c, Dictionary* state = nullptr) {
  const auto dirs = listTimeDirectories(c);
  return readTimeDirectory(c / dirs.back().name, state);
}

// The hydrostatic tank of tests/cases/sphHydrostatic2D (H = 0.1 m, l0 =
// 0.005 m, h = 1.5 l0) for ten fixed steps of 1e-5 s.
fs::path tank(const std::string& name) {
  const fs::path c = copyCase("sphHydrostatic2D", name, "spumeSphPlugins");
  setEntry(c / "system/controlDict", "adjustTimeStep", "no");
  setEntry(c / "system/controlDict", "endTime", "1e-4");
  setEntry(c / "system/controlDict", "writeInterval", "1e-4");
  return c;
}

void withTerms(const fs::path& c, const std::string& strength) {
  std::ofstream(c / "system/controlDict", std::ios::app) << "libs (\"libtestSphTerms.so\");\n";
  std::ofstream(c / "system/schemes", std::ios::app)
      << "pairTerms { gradient { type testColourGradient; } push { type testColourForce; strength " << strength
      << "; } }\n";
}

// Fluid particles whose kernel support (2h = 0.015 m) lies inside the fluid.
template <class F>
void forInterior(const ParticleSet& p, F f) {
  const label fluid = p.findType("fluid");
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.positions()[i];
    if (p.types()[i] == fluid && x.x() > 0.016 && x.x() < 0.034 && x.y() > 0.016 && x.y() < 0.084) f(i);
  }
}

}  // namespace

// 50 m/s^2 along the colour gradient for 1e-4 s: the interior fluid moves
// 5e-3 m/s faster along x than without the terms (pressure waves from the
// walls travel c0 t = 1.4 mm in that time), in each build of the rows; the
// rows term's colour gradient is (1 0 0) there.
TEST(SphPlugins, APairTermFromAnotherPluginJoinsThePassInEveryBuild) {
  struct Build {
    std::string name, env, precision;
  };
  std::vector<Build> builds{{"scalar", "SPUME_SIMD=off", ""}};
  if (useAvx512())
    builds.push_back({"avx512double", "", "double"}), builds.push_back({"avx512single", "", "single"});
  else
    std::cout << "[ SKIPPED  ] the AVX-512 builds of the rows: this CPU has no AVX-512\n";
  for (const auto& b : builds) {
    SCOPED_TRACE(b.name);
    const fs::path ref = tank(b.name + "Reference"), pushed = tank(b.name + "Pushed");
    withTerms(pushed, "50");
    for (const auto& c : {ref, pushed}) {
      if (!b.precision.empty())
        std::ofstream(c / "system/schemes", std::ios::app) << "pairPrecision " << b.precision << ";\n";
      ASSERT_EQ(runWithTestPlugins("spumeGen", c).code, 0);
    }
    const RunResult r0 = runWithTestPlugins("spumeRun", ref, b.env);
    ASSERT_EQ(r0.code, 0) << r0.out;
    const RunResult r1 = runWithTestPlugins("spumeRun", pushed, b.env);
    ASSERT_EQ(r1.code, 0) << r1.out;
    // One pass over the pairs: the fused models' and the term's.
    EXPECT_NE(r1.out.find("one pass over the pairs (artificial+fourtakas + gradient + push)"), std::string::npos)
        << r1.out;
    const ParticleSet a = latest(ref), p = latest(pushed);
    ASSERT_EQ(a.size(), p.size());
    const auto& Ua = a.field<Vec3>("U");
    const auto& Up = p.field<Vec3>("U");
    const auto& grad = p.field<Vec3>("colourGradient");
    scalar du = 0, gx = 0, gy = 0;
    std::size_t n = 0;
    // The same particles in both (the same initial order, no reordering in ten steps).
    forInterior(p, [&](std::size_t i) {
      du += Up[i].x() - Ua[i].x();
      gx += grad[i].x();
      gy += grad[i].y();
      ++n;
    });
    ASSERT_GT(n, 50u);
    EXPECT_NEAR(du / n, 50 * 1e-4, 0.03 * 50 * 1e-4);
    EXPECT_NEAR(gx / n, 1, 0.02);
    EXPECT_NEAR(gy / n, 0, 0.02);
    fs::remove_all(ref.parent_path());
  }
}

// A strength of 4e4 m/s^2: the body-force limit C sqrt(h / |a|) = 8.7e-5 s
// falls below the acoustic one, C h / c0 = 1.07e-4 s, which sets the step
// without the terms.
TEST(SphPlugins, APairTermsAccelerationEntersTheTimeStepLimit) {
  const fs::path ref = tank("limitReference"), pushed = tank("limitPushed");
  withTerms(pushed, "4e4");
  scalar dt[2];
  int k = 0;
  for (const auto& c : {ref, pushed}) {
    setEntry(c / "system/controlDict", "adjustTimeStep", "yes");
    setEntry(c / "system/controlDict", "deltaT", "1e-4");
    setEntry(c / "system/controlDict", "endTime", "2e-4");
    setEntry(c / "system/controlDict", "writeInterval", "2e-4");
    ASSERT_EQ(runWithTestPlugins("spumeGen", c).code, 0);
    const RunResult r = runWithTestPlugins("spumeRun", c);
    ASSERT_EQ(r.code, 0) << r.out;
    Dictionary state;
    latest(c, &state);
    dt[k++] = state.get<scalar>("adjustedDeltaT");
  }
  EXPECT_NEAR(dt[0], 0.2 * 0.0075 / 14, 0.05 * dt[0]);
  EXPECT_LT(dt[1], 0.9 * dt[0]) << dt[0] << " " << dt[1];
  fs::remove_all(ref.parent_path());
}

// The terms' own fields are written with each time directory, so a restart
// continues bit for bit: the colour carried with the particles comes back
// from the directory, not from the positions of the restart.
TEST(SphPlugins, ARunWithPairTermsRestartsBitForBit) {
  const fs::path a = tank("straight"), b = tank("restarted");
  // With the adjusted step, as the solver's own restart test (a fixed step
  // that a write time shortens comes back from the state file shortened).
  for (const auto& c : {a, b}) {
    withTerms(c, "50");
    setEntry(c / "system/controlDict", "adjustTimeStep", "yes");
    setEntry(c / "system/controlDict", "endTime", "2e-3");
    setEntry(c / "system/controlDict", "writeInterval", "1e-3");
    ASSERT_EQ(runWithTestPlugins("spumeGen", c).code, 0);
  }
  ASSERT_EQ(runWithTestPlugins("spumeRun", a).code, 0);
  setEntry(b / "system/controlDict", "endTime", "1e-3");
  ASSERT_EQ(runWithTestPlugins("spumeRun", b).code, 0);
  setEntry(b / "system/controlDict", "endTime", "2e-3");
  const RunResult r = runWithTestPlugins("spumeRun", b);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("Starting from time 0.001"), std::string::npos) << r.out;
  const ParticleSet pa = latest(a), pb = latest(b);
  ASSERT_EQ(pa.size(), pb.size());
  EXPECT_EQ(pa.positions(), pb.positions());
  EXPECT_EQ(pa.field<Vec3>("U"), pb.field<Vec3>("U"));
  EXPECT_EQ(pa.field<scalar>("colour"), pb.field<scalar>("colour"));
  EXPECT_EQ(pa.field<Vec3>("colourGradient"), pb.field<Vec3>("colourGradient"));
  fs::remove_all(a.parent_path());
}
