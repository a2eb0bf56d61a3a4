#pragma once
// What the sensors of this plugin (wallPressure, forces, waterGauge, probes,
// surgeFront) share: particle types chosen by name, points written in
// headers, and rows every writeInterval seconds of simulated time.
#include <algorithm>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "dictionary/Dictionary.hpp"
#include "particles/ParticleSet.hpp"
#include "time/Time.hpp"

namespace Spume::sensors {

// "(x y z)" with 12 significant digits.
inline std::string vectorText(const Vec3& v) {
  std::ostringstream os;
  os << std::setprecision(12) << '(' << v[0] << ' ' << v[1] << ' ' << v[2] << ')';
  return os.str();
}

// A flag per type index for the named types. A name the case does not hold
// is a located error at `key` when the user gave it (a misspelling would
// read nothing); a default type the case lacks is left out.
inline std::vector<char> typeFlags(const ParticleSet& p, const std::vector<word>& names, const Dictionary& dict,
                                   const char* key, const std::string& model) {
  std::vector<char> flags(p.typeNames().size(), 0);
  for (const auto& t : names) {
    const label k = p.findType(t);
    if (k >= 0) {
      flags[k] = 1;
      continue;
    }
    if (!dict.found(key)) continue;
    std::string msg = model + ": unknown particle type '" + t + "' in " + key + "; the case has:";
    for (const auto& n : p.typeNames()) msg += " " + n;
    throw FatalIOError(msg, dict.lookupEntry(key));
  }
  return flags;
}

inline bool isType(const std::vector<char>& flags, label t) {
  return t >= 0 && static_cast<std::size_t>(t) < flags.size() && flags[t];
}

// A row at the first step at or past each multiple of the interval after
// the start (every step with an interval of 0).
class RowClock {
 public:
  RowClock(scalar start, scalar interval) : interval_(interval), next_(start + interval) {}
  // Whether the step that reached time.value() writes a row; if so, the next
  // row's time moves past it.
  bool due(const Time& time) {
    const scalar t = time.value();
    if (t < next_ - 1e-9 * std::max<scalar>(interval_, time.deltaT())) return false;
    if (interval_ > 0)
      while (next_ <= t + 1e-9 * interval_) next_ += interval_;
    return true;
  }

 private:
  scalar interval_, next_;
};

}  // namespace Spume::sensors
