// A 2D solid bounded by a closed polyline: its vertices as a list in the
// dictionary or, one "x y" per line ('#' starts a comment), in a file
// relative to the case. The last vertex joins the first (repeating the first
// at the end is allowed). The polyline must be simple: no repeated vertex,
// no two edges crossing, so that inside is well defined; either winding.
//
// Signed distance: the distance to the nearest edge, negative where the
// even-odd crossing rule puts x inside. Cost O(edges) per point.
#include <cmath>
#include <fstream>
#include <sstream>

#include "dictionary/Keyword.hpp"
#include "geometry/Solid.hpp"

namespace Spume {
namespace {

using Vec2 = Eigen::Vector2d;

scalar cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Proper or touching intersection of segments ab and cd.
bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const scalar d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const auto onSegment = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on pq, given collinear
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
           r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && onSegment(a, b, c)) || (d2 == 0 && onSegment(a, b, d)) || (d3 == 0 && onSegment(c, d, a)) ||
         (d4 == 0 && onSegment(c, d, b));
}

class Polygon final : public Solid {
 public:
  Polygon(const Dictionary& dict, const GeometrySource& src) {
    if (src.dimension != 2)
      throw FatalIOError("polygon: a 2D solid, in a case of dimensions 3 (use stl in 3D)", dict.lookupEntry("type"));
    std::string where;  // names the source in messages
    const bool inList = dict.found(points.name()), inFile = dict.found(file.name());
    if (inList == inFile) throw FatalIOError("polygon: give the vertices as either 'points' or 'file'", dict);
    if (inList) {
      const Entry& e = dict.lookupEntry(points.name());
      where = e.file() + ":" + std::to_string(e.line());
      for (const Vec3& p : points.readEntry(e)) v_.emplace_back(p.x(), p.y());
    } else {
      const Entry& e = dict.lookupEntry(file.name());
      const std::filesystem::path path = src.caseDir / file.readEntry(e);
      where = path.string();
      readFile(path, e);
    }
    if (v_.size() > 3 && v_.front() == v_.back()) v_.pop_back();
    check(where);
  }
  static std::vector<KeywordInfo> keywords() { return {points.info(), file.info()}; }

  scalar signedDistance(const Vec3& x3) const override {
    const Vec2 x(x3.x(), x3.y());
    scalar best2 = 1e300;
    bool inside = false;
    const std::size_t n = v_.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const Vec2 &a = v_[j], &b = v_[i];
      const Vec2 ab = b - a;
      const scalar t = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      best2 = std::min(best2, (x - a - t * ab).squaredNorm());
      if ((a.y() > x.y()) != (b.y() > x.y()) && x.x() < a.x() + (x.y() - a.y()) / (b.y() - a.y()) * ab.x())
        inside = !inside;
    }
    return inside ? -std::sqrt(best2) : std::sqrt(best2);
  }
  BoundBox bounds() const override { return box_; }
  std::optional<scalar> volume() const override { return area_; }

 private:
  static inline const Keyword<std::vector<Vec3>> points{
      "points", {}, "m", "the vertices in order, ((x y 0) ...), z unused; or 'file'"};
  // Either this or `points`: no default of its own (read only when present).
  static inline const Keyword<word> file{Keyword<word>::computed(
      "file", "none: the points", "-", "a file of vertices, one 'x y' per line, relative to the case")};

  void readFile(const std::filesystem::path& path, const Entry& e) {
    std::ifstream in(path);
    if (!in) throw FatalIOError("polygon: cannot open '" + path.string() + "'", e);
    std::string line;
    for (int no = 1; std::getline(in, line); ++no) {
      line = line.substr(0, line.find('#'));
      std::istringstream s(line);
      double x, y;
      if (!(s >> x)) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        throw FatalIOError("polygon: expected 'x y', found '" + line + "'", path.string(), no);
      }
      if (!(s >> y) || !std::isfinite(x) || !std::isfinite(y))
        throw FatalIOError("polygon: expected two finite numbers 'x y', found '" + line + "'", path.string(), no);
      v_.emplace_back(x, y);
    }
  }

  void check(const std::string& where) {
    const std::size_t n = v_.size();
    if (n < 3) throw FatalError("polygon " + where + ": " + std::to_string(n) + " vertices, at least 3 needed");
    Vec2 lo = v_[0], hi = v_[0];
    for (std::size_t i = 0; i < n; ++i) {
      if (!v_[i].allFinite()) throw FatalError("polygon " + where + ": vertex " + std::to_string(i) + " is not finite");
      lo = lo.cwiseMin(v_[i]);
      hi = hi.cwiseMax(v_[i]);
    }
    box_ = {Vec3(lo.x(), lo.y(), 0), Vec3(hi.x(), hi.y(), 0)};
    const auto vertex = [&](std::size_t i) {
      std::ostringstream s;
      s << "vertex " << i << " (" << v_[i].x() << ' ' << v_[i].y() << ")";
      return s.str();
    };
    for (std::size_t i = 0; i < n; ++i)
      if (v_[i] == v_[(i + 1) % n])
        throw FatalError("polygon " + where + ": " + vertex(i) + " is repeated: the edge to the next has no length");
    // Edges that are not neighbours must not meet; neighbours meet only at their shared vertex.
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 &a = v_[i], &b = v_[(i + 1) % n];
      for (std::size_t j = i + 1; j < n; ++j) {
        const std::size_t jn = (j + 1) % n;
        const Vec2 &c = v_[j], &d = v_[jn];
        // Neighbours meet beyond their shared vertex only where one folds back on the other.
        const bool neighbours = j == i + 1 || jn == i;
        const bool meet =
            neighbours ? cross(b - a, d - c) == 0 && (d - c).dot(b - a) < 0 : segmentsIntersect(a, b, c, d);
        if (meet)
          throw FatalError("polygon " + where + ": the edge from " + vertex(i) + " meets the edge from " + vertex(j) +
                           ": the polyline must not cross itself");
      }
    }
    scalar twice = 0;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) twice += cross(v_[j], v_[i]);
    area_ = 0.5 * std::abs(twice);
    if (!(area_ > 0)) throw FatalError("polygon " + where + ": it encloses no area");
  }

  std::vector<Vec2> v_;
  BoundBox box_;
  scalar area_ = 0;
};

}  // namespace

SPUME_REGISTER(Solid, Polygon, "polygon", "2D: a closed simple polyline, its vertices listed or in a file")

}  // namespace Spume
