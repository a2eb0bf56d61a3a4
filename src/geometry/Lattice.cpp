#include "geometry/Lattice.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/error.hpp"

namespace Spume {

double defaultParticleLimit() {
  const double pages = static_cast<double>(sysconf(_SC_PHYS_PAGES)), page = static_cast<double>(sysconf(_SC_PAGE_SIZE));
  const double bytes = pages > 0 && page > 0 ? pages * page : 8e9;
  return std::floor(bytes / runBytesPerParticle);
}

void checkLatticeSize(double nodes, scalar l0, double maxNodes) {
  if (nodes <= maxNodes) return;
  std::ostringstream msg;
  msg << std::setprecision(3) << "at l0 = " << l0 << " this makes " << nodes
      << " particles (lattice nodes), more than maxParticles = " << maxNodes << ": spumeGen would need about "
      << nodes * generateBytesPerParticle / 1e9 << " GB for them and a run about " << nodes * runBytesPerParticle / 1e9
      << " GB. Raise l0, or maxParticles in system/particleDict if the machine has the memory";
  throw FatalError(msg.str());
}

double boxNodeLimit() { return std::floor(defaultParticleLimit() * runBytesPerParticle / 48); }

namespace {
// Number of lattice cells across [a, b], tolerant to round-off in (b - a)/l0;
// a double, so that a count beyond any integer is still counted (and refused).
double cells(scalar a, scalar b, scalar l0) { return std::max(0.0, std::floor((b - a) / l0 + 1e-9)); }
}  // namespace

std::vector<Vec3> boxLattice(const Vec3& min, const Vec3& max, scalar l0, int dim, double maxNodes) {
  if (!(l0 > 0)) throw FatalError("boxLattice: spacing must be positive");
  const double cx = cells(min.x(), max.x(), l0), cy = cells(min.y(), max.y(), l0);
  const double cz = dim == 3 ? cells(min.z(), max.z(), l0) : 1;
  checkLatticeSize(cx * cy * cz, l0, maxNodes);
  const long nx = static_cast<long>(cx), ny = static_cast<long>(cy), nz = static_cast<long>(cz);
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
    msg << std::setprecision(3) << "the box (" << lo.x() << ' ' << lo.y() << ' ' << lo.z() << ") - (" << hi.x() << ' '
        << hi.y() << ' ' << hi.z() << ") holds " << total << " lattice nodes at l0 = " << l0 << " (" << total * 24 / 1e9
        << " GB of positions), more than the " << maxNodes << " this machine's memory allows; raise l0";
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

std::vector<LayeredPoint> tankLattice(const Vec3& min, const Vec3& max, scalar l0, int dim, int layers,
                                      double maxNodes) {
  const double cx = cells(min.x(), max.x(), l0), cy = cells(min.y(), max.y(), l0);
  const double cz = dim == 3 ? cells(min.z(), max.z(), l0) : 1;
  // The wall shell's nodes: the outer box less the inner space.
  const double shell = (cx + 2.0 * layers) * (cy + layers) * (dim == 3 ? cz + 2.0 * layers : 1.0) - cx * cy * cz;
  checkLatticeSize(shell, l0, maxNodes);
  const long nx = static_cast<long>(cx), ny = static_cast<long>(cy), nz = static_cast<long>(cz);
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
