#include "geometry/Solid.hpp"

namespace Spume {

std::unique_ptr<Solid> Solid::New(const Dictionary& dict, const GeometrySource& src) {
  return Table::New(dict, "type", dict, src);
}

void Solid::signedDistances(const std::vector<Vec3>& x, std::vector<scalar>& d) const {
  d.resize(x.size());
  const std::size_t n = x.size();
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::size_t i = 0; i < n; ++i) d[i] = signedDistance(x[i]);
}

}  // namespace Spume
