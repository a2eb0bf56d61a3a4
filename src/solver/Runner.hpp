#pragma once
// The time loop of spumeRun: loads the solver and the libraries a case names,
// starts from the initial or latest time directory, runs the hooks every
// step, checks the state, writes when due, and stops cleanly on SIGINT or
// SIGTERM (writing the current state) or on divergence (writing the last good
// state, then a fatal error naming the step, the particle and the quantity).
// In a parallel run (spumeRun -parallel) every rank runs this loop on its
// own particles (Decomposition.hpp); the time step, the checks and the stop
// are agreed on by reductions, so the ranks stop together, and an error only
// one rank meets stops them all (spumeRun aborts).
#include <filesystem>
#include <memory>
#include <vector>

#include "io/VtpFile.hpp"
#include "solver/BoundaryCondition.hpp"
#include "solver/Case.hpp"
#include "solver/CaseLock.hpp"
#include "solver/FunctionObject.hpp"
#include "solver/ParticleSolver.hpp"

namespace Spume {

class Decomposition;

struct RunSummary {
  std::int64_t steps = 0;
  double wallSeconds = 0;
  double interactions = 0;
  bool interrupted = false;
  int signal = 0;  // the signal that stopped it (SIGINT, SIGTERM) when interrupted
};

class Runner {
 public:
  explicit Runner(const std::filesystem::path& caseDir);
  ~Runner();
  // The time loop; with maxSteps > 0, at most that many steps, the last
  // state written (spumeRun -steps N).
  RunSummary run(std::int64_t maxSteps = 0);
  // Set by the signal handler; checked once per step.
  static void requestStop(int signal);
  // Every keyword of system/controlDict (the case's, the time's and the
  // run's), documented by spumeInfo as the model "controlDict".
  static std::vector<KeywordInfo> keywords();

 private:
  void loadLibraries();
  void readInitialState();
  void checkForeignDirectories() const;
  void write();
  void purge();
  void checkState() const;
  // The optional domain box (Case::domain): wraps the periodic directions; a
  // particle outside the others is an error naming it, or removed, as chosen.
  void applyDomain();
  void applyBoundaries();
  Case case_;
  CaseLock lock_;                                 // after case_: the case's directory is checked first
  std::unique_ptr<Decomposition> decomposition_;  // a parallel run's (null: serial)
  std::unique_ptr<ParticleSolver> solver_;
  std::vector<std::unique_ptr<FunctionObject>> functions_;
  std::vector<std::unique_ptr<BoundaryCondition>> boundaries_;  // constant/boundaries
  std::vector<std::string> written_;                            // time names written by this run (purgeWrite)
  scalar minDeltaT_ = 0;
  scalar minDeltaTRatio_ = 0;
  scalar largestDeltaT_ = 0;         // of the steps taken so far
  std::int64_t checkInterval_ = 10;  // steps between checks of the state for NaN
  VtkCompression compression_ = VtkCompression::none;
  ParticleSet lastGood_;
  scalar lastGoodTime_ = 0;
  std::int64_t lastGoodIndex_ = 0;
  std::string lastGoodDirectory_;  // the time directory on disk that holds lastGood_; "" if none
};

}  // namespace Spume
