#include "geometry/SignedDistanceGrid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace Spume {

SignedDistanceGrid::SignedDistanceGrid(const Sampler& f, const BoundBox& box, scalar h, int dim)
    : dim_(dim), h_(h), box_(box) {
  if (!(h > 0) || !std::isfinite(h)) throw FatalError("SignedDistanceGrid: the spacing must be positive");
  double count = 1;
  for (int d = 0; d < dim; ++d) {
    const scalar extent = box.max[d] - box.min[d];
    if (!(extent >= 0) || !std::isfinite(extent)) throw FatalError("SignedDistanceGrid: the box has max < min");
    n_[d] = static_cast<long>(std::ceil(extent / h - 1e-9)) + 1;
    count *= static_cast<double>(n_[d]);
  }
  // 2^31 nodes is 8 GB of floats: far beyond any grid a wall needs.
  if (count > 2147483647.0) {
    std::ostringstream msg;
    msg << "SignedDistanceGrid: " << count << " nodes at spacing " << h
        << " (more than 2^31): use a coarser spacing or a smaller box";
    throw FatalError(msg.str());
  }
  for (int d = dim; d < 3; ++d) n_[d] = 1;
  box_.max = box_.min;
  for (int d = 0; d < dim; ++d) box_.max[d] = box.min[d] + (n_[d] - 1) * h;
  std::vector<Vec3> x;
  x.reserve(static_cast<std::size_t>(count));
  for (long k = 0; k < n_[2]; ++k)
    for (long j = 0; j < n_[1]; ++j)
      for (long i = 0; i < n_[0]; ++i)
        x.emplace_back(box.min.x() + i * h, box.min.y() + j * h, dim == 3 ? box.min.z() + k * h : 0.0);
  std::vector<scalar> d;
  f(x, d);
  data_.assign(d.begin(), d.end());
}

SignedDistanceGrid::SignedDistanceGrid(const Solid& s, const BoundBox& box, scalar h, int dim)
    : SignedDistanceGrid([&s](const std::vector<Vec3>& x, std::vector<scalar>& d) { s.signedDistances(x, d); }, box, h,
                         dim) {}

scalar SignedDistanceGrid::value(const Vec3& x, Vec3& grad) const {
  // Cell index and local coordinates of the point clamped onto the grid.
  long c[3] = {0, 0, 0};
  scalar t[3] = {0, 0, 0};
  scalar outside2 = 0;
  for (int d = 0; d < dim_; ++d) {
    const scalar lo = box_.min[d], hi = box_.max[d];
    const scalar xc = std::clamp(x[d], lo, hi);
    outside2 += (x[d] - xc) * (x[d] - xc);
    if (n_[d] == 1) continue;
    const scalar s = (xc - lo) / h_;
    c[d] = std::min(static_cast<long>(s), n_[d] - 2);
    t[d] = s - static_cast<scalar>(c[d]);
  }
  grad = Vec3::Zero();
  scalar v = 0;
  const int corners = 1 << dim_;
  for (int m = 0; m < corners; ++m) {
    const long i = c[0] + (m & 1), j = c[1] + ((m >> 1) & 1), k = c[2] + ((m >> 2) & 1);
    if (i >= n_[0] || j >= n_[1] || k >= n_[2]) continue;  // a grid one node wide in that direction
    const scalar f = at(i, j, k);
    scalar w[3], dw[3];
    for (int d = 0; d < 3; ++d) {
      const bool upper = (m >> d) & 1;
      w[d] = d < dim_ ? (upper ? t[d] : 1 - t[d]) : 1;
      dw[d] = d < dim_ ? (upper ? 1 : -1) / h_ : 0;
    }
    v += f * w[0] * w[1] * w[2];
    grad.x() += f * dw[0] * w[1] * w[2];
    grad.y() += f * w[0] * dw[1] * w[2];
    if (dim_ == 3) grad.z() += f * w[0] * w[1] * dw[2];
  }
  // Beyond the grid, away from the zero level: deeper into whatever side the border is on.
  const scalar beyond = std::sqrt(outside2);
  return v < 0 ? v - beyond : v + beyond;
}

scalar SignedDistanceGrid::value(const Vec3& x) const {
  Vec3 g;
  return value(x, g);
}

Vec3 SignedDistanceGrid::gradient(const Vec3& x) const {
  Vec3 g;
  value(x, g);
  return g;
}

}  // namespace Spume
