// A ball of a centre and a radius (a disc in the x-y plane in 2D), with its
// exact signed distance |x - centre| - radius.
#include <numbers>

#include "dictionary/Keyword.hpp"
#include "geometry/Solid.hpp"

namespace Spume {
namespace {

class Sphere final : public Solid {
 public:
  Sphere(const Dictionary& dict, const GeometrySource& src)
      : dim_(src.dimension), centre_(centre.read(dict)), r_(radius.read(dict)) {
    if (dim_ == 2) centre_.z() = 0;
  }
  static std::vector<KeywordInfo> keywords() { return {centre.info(), radius.info()}; }

  scalar signedDistance(const Vec3& x) const override {
    Vec3 d = x - centre_;
    if (dim_ == 2) d.z() = 0;
    return d.norm() - r_;
  }
  BoundBox bounds() const override {
    Vec3 r = Vec3::Constant(r_);
    if (dim_ == 2) r.z() = 0;
    return {centre_ - r, centre_ + r};
  }
  std::optional<scalar> volume() const override {
    return dim_ == 3 ? 4.0 / 3.0 * std::numbers::pi * r_ * r_ * r_ : std::numbers::pi * r_ * r_;
  }

 private:
  static inline const Keyword<Vec3> centre{Keyword<Vec3>::required("centre", "m", "centre (z unused in 2D)")};
  static inline const Keyword<scalar> radius{Keyword<scalar>::required("radius", "m", "radius", Range::positive())};
  int dim_;
  Vec3 centre_;
  scalar r_;
};

}  // namespace

SPUME_REGISTER(Solid, Sphere, "sphere", "a ball of centre and radius; a disc in 2D")

}  // namespace Spume
