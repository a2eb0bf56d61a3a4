#pragma once
// The particles spumeGen makes, as the regions append them: one entry per
// particle in every array, in the order written (the global ids follow it).
#include <string>
#include <vector>

#include "core/types.hpp"

namespace Spume {

struct GeneratedParticles {
  std::vector<Vec3> x;
  std::vector<Vec3> U;
  std::vector<scalar> p;
  std::vector<word> type;   // the particle type by name: fluid, wall, dummy, ...
  std::vector<int> region;  // index of the region that made it, in particleDict order

  void add(const Vec3& position, const Vec3& velocity, scalar pressure, const word& typeName, int regionIndex) {
    x.push_back(position);
    U.push_back(velocity);
    p.push_back(pressure);
    type.push_back(typeName);
    region.push_back(regionIndex);
  }
  std::size_t size() const { return x.size(); }
};

}  // namespace Spume
