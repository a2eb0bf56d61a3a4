#include "models/BodyForce.hpp"

#include <algorithm>
#include <cmath>

#include "registry/selectModel.hpp"

namespace Spume {

std::vector<std::unique_ptr<BodyForce>> BodyForce::list(const Dictionary& props) {
  return selectModels<BodyForce>(props, "bodyForces");
}

scalar addBodyForces(const std::vector<std::unique_ptr<BodyForce>>& forces, scalar t, const std::vector<Vec3>& x,
                     const std::vector<char>& moves, std::vector<Vec3>& a) {
  if (forces.empty()) return 0;
  std::vector<Vec3> b(x.size(), Vec3::Zero());
  for (const auto& f : forces) f->add(t, x, moves, b);
  scalar a2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (moves[i]) {
      a[i] += b[i];
      a2 = std::max(a2, b[i].squaredNorm());
    }
  return std::sqrt(a2);
}

}  // namespace Spume
