// An axis-aligned box [min, max] (a rectangle in 2D), with its exact signed
// distance: outside, the distance to the nearest face, edge or corner;
// inside, minus the distance to the nearest face.
#include <cmath>

#include "dictionary/Keyword.hpp"
#include "geometry/Solid.hpp"

namespace Spume {
namespace {

class Box final : public Solid {
 public:
  Box(const Dictionary& dict, const GeometrySource& src)
      : dim_(src.dimension), min_(lowerCorner.read(dict)), max_(upperCorner.read(dict)) {
    for (int d = 0; d < dim_; ++d)
      if (!(max_[d] > min_[d]))
        throw FatalIOError("box: max must exceed min along every axis" + std::string(dim_ == 2 ? " (x, y)" : ""),
                           dict.lookupEntry(upperCorner.name()));
    if (dim_ == 2) min_.z() = max_.z() = 0;
  }
  static std::vector<KeywordInfo> keywords() { return {lowerCorner.info(), upperCorner.info()}; }

  scalar signedDistance(const Vec3& x) const override {
    scalar outside2 = 0, inside = -1e300;
    for (int d = 0; d < dim_; ++d) {
      const scalar q = std::abs(x[d] - 0.5 * (min_[d] + max_[d])) - 0.5 * (max_[d] - min_[d]);
      if (q > 0) outside2 += q * q;
      inside = std::max(inside, q);
    }
    return outside2 > 0 ? std::sqrt(outside2) : inside;
  }
  BoundBox bounds() const override { return {min_, max_}; }
  std::optional<scalar> volume() const override {
    const Vec3 s = max_ - min_;
    return dim_ == 3 ? s.x() * s.y() * s.z() : s.x() * s.y();
  }

 private:
  static inline const Keyword<Vec3> lowerCorner{Keyword<Vec3>::required("min", "m", "lower corner (z unused in 2D)")};
  static inline const Keyword<Vec3> upperCorner{Keyword<Vec3>::required("max", "m", "upper corner (z unused in 2D)")};
  int dim_;
  Vec3 min_, max_;
};

}  // namespace

SPUME_REGISTER(Solid, Box, "box", "an axis-aligned box [min, max]; a rectangle in 2D")

}  // namespace Spume
