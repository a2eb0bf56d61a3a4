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
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "dictionary/Keyword.hpp"
#include "geometry/Motion.hpp"

namespace Spume {
namespace {

class TableMotion final : public Motion {
 public:
  TableMotion(const Dictionary& dict, const GeometrySource& src)
      : angle_(quantity.read(dict) == "angle"), origin_(origin.read(dict, Vec3::Zero())), axis_(axis.read(dict)) {
    if (src.dimension == 2) {
      origin_.z() = 0;
      axis_ = Vec3::UnitZ();
    }
    if (angle_) {
      if (!dict.found(origin.name()))
        throw FatalIOError("table: quantity angle needs the origin of its axis", dict.lookupEntry(quantity.name()));
      const scalar n = axis_.norm();
      if (!(n > 0)) throw FatalIOError("table: the axis has no length", dict.lookupEntry(axis.name()));
      axis_ /= n;
    }
    const Entry& e = dict.lookupEntry(file.name());
    read(src.caseDir / file.readEntry(e), e);
    const Vec3 zero = value(0);
    for (auto& v : v_) {
      v -= zero;
      if (src.dimension == 2) v.z() = 0;
    }
  }
  static std::vector<KeywordInfo> keywords() {
    return {file.info(), quantity.info(), origin.info(), axis.info()};
  }

  RigidTransform at(scalar t) const override {
    if (angle_) return rotationAbout(origin_, axis_, value(t).x() * std::numbers::pi / 180);
    RigidTransform x;
    x.c = value(t);
    return x;
  }
  Vec3 translationVelocity(scalar t) const override {
    if (angle_) return -angularVelocity(t).cross(at(t).R * origin_);
    return slope(t);
  }
  Vec3 angularVelocity(scalar t) const override {
    if (!angle_) return Vec3::Zero();
    return (slope(t).x() * std::numbers::pi / 180) * axis_;
  }

 private:
  static inline const Keyword<word> file{Keyword<word>::required(
      "file", "-", "rows 't dx dy dz' (displacement) or 't angle' (degrees), relative to the case")};
  static inline const Keyword<word> quantity{
      "quantity", "displacement", "what the rows give: a displacement or an angle about the axis",
      {"displacement", "angle"}};
  static inline const Keyword<Vec3> origin{"origin", Vec3::Zero(), "m", "angle: a point on the axis"};
  static inline const Keyword<Vec3> axis{"axis", Vec3::UnitZ(), "-", "angle: direction of the axis (2D: z)"};

  void read(const std::filesystem::path& path, const Entry& e) {
    std::ifstream in(path);
    if (!in) throw FatalIOError("table: cannot open '" + path.string() + "'", e);
    const int columns = angle_ ? 2 : 4;
    const char* expected = angle_ ? "'t angle'" : "'t dx dy dz'";
    std::string line;
    for (int no = 1; std::getline(in, line); ++no) {
      line = line.substr(0, line.find('#'));
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      std::istringstream s(line);
      double v[4] = {0, 0, 0, 0};
      int k = 0;
      while (k < columns && s >> v[k]) ++k;
      std::string rest;
      if (k < columns || (s >> rest))
        throw FatalIOError("table: expected " + std::to_string(columns) + " numbers " + expected + ", found '" + line +
                               "'",
                           path.string(), no);
      for (int q = 0; q < columns; ++q)
        if (!std::isfinite(v[q])) throw FatalIOError("table: '" + line + "' is not finite", path.string(), no);
      if (!t_.empty() && !(v[0] > t_.back()))
        throw FatalIOError("table: times must increase; " + std::to_string(v[0]) + " follows " +
                               std::to_string(t_.back()),
                           path.string(), no);
      t_.push_back(v[0]);
      v_.emplace_back(v[1], v[2], v[3]);
      if (angle_) v_.back().y() = v_.back().z() = 0;
    }
    if (t_.empty()) throw FatalIOError("table: '" + path.string() + "' holds no row", e);
  }

  // The interval [t_k, t_k+1] holding t (k = -1 before the first row).
  long interval(scalar t) const {
    return static_cast<long>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  }
  Vec3 value(scalar t) const {
    const long k = interval(t);
    if (k < 0) return v_.front();
    if (k + 1 >= static_cast<long>(t_.size())) return v_.back();
    const scalar a = (t - t_[k]) / (t_[k + 1] - t_[k]);
    return (1 - a) * v_[k] + a * v_[k + 1];
  }
  Vec3 slope(scalar t) const {
    const long k = interval(t);
    if (k < 0 || k + 1 >= static_cast<long>(t_.size())) return Vec3::Zero();
    return (v_[k + 1] - v_[k]) / (t_[k + 1] - t_[k]);
  }

  bool angle_;
  Vec3 origin_, axis_;
  std::vector<scalar> t_;
  std::vector<Vec3> v_;
};

}  // namespace

SPUME_REGISTER(Motion, TableMotion, "table", "a displacement or an angle from a table of times, linear between rows")

}  // namespace Spume
