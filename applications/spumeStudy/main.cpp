// spumeStudy: the speed-accuracy trade and the stability map of a case.
// Reads system/studyDict, runs each variant of the case in study/<variant>/
// (resumable), measures what the dictionary names and writes study/results.csv,
// results.md, the plots and, with a `stability` entry, the stability map.
#include <cstring>
#include <iostream>
#include <string>

#include "Report.hpp"
#include "Runs.hpp"
#include "Stability.hpp"
#include "Study.hpp"
#include "core/buildConfig.hpp"
#include "core/error.hpp"

namespace {

constexpr const char* usage =
    "Usage: spumeStudy [-case DIR] [-list] [-report] [-parallel N] [-threads N] [-help]\n"
    "\n"
    "Runs the variants of a case that its system/studyDict asks for, each in its own\n"
    "copy under <case>/study/<variant>/, and writes study/results.csv, results.md and\n"
    "the plots (study/plots/, PNG by gnuplot). A variant already run with the same\n"
    "inputs is not run again; Ctrl-C stops the running variants cleanly, and the next\n"
    "call goes on. With a `stability` entry it also sweeps the stability map\n"
    "(study/stability.csv, stability.md, plots/stability_*.png).\n"
    "\n"
    "  -case DIR     the case holding system/studyDict (default: .)\n"
    "  -list         print the variants and their settings, run nothing\n"
    "  -report       write the tables and plots (the stability map's too) from the runs\n"
    "                made so far, run nothing\n"
    "  -parallel N   variants at once (default: studyDict's parallel, else 1)\n"
    "  -threads N    threads in all, divided between the variants at once (default:\n"
    "                studyDict's threads, else the machine's cores)\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace Spume::study;
  std::string caseDir = ".";
  bool list = false, reportOnly = false;
  int parallel = 0, threads = -1;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const auto operand = [&]() -> std::string {
        if (i + 1 >= argc) throw Spume::FatalError("option " + a + " needs an argument\n\n" + usage);
        return argv[++i];
      };
      const auto count = [&](int least) {
        const std::string v = operand();
        char* end = nullptr;
        const long n = std::strtol(v.c_str(), &end, 10);
        if (*end != '\0' || n < least)
          throw Spume::FatalError(a + " needs a whole number of at least " + std::to_string(least) + ", not '" + v +
                                  "'");
        return static_cast<int>(n);
      };
      if (a == "-case") {
        caseDir = operand();
      } else if (a == "-list") {
        list = true;
      } else if (a == "-report") {
        reportOnly = true;
      } else if (a == "-parallel") {
        parallel = count(1);
      } else if (a == "-threads") {
        threads = count(1);
      } else if (a == "-help" || a == "--help") {
        std::cout << usage;
        return 0;
      } else {
        throw Spume::FatalError("unknown argument '" + a + "'\n\n" + usage);
      }
    }
    std::cout << "spumeStudy (Spume " << SPUME_VERSION << ")\n";
    const Study study = readStudy(caseDir);
    const fs::path studyDir = study.caseDir / "study";
    const bool runsVariants = !study.parameters.empty() || !study.stability;
    std::vector<RunRequest> requests;
    if (runsVariants)
      for (auto& v : variants(study)) requests.push_back({v, studyDir / v.name});
    if (list) {
      for (const auto& r : requests) {
        std::cout << r.variant.name << "  (" << r.variant.baseCase.string() << ")\n";
        for (const auto& s : r.variant.settings) std::cout << "    " << s.path << " " << s.value << "\n";
      }
      if (study.stability)
        std::cout << "stability: " << study.stability->axes[0].name
                  << (study.stability->axes.size() > 1 ? " against " + study.stability->axes[1].name : std::string())
                  << (study.stability->series.empty() ? "" : ", per " + study.stability->series) << "\n";
      return 0;
    }
    Executor executor(threads > 0 ? threads : study.threads, parallel > 0 ? parallel : study.parallel);
    fs::create_directories(studyDir);
    std::vector<RunResult> results;
    executor.setReportOnly(reportOnly);
    if (reportOnly) {
      results = executor.run(requests);
    } else if (runsVariants) {
      std::cout << "Study " << study.caseDir.string() << ": " << requests.size() << " variant(s), "
                << executor.parallel() << " at a time with " << executor.threadsPerRun() << " thread(s) each\n";
      results = executor.run(requests);
      std::size_t reused = 0;
      for (const auto& r : results) reused += r.reused;
      if (reused) std::cout << "  " << reused << " variant(s) already run with the same inputs: not run again\n";
    }
    if (runsVariants) {
      std::vector<Row> rows;
      for (std::size_t i = 0; i < requests.size(); ++i) rows.push_back(evaluateRow(study, requests[i], results[i]));
      writeResults(study, rows, studyDir);
      std::cout << "Wrote " << (studyDir / "results.csv").string() << ", " << (studyDir / "results.md").string()
                << "\n";
      for (const auto& p : writePlots(study, rows, studyDir)) std::cout << "  " << p << "\n";
    }
    // With -report the sweep is replayed from the runs on disk: the same
    // results lead bisection to the same runs, and one never made ends its line.
    if (study.stability && !Executor::interrupted()) {
      runStability(study, executor, studyDir);
      std::cout << "Wrote " << (studyDir / "stability.csv").string() << ", " << (studyDir / "stability.md").string()
                << "\n";
    }
    if (Executor::interrupted()) {
      std::cout << "\nspumeStudy: stopped by signal " << Executor::interruptSignal()
                << ": run it again to go on where it stopped\n";
      return 128 + Executor::interruptSignal();
    }
    return 0;
  } catch (const std::exception& e) {
    return Spume::reportFatal(e, "spumeStudy");
  }
}
