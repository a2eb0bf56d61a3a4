// A capped circular cylinder: the axis from point1 to point2, a radius. Its
// signed distance is exact: with t the position along the axis and rho the
// distance from it, the solid is the rectangle |t - L/2| <= L/2, rho <= R of
// the (t, rho) half plane, whose distance is that of a 2D box. In 2D the
// cylinder stands along z: its section is the disc of the radius at point1.
#include <cmath>
#include <numbers>

#include "dictionary/Keyword.hpp"
#include "geometry/Solid.hpp"

namespace Spume {
namespace {

class Cylinder final : public Solid {
 public:
  Cylinder(const Dictionary& dict, const GeometrySource& src)
      : dim_(src.dimension), p1_(point1.read(dict)), r_(radius.read(dict)) {
    if (dim_ == 2) {
      p1_.z() = 0;
      p2_ = p1_;
      return;
    }
    p2_ = point2.read(dict);
    length_ = (p2_ - p1_).norm();
    if (!(length_ > 0))
      throw FatalIOError("cylinder: point1 and point2 coincide: the axis has no length",
                         dict.lookupEntry(point2.name()));
    axis_ = (p2_ - p1_) / length_;
  }
  static std::vector<KeywordInfo> keywords() { return {point1.info(), point2.info(), radius.info()}; }

  scalar signedDistance(const Vec3& x) const override {
    const Vec3 d = x - p1_;
    if (dim_ == 2) return std::hypot(d.x(), d.y()) - r_;
    const scalar t = d.dot(axis_);
    const scalar rho = (d - t * axis_).norm();
    const scalar qa = std::abs(t - 0.5 * length_) - 0.5 * length_, qr = rho - r_;
    const scalar out = std::hypot(std::max<scalar>(qa, 0), std::max<scalar>(qr, 0));
    return out > 0 ? out : std::max(qa, qr);
  }
  BoundBox bounds() const override {
    if (dim_ == 2) return {p1_ - Vec3(r_, r_, 0), p1_ + Vec3(r_, r_, 0)};
    // The caps are discs normal to the axis: their extent along e_k is r sqrt(1 - a_k^2).
    Vec3 e;
    for (int k = 0; k < 3; ++k) e[k] = r_ * std::sqrt(std::max<scalar>(0, 1 - axis_[k] * axis_[k]));
    return {p1_.cwiseMin(p2_) - e, p1_.cwiseMax(p2_) + e};
  }
  std::optional<scalar> volume() const override {
    const scalar area = std::numbers::pi * r_ * r_;
    return dim_ == 3 ? area * length_ : area;
  }

 private:
  static inline const Keyword<Vec3> point1{Keyword<Vec3>::required("point1", "m", "centre of one cap")};
  static inline const Keyword<Vec3> point2{
      Keyword<Vec3>::required("point2", "m", "centre of the other cap (3D; a 2D cylinder stands along z)")};
  static inline const Keyword<scalar> radius{Keyword<scalar>::required("radius", "m", "radius", Range::positive())};
  int dim_;
  Vec3 p1_, p2_, axis_ = Vec3::UnitZ();
  scalar r_, length_ = 0;
};

}  // namespace

SPUME_REGISTER(Solid, Cylinder, "cylinder", "a capped cylinder from point1 to point2; a disc at point1 in 2D")

}  // namespace Spume
