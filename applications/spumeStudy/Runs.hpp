#pragma once
// Running a study's variants: each in its own copy of its base case, with
// spumeGen and spumeRun as child processes, N at a time with the threads
// divided between them. A variant whose directory holds the result of a run
// with the same inputs (the base case's files and the settings) is not run
// again; SIGINT or SIGTERM lets the running ones write their state and stop,
// and starts no more; the next call resumes those from the state they wrote
// (spumeRun's startFrom latestTime), their cost summed over the parts.
#include <filesystem>
#include <string>
#include <vector>

#include "Study.hpp"

namespace Spume::study {

struct RunResult {
  // completed: spumeRun ended normally; stopped: it stopped with a message
  // (a stability guard, a divergence, an input error); crashed: it was killed
  // by a signal; failed: spumeGen failed; interrupted: the study was stopped.
  std::string status = "pending";
  std::string cause;               // the message the run stopped with
  double wallTime = notAvailable;  // spumeRun's, measured by spumeStudy (s)
  double steps = notAvailable;
  double medianDt = notAvailable;
  double msPerStep = notAvailable;
  double particles = notAvailable;
  double maxRssMB = notAvailable;
  double threads = notAvailable;
  double load = notAvailable;                    // 1-minute load average when the run started
  bool reused = false;                           // found finished, not run by this call
  double cost(const std::string& column) const;  // a cost column by name
};

// The cost figures of a run, by name, in the order of the tables.
struct CostColumn {
  const char* name;
  double RunResult::*value;
};
const std::vector<CostColumn>& costColumns();

struct RunRequest {
  Variant variant;
  fs::path dir;
};

// The text that identifies a variant's inputs (written as <dir>/study.inputs).
std::string inputsKey(const Variant& v);

// The result recorded in a run directory (study.result), or status
// "pending". study.interrupted holds the same for the parts of a run that a
// signal stopped, which the next call resumes from its written state.
RunResult readResult(const fs::path& dir, const std::string& name = "study.result");

class Executor {
 public:
  // threads: in all (0: the machine's cores); parallel: runs at once.
  Executor(int threads, int parallel);
  std::vector<RunResult> run(const std::vector<RunRequest>& runs);
  // Report only: run() returns what the run directories hold and starts
  // nothing (a run never made is "pending").
  void setReportOnly(bool on) { reportOnly_ = on; }
  int threadsPerRun() const { return threadsPerRun_; }
  int parallel() const { return parallel_; }
  // SIGINT/SIGTERM handlers are installed by the constructor.
  static bool interrupted();
  static int interruptSignal();

 private:
  int threadsPerRun_, parallel_;
  bool reportOnly_ = false;
  fs::path binDir_;
};

}  // namespace Spume::study
