#include "solver/Progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace Spume {

Progress::Progress(double startTime, double endTime) : start_(startTime), end_(endTime) {
  const char* env = std::getenv("SPUME_PROGRESS");
  enabled_ = env ? std::strcmp(env, "0") != 0 : isatty(STDERR_FILENO);
}

static std::string hms(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

std::string Progress::format(double simTime, double startTime, double endTime, double wallSeconds) {
  const double done = endTime > startTime ? (simTime - startTime) / (endTime - startTime) : 1;
  const double rate = wallSeconds > 0 ? (simTime - startTime) / wallSeconds : 0;
  const double left = rate > 0 ? (endTime - simTime) / rate : 0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "[%5.1f%%] t = %.6g / %.6g s | %.3g sim-s per wall-s | elapsed %s | left %s",
                100 * done, simTime, endTime, rate, hms(wallSeconds).c_str(), hms(left).c_str());
  return buf;
}

void Progress::update(double simTime, double wallSeconds) {
  if (!enabled_ || (wallSeconds - lastDraw_ < 0.2 && simTime < end_)) return;
  lastDraw_ = wallSeconds;
  std::fprintf(stderr, "\r\033[K%s", format(simTime, start_, end_, wallSeconds).c_str());
  std::fflush(stderr);
  shown_ = true;
}

void Progress::clear() {
  if (!shown_) return;
  std::fflush(stdout);
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  shown_ = false;
}

}  // namespace Spume
