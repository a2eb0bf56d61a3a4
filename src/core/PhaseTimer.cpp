#include "core/PhaseTimer.hpp"

#include <iomanip>

namespace Spume {

void PhaseTimer::print(std::ostream& os, std::int64_t steps) const {
  double total = 0;
  for (const auto& [name, s] : seconds_) total += s;
  os << "Time per step by phase (ms):\n";
  for (const auto& [name, s] : seconds_)
    os << "  " << std::left << std::setw(20) << name << std::right << std::fixed << std::setprecision(3)
       << (steps ? 1e3 * s / steps : 0) << "  (" << std::setprecision(1) << (total > 0 ? 100 * s / total : 0) << "%)\n"
       << std::defaultfloat;
}

}  // namespace Spume
