#include "geometry/Lattice.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace Spume {

namespace {
// Number of lattice cells across [a, b], tolerant to round-off in (b - a)/l0.
long cells(scalar a, scalar b, scalar l0) { return std::max(0L, std::lround(std::floor((b - a) / l0 + 1e-9))); }
}  // namespace

std::vector<Vec3> boxLattice(const Vec3& min, const Vec3& max, scalar l0, int dim) {
  if (!(l0 > 0)) throw FatalError("boxLattice: spacing must be positive");
  const long nx = cells(min.x(), max.x(), l0), ny = cells(min.y(), max.y(), l0);
  const long nz = dim == 3 ? cells(min.z(), max.z(), l0) : 1;
  std::vector<Vec3> pts;
  pts.reserve(static_cast<std::size_t>(nx * ny * nz));
  for (long k = 0; k < nz; ++k)
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i)
        pts.emplace_back(min.x() + (i + 0.5) * l0, min.y() + (j + 0.5) * l0, dim == 3 ? min.z() + (k + 0.5) * l0 : 0.0);
  return pts;
}

std::vector<Vec3> latticeNodes(const Vec3& lo, const Vec3& hi, const Vec3& origin, scalar l0, int dim,
                               double maxNodes) {
  if (!(l0 > 0)) throw FatalError("latticeNodes: spacing must be positive");
  long first[3] = {0, 0, 0}, count[3] = {1, 1, 1};
  double total = 1;
  for (int d = 0; d < dim; ++d) {
    const double a = std::ceil((lo[d] - origin[d]) / l0 - 0.5 - 1e-9),
                 b = std::floor((hi[d] - origin[d]) / l0 - 0.5 + 1e-9);
    if (!(b >= a)) return {};
    if (!(b - a < 1e12)) throw FatalError("latticeNodes: the box is not finite");
    first[d] = static_cast<long>(a);
    count[d] = static_cast<long>(b - a) + 1;
    total *= static_cast<double>(count[d]);
  }
  if (total > maxNodes) {
    std::ostringstream msg;
    msg << "the box (" << lo.x() << ' ' << lo.y() << ' ' << lo.z() << ") - (" << hi.x() << ' ' << hi.y() << ' '
        << hi.z() << ") holds " << total << " lattice nodes at l0 = " << l0 << " (" << total * 24 / 1e9
        << " GB of positions), more than the limit of " << maxNodes;
    throw FatalError(msg.str());
  }
  std::vector<Vec3> pts;
  pts.reserve(static_cast<std::size_t>(total));
  for (long k = 0; k < count[2]; ++k)
    for (long j = 0; j < count[1]; ++j)
      for (long i = 0; i < count[0]; ++i)
        pts.emplace_back(origin.x() + (first[0] + i + 0.5) * l0, origin.y() + (first[1] + j + 0.5) * l0,
                         dim == 3 ? origin.z() + (first[2] + k + 0.5) * l0 : 0.0);
  return pts;
}

std::vector<LayeredPoint> tankLattice(const Vec3& min, const Vec3& max, scalar l0, int dim, int layers) {
  const long nx = cells(min.x(), max.x(), l0), ny = cells(min.y(), max.y(), l0);
  const long nz = dim == 3 ? cells(min.z(), max.z(), l0) : 1;
  std::vector<LayeredPoint> pts;
  const long L = layers;
  const long kz0 = dim == 3 ? -L : 0, kz1 = dim == 3 ? nz + L : 1;
  for (long k = kz0; k < kz1; ++k)
    for (long j = -L; j < ny; ++j)
      for (long i = -L; i < nx + L; ++i) {
        // How many cells outside the inner space, in the worst direction.
        long out = std::max({-i, i - (nx - 1), -j, 0L});
        if (dim == 3) out = std::max({out, -k, k - (nz - 1)});
        if (out <= 0) continue;
        pts.push_back(
            {Vec3(min.x() + (i + 0.5) * l0, min.y() + (j + 0.5) * l0, dim == 3 ? min.z() + (k + 0.5) * l0 : 0.0),
             static_cast<int>(out)});
      }
  return pts;
}

}  // namespace Spume
