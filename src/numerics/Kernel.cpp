#include "numerics/Kernel.hpp"

#include <cmath>

namespace Spume {

std::unique_ptr<Kernel> Kernel::New(const Dictionary& dict, int dimension, scalar l0) {
  return Table::New(dict, "type", dict, dimension, l0);
}

LatticeSums latticeSums(const Kernel& kernel) {
  LatticeSums s;
  const scalar l0 = kernel.spacing();
  const int dim = kernel.dimension();
  const long m = static_cast<long>(std::ceil(kernel.radius() / l0)) + 1;
  const long mz = dim == 3 ? m : 0;
  const scalar cell = std::pow(l0, dim);
  scalar sumWr2 = 0;
  for (long a = -m; a <= m; ++a)
    for (long b = -m; b <= m; ++b)
      for (long c = -mz; c <= mz; ++c) {
        const Vec3 r(a * l0, b * l0, c * l0);
        const scalar d = r.norm();
        if (d >= kernel.radius()) continue;
        if (d > 0) {
          const scalar w = kernel.w(d);
          s.n0 += w;
          sumWr2 += w * d * d;
          ++s.neighbours;
          s.volumeSum += cell * w;
          s.firstMoment += cell * w * r;
        } else if (kernel.hasGradient()) {
          s.volumeSum += cell * kernel.w(0);
        }
      }
  s.lambda = s.n0 > 0 ? sumWr2 / s.n0 : 0;
  return s;
}

}  // namespace Spume
