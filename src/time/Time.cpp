#include "time/Time.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace Spume {

namespace {
// Relative tolerance for "this time is that write time".
constexpr scalar timeTol = 1e-9;
}  // namespace

Time::Time(const Dictionary& d)
    : startTime_(d.getOrDefault<scalar>("startTime", 0)),
      endTime_(d.get<scalar>("endTime")),
      maxCourant_(d.getOrDefault<scalar>("maxCourant", 0.2)),
      maxDeltaT_(d.getOrDefault<scalar>("maxDeltaT", std::numeric_limits<scalar>::max())),
      adjust_(d.getOrDefault<bool>("adjustTimeStep", false)),
      purgeWrite_(d.getOrDefault<label>("purgeWrite", 0)) {
  t_ = startTime_;
  dt_ = d.get<scalar>("deltaT");
  const word from = d.getOrDefault<word>("startFrom", "startTime");
  if (from != "startTime" && from != "latestTime") {
    const Entry& e = d.lookupEntry("startFrom");
    throw FatalIOError("startFrom must be startTime or latestTime, not '" + from + "'", e.file(), e.line());
  }
  latest_ = from == "latestTime";
  const word wc = d.getOrDefault<word>("writeControl", "runTime");
  if (wc == "timeStep") {
    writeControl_ = WriteControl::TimeStep;
  } else if (wc == "runTime" || wc == "adjustableRunTime") {
    writeControl_ = WriteControl::RunTime;
  } else {
    const Entry& e = d.lookupEntry("writeControl");
    throw FatalIOError("writeControl must be timeStep or runTime, not '" + wc + "'", e.file(), e.line());
  }
  writeInterval_ = d.get<scalar>("writeInterval");
  auto bad = [&](const char* key, const std::string& what) {
    const Entry* e = d.findEntry(key);
    throw FatalIOError(std::string(key) + " " + what, e ? e->file() : d.file(), e ? e->line() : d.line());
  };
  if (!(dt_ > 0)) bad("deltaT", "must be positive");
  if (!(endTime_ > startTime_)) bad("endTime", "must be later than startTime");
  if (!(writeInterval_ > 0)) bad("writeInterval", "must be positive");
  if (writeControl_ == WriteControl::TimeStep && writeInterval_ != std::floor(writeInterval_))
    bad("writeInterval", "must be a whole number of steps with writeControl timeStep");
  if (!(maxCourant_ > 0)) bad("maxCourant", "must be positive");
  if (!(maxDeltaT_ > 0)) bad("maxDeltaT", "must be positive");
  if (purgeWrite_ < 0) bad("purgeWrite", "must not be negative");
}

std::vector<KeywordInfo> Time::keywords() {
  return {{"startFrom", "startTime", "-", "startTime | latestTime (newest complete time directory)"},
          {"startTime", "0", "s", "time of the initial directory"},
          {"endTime", "", "s", "end of the run"},
          {"deltaT", "", "s", "time step (the first one when adjustTimeStep is on)"},
          {"adjustTimeStep", "no", "-", "adapt the step to the solver's stability limits"},
          {"maxCourant", "0.2", "-", "Courant number C in the solver's limit"},
          {"maxDeltaT", "unlimited", "s", "upper bound of an adjusted step"},
          {"writeControl", "runTime", "-", "timeStep | runTime"},
          {"writeInterval", "", "s or steps", "interval between written time directories"},
          {"purgeWrite", "0", "-", "keep only this many newest written directories (0: all)"},
          {"minDeltaT", "1e-6 deltaT", "s", "stop as diverging when the stable step falls below this"},
          {"checkInterval", "10", "steps", "check the state for NaN (and keep it as the last good one) this often"},
          {"writeCompression", "none", "-", "none | lz4 | zlib for the VTK files"}};
}

void Time::restart(scalar t, std::int64_t index, scalar deltaT, scalar adjustedDeltaT) {
  t_ = t;
  index_ = index;
  if (deltaT > 0) dt_ = deltaT;
  lastDt_ = adjustedDeltaT;
}

bool Time::running() const { return t_ < endTime_ - timeTol * dt_; }

scalar Time::nextWriteTime() const {
  const scalar k = std::floor((t_ - startTime_) / writeInterval_ + timeTol) + 1;
  return startTime_ + k * writeInterval_;
}

void Time::adjustDeltaT(scalar stable) {
  if (adjust_) {
    scalar dt = std::min(stable, maxDeltaT_);
    if (lastDt_ > 0) dt = std::min(dt, 1.2 * lastDt_);
    if (!(dt > 0) || !std::isfinite(dt)) dt = std::min(dt_, maxDeltaT_);
    dt_ = dt;
    lastDt_ = dt;
    if (writeControl_ == WriteControl::RunTime) {
      // Shorten to hit the write time; spread over two steps when the
      // remainder would be a sliver.
      const scalar left = nextWriteTime() - t_;
      if (left < dt_ * (1 + timeTol))
        dt_ = left;
      else if (left < 2 * dt_)
        dt_ = 0.5 * left;
    }
  }
  const scalar toEnd = endTime_ - t_;
  if (toEnd < dt_ * (1 + timeTol)) dt_ = toEnd;
}

void Time::advance() {
  const scalar target = nextWriteTime();
  t_ += dt_;
  ++index_;
  if (writeControl_ == WriteControl::TimeStep) {
    writeTime_ = index_ % static_cast<std::int64_t>(writeInterval_) == 0;
  } else {
    writeTime_ = t_ >= target - timeTol * std::max(dt_, std::abs(target));
    if (writeTime_ && std::abs(t_ - target) <= timeTol * std::max(dt_, std::abs(target))) t_ = target;
  }
  if (std::abs(t_ - endTime_) <= timeTol * std::max(dt_, std::abs(endTime_))) {
    t_ = endTime_;
    writeTime_ = true;
  }
}

std::string Time::timeName(scalar t) {
  char buf[64];
  for (int p = 1; p <= 17; ++p) {
    auto res = std::to_chars(buf, buf + sizeof buf, t, std::chars_format::general, p);
    std::string s(buf, res.ptr);
    scalar back = 0;
    std::from_chars(s.data(), s.data() + s.size(), back);
    if (std::abs(back - t) <= 1e-12 * std::max<scalar>(1e-300, std::abs(t))) return s;
  }
  auto res = std::to_chars(buf, buf + sizeof buf, t);
  return std::string(buf, res.ptr);
}

}  // namespace Spume
