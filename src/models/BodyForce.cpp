#include "models/BodyForce.hpp"

#include <algorithm>
#include <cmath>

namespace Spume {

std::vector<std::unique_ptr<BodyForce>> BodyForce::list(const Dictionary& props) {
  std::vector<std::unique_ptr<BodyForce>> forces;
  const Dictionary* d = props.findDict("bodyForces");
  if (!d) return forces;
  for (const auto& e : d->entries()) {
    if (!e->isDict()) throw FatalIOError("bodyForces: '" + e->keyword() + "' is not a dictionary { type ...; }", *e);
    e->markUsed();
    forces.push_back(Table::New(e->dict(), "type", e->dict()));
  }
  return forces;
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
