// spumeGen and spumeRun end to end on tests/cases/falling2D with the test
// solver: time directories and the .pvd index, the log and the summary, the
// progress line, restart bit for bit, divergence, signals, bad input.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>

#include "CaseRun.hpp"
#include "io/TimeDirectory.hpp"

using namespace Spume;
using namespace Spume::test;

namespace {

// The test solver fallingParticles lives in lib/spume-test.
RunResult run(const std::string& cmd, const fs::path& caseDir, const std::string& extraEnv = "") {
  RunOptions o;
  o.env = extraEnv;
  o.pluginPath = testPluginDir + ":" + pluginDir;
  return runInCase(cmd, caseDir, o);
}

fs::path freshCase(const std::string& name) { return copyCase("falling2D", name, "spumeDriver"); }

}  // namespace

TEST(Driver, GeneratesRunsWritesAndSummarises) {
  const fs::path c = freshCase("basic");
  auto gen = run(bin + "spumeGen", c);
  ASSERT_EQ(gen.code, 0) << gen.out << gen.err;
  EXPECT_TRUE(fs::exists(c / "0" / "fluid.vtp"));
  EXPECT_TRUE(fs::exists(c / "0" / "wall.vtp"));
  EXPECT_TRUE(fs::exists(c / "0" / "dummy.vtp"));

  auto r = run(bin + "spumeRun", c, "OMP_NUM_THREADS=2");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("Threads: 2"), std::string::npos);
  EXPECT_NE(r.out.find("Time = 0.05\n"), std::string::npos);
  EXPECT_NE(r.out.find("Courant Number max"), std::string::npos);
  EXPECT_NE(r.out.find("ExecutionTime = "), std::string::npos);
  EXPECT_NE(r.out.find("Particle interactions per second: "), std::string::npos);
  EXPECT_NE(r.out.find("Time per step: "), std::string::npos);

  std::vector<std::string> names;
  for (const auto& t : listTimeDirectories(c)) names.push_back(t.name);
  EXPECT_EQ(names, (std::vector<std::string>{"0", "0.05", "0.1", "0.15", "0.2"}));

  const std::string pvd = slurp(c / "basic.pvd");
  EXPECT_NE(pvd.find("timestep=\"0.15\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("0.2/fluid.vtp"), std::string::npos) << pvd;

  // Free fall: y(t) = y0 - g t^2 / 2 to round-off for every fluid particle.
  Dictionary state;
  ParticleSet p0 = readTimeDirectory(c / "0");
  ParticleSet p = readTimeDirectory(c / "0.2", &state);
  EXPECT_EQ(state.get<scalar>("time"), 0.2);
  ASSERT_EQ(p.size(), p0.size());
  const label fluid = p.findType("fluid");
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.ids()[i], p0.ids()[i]);
    if (p.types()[i] != fluid) {
      EXPECT_EQ(p.positions()[i], p0.positions()[i]);
      continue;
    }
    // Symplectic Euler overshoots g t^2/2 by g sum(dt_k^2)/2; the first steps
    // are long (the particles barely move), so allow 3%.
    const scalar drop = p0.positions()[i].y() - p.positions()[i].y();
    EXPECT_GE(drop, 0.5 * 9.81 * 0.04 * (1 - 1e-12));
    EXPECT_LE(drop, 1.03 * 0.5 * 9.81 * 0.04);
    EXPECT_NEAR(p.positions()[i].x() - p0.positions()[i].x(), 0.1 * 0.2, 1e-12);
  }
  // The number density field was published and is positive for the fluid.
  const auto& n = p.field<scalar>("n");
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_GT(n[i], 0.0);

  // The function object wrote one line per step.
  const std::string count = slurp(c / "postProcessing" / "inBox" / "0" / "particleCount.dat");
  EXPECT_NE(count.find("# Time count"), std::string::npos);
  EXPECT_NE(count.find("\n0.2 "), std::string::npos) << count;
}

TEST(Driver, RestartGivesTheSameParticlesBitForBit) {
  const fs::path a = freshCase("straight"), b = freshCase("restarted");
  ASSERT_EQ(run(bin + "spumeGen", a).code, 0);
  ASSERT_EQ(run(bin + "spumeGen", b).code, 0);
  ASSERT_EQ(run(bin + "spumeRun", a).code, 0);
  setEntry(b / "system" / "controlDict", "endTime", "0.1");
  ASSERT_EQ(run(bin + "spumeRun", b).code, 0);
  setEntry(b / "system" / "controlDict", "endTime", "0.2");
  auto r = run(bin + "spumeRun", b);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Starting from time 0.1"), std::string::npos) << r.out;
  ParticleSet pa = readTimeDirectory(a / "0.2"), pb = readTimeDirectory(b / "0.2");
  ASSERT_EQ(pa.size(), pb.size());
  for (const auto& name : {"U", "n"}) {
    const std::string f = name;
    if (f == "U") {
      EXPECT_EQ(pa.field<Vec3>(f), pb.field<Vec3>(f));
    } else {
      EXPECT_EQ(pa.field<scalar>(f), pb.field<scalar>(f));
    }
  }
  EXPECT_EQ(pa.positions(), pb.positions());
  EXPECT_EQ(pa.ids(), pb.ids());
}

// A fixed step continues as controlDict gives it: the run before ended with
// a step shortened to land on its endTime (0.09 to 0.1 with deltaT 0.03),
// which the restart must not take up.
TEST(Driver, AFixedStepRestartsWithTheStepOfControlDict) {
  const fs::path c = freshCase("fixedRestart");
  setEntry(c / "system" / "controlDict", "adjustTimeStep", "no");
  setEntry(c / "system" / "controlDict", "deltaT", "0.03");
  setEntry(c / "system" / "controlDict", "endTime", "0.1");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  auto first = run(bin + "spumeRun", c);
  ASSERT_EQ(first.code, 0) << first.err;
  ASSERT_NE(first.out.find("deltaT = 0.01"), std::string::npos) << first.out;
  setEntry(c / "system" / "controlDict", "endTime", "0.2");
  auto r = run(bin + "spumeRun", c);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::size_t start = r.out.find("Starting from time 0.1");
  ASSERT_NE(start, std::string::npos) << r.out;
  const std::size_t step = r.out.find("deltaT = ", start);
  ASSERT_NE(step, std::string::npos) << r.out;
  EXPECT_EQ(r.out.substr(step, 13), "deltaT = 0.03") << r.out;
}

// And with a fixed step that divides the run, a restart repeats it bit for
// bit: the step before endTime, within round-off of a whole one, stays whole
// in both runs.
TEST(Driver, AFixedStepRestartGivesTheSameParticlesBitForBit) {
  const fs::path a = freshCase("fixedStraight"), b = freshCase("fixedRestarted");
  for (const auto& c : {a, b}) {
    setEntry(c / "system" / "controlDict", "adjustTimeStep", "no");
    ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  }
  ASSERT_EQ(run(bin + "spumeRun", a).code, 0);
  setEntry(b / "system" / "controlDict", "endTime", "0.1");
  ASSERT_EQ(run(bin + "spumeRun", b).code, 0);
  setEntry(b / "system" / "controlDict", "endTime", "0.2");
  ASSERT_EQ(run(bin + "spumeRun", b).code, 0);
  const ParticleSet pa = readTimeDirectory(a / "0.2"), pb = readTimeDirectory(b / "0.2");
  EXPECT_EQ(pa.positions(), pb.positions());
  EXPECT_EQ(pa.field<Vec3>("U"), pb.field<Vec3>("U"));
}

TEST(Driver, ProgressLineShowsTheTimeLeft) {
  const fs::path c = freshCase("progress");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  auto r = run(bin + "spumeRun", c, "SPUME_PROGRESS=1");
  ASSERT_EQ(r.code, 0);
  EXPECT_NE(r.err.find("[100.0%] t = 0.2 / 0.2 s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("left 0:00:00"), std::string::npos) << r.err;
  auto quiet = run(bin + "spumeRun", freshCase("quiet"), "SPUME_PROGRESS=0");
  EXPECT_EQ(quiet.err.find("left"), std::string::npos);
}

// A misspelt keyword is reported before the first step, so a run that then
// stops on an error still says so, once.
TEST(Driver, UnusedKeywordsAreReportedBeforeTheFirstStep) {
  const fs::path c = freshCase("misspelt");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  std::ofstream(c / "system" / "controlDict", std::ios::app) << "maxCourrant 0.3;\n";
  std::ofstream(c / "constant" / "physicalProperties", std::ios::app) << "failAtTime 0.002;\n";
  auto r = run(bin + "spumeRun", c);
  EXPECT_NE(r.code, 0);
  const std::string warning = "keyword 'maxCourrant' in dictionary";
  const std::size_t at = r.err.find(warning);
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_NE(r.err.find("was not used (misspelt?)", at), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(warning, at + 1), std::string::npos) << r.err;
  const std::size_t stop = r.err.find("diverged at step");
  ASSERT_NE(stop, std::string::npos) << r.err;
  EXPECT_GT(stop, at) << r.err;
}

TEST(Driver, DivergenceStopsNamingStepParticleAndQuantity) {
  const fs::path c = freshCase("diverging");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  std::ofstream(c / "constant" / "physicalProperties", std::ios::app) << "failAtTime 0.07;\n";
  auto r = run(bin + "spumeRun", c);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("diverged at step"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("field 'U' of particle"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("Writing the last good state"), std::string::npos) << r.out;
  // The newest directory is the last good state: finite, before 0.07.
  auto dirs = listTimeDirectories(c);
  ASSERT_FALSE(dirs.empty());
  EXPECT_LT(dirs.back().time, 0.07);
  EXPECT_GT(dirs.back().time, 0.05);
  ParticleSet p = readTimeDirectory(c / dirs.back().name);
  for (const auto& u : p.field<Vec3>("U")) ASSERT_TRUE(u.allFinite());
}

TEST(Driver, SigtermWritesTheCurrentState) {
  const fs::path c = freshCase("signal");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  setEntry(c / "system" / "controlDict", "endTime", "1000");
  setEntry(c / "system" / "controlDict", "writeInterval", "500");
  setEntry(c / "system" / "controlDict", "maxCourant", "1e-4");
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string out = (c / "log.out").string();
    freopen(out.c_str(), "w", stdout);
    setenv("SPUME_PLUGIN_PATH", (testPluginDir + ":" + pluginDir).c_str(), 1);
    execl((bin + "spumeRun").c_str(), "spumeRun", "-case", c.c_str(), (char*)nullptr);
    _exit(127);
  }
  // Wait until the loop runs, then stop it.
  for (int i = 0; i < 200 && slurp(c / "log.out").find("ExecutionTime") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  const std::string out = slurp(c / "log.out");
  EXPECT_NE(out.find("Signal 15 received"), std::string::npos) << out;
  auto dirs = listTimeDirectories(c);
  ASSERT_GE(dirs.size(), 2u);
  EXPECT_GT(dirs.back().time, 0.0);
}

// -case without its directory is named as such, not as an unknown argument.
TEST(Driver, CaseWithoutADirectoryIsNamed) {
  for (const char* app : {"spumeRun", "spumeGen"}) {
    SCOPED_TRACE(app);
    const std::string err = (fs::temp_directory_path() / ("spumeNoCase_" + std::to_string(getpid()))).string();
    const int status = std::system((bin + app + " -case 2> " + err).c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != 0);
    const std::string text = slurp(err);
    EXPECT_NE(text.find("-case needs a case directory"), std::string::npos) << text;
    fs::remove(err);
  }
}

TEST(Driver, BadInputGivesALocatedErrorAndNonZeroExit) {
  const fs::path c = freshCase("bad");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  setEntry(c / "system" / "controlDict", "solver", "fallingParticle");
  auto r = run(bin + "spumeRun", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("FATAL IO ERROR: unknown solver 'fallingParticle'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'fallingParticles'?"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("controlDict, line 9"), std::string::npos) << r.err;

  const fs::path m = freshCase("noCase");
  fs::remove_all(m / "system");
  r = run(bin + "spumeRun", m);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("system/controlDict"), std::string::npos) << r.err;
}

TEST(Driver, SpumeGenReportsOverlapsAndGaps) {
  const fs::path c = freshCase("overlap");
  const fs::path pd = c / "system" / "particleDict";
  std::string text = slurp(pd);
  std::string overlap = text;
  ASSERT_NE(overlap.find("regions\n{"), std::string::npos);
  overlap.replace(overlap.find("regions\n{"), 9,
                  "regions\n{\n    second { type fluidBox; min (0.05 0.05 0); max (0.15 0.1 0); }\n");
  std::ofstream(pd) << overlap;
  auto r = run(bin + "spumeGen", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("overlap"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(c / "0"));

  std::string gap = text;
  const std::string from = "min         (0 0 0);\n        max         (0.1 0.1 0);";
  ASSERT_NE(gap.find(from), std::string::npos);
  gap.replace(gap.find(from), from.size(), "min         (0.005 0 0);\n        max         (0.105 0.1 0);");
  std::ofstream(pd) << gap;
  r = run(bin + "spumeGen", c);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("leave a gap"), std::string::npos) << r.err;
}

TEST(Driver, PurgeWriteKeepsTheNewestDirectories) {
  const fs::path c = freshCase("purge");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  std::ofstream(c / "system" / "controlDict", std::ios::app) << "purgeWrite 2;\n";
  ASSERT_EQ(run(bin + "spumeRun", c).code, 0);
  std::vector<std::string> names;
  for (const auto& t : listTimeDirectories(c)) names.push_back(t.name);
  // The initial directory is not this run's to purge.
  EXPECT_EQ(names, (std::vector<std::string>{"0", "0.15", "0.2"}));
  const std::string pvd = slurp(c / "purge.pvd");
  EXPECT_EQ(pvd.find("0.1/fluid.vtp"), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("0.15/fluid.vtp"), std::string::npos) << pvd;
}

TEST(Driver, ParticlesLeavingTheDomainStopTheRunOrAreRemoved) {
  // The falling fluid (lowest at y = 0.005, dropping 0.196 by t = 0.2) crosses
  // y = -0.12; the walls and dummies reach down to -0.035 only.
  const fs::path c = freshCase("domainError");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  std::ofstream(c / "system" / "controlDict", std::ios::app) << "domain { min (-1 -0.12 0); max (1 1 0); }\n";
  auto r = run(bin + "spumeRun", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("(fluid) at ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("left the domain box"), std::string::npos) << r.err;

  const fs::path d = freshCase("domainRemove");
  ASSERT_EQ(run(bin + "spumeGen", d).code, 0);
  std::ofstream(d / "system" / "controlDict", std::ios::app)
      << "domain { min (-1 -0.12 0); max (1 1 0); outside remove; }\n";
  r = run(bin + "spumeRun", d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("particles that left the domain"), std::string::npos);
  ParticleSet p0 = readTimeDirectory(d / "0"), p = readTimeDirectory(d / "0.2");
  EXPECT_LT(p.size(), p0.size());
  for (const auto& x : p.positions()) EXPECT_GE(x.y(), -0.12);
  // The walls and dummies all stay.
  std::size_t boundary = 0;
  for (auto t : p.types()) boundary += t != p.findType("fluid");
  std::size_t boundary0 = 0;
  for (auto t : p0.types()) boundary0 += t != p0.findType("fluid");
  EXPECT_EQ(boundary, boundary0);
}
