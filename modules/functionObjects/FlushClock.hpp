#pragma once
// When a function object's table, written a row every step, goes to disk:
// at most once a second of wall time (a flush is a system call, and at a
// step of a few milliseconds one a step was a few percent of the run), and
// at every write time and at the end (write(), end()). A stream still holds
// its last rows until then; its destructor writes them on any exit that
// unwinds, an error stop included.
#include <chrono>

namespace Spume {

class FlushClock {
 public:
  bool due() {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::seconds(1)) return false;
    last_ = now;
    return true;
  }

 private:
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace Spume
