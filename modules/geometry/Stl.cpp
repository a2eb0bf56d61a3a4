// A solid bounded by a closed triangulated surface from an STL file (ASCII
// or binary), placed in the scene: each vertex scaled about the origin (an
// STL in mm takes scale 0.001), rotated about rotationCentre, then
// translated. 3D only: a 2D case takes a polygon.
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "TriangleSurface.hpp"
#include "dictionary/Keyword.hpp"

namespace Spume {
namespace {

class Stl final : public Solid {
 public:
  Stl(const Dictionary& dict, const GeometrySource& src) : surface_(read(dict, src)) {}
  static std::vector<KeywordInfo> keywords() {
    return {file.info(),          scale.info(),          rotationAxis.info(),
            rotationAngle.info(), rotationCentre.info(), translate.info()};
  }

  scalar signedDistance(const Vec3& x) const override { return surface_.signedDistance(x); }
  void signedDistances(const std::vector<Vec3>& x, std::vector<scalar>& d, scalar band) const override {
    d.resize(x.size());
    const std::size_t n = x.size();
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) d[i] = surface_.signedDistance(x[i], band);
  }
  using Solid::signedDistances;
  BoundBox bounds() const override { return surface_.bounds(); }
  std::optional<scalar> volume() const override { return surface_.volume(); }

 private:
  static inline const Keyword<word> file{Keyword<word>::required("file", "-", "the STL file, relative to the case")};
  static inline const Keyword<scalar> scale{"scale", 1, "-", "factor on every coordinate (0.001 for mm)",
                                            Range::positive()};
  static inline const Keyword<Vec3> rotationAxis{"rotationAxis", Vec3::UnitZ(), "-", "axis of the rotation"};
  static inline const Keyword<scalar> rotationAngle{"rotationAngle", 0, "deg",
                                                    "angle of the rotation, right-handed about the axis"};
  static inline const Keyword<Vec3> rotationCentre{"rotationCentre", Vec3::Zero(), "m",
                                                   "point the rotation leaves in place (after scaling)"};
  static inline const Keyword<Vec3> translate{"translate", Vec3::Zero(), "m", "shift applied last"};

  static TriangleSurface read(const Dictionary& dict, const GeometrySource& src) {
    if (src.dimension != 3)
      throw FatalIOError("stl: a 3D solid, in a case of dimensions 2 (use polygon in 2D)", dict.lookupEntry("type"));
    const Entry& fileEntry = dict.lookupEntry(file.name());
    const std::filesystem::path path = src.caseDir / file.readEntry(fileEntry);
    const scalar s = scale.read(dict);
    const Vec3 axis = rotationAxis.read(dict);
    const scalar angle = rotationAngle.read(dict) * std::numbers::pi / 180;
    if (angle != 0 && !(axis.norm() > 0))
      throw FatalIOError("stl: rotationAxis has no direction", dict.lookupEntry(rotationAxis.name()));
    const Eigen::Matrix3d R =
        angle == 0 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
    const Vec3 c = rotationCentre.read(dict), t = translate.read(dict);
    try {
      return TriangleSurface::readStl(path, [&](const Vec3& x) -> Vec3 { return R * (s * x - c) + c + t; });
    } catch (const FatalIOError&) {
      throw;
    } catch (const FatalError& e) {
      // Name the dictionary line that asked for the file, too.
      throw FatalIOError(e.what(), fileEntry);
    }
  }

  TriangleSurface surface_;
};

}  // namespace

SPUME_REGISTER(Solid, Stl, "stl", "3D: the closed surface of an STL file, scaled, rotated and translated")

}  // namespace Spume
