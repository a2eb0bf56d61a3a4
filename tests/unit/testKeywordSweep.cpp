// The generated keyword test: every number the models of a case read through
// a Keyword (dictionary/Keyword.hpp), written in the case or left at its
// default, is fed nan, inf, 0, -1 and 1e300 in turn, the rest of the case
// unchanged. A value the keyword's range refuses must stop the run before its
// first step with a FatalIOError naming the keyword, its file and its line; a
// value it accepts must run bounded (finish a few steps, or stop with a FATAL
// message of a stability guard), never crash, hang or end in an unexpected
// exception. nan is refused everywhere, inf wherever the range does not take it.
//
// Nothing is listed here. spumeGen and spumeRun, run with SPUME_KEYWORD_TRACE,
// report every keyword read (its entry's file and line, or the dictionary it
// was absent from) and every model selected (at the entry naming it). Each
// selection is then switched to every other registered model of its family,
// and what that model reads is swept too. So a new model is swept as soon as
// one base case can select it, and KeywordSweepCoverage fails, naming it, for a
// registered model that no base case reaches.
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
  bool absent = false;  // left at its default: `line` is its dictionary's, where the entry is added
  bool top = false;     // absent from a file's top level: the entry is appended to the file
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
    std::string tag, file, lineNo, keyword, kind, inf, top;
    const bool absent = line.rfind("absent\t", 0) == 0;
    if (absent) std::getline(ss, tag, '\t');
    std::getline(ss, file, '\t');
    std::getline(ss, lineNo, '\t');
    std::getline(ss, keyword, '\t');
    std::getline(ss, kind, '\t');
    std::getline(ss, inf, '\t');
    std::getline(ss, top, '\t');
    if (line.rfind("select\t", 0) == 0) continue;
    if (kind != "scalar" && kind != "integer" && kind != "vector" && kind != "vectors") continue;
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(file, ec);
    if (ec || canonical.string().rfind(prefix, 0) != 0 || std::stoi(lineNo) <= 0) continue;
    out.insert({canonical.string().substr(prefix.size()), std::stoi(lineNo), keyword, kind, inf == "1", bySpumeGen,
                absent, top == "1"});
  }
}

std::vector<std::string> readLines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}
void writeLines(const fs::path& file, const std::vector<std::string>& lines) {
  std::ofstream out(file);
  for (const auto& s : lines) out << s << "\n";
}

// Give entry e the value: replaced on its line, or, for an absent one, added
// after the opening brace of its dictionary (appended to the file at the top
// level). Returns the line the value is on; 0 if the line does not hold the
// entry (one made by a $macro).
int applyValue(const fs::path& file, const TracedEntry& e, const std::string& value) {
  std::vector<std::string> lines = readLines(file);
  if (e.line < 1 || e.line > static_cast<int>(lines.size())) return 0;
  if (e.absent && e.top) {
    lines.push_back(e.keyword + " " + value + ";");
    writeLines(file, lines);
    return static_cast<int>(lines.size());
  }
  if (e.absent) {
    for (std::size_t i = e.line - 1; i < lines.size(); ++i) {
      const std::size_t brace = lines[i].find('{');
      if (brace == std::string::npos) continue;
      lines[i].insert(brace + 1, " " + e.keyword + " " + value + "; ");
      writeLines(file, lines);
      return static_cast<int>(i + 1);
    }
    return 0;
  }
  std::string& l = lines[e.line - 1];
  const std::regex entry("(^|[\\s{;])" + e.keyword + "(\\s+)([^;{}]*);");
  std::smatch m;
  if (!std::regex_search(l, m, entry)) return 0;
  l = m.prefix().str() + m[1].str() + e.keyword + m[2].str() + value + ";" + m.suffix().str();
  writeLines(file, lines);
  return e.line;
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

Outcome classify(const RunResult& r, const TracedEntry& e, int line, const fs::path& caseDir) {
  const std::string& err = r.err;
  const std::string located = "file: " + (caseDir / e.file).string() + ", line " + std::to_string(line);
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

// A model a trace says was selected, at the entry that names it.
struct Selection {
  std::string family, model, file;  // file relative to the case
  int line;
};

struct Trace {
  std::set<TracedEntry> entries;
  std::vector<Selection> selections;
};

void readSelections(const fs::path& trace, const fs::path& caseDir, std::vector<Selection>& out) {
  std::ifstream in(trace);
  const std::string prefix = fs::canonical(caseDir).string() + "/";
  for (std::string line; std::getline(in, line);) {
    std::stringstream ss(line);
    std::string tag, family, model, file, lineNo;
    std::getline(ss, tag, '\t');
    if (tag != "select") continue;
    std::getline(ss, family, '\t');
    std::getline(ss, model, '\t');
    std::getline(ss, file, '\t');
    std::getline(ss, lineNo, '\t');
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(file, ec);
    if (file.empty() || ec || canonical.string().rfind(prefix, 0) != 0 || std::stoi(lineNo) <= 0) continue;
    out.push_back({family, model, canonical.string().substr(prefix.size()), std::stoi(lineNo)});
  }
}

// The registered models by family, from spumeInfo's listing; the families a
// case cannot name (the case dictionaries, wcsph's generated fused rates) are
// left out.
std::map<std::string, std::vector<std::string>> registeredModels() {
  const fs::path out = fs::temp_directory_path() / ("spumeKeywordSweep_info_" + std::to_string(getpid()));
  std::system(("SPUME_PLUGIN_PATH=" + pluginDir + " " + bin + "spumeInfo > " + out.string()).c_str());
  std::ifstream in(out);
  std::map<std::string, std::vector<std::string>> models;
  std::string family;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (line[0] != ' ') {
      family = line.substr(0, line.find(' '));
      continue;
    }
    // The communicator is spumeRun -parallel's, no case names it
    // (tests/unit/testParallel.cpp runs it).
    if (family == "caseDictionary" || family == "sphFusedRates" || family == "communicator") continue;
    std::stringstream ss(line);
    std::string name;
    ss >> name;
    models[family].push_back(name);
  }
  fs::remove(out);
  return models;
}

// Replace the word `from` by `to` on line `lineNo` of `file`; false if absent.
bool replaceWordOnLine(const fs::path& file, int lineNo, const std::string& from, const std::string& to) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  in.close();
  if (lineNo < 1 || lineNo > static_cast<int>(lines.size())) return false;
  std::string& l = lines[lineNo - 1];
  const std::regex word("(^|[^A-Za-z0-9_+])" + from + "($|[^A-Za-z0-9_+])");
  std::smatch m;
  if (!std::regex_search(l, m, word)) return false;
  l = m.prefix().str() + m[1].str() + to + m[2].str() + m.suffix().str();
  std::ofstream outFile(file);
  for (const auto& s : lines) outFile << s << "\n";
  return true;
}

std::string firstLine(const std::string& err) {
  const std::size_t at = err.find("FATAL");
  const std::string from = at == std::string::npos ? err : err.substr(at);
  return from.substr(0, from.find('\n'));
}

// spumeGen (in `pristine`, which then holds the generated case) and a few
// steps of spumeRun (in a copy), both traced; empty entries if either failed.
struct TracedRun {
  RunResult gen{0, "", ""}, run{0, "", ""};
  Trace trace;
  bool ok() const { return gen.code == 0 && run.code == 0; }
};
TracedRun tracedRun(const fs::path& pristine, const fs::path& work, bool generate) {
  TracedRun t;
  const fs::path genTrace = work.string() + ".gen.trace", runTrace = work.string() + ".run.trace";
  fs::remove(genTrace);
  fs::remove(runTrace);
  RunOptions o = RunOptions::limited(120);
  if (generate) {
    o.env = "SPUME_PROGRESS=0 SPUME_KEYWORD_TRACE=" + genTrace.string();
    t.gen = runInCase(bin + "spumeGen -clean", pristine, o);
    if (t.gen.code != 0) return t;
    readTrace(genTrace, pristine, true, t.trace.entries);
    readSelections(genTrace, pristine, t.trace.selections);
  }
  fs::remove_all(work);
  fs::copy(pristine, work, fs::copy_options::recursive);
  o.env = "SPUME_PROGRESS=0 SPUME_KEYWORD_TRACE=" + runTrace.string();
  t.run = runInCase(bin + "spumeRun -steps 3", work, o);
  readTrace(runTrace, work, false, t.trace.entries);
  readSelections(runTrace, work, t.trace.selections);
  return t;
}

// nan, inf, 0, -1 and 1e300 into each entry, in a copy of `pristine`.
void sweepEntries(const fs::path& pristine, const std::vector<TracedEntry>& entries, const std::string& label,
                  std::vector<std::string>& failures, std::size_t& variants, std::size_t& skipped) {
  const fs::path c = pristine.string() + ".variant";
  for (const auto& e : entries) {
    for (const std::string number : {"nan", "inf", "0", "-1", "1e300"}) {
      fs::remove_all(c);
      fs::copy(pristine, c, fs::copy_options::recursive);
      fs::remove(c / ".spume.lock");
      const int line = applyValue(c / e.file, e, badValue(e.kind, number));
      if (line == 0) {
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
      const Outcome out = classify(r, e, line, c);
      const bool mustRefuse = number == "nan" || (number == "inf" && !e.acceptsInfinity);
      if ((mustRefuse && !out.refusedHere) || (!mustRefuse && !out.refusedHere && !out.bounded))
        failures.push_back(label + e.file + ":" + std::to_string(line) + (e.absent ? " (added) " : " ") + e.keyword +
                           " " + number + " -> " + out.what);
    }
  }
  fs::remove_all(c);
}

struct SweepResult {
  std::set<std::string> covered;                 // "family model" run in a case
  std::map<std::string, std::string> unreached;  // "family model" -> why a swap did not run
  std::vector<std::string> failures;
  std::size_t entries = 0, variants = 0, skipped = 0;  // skipped: entries the test could not rewrite
};

// The base case, then every selection in it switched to each other model of
// its family; with `feed`, every entry each of them reads gets the bad values.
SweepResult sweep(const std::string& base, bool feed, const std::map<std::string, std::vector<std::string>>& models) {
  SweepResult s;
  const fs::path root = fs::temp_directory_path() / ("spumeKeywordSweep_" + std::to_string(getpid())) / base;
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path pristine = root / "base";
  fs::copy(fs::path(SPUME_SOURCE_DIR) / "tests" / "cases" / base, pristine, fs::copy_options::recursive);
  const TracedRun t0 = tracedRun(pristine, root / "run", true);
  if (!t0.ok()) {
    s.failures.push_back(base + " itself does not run: " + firstLine(t0.gen.err + t0.run.err));
    return s;
  }
  if (t0.trace.entries.size() < 10) s.failures.push_back(base + ": the trace found almost nothing");
  s.entries = t0.trace.entries.size();
  if (feed) {
    sweepEntries(pristine, {t0.trace.entries.begin(), t0.trace.entries.end()}, "", s.failures, s.variants, s.skipped);
  }
  for (const auto& sel : t0.trace.selections) s.covered.insert(sel.family + " " + sel.model);
  std::set<std::string> tried;
  for (const auto& sel : t0.trace.selections) {
    const auto family = models.find(sel.family);
    if (family == models.end()) continue;
    for (const auto& other : family->second) {
      const std::string key = sel.family + " " + other;
      if (other == sel.model || !tried.insert(sel.file + ":" + std::to_string(sel.line) + " " + other).second) continue;
      const fs::path swapped = root / ("swap_" + sel.family + "_" + other);
      fs::remove_all(swapped);
      fs::copy(fs::path(SPUME_SOURCE_DIR) / "tests" / "cases" / base, swapped, fs::copy_options::recursive);
      if (!replaceWordOnLine(swapped / sel.file, sel.line, sel.model, other)) break;  // a default: not on the line
      const TracedRun t = tracedRun(swapped, root / "swapRun", true);
      const std::string label = "[" + sel.family + " " + other + "] ";
      for (const RunResult* r : {&t.gen, &t.run})
        if (r->code != 0 && r->code != 1)
          s.failures.push_back(label + "exit " + std::to_string(r->code) + ": " + firstLine(r->err));
        else if (r->code == 1 && r->err.find("unexpected") != std::string::npos)
          s.failures.push_back(label + firstLine(r->err));
      if (!t.ok()) {
        s.unreached.emplace(key, base + ": " + firstLine(t.gen.err + t.run.err));
        continue;
      }
      s.covered.insert(key);
      std::vector<TracedEntry> fresh;
      for (const auto& e : t.trace.entries)
        if (!t0.trace.entries.count(e)) fresh.push_back(e);
      s.entries += fresh.size();
      if (feed) sweepEntries(swapped, fresh, label, s.failures, s.variants, s.skipped);
      fs::remove_all(swapped);
    }
  }
  fs::remove_all(root);
  std::error_code ec;
  fs::remove(root.parent_path(), ec);  // once the last case is done
  return s;
}

const std::vector<std::string> baseCases = {
    "stabilityMps2D",    "stabilityExplicitMps2D", "stabilitySph2D",     "keywordSweepModels2D", "keywordSweepStl3D",
    "mpsDistanceWall2D", "inflowChannelMps2D",     "pistonChannelSph2D", "poiseuilleSph2D",      "sphDamBreak2D"};

class KeywordSweep : public ::testing::TestWithParam<std::string> {};

TEST_P(KeywordSweep, EveryNumberIsRangeCheckedOrRunsBounded) {
  const SweepResult s = sweep(GetParam(), true, registeredModels());
  std::cout << GetParam() << ": " << s.covered.size() << " models run, " << s.entries << " numeric entries read, "
            << s.variants << " variants, " << s.skipped << " entries not rewritable (a $macro)\n";
  // An entry the test cannot find on its line is not swept: a few made by
  // macros at most, never most of them (a broken rewriter would pass quietly).
  EXPECT_LE(s.skipped * 10, s.entries) << s.skipped << " of " << s.entries << " entries could not be rewritten";
  std::string all;
  for (const auto& f : s.failures) all += "\n  " + f;
  EXPECT_TRUE(s.failures.empty()) << s.failures.size() << " variants misbehaved:" << all;
}

// Every registered model runs in one of the base cases or a swap of them, so
// the sweep reaches its keywords: a new model is covered once a base case
// can select it (a model that needs entries no base case has is named here).
TEST(KeywordSweepCoverage, EveryRegisteredModelIsReached) {
  const auto models = registeredModels();
  ASSERT_GT(models.size(), 10u);
  std::set<std::string> covered;
  std::map<std::string, std::string> why;
  for (const auto& base : baseCases) {
    const SweepResult s = sweep(base, false, models);
    for (const auto& f : s.failures) ADD_FAILURE() << f;
    covered.insert(s.covered.begin(), s.covered.end());
    why.insert(s.unreached.begin(), s.unreached.end());
  }
  std::string missing;
  std::size_t total = 0, reached = 0;
  for (const auto& [family, names] : models)
    for (const auto& name : names) {
      ++total;
      const std::string key = family + " " + name;
      if (covered.count(key)) {
        ++reached;
        continue;
      }
      missing += "\n  " + key;
      if (why.count(key)) missing += " (swapped in: " + why[key] + ")";
    }
  std::cout << reached << " of " << total << " registered models reached\n";
  EXPECT_TRUE(missing.empty()) << "not reached by any base case:" << missing;
}

// One case per solver and the models the test cases select (inflow, moving
// walls, distance-function walls, periodic channels, function objects).
INSTANTIATE_TEST_SUITE_P(Cases, KeywordSweep, ::testing::ValuesIn(baseCases),
                         [](const auto& info) { return info.param; });

}  // namespace
