#pragma once
// Wall time spent in named phases of a step, summed over the run, for the
// end-of-run report ("where the time went"). Not for tests: machines are
// shared and noisy.
#include <chrono>
#include <map>
#include <ostream>
#include <string>

namespace Spume {

class PhaseTimer {
 public:
  class Scope {
   public:
    Scope(PhaseTimer& t, const char* phase) : t_(t), phase_(phase), start_(std::chrono::steady_clock::now()) {}
    ~Scope() { t_.add(phase_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()); }

   private:
    PhaseTimer& t_;
    const char* phase_;
    std::chrono::steady_clock::time_point start_;
  };
  void add(const char* phase, double seconds) { seconds_[phase] += seconds; }
  void print(std::ostream& os, std::int64_t steps) const;

 private:
  std::map<std::string, double> seconds_;
};

}  // namespace Spume
