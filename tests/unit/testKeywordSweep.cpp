// The generated keyword test: every number a case's models read through a
// Keyword (core/Keyword.hpp) is fed nan, inf, 0, -1 and 1e300 in turn, with
// the unchanged rest of the case. A value the keyword's range refuses must
// stop the run before its first step with a FatalIOError naming the keyword,
// its file and its line; a value it accepts must run bounded (finish, or stop
// with a FATAL message of a stability guard), never crash, hang or fail with
// an unexpected exception. nan is refused everywhere, inf wherever the range
// does not take it.
//
// The entries are not listed here: spumeGen and spumeRun, run with
// SPUME_KEYWORD_TRACE, report every entry read by a Keyword (file, line,
// keyword, kind), so a new model in one of the base cases below is swept
// without a change to this file, and a keyword read without a Keyword (no
// range check) is missed by the trace and, through it, shows up in the
// coverage figure that each case prints.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "CaseRun.hpp"

using namespace Spume::test;

namespace {

struct TracedEntry {
  std::string file;  // relative to the case
  int line;
  std::string keyword;
  std::string kind;  // scalar, integer, vector, vectors
  bool acceptsInfinity;
  bool readBySpumeGen;
  bool operator<(const TracedEntry& o) const {
    return std::tie(file, line, keyword) < std::tie(o.file, o.line, o.keyword);
  }
};

// The numeric entries a trace lists in files of the case (#include'd files
// outside it, and entries a model built itself with no line, are left out).
void readTrace(const fs::path& trace, const fs::path& caseDir, bool bySpumeGen, std::set<TracedEntry>& out) {
  std::ifstream in(trace);
  std::string line;
  const std::string prefix = fs::canonical(caseDir).string() + "/";
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string file, lineNo, keyword, kind, inf;
    std::getline(ss, file, '\t');
    std::getline(ss, lineNo, '\t');
    std::getline(ss, keyword, '\t');
    std::getline(ss, kind, '\t');
    std::getline(ss, inf, '\t');
    if (kind != "scalar" && kind != "integer" && kind != "vector" && kind != "vectors") continue;
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(file, ec);
    if (ec || canonical.string().rfind(prefix, 0) != 0 || std::stoi(lineNo) <= 0) continue;
    out.insert({canonical.string().substr(prefix.size()), std::stoi(lineNo), keyword, kind, inf == "1", bySpumeGen});
  }
}

// `keyword value;` on line `lineNo` of `file` with the value replaced;
// false if the line does not hold it (an entry made by a $macro).
bool replaceOnLine(const fs::path& file, int lineNo, const std::string& keyword, const std::string& value) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  in.close();
  if (lineNo < 1 || lineNo > static_cast<int>(lines.size())) return false;
  std::string& l = lines[lineNo - 1];
  const std::regex entry("(^|[\\s{;])" + keyword + "(\\s+)([^;{}]*);");
  std::smatch m;
  if (!std::regex_search(l, m, entry)) return false;
  l = m.prefix().str() + m[1].str() + keyword + m[2].str() + value + ";" + m.suffix().str();
  std::ofstream outFile(file);
  for (const auto& s : lines) outFile << s << "\n";
  return true;
}

std::string badValue(const std::string& kind, const std::string& number) {
  if (kind == "vector") return "(" + number + " " + number + " " + number + ")";
  if (kind == "vectors") return "((" + number + " " + number + " " + number + "))";
  return number;
}

struct Outcome {
  bool refusedHere;  // exit 1, a FatalIOError naming the keyword at its file and line, before the first step
  bool bounded;      // exit 0, or a FATAL message of Spume (not a crash, hang or unexpected exception)
  std::string what;
};

Outcome classify(const RunResult& r, const TracedEntry& e, const fs::path& caseDir) {
  const std::string& err = r.err;
  const std::string located = "file: " + (caseDir / e.file).string() + ", line " + std::to_string(e.line);
  Outcome o;
  o.refusedHere = r.code == 1 && err.find("FATAL IO ERROR") != std::string::npos &&
                  err.find("'" + e.keyword + "'") != std::string::npos && err.find(located) != std::string::npos &&
                  r.out.find("\nTime = ") == std::string::npos;
  o.bounded = r.code == 0 ||
              (r.code == 1 && err.find("FATAL") != std::string::npos && err.find("unexpected") == std::string::npos);
  const std::size_t at = err.find("FATAL");
  o.what =
      "exit " + std::to_string(r.code) + ": " + (at == std::string::npos ? err.substr(0, 300) : err.substr(at, 300));
  return o;
}

class KeywordSweep : public ::testing::TestWithParam<std::string> {};

TEST_P(KeywordSweep, EveryNumberIsRangeCheckedOrRunsBounded) {
  const std::string base = GetParam();
  const fs::path ref = copyCase(base, "reference", "spumeKeywordSweep_" + base);
  // The base case itself: generated and run a few steps, tracing the reads.
  const fs::path genTrace = ref.parent_path() / "gen.trace", runTrace = ref.parent_path() / "run.trace";
  RunOptions o = RunOptions::limited(120);
  o.env = "SPUME_PROGRESS=0 SPUME_KEYWORD_TRACE=" + genTrace.string();
  auto gen = runInCase(bin + "spumeGen", ref, o);
  ASSERT_EQ(gen.code, 0) << gen.out << gen.err;
  o.env = "SPUME_PROGRESS=0 SPUME_KEYWORD_TRACE=" + runTrace.string();
  // A copy of the generated case to start each variant from.
  const fs::path pristine = ref.parent_path() / "pristine";
  fs::remove_all(pristine);
  fs::copy(ref, pristine, fs::copy_options::recursive);
  auto run = runInCase(bin + "spumeRun -steps 3", ref, o);
  ASSERT_EQ(run.code, 0) << run.out << run.err;
  std::set<TracedEntry> entries;
  readTrace(genTrace, ref, true, entries);
  readTrace(runTrace, ref, false, entries);
  ASSERT_GT(entries.size(), 10u) << "the trace found almost nothing: is SPUME_KEYWORD_TRACE still written?";

  std::vector<std::string> failures;
  std::size_t variants = 0, skipped = 0;
  for (const auto& e : entries) {
    for (const std::string number : {"nan", "inf", "0", "-1", "1e300"}) {
      const fs::path c = ref.parent_path() / "variant";
      fs::remove_all(c);
      fs::copy(pristine, c, fs::copy_options::recursive);
      fs::remove(c / ".spume.lock");
      if (!replaceOnLine(c / e.file, e.line, e.keyword, badValue(e.kind, number))) {
        ++skipped;
        break;
      }
      ++variants;
      RunOptions v = RunOptions::limited(60);
      v.env = "SPUME_PROGRESS=0";
      RunResult r{0, "", ""};
      if (e.readBySpumeGen) {
        r = runInCase(bin + "spumeGen -clean", c, v);
        if (r.code == 0) r = runInCase(bin + "spumeRun -steps 3", c, v);
      } else {
        r = runInCase(bin + "spumeRun -steps 3", c, v);
      }
      const Outcome out = classify(r, e, c);
      const bool mustRefuse = number == "nan" || (number == "inf" && !e.acceptsInfinity);
      if ((mustRefuse && !out.refusedHere) || (!mustRefuse && !out.refusedHere && !out.bounded))
        failures.push_back(e.file + ":" + std::to_string(e.line) + " " + e.keyword + " " + number + " -> " + out.what);
    }
  }
  std::cout << base << ": " << entries.size() << " numeric entries read, " << variants << " variants run, " << skipped
            << " entries not on their line (macros)\n";
  std::string all;
  for (const auto& f : failures) all += "\n  " + f;
  EXPECT_TRUE(failures.empty()) << failures.size() << " variants misbehaved:" << all;
}

// One case per solver and the models the test cases select (inflow, moving
// walls, distance-function walls, periodic channels, function objects).
INSTANTIATE_TEST_SUITE_P(Cases, KeywordSweep,
                         ::testing::Values("stabilityMps2D", "stabilityExplicitMps2D", "stabilitySph2D",
                                           "mpsDistanceWall2D", "inflowChannelMps2D", "pistonChannelSph2D",
                                           "poiseuilleSph2D", "sphDamBreak2D"),
                         [](const auto& info) { return info.param; });

}  // namespace
