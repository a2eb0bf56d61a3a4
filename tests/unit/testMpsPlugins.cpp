// The MPS solvers are open to models of other plugins: a force and a wall
// model from tests/plugins/TestMpsModels.cpp (built against the solver's
// family headers only, loaded through controlDict's libs) change a run as
// their physics says, and the force enters the time-step limit.
#include <gtest/gtest.h>

#include <fstream>

#include "CaseRun.hpp"
#include "io/TimeDirectory.hpp"

using namespace Spume;
using namespace Spume::test;

namespace {

RunResult runWithTestPlugins(const std::string& app, const fs::path& c) {
  RunOptions o;
  o.mergeStderr = true;
  o.timeLimit = 120;
  o.pluginPath = pluginDir + ":" + testPluginDir;
  return runInCase(bin + app, c, o);
}

struct Latest {
  ParticleSet p{2};
  std::int64_t steps = 0;
};

Latest latest(const fs::path& c) {
  const auto dirs = listTimeDirectories(c);
  Latest l;
  Dictionary state;
  l.p = readTimeDirectory(c / dirs.back().name, &state);
  l.steps = state.get<globalId>("timeIndex");
  return l;
}

// The fluid's mean of f(x, U).
template <class F>
scalar fluidMean(const ParticleSet& p, F f) {
  const label fluid = p.findType("fluid");
  const auto& U = p.field<Vec3>("U");
  scalar s = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.types()[i] == fluid) {
      s += f(p.positions()[i], U[i]);
      ++n;
    }
  return s / static_cast<scalar>(n);
}

// The dam-break column of tests/cases/stabilityMps2D without its tank.
fs::path column(const std::string& name, const std::string& endTime) {
  const fs::path c = copyCase("stabilityMps2D", name, "spumeMpsPlugins");
  setEntry(c / "system/controlDict", "endTime", endTime);
  std::ofstream(c / "system/particleDict")
      << "l0 0.005715;\nregions { water { type fluidBox; min (0 0 0); max (0.05715 0.1143 0); } }\n";
  return c;
}

}  // namespace

// 30 m/s^2 to the right for 0.05 s on a falling column: its mean velocity
// gains 1.5 m/s over the same run without it, and the body-force limit takes
// the larger acceleration,
// 0.05 sqrt(l0/30) = 6.9e-4 s, below maxDeltaT 1e-3 that bounds the run
// without it: more steps.
TEST(MpsPlugins, AForceFromAnotherPluginActsAndLimitsTheStep) {
  const fs::path ref = column("reference", "0.05"), pushed = column("pushed", "0.05");
  std::ofstream(pushed / "system/controlDict", std::ios::app) << "libs (\"libtestMpsModels.so\");\n";
  std::ofstream(pushed / "system/schemes", std::ios::app)
      << "forces { push { type testUniform; acceleration (30 0 0); } }\n";
  for (const auto& c : {ref, pushed}) {
    ASSERT_EQ(runWithTestPlugins("spumeGen", c).code, 0);
    const RunResult r = runWithTestPlugins("spumeRun", c);
    ASSERT_EQ(r.code, 0) << r.out;
  }
  const Latest a = latest(ref), b = latest(pushed);
  const auto ux = [](const Vec3&, const Vec3& u) { return u.x(); };
  EXPECT_NEAR(fluidMean(b.p, ux) - fluidMean(a.p, ux), 30 * 0.05, 0.02 * 30 * 0.05);
  EXPECT_GT(static_cast<double>(b.steps), 1.3 * static_cast<double>(a.steps)) << a.steps << " " << b.steps;
  fs::remove_all(ref.parent_path());
}

// The column falling 0.1 s (0.049 m): without a wall model of its own the
// lower 43 % of it lies below y = 0 by then; with the floor of the test
// plugin none of it does.
TEST(MpsPlugins, AWallModelFromAnotherPluginKeepsTheFluidOut) {
  const fs::path open = column("noFloor", "0.1"), floor = column("floor", "0.1");
  std::ofstream(floor / "system/controlDict", std::ios::app) << "libs (\"libtestMpsModels.so\");\n";
  std::ofstream(floor / "system/schemes", std::ios::app) << "wall { type testFloor; level 0; }\n";
  for (const auto& c : {open, floor}) {
    ASSERT_EQ(runWithTestPlugins("spumeGen", c).code, 0);
    const RunResult r = runWithTestPlugins("spumeRun", c);
    ASSERT_EQ(r.code, 0) << r.out;
  }
  const auto below = [](const Vec3& x, const Vec3&) { return x.y() < 0 ? 1.0 : 0.0; };
  EXPECT_NEAR(fluidMean(latest(open).p, below), 0.43, 0.05);
  EXPECT_EQ(fluidMean(latest(floor).p, below), 0.0);
  fs::remove_all(open.parent_path());
}
