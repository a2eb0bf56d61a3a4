#pragma once
// A signed distance sampled once on the nodes of a regular grid (square in
// 2D, cubic in 3D) and interpolated: what a wall model evaluates every step
// at every particle instead of the solid itself. Values are stored in single
// precision (a cubic metre at h = 2.5 mm is 64 M nodes, 256 MB): their
// error, ~1e-7 |d|, is far below the interpolation error O(h^2 / R) of a
// surface of curvature radius R.
//
// value(x) is multilinear in the cell holding x, so it is exact for a plane
// and continuous everywhere; gradient(x) is the gradient of that
// interpolant. Beyond the grid, value() is the value v at the nearest grid
// point moved away from the zero level by the distance to it (v + dist, or
// v - dist where v < 0), so that it keeps the sign of the grid's border: a
// point beyond the grid in a wall is still in the wall. gradient() is that
// of the nearest grid point.
#include <functional>
#include <vector>

#include "geometry/Solid.hpp"

namespace Spume {

class SignedDistanceGrid {
 public:
  // The batch distance function d[i] = f(x[i]), e.g. Solid::signedDistances.
  using Sampler = std::function<void(const std::vector<Vec3>&, std::vector<scalar>&)>;

  SignedDistanceGrid() = default;
  // Nodes of spacing h covering `box` (z unused in 2D), box.min the first node.
  SignedDistanceGrid(const Sampler& f, const BoundBox& box, scalar h, int dim);
  SignedDistanceGrid(const Solid& s, const BoundBox& box, scalar h, int dim);

  scalar value(const Vec3& x) const;
  Vec3 gradient(const Vec3& x) const;
  // Both at once (one cell lookup).
  scalar value(const Vec3& x, Vec3& grad) const;

  scalar spacing() const { return h_; }
  const BoundBox& box() const { return box_; }
  std::size_t nodes() const { return data_.size(); }

 private:
  int dim_ = 3;
  scalar h_ = 1;
  BoundBox box_;
  long n_[3] = {1, 1, 1};
  std::vector<float> data_;
  float at(long i, long j, long k) const { return data_[static_cast<std::size_t>((k * n_[1] + j) * n_[0] + i)]; }
};

}  // namespace Spume
