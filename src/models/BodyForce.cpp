#include "models/BodyForce.hpp"

#include "registry/selectModel.hpp"

namespace Spume {

std::vector<std::unique_ptr<BodyForce>> BodyForce::list(const Dictionary& props) {
  return selectModels<BodyForce>(props, "bodyForces");
}

void addBodyForces(const std::vector<std::unique_ptr<BodyForce>>& forces, scalar t, const std::vector<Vec3>& x,
                   const std::vector<char>& moves, std::vector<Vec3>& a) {
  for (const auto& f : forces) f->add(t, x, moves, a);
}

}  // namespace Spume
