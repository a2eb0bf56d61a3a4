#pragma once
// Run time and write control, read from system/controlDict:
//   startFrom startTime|latestTime; startTime; endTime; deltaT;
//   adjustTimeStep; maxCourant; maxDeltaT;
//   writeControl timeStep|runTime; writeInterval; purgeWrite.
// With writeControl runTime the write times are startTime + k writeInterval;
// an adjustable step is shortened to land on them (and on endTime) exactly,
// and the time value is snapped to the write time, so directory names never
// carry round-off (no "0.30000000000000004/").
#include <string>

#include "dictionary/Dictionary.hpp"
#include "registry/Registry.hpp"

namespace Spume {

class Time {
 public:
  enum class WriteControl { TimeStep, RunTime };

  explicit Time(const Dictionary& controlDict);
  static std::vector<KeywordInfo> keywords();

  scalar value() const { return t_; }
  std::int64_t timeIndex() const { return index_; }
  scalar deltaT() const { return dt_; }
  scalar startTime() const { return startTime_; }
  scalar endTime() const { return endTime_; }
  bool adjustTimeStep() const { return adjust_; }
  scalar maxCourant() const { return maxCourant_; }
  scalar maxDeltaT() const { return maxDeltaT_; }
  int purgeWrite() const { return purgeWrite_; }
  bool startFromLatest() const { return latest_; }

  // Resume at a written state (exact values from the state file).
  void restart(scalar t, std::int64_t index, scalar deltaT, scalar adjustedDeltaT);
  // The step the stability limit gave before it was shortened for a write
  // time: part of the state, so a restart continues bit for bit.
  scalar adjustedDeltaT() const { return lastDt_; }

  bool running() const;
  // Choose the next step: min(stable, maxDeltaT) when adjusting (growth
  // limited to 20% a step), shortened to hit the next write time and endTime.
  void adjustDeltaT(scalar stableDeltaT);
  void setDeltaT(scalar dt) { dt_ = dt; }
  // t += deltaT, index += 1, and decide whether this is a write time.
  void advance();
  bool writeTime() const { return writeTime_; }

  std::string timeName() const { return timeName(t_); }
  // Shortest decimal text that reads back within 1e-12 relative of t.
  static std::string timeName(scalar t);

 private:
  scalar nextWriteTime() const;
  scalar t_, dt_, startTime_, endTime_, maxCourant_, maxDeltaT_, writeInterval_;
  std::int64_t index_ = 0;
  bool adjust_, latest_, writeTime_ = false;
  WriteControl writeControl_;
  int purgeWrite_;
  scalar lastDt_ = 0;
};

}  // namespace Spume
