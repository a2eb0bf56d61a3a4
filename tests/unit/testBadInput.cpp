// Nonsense never runs to success: bad input and bad states end to end, on the
// small MPS dam break of the stability tests (tests/cases/stabilityMps2D) and
// the SPH hydrostatic tank. Each must give a non-zero exit, a message naming
// the keyword, file and line (or the directory, field and particle), and lose
// or half-write no result. The numbered tests follow the list of issue 18.
// The generated sweep of every keyword is tests/unit/testKeywordSweep.cpp.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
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

RunResult run(const std::string& cmd, const fs::path& caseDir) {
  RunOptions o = RunOptions::limited(120);
  o.env = "SPUME_PROGRESS=0";
  return runInCase(cmd, caseDir, o);
}

// A command without -case (spumeDictionary, spumeInfo), its output kept in dir.
RunResult runPlain(const std::string& cmd, const fs::path& dir) {
  const fs::path out = dir / "plain.out", err = dir / "plain.err";
  const std::string full = "SPUME_PLUGIN_PATH=" + pluginDir + " " + cmd + " > " + out.string() + " 2> " + err.string();
  const int status = std::system(full.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

fs::path mpsCase(const std::string& name) { return copyCase("stabilityMps2D", name, "spumeBadInput"); }

// Replace the first `from` in `file` by `to`; the text must be there.
void replaceIn(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = slurp(file);
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from << " in " << file;
  text.replace(at, from.size(), to);
  std::ofstream(file) << text;
}

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

// The time directories of a case by name.
std::vector<std::string> timeNames(const fs::path& c) {
  std::vector<std::string> names;
  for (const auto& d : listTimeDirectories(c)) names.push_back(d.name);
  return names;
}

// A run that stopped with a located error, before its first step.
void expectLocated(const RunResult& r, const std::string& keyword, const std::string& file) {
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.err, "FATAL IO ERROR")) << r.err;
  EXPECT_TRUE(has(r.err, "'" + keyword + "'")) << r.err;
  EXPECT_TRUE(has(r.err, file + ", line ")) << r.err;
  EXPECT_FALSE(has(r.out, "\nTime = ")) << r.out;
}

}  // namespace

// 1. endTime inf is refused at its line; no directory "inf/".
TEST(BadInput, AnInfiniteEndTimeIsRefused) {
  const fs::path c = mpsCase("endTimeInf");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  setEntry(c / "system/controlDict", "endTime", "inf");
  expectLocated(run(bin + "spumeRun", c), "endTime", "system/controlDict");
  EXPECT_FALSE(fs::exists(c / "inf"));
}

// 2. A step longer than the run is refused, not a run of no step.
TEST(BadInput, AStepLongerThanTheRunIsRefused) {
  for (const char* dt : {"1e10", "1e300", "inf"}) {
    SCOPED_TRACE(dt);
    const fs::path c = mpsCase(std::string("deltaT") + dt);
    ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
    setEntry(c / "system/controlDict", "deltaT", dt);
    const auto r = run(bin + "spumeRun", c);
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_TRUE(has(r.err, "system/controlDict, line ")) << r.err;
    EXPECT_TRUE(has(r.err, "deltaT")) << r.err;
    EXPECT_FALSE(has(r.out, "\nEnd\n")) << r.out;
  }
}

// 3. A fixed step is checked on the state it reaches before that state is
// accepted: from rest, the first step (here also the last) is within the
// limit by the state before it and 70 times over by the state after it. It is
// refused, nothing is written, and 0/ stays as spumeGen wrote it.
TEST(BadInput, AFixedStepOverTheLimitIsRefusedOnTheStateItReached) {
  for (const char* endTime : {"0.05", "0.1"}) {
    SCOPED_TRACE(endTime);
    const fs::path c = mpsCase(std::string("fixedStep") + endTime);
    ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
    const std::string initial = slurp(c / "0" / "fluid.vtp");
    setEntry(c / "system/controlDict", "adjustTimeStep", "no");
    setEntry(c / "system/controlDict", "deltaT", "0.05");
    setEntry(c / "system/controlDict", "endTime", endTime);
    const auto r = run(bin + "spumeRun", c);
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_TRUE(has(r.err, "exceeds the Courant limit at step 1")) << r.err;
    EXPECT_EQ(timeNames(c), std::vector<std::string>{"0"});
    EXPECT_EQ(slurp(c / "0" / "fluid.vtp"), initial);
  }
  // The explicit SPH step over the acoustic limit (refused before the step).
  const fs::path s = copyCase("sphHydrostatic2D", "fixedStepSph", "spumeBadInput");
  ASSERT_EQ(run(bin + "spumeGen", s).code, 0);
  setEntry(s / "system/controlDict", "adjustTimeStep", "no");
  setEntry(s / "system/controlDict", "deltaT", "0.01");
  setEntry(s / "system/controlDict", "endTime", "0.01");
  const auto r = run(bin + "spumeRun", s);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_TRUE(has(r.err, "exceeds the acoustic limit")) << r.err;
  EXPECT_EQ(timeNames(s), std::vector<std::string>{"0"});
}

// 4. Parameters that would switch a model off or make every value NaN.
TEST(BadInput, NonsenseParametersStopAtTheirLine) {
  struct Case {
    const char* file;
    const char* from;
    const char* to;
    const char* keyword;
  };
  const std::vector<Case> cases = {
      {"system/schemes", "relaxation 0.2", "relaxation -1", "relaxation"},
      {"system/schemes", "relaxation 0.2", "relaxation 0", "relaxation"},
      {"system/schemes", "coefficient 0.2", "coefficient nan", "coefficient"},
      {"system/schemes", "distance 0.85", "distance -1", "distance"},
      {"system/solution", "tolerance   1e-6", "tolerance   1e300", "tolerance"},
      {"system/schemes", "threshold 0.1", "threshold 1e300", "threshold"},
      {"system/schemes", "laplacian 3.1", "laplacian 0", "laplacian"},
      {"constant/physicalProperties", "nu      1e-6", "nu      nan", "nu"},
  };
  for (const auto& k : cases) {
    SCOPED_TRACE(k.to);
    const fs::path c = mpsCase("nonsense");
    ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
    replaceIn(c / k.file, k.from, k.to);
    expectLocated(run(bin + "spumeRun", c), k.keyword, k.file);
  }
  // A function object's vector.
  const fs::path c = mpsCase("surgeFrontNan");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  std::ofstream(c / "system/controlDict", std::ios::app)
      << "functions { front { type surgeFront; direction (1 0 0); origin (0 0 0); floorNormal (nan 1 0); "
         "floorLevel 0; columnWidth 0.05715; g 9.81; } }\n";
  expectLocated(run(bin + "spumeRun", c), "floorNormal", "system/controlDict");
}

// 5, 6. No fluid, or NaN gravity: spumeGen writes nothing.
TEST(BadInput, SpumeGenRefusesNoFluidAndNanGravity) {
  {
    const fs::path c = mpsCase("emptyBox");
    replaceIn(c / "system/particleDict", "min (0 0 0); max (0.05715 0.1143 0)", "min (0.1 0.1 0); max (0 0 0)");
    const auto r = run(bin + "spumeGen", c);
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(has(r.err, "region 'water'") && has(r.err, "holds no particle")) << r.err;
    EXPECT_FALSE(fs::exists(c / "0"));
  }
  {
    const fs::path c = mpsCase("coarse");
    setEntry(c / "system/particleDict", "l0", "0.1");
    const auto r = run(bin + "spumeGen", c);
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(has(r.err, "holds no particle")) << r.err;
    EXPECT_FALSE(fs::exists(c / "0"));
  }
  {
    const fs::path c = mpsCase("nanGravity");
    setEntry(c / "constant/physicalProperties", "g", "(0 nan 0)");
    const auto r = run(bin + "spumeGen", c);
    expectLocated(r, "g", "constant/physicalProperties");
    EXPECT_FALSE(fs::exists(c / "0"));
  }
  {
    const fs::path c = mpsCase("infiniteSpacing");
    setEntry(c / "system/particleDict", "l0", "inf");
    expectLocated(run(bin + "spumeGen", c), "l0", "system/particleDict");
  }
}

// 7. A directory named as a time of the run that Spume did not write (a
// user's) stops the run before its first step and keeps its files.
TEST(BadInput, ADirectorySpumeDidNotWriteIsNeverReplaced) {
  const fs::path c = mpsCase("foreign");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  setEntry(c / "system/controlDict", "endTime", "0.1");
  fs::create_directory(c / "0.05");
  std::ofstream(c / "0.05" / "notes.txt") << "mine\n";
  auto r = run(bin + "spumeRun", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "0.05/ has no state file")) << r.err;
  EXPECT_FALSE(has(r.out, "\nTime = ")) << r.out;
  EXPECT_EQ(slurp(c / "0.05" / "notes.txt"), "mine\n");
  // A time directory Spume wrote, with a file of the user's added.
  fs::remove_all(c / "0.05");
  ASSERT_EQ(run(bin + "spumeRun", c).code, 0);
  std::ofstream(c / "0.05" / "notes.txt") << "mine\n";
  setEntry(c / "system/controlDict", "startFrom", "startTime");
  r = run(bin + "spumeRun", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "0.05/ holds 'notes.txt'")) << r.err;
  EXPECT_EQ(slurp(c / "0.05" / "notes.txt"), "mine\n");
  // spumeGen -clean leaves it too, and says why.
  r = run(bin + "spumeGen -clean", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "holds 'notes.txt'")) << r.err;
  EXPECT_EQ(slurp(c / "0.05" / "notes.txt"), "mine\n");
  // The writer itself refuses too (a directory made during the run).
  ParticleSet p = readTimeDirectory(c / "0");
  Dictionary state;
  EXPECT_THROW(writeTimeDirectory(c, "0.05", 0.05, p, state), FatalError);
  EXPECT_EQ(slurp(c / "0.05" / "notes.txt"), "mine\n");
}

// NaN in a field on disk is named where it is read (the file, field and
// particle), before the first step, and the directory is left as it was.
TEST(BadInput, ANonFiniteValueOnDiskIsNamedWhereItIsRead) {
  const fs::path c = mpsCase("nanField");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  Dictionary state;
  ParticleSet p = readTimeDirectory(c / "0", &state);
  const globalId id = p.ids()[3];
  p.field<Vec3>("U")[3].x() = std::nan("");
  fs::remove_all(c / "0");
  state.remove("dimensions");
  state.remove("typeNames");
  state.remove("sets");
  writeTimeDirectory(c, "0", 0, p, state);
  const std::string before = slurp(c / "0" / "fluid.vtp");
  const auto r = run(bin + "spumeRun", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "fluid.vtp")) << r.err;
  EXPECT_TRUE(has(r.err, "field 'U' of particle " + std::to_string(id))) << r.err;
  EXPECT_FALSE(has(r.out, "\nTime = ")) << r.out;
  EXPECT_EQ(slurp(c / "0" / "fluid.vtp"), before);
}

// A tiny l0 is refused before the lattice is allocated, with the particle
// count and the memory (6.5e9 particles: beyond the default limit of any
// machine; without the check, a bad_alloc).
TEST(BadInput, TooManyParticlesAreRefusedWithTheCountAndMemory) {
  const fs::path c = mpsCase("tinySpacing");
  setEntry(c / "system/particleDict", "l0", "1e-6");
  auto r = run(bin + "spumeGen", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "particles (lattice nodes), more than maxParticles")) << r.err;
  EXPECT_TRUE(has(r.err, " GB")) << r.err;
  EXPECT_TRUE(has(r.err, "system/particleDict, line ")) << r.err;
  EXPECT_FALSE(has(r.err, "unexpected")) << r.err;
  EXPECT_FALSE(fs::exists(c / "0"));
  // The limit is the user's to set.
  const fs::path d = mpsCase("limit");
  std::ofstream(d / "system/particleDict", std::ios::app) << "maxParticles 100;\n";
  r = run(bin + "spumeGen", d);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "more than maxParticles = 100")) << r.err;
}

// A state file is checked against its directory's name and particleDict's
// l0, and spumeGen does not leave an earlier run's directories behind.
TEST(BadInput, StateFilesAreCheckedAgainstTheCase) {
  const fs::path c = mpsCase("state");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  setEntry(c / "system/controlDict", "endTime", "0.05");
  ASSERT_EQ(run(bin + "spumeRun", c).code, 0);
  ASSERT_EQ(timeNames(c), (std::vector<std::string>{"0", "0.05"}));
  // A new l0: spumeGen refuses the old run's directories...
  setEntry(c / "system/particleDict", "l0", "0.01143");
  auto r = run(bin + "spumeGen", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "time directories of an earlier run (0.05)")) << r.err;
  // ... and spumeRun the old resolution.
  r = run(bin + "spumeRun", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "made at l0 = 0.005715")) << r.err;
  EXPECT_TRUE(has(r.err, "system/particleDict, line ")) << r.err;
  // -clean removes them.
  r = run(bin + "spumeGen -clean", c);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(timeNames(c), std::vector<std::string>{"0"});
  // A directory renamed to another time.
  fs::rename(c / "0", c / "0.02");
  setEntry(c / "system/controlDict", "startFrom", "latestTime");
  r = run(bin + "spumeRun", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "the state of time directory '0.02' says time 0")) << r.err;
  EXPECT_TRUE(has(r.err, "0.02/state, line ")) << r.err;
}

// A full disk is named as such and leaves no partial file. Needs a small
// tmpfs (root); skipped where mounting is not allowed.
TEST(BadInput, AFullDiskIsNamedAndLeavesNoPartialFiles) {
  const fs::path mnt = fs::temp_directory_path() / ("spumeFullDisk_" + std::to_string(getpid()));
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=150k") != 0) {
    fs::remove(mnt);
    GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  }
  const fs::path c = mnt / "c";
  fs::copy(fs::path(SPUME_SOURCE_DIR) / "tests/cases/stabilityMps2D", c, fs::copy_options::recursive);
  const auto gen = run(bin + "spumeGen", c);
  const auto r = gen.code == 0 ? run(bin + "spumeRun", c) : gen;
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "No space left on device")) << r.err;
  EXPECT_FALSE(has(r.err, "the VTK pipeline failed")) << r.err;
  for (const auto& e : fs::directory_iterator(c)) {
    const std::string name = e.path().filename().string();
    EXPECT_FALSE(name.size() > 4 && name.substr(name.size() - 4) == ".tmp") << name;
  }
  for (const auto& d : listTimeDirectories(c)) EXPECT_NO_THROW(readTimeDirectory(c / d.name)) << d.name;
  ::umount(mnt.c_str());
  fs::remove_all(mnt);
}

// spumeDictionary refuses a mistyped -entry for -set (no new key), two
// entries as one value, a directory, and a NUL byte in a dictionary.
TEST(BadInput, SpumeDictionaryRefusesWhatItCannotDo) {
  const fs::path c = mpsCase("dictionary");
  const std::string controlDict = (c / "system/controlDict").string();
  const std::string original = slurp(controlDict);
  auto r = runPlain(bin + "spumeDictionary " + controlDict + " -entry endTme -set 0.1", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "did you mean 'endTime'?")) << r.err;
  r = runPlain(bin + "spumeDictionary " + controlDict + " -entry endTime -set '0.1; solver bogus'", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "not the value of one entry")) << r.err;
  EXPECT_EQ(slurp(controlDict), original);
  r = runPlain(bin + "spumeDictionary " + (c / "system").string(), c);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "is a directory")) << r.err;
  {
    std::ofstream out(c / "nul", std::ios::binary);
    out << "FoamFile { version 2.0; }\nab";
    out.put('\0');
    out << "c 1;\n";
  }
  r = runPlain(bin + "spumeDictionary " + (c / "nul").string() + " -keywords", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "a control character (byte 0x00)")) << r.err;
  EXPECT_TRUE(has(r.err, "nul, line 2")) << r.err;
}

// spumeInfo suggests the model a partial name means, and shows every model
// of a name that two families use.
TEST(BadInput, SpumeInfoSuggestsAndShowsEveryModelOfAName) {
  const fs::path c = mpsCase("info");
  auto r = runPlain(bin + "spumeInfo -model wendland", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.err, "did you mean 'wendlandC2'?")) << r.err;
  r = runPlain(bin + "spumeInfo -model numberDensity", c);
  EXPECT_EQ(r.code, 0);
  EXPECT_TRUE(has(r.out, "mpsFreeSurface 'numberDensity'")) << r.out;
  EXPECT_TRUE(has(r.out, "mpsSourceTerm 'numberDensity'")) << r.out;
}

// A second process in a case stops at once, naming the first.
TEST(BadInput, ASecondProcessInTheCaseIsStoppedNamingTheFirst) {
  const fs::path c = mpsCase("twoRuns");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  setEntry(c / "system/controlDict", "endTime", "1000");
  setEntry(c / "system/controlDict", "maxDeltaT", "1e-5");
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string out = (c / "first.out").string();
    if (!freopen(out.c_str(), "w", stdout)) _exit(127);
    setenv("SPUME_PLUGIN_PATH", pluginDir.c_str(), 1);
    execl((bin + "spumeRun").c_str(), "spumeRun", "-case", c.c_str(), (char*)nullptr);
    _exit(127);
  }
  for (int i = 0; i < 200 && !has(slurp(c / "first.out"), "ExecutionTime"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto second = run(bin + "spumeRun", c);
  const auto gen = run(bin + "spumeGen -clean", c);
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM);
  EXPECT_EQ(second.code, 1);
  EXPECT_TRUE(has(second.err, "another process is working in the case")) << second.err;
  EXPECT_TRUE(has(second.err, "spumeRun (pid " + std::to_string(pid) + ")")) << second.err;
  EXPECT_EQ(gen.code, 1);
  EXPECT_TRUE(has(gen.err, "spumeRun (pid " + std::to_string(pid) + ")")) << gen.err;
  // Released when the first one stops.
  EXPECT_EQ(run(bin + "spumeRun -steps 1", c).code, 0);
}

// spumeRun -steps N: N steps, the state reached written.
TEST(BadInput, StepsStopsAfterThatManyStepsAndWrites) {
  const fs::path c = mpsCase("steps");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  auto r = run(bin + "spumeRun -steps 3", c);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "Stopping after 3 steps")) << r.out;
  ASSERT_EQ(listTimeDirectories(c).size(), 2u);
  Dictionary state;
  readTimeDirectory(c / listTimeDirectories(c).back().name, &state);
  EXPECT_EQ(state.get<label>("timeIndex"), 3);
  for (const char* bad : {"0", "-2", "x", "3.5"}) {
    r = run(bin + "spumeRun -steps " + bad, c);
    EXPECT_EQ(r.code, 1) << bad;
    EXPECT_TRUE(has(r.err, "-steps needs a whole number")) << r.err;
  }
}
