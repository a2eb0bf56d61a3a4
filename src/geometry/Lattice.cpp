#include "geometry/Lattice.hpp"

#include <algorithm>
#include <cmath>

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
