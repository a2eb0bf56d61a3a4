// motion table: a displacement or an angle given at times, from a file
// relative to the case, one row per line ('#' starts a comment), times
// increasing:
//
//   quantity displacement;   // rows "t dx dy dz" (m): c(t)
//   quantity angle;          // rows "t angle" (degrees) about axis through origin
//
// Between rows the motion is linear in time (so the velocity is constant
// over each interval); before the first row it is the first row's, after the
// last the last row's, at rest. The first row need not be at time 0 or zero:
// the body's place at time 0 is where the solid is drawn, and the table is
// relative to it (its value at time 0 is subtracted).
#include <numbers>

#include "dictionary/Keyword.hpp"
#include "geometry/Motion.hpp"
#include "io/TimeTable.hpp"

namespace Spume {
namespace {

class TableMotion final : public Motion {
 public:
  TableMotion(const Dictionary& dict, const GeometrySource& src)
      : angle_(quantity.read(dict) == "angle"),
        origin_(origin.read(dict, Vec3::Zero())),
        axis_(axis.read(dict)),
        table_(readTable(dict, src)) {
    if (src.dimension == 2) {
      origin_.z() = 0;
      axis_ = Vec3::UnitZ();
    }
    if (angle_) {
      const scalar n = axis_.norm();
      if (!(n > 0)) throw FatalIOError("table: the axis has no length", dict.lookupEntry(axis.name()));
      axis_ /= n;
    }
    table_.subtract(table_.value(0));
  }
  static std::vector<KeywordInfo> keywords() { return {file.info(), quantity.info(), origin.info(), axis.info()}; }

  RigidTransform at(scalar t) const override {
    if (angle_) return rotationAbout(origin_, axis_, table_.value(t).x() * std::numbers::pi / 180);
    RigidTransform x;
    x.c = planar(table_.value(t));
    return x;
  }
  Vec3 translationVelocity(scalar t) const override {
    if (angle_) return -angularVelocity(t).cross(at(t).R * origin_);
    return planar(table_.slope(t));
  }
  Vec3 angularVelocity(scalar t) const override {
    if (!angle_) return Vec3::Zero();
    return (table_.slope(t).x() * std::numbers::pi / 180) * axis_;
  }

 private:
  static inline const Keyword<word> file{Keyword<word>::required(
      "file", "-", "rows 't dx dy dz' (displacement) or 't angle' (degrees), relative to the case")};
  static inline const Keyword<word> quantity{"quantity",
                                             "displacement",
                                             "what the rows give: a displacement or an angle about the axis",
                                             {"displacement", "angle"}};
  static inline const Keyword<Vec3> origin{"origin", Vec3::Zero(), "m", "angle: a point on the axis"};
  static inline const Keyword<Vec3> axis{"axis", Vec3::UnitZ(), "-", "angle: direction of the axis (2D: z)"};

  TimeTable readTable(const Dictionary& dict, const GeometrySource& src) {
    dimension_ = src.dimension;
    if (angle_ && !dict.found(origin.name()))
      throw FatalIOError("table: quantity angle needs the origin of its axis", dict.lookupEntry(quantity.name()));
    const Entry& e = dict.lookupEntry(file.name());
    return TimeTable::read(src.caseDir / file.readEntry(e), angle_ ? 1 : 3, "motion table", e);
  }
  // In 2D the displacement stays in the x-y plane.
  Vec3 planar(Vec3 v) const {
    if (dimension_ == 2) v.z() = 0;
    return v;
  }

  bool angle_;
  Vec3 origin_, axis_;
  int dimension_ = 3;
  TimeTable table_;
};

}  // namespace

SPUME_REGISTER(Motion, TableMotion, "table", "a displacement or an angle from a table of times, linear between rows")

}  // namespace Spume
