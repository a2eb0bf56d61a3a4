// spumeStudy: its numbers on series with a known answer (unit), its
// dictionary's errors, and whole studies of the falling-particles test solver
// (tests/cases/studyFalling2D, label run): variants made and run, the table's
// rows and columns, exact metrics, a deliberately unstable variant recorded
// as such, resuming without running anything twice, a clean stop on SIGINT
// and a run resumed from the state it wrote, and a stability boundary found
// where it is known to be.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <thread>

#include "CaseRun.hpp"
#include "Series.hpp"
#include "Study.hpp"
#include "core/error.hpp"

using namespace Spume::study;
namespace fs = std::filesystem;

namespace {

Series sampled(double from, double to, double h, double (*f)(double)) {
  Series s;
  const int n = static_cast<int>(std::lround((to - from) / h));
  for (int i = 0; i <= n; ++i) {
    const double x = i == n ? to : from + i * h;
    s.x.push_back(x);
    s.y.push_back(f(x));
  }
  return s;
}

}  // namespace

TEST(StudySeries, ErrorNormsAreExactForAKnownDifference) {
  // The reference at 21 points of [1, 3]; the "run" 1.1 times it at the same
  // points and in between, so interpolation adds nothing at the nodes.
  const Series ref = sampled(1, 3, 0.1, [](double x) { return 2 + std::sin(x); });
  const Series sim = sampled(0, 4, 0.05, [](double x) { return 1.1 * (2 + std::sin(x)); });
  EXPECT_NEAR(seriesError(sim, ref, Norm::max, true, 1, 3, 0).error, 0.1, 1e-12);
  EXPECT_NEAR(seriesError(sim, ref, Norm::rms, true, 1, 3, 0).error, 0.1, 1e-12);
  EXPECT_NEAR(seriesError(sim, ref, Norm::l2, false, 1, 3, 0).error, 0.1, 1e-12);
  double maxAbs = 0;
  for (double y : ref.y) maxAbs = std::max(maxAbs, 0.1 * y);
  EXPECT_NEAR(seriesError(sim, ref, Norm::max, false, 1, 3, 0).error, maxAbs, 1e-12);
  // The window keeps the points inside it only.
  EXPECT_NEAR(seriesError(sim, ref, Norm::max, false, 1, 1, 0).error, 0.1 * (2 + std::sin(1.0)), 1e-12);
}

TEST(StudySeries, TheBestShiftIsFound) {
  // A run 0.1 ahead of the reference: sim(x) = f(x + 0.1), read at x - s.
  const Series ref = sampled(1, 3, 0.25, [](double x) { return x * x; });
  const Series sim = sampled(0, 4, 1e-3, [](double x) { return (x + 0.1) * (x + 0.1); });
  const auto e = seriesError(sim, ref, Norm::max, true, 1, 3, 0.3);
  EXPECT_NEAR(e.shift, 0.1, 1e-4);
  EXPECT_LT(e.error, 1e-5);
  EXPECT_GT(e.unshifted, 0.06);
  // A run that does not cover the window at some shift is not read there; one
  // that never covers it gives no figure.
  const Series shortRun = sampled(0, 2, 1e-3, [](double x) { return x * x; });
  EXPECT_TRUE(std::isnan(seriesError(shortRun, ref, Norm::max, true, 1, 3, 0.3).error));
}

TEST(StudySeries, NoiseAndStatistics) {
  // A sine of amplitude 0.5 about 3, averaged over whole periods: the moving
  // average is 3, the noise 0.5 / sqrt 2.
  const Series s = sampled(0, 10, 1e-3, [](double x) { return 3 + 0.5 * std::sin(2 * M_PI * x); });
  EXPECT_NEAR(noise(s, 1.0, 0, 10), 0.5 / std::sqrt(2.0), 1e-3);
  const Series line = sampled(0, 1, 0.01, [](double x) { return 2 * x; });
  EXPECT_NEAR(statistic(line, "mean", 0, 1), 1.0, 1e-12);
  EXPECT_NEAR(statistic(line, "slope", 0, 1), 2.0, 1e-12);
  EXPECT_NEAR(statistic(line, "max", 0, 0.5), 1.0, 1e-12);
  EXPECT_NEAR(statistic(line, "first", 0.5, 1), 1.0, 1e-12);
  EXPECT_NEAR(statistic(line, "last", 0, 1), 2.0, 1e-12);
  EXPECT_TRUE(std::isnan(statistic(line, "max", 2, 3)));
  // y = 2x reaches 0.5 at x = 0.25, between two points; never reaches 3.
  EXPECT_NEAR(statistic(line, "firstAbove", 0, 1, 0.5), 0.25, 1e-12);
  EXPECT_NEAR(statistic(line, "firstAbove", 0.3, 1, 0.5), 0.3, 1e-12);
  EXPECT_TRUE(std::isnan(statistic(line, "firstAbove", 0, 1, 3)));
  // A centred moving average keeps a straight line where its window is whole,
  // and flattens a spike to its share of the window.
  const Series avg = movingAverage(line, 0.2);
  EXPECT_NEAR(avg.y[50], 1.0, 1e-12);
  Series spike = sampled(0, 1, 0.01, [](double) { return 0.0; });
  spike.y[50] = 21;
  EXPECT_NEAR(statistic(movingAverage(spike, 0.205), "max", 0, 1), 1.0, 1e-12);  // 21 points
  // The order of convergence of y = 3 x^2, and the Pareto front of four points.
  EXPECT_NEAR(fittedOrder({0.1, 0.05, 0.025}, {0.03, 0.0075, 0.001875}), 2.0, 1e-12);
  const auto front = paretoFront({1, 2, 3, 4}, {5, 6, 1, 0.5});
  EXPECT_EQ(front, (std::vector<std::size_t>{0, 2, 3}));
}

TEST(StudySeries, TablesOfFunctionObjectsAndCsv) {
  const fs::path dir = fs::temp_directory_path() / ("spumeStudyTables_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "probe.dat") << "# probes: p\n# Time p0 p1\n0 1 nan\n0.1 2 3\n";
  std::ofstream(dir / "ref.csv") << "# a comment\nT,Z\n1,2\n2,4\n";
  std::ofstream(dir / "ragged.dat") << "0 1\n0.1 2 3\n";
  std::ofstream(dir / "U.dat") << "# Probe 0 (1 1 0)\n# Time U0 U1\n0 (1 2 3) (4 5 6)\n0.5 (7 nan 9) (1 1 1)\n";
  const Table t = readTable(dir / "probe.dat");
  EXPECT_EQ(t.names, (std::vector<std::string>{"Time", "p0", "p1"}));
  EXPECT_EQ(t.column("p0")[1], 2);
  EXPECT_EQ(t.column("3")[1], 3);
  EXPECT_TRUE(std::isnan(t.column("p1")[0]));
  // Vectors of probes: three columns each, named by component.
  const Table u = readTable(dir / "U.dat");
  EXPECT_EQ(u.names, (std::vector<std::string>{"Time", "U0_x", "U0_y", "U0_z", "U1_x", "U1_y", "U1_z"}));
  EXPECT_EQ(u.column("U1_y")[0], 5);
  EXPECT_EQ(u.column("U0_x")[1], 7);
  EXPECT_TRUE(std::isnan(u.column("U0_y")[1]));
  const Table c = readTable(dir / "ref.csv");
  EXPECT_EQ(c.column("Z")[1], 4);
  try {
    (void)t.column("U");
    ADD_FAILURE() << "no error for a missing column";
  } catch (const Spume::FatalError& e) {
    EXPECT_NE(std::string(e.what()).find("Time p0 p1"), std::string::npos) << e.what();
  }
  try {
    (void)readTable(dir / "ragged.dat");
    ADD_FAILURE() << "no error for a ragged table";
  } catch (const Spume::FatalError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

namespace {

fs::path studyCase(const std::string& name) { return Spume::test::copyCase("studyFalling2D", name, "spumeStudy"); }

// The message readStudy gives for a studyDict with `from` replaced by `to`.
std::string studyError(const std::string& from, const std::string& to) {
  const fs::path c = studyCase("malformed");
  std::string text = Spume::test::slurp(c / "system" / "studyDict");
  const auto at = text.find(from);
  if (at == std::string::npos) return "test error: '" + from + "' not in the studyDict";
  text.replace(at, from.size(), to);
  std::ofstream(c / "system" / "studyDict") << text;
  try {
    readStudy(c);
  } catch (const Spume::FatalIOError& e) {
    return std::string(e.what()) + " @ " + e.file() + ":" + std::to_string(e.line());
  } catch (const Spume::FatalError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(StudyDict, VariantsAreTheProductOfTheLevels) {
  const Study s = readStudy(studyCase("product"));
  const auto v = variants(s);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].name, "courant-0.1_clean");
  EXPECT_EQ(v[1].name, "courant-0.1_failing");
  EXPECT_EQ(v[3].name, "courant-0.2_failing");
  EXPECT_DOUBLE_EQ(v[2].number.at("courant"), 0.2);
  // The common settings first, then each parameter's.
  ASSERT_EQ(v[3].settings.size(), 4u);
  EXPECT_EQ(v[3].settings[2].path, "controlDict/maxCourant");
  EXPECT_EQ(v[3].settings[3].path, "physicalProperties/failAtTime");
  EXPECT_EQ(v[3].settings[3].value, "0.05");
}

TEST(StudyDict, MistakesAreLocatedBeforeAnyRun) {
  const auto hasAll = [](const std::string& msg, std::vector<std::string> parts) {
    for (const auto& p : parts)
      if (msg.find(p) == std::string::npos) return ::testing::AssertionFailure() << "'" << p << "' not in: " << msg;
    return ::testing::AssertionSuccess();
  };
  EXPECT_TRUE(hasAll(studyError("entry   controlDict/maxCourant", "entry   controlDct/maxCourant"),
                     {"controlDct/maxCourant", "studyDict, line 18", "names no dictionary"}));
  EXPECT_TRUE(hasAll(studyError("type    statistic;", "type    statistc;"), {"unknown metric type", "studyDict:"}));
  EXPECT_TRUE(hasAll(studyError("\nplots", "\nplotz"), {"plotz", "not a studyDict keyword"}));
  EXPECT_TRUE(hasAll(studyError("y       steps;", "y       stps;"), {"stps", "wallTime", "startCount"}));
  EXPECT_TRUE(hasAll(studyError("values  (0.1 0.2);", "values  ();"), {"empty", "studyDict:19"}));
  EXPECT_TRUE(hasAll(studyError("range       (0.02 0.18);", "range       (0.18 0.02);"), {"lo < hi"}));
}

namespace {

using Spume::test::bin;
using Spume::test::pluginDir;
using Spume::test::testPluginDir;

Spume::test::RunResult runStudy(const fs::path& c, const std::string& extra = "") {
  Spume::test::RunOptions o = Spume::test::RunOptions::limited(300);
  o.pluginPath = testPluginDir + ":" + pluginDir;
  return Spume::test::runInCase(bin + "spumeStudy " + extra, c, o);
}

// results.csv as rows of column -> field.
std::vector<std::map<std::string, std::string>> readCsv(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::map<std::string, std::string>> rows;
  std::vector<std::string> names;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::string f;
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"')
        quoted = !quoted;
      else if (ch == ',' && !quoted)
        fields.push_back(f), f.clear();
      else
        f += ch;
    }
    fields.push_back(f);
    if (names.empty()) {
      names = fields;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < names.size() && i < fields.size(); ++i) row[names[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST(StudyRuns, VariantsRunAreTabledAndNotRunTwice) {
  const fs::path c = studyCase("runs");
  const auto first = runStudy(c);
  ASSERT_EQ(first.code, 0) << first.out << first.err;
  const auto rows = readCsv(c / "study" / "results.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (const char* column : {"variant", "courant", "run", "status", "bounded", "particles", "steps", "medianDt",
                             "msPerStep", "wallTime", "maxRssMB", "threads", "load", "startCount", "endTime", "cause"})
    EXPECT_EQ(rows[0].count(column), 1u) << column;
  for (const auto& r : rows) {
    // The box holds 50 particles at t = 0 in every run, whatever happens later.
    EXPECT_EQ(r.at("startCount"), "0") << r.at("variant");
    EXPECT_GT(std::stod(r.at("steps")), 0) << r.at("variant");
    if (r.at("run") == "clean") {
      EXPECT_EQ(r.at("status"), "completed") << r.at("variant");
      EXPECT_EQ(r.at("endTime"), "0.1");
      EXPECT_EQ(r.at("cause"), "");
    } else {
      // The NaN put into U at 0.05 s stops the run with the checker's message.
      EXPECT_EQ(r.at("status"), "stopped") << r.at("variant");
      EXPECT_NE(r.at("cause").find("is not finite"), std::string::npos) << r.at("cause");
      EXPECT_LT(std::stod(r.at("endTime")), 0.06);
    }
  }
  // A finer Courant number takes more steps.
  EXPECT_GT(std::stod(rows[0].at("steps")), std::stod(rows[2].at("steps")));
  EXPECT_TRUE(fs::exists(c / "study" / "results.md"));
  EXPECT_TRUE(fs::exists(c / "study" / "plots" / "stepsAgainstCourant.png"));

  // The stability sweep: a run stops exactly when failAtTime comes before the
  // end (0.1 s, reached in steps of at most 2 ms), and the bracket is refined
  // to the tolerance of 0.01.
  const auto stab = readCsv(c / "study" / "stability.csv");
  double stoppedEnd = -1, boundedEnd = 1;
  for (const auto& r : stab) {
    const double x = std::stod(r.at("x"));
    if (r.at("state") == "stopped") stoppedEnd = std::max(stoppedEnd, x);
    if (r.at("state") == "bounded") boundedEnd = std::min(boundedEnd, x);
    EXPECT_TRUE(r.at("state") == "stopped" || r.at("state") == "bounded") << r.at("state");
  }
  EXPECT_GE(stoppedEnd, 0.09);
  EXPECT_LE(boundedEnd - stoppedEnd, 0.01 + 1e-12);
  EXPECT_LT(stoppedEnd, boundedEnd);
  EXPECT_GE(boundedEnd, 0.1);
  EXPECT_LE(stoppedEnd, 0.102);

  // A second call runs nothing.
  const auto stamp = fs::last_write_time(c / "study" / "courant-0.1_clean" / "study.result");
  const auto second = runStudy(c);
  ASSERT_EQ(second.code, 0) << second.out << second.err;
  EXPECT_NE(second.out.find("4 variant(s) already run"), std::string::npos) << second.out;
  EXPECT_EQ(second.out.find("] courant"), std::string::npos) << second.out;
  EXPECT_EQ(second.out.find("] all/"), std::string::npos) << second.out;
  EXPECT_EQ(fs::last_write_time(c / "study" / "courant-0.1_clean" / "study.result"), stamp);

  // -report rewrites the tables, the stability map's too, from the runs on disk.
  const std::string stabilityTable = Spume::test::slurp(c / "study" / "stability.csv");
  fs::remove(c / "study" / "stability.csv");
  fs::remove(c / "study" / "results.csv");
  const auto report = runStudy(c, "-report");
  ASSERT_EQ(report.code, 0) << report.out << report.err;
  EXPECT_EQ(Spume::test::slurp(c / "study" / "stability.csv"), stabilityTable);
  EXPECT_EQ(readCsv(c / "study" / "results.csv").size(), 4u);
  EXPECT_EQ(report.out.find("] courant"), std::string::npos) << report.out;

  // A new level runs only its own variants.
  Spume::test::setEntry(c / "system" / "studyDict", "        values", "(0.1 0.3)");
  const auto third = runStudy(c);
  ASSERT_EQ(third.code, 0) << third.out << third.err;
  EXPECT_NE(third.out.find("[2/2] courant-0.3_failing"), std::string::npos) << third.out;
  EXPECT_NE(third.out.find("2 variant(s) already run"), std::string::npos) << third.out;
  EXPECT_EQ(readCsv(c / "study" / "results.csv").size(), 4u);
}

TEST(StudyRuns, AMalformedStudyDictRunsNothing) {
  const fs::path c = studyCase("malformedRun");
  Spume::test::setEntry(c / "system" / "studyDict", "        entry", "controlDict/maxCourrant");
  const auto r = runStudy(c);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("studyDict, line"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("maxCourrant"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(c / "study"));
}

TEST(StudyRuns, SigintStopsCleanlyAndTheNextCallGoesOn) {
  const fs::path c = studyCase("interrupt");
  // Runs long enough (some seconds each) to be stopped in the middle.
  Spume::test::setEntry(c / "system" / "studyDict", "    controlDict/endTime", "3");
  Spume::test::setEntry(c / "system" / "studyDict", "    controlDict/writeInterval", "0.5");
  Spume::test::setEntry(c / "system" / "studyDict", "        values", "(0.2)");
  {
    std::string text = Spume::test::slurp(c / "system" / "studyDict");
    text = text.substr(0, text.find("\nstability"));
    std::ofstream(c / "system" / "studyDict") << text;
  }
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setenv("SPUME_PLUGIN_PATH", (testPluginDir + ":" + pluginDir).c_str(), 1);
    const std::string out = (c / "log.first").string();
    freopen(out.c_str(), "w", stdout);
    execl((bin + "spumeStudy").c_str(), "spumeStudy", "-case", c.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait for the first run to be under way, then interrupt spumeStudy alone.
  const fs::path log = c / "study" / "courant-0.2_clean" / "log.spumeRun";
  for (int i = 0; i < 200 && Spume::test::slurp(log).find("Time = 0.0") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << Spume::test::slurp(c / "log.first");
  // The run wrote its state and stopped; it is not recorded as finished, and
  // the variant after it never started.
  EXPECT_NE(Spume::test::slurp(log).find("Signal 2 received"), std::string::npos) << Spume::test::slurp(log);
  EXPECT_FALSE(fs::exists(c / "study" / "courant-0.2_clean" / "study.result"));
  EXPECT_FALSE(fs::exists(c / "study" / "courant-0.2_failing" / "log.spumeRun"));
  EXPECT_TRUE(fs::exists(c / "study" / "courant-0.2_clean" / "study.interrupted"));
  const auto next = runStudy(c);
  ASSERT_EQ(next.code, 0) << next.out << next.err;
  // The interrupted run went on from the state it wrote, not from t = 0.
  const fs::path dir = c / "study" / "courant-0.2_clean";
  const std::string firstPart = Spume::test::slurp(dir / "log.spumeRun.part1");
  const std::string resumed = Spume::test::slurp(dir / "log.spumeRun");
  EXPECT_NE(firstPart.find("Starting from time 0 "), std::string::npos) << firstPart.substr(0, 2000);
  EXPECT_EQ(resumed.find("Starting from time 0 "), std::string::npos) << resumed.substr(0, 2000);
  EXPECT_NE(resumed.find("Starting from time "), std::string::npos) << resumed.substr(0, 2000);
  EXPECT_FALSE(fs::exists(dir / "study.interrupted"));
  const auto rows = readCsv(c / "study" / "results.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("status"), "completed");
  // The steps of both parts are counted.
  const auto count = [](const std::string& log) {
    std::size_t n = 0;
    for (std::size_t at = 0; (at = log.find("\ndeltaT = ", at)) != std::string::npos; ++at) ++n;
    return n;
  };
  EXPECT_EQ(std::stod(rows[0].at("steps")), static_cast<double>(count(firstPart) + count(resumed)));
  EXPECT_EQ(rows[0].at("endTime"), "3");
  EXPECT_EQ(rows[1].at("status"), "stopped");
}

// The studies shipped in tutorials/studies read and expand (what -list does).
TEST(StudyDict, ShippedStudiesRead) {
  const fs::path root = fs::path(SPUME_SOURCE_DIR) / "tutorials" / "studies";
  int studies = 0;
  for (const auto& d : fs::directory_iterator(root)) {
    if (!fs::exists(d.path() / "system" / "studyDict")) continue;
    const Study s = readStudy(d.path());
    EXPECT_FALSE(s.parameters.empty() && !s.stability) << d.path();
    EXPECT_GE(variants(s).size(), 1u);
    ++studies;
  }
  EXPECT_GE(studies, 6);
  const Study methods = readStudy(root / "damBreakMethods");
  EXPECT_EQ(variants(methods).size(), 9u);
}
