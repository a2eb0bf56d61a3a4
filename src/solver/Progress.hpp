#pragma once
// A progress line (simulated time, rate, estimated time left) redrawn on
// stderr when stderr is a terminal, or always with SPUME_PROGRESS=1. clear()
// erases it before a log line is printed.
#include <string>

namespace Spume {

class Progress {
 public:
  Progress(double startTime, double endTime);
  void update(double simTime, double wallSeconds);
  void clear();
  bool enabled() const { return enabled_; }
  // The text of the line (for tests).
  static std::string format(double simTime, double startTime, double endTime, double wallSeconds);

 private:
  double start_, end_;
  bool enabled_, shown_ = false;
  double lastDraw_ = -1;
};

}  // namespace Spume
