#pragma once
// A closed solid given by its signed distance: what the regions of
// spumeGen fill and what a distance-function wall is built from. Chosen by
// `type` from libgeometry.so (modules/geometry), reading its own dictionary:
//
//   { type box; min (0 0 0); max (0.8 0.6 0.4); }
//   { type cylinder; point1 (0 0 0); point2 (0 0 1); radius 0.1; }   // 2D: a disc at point1
//   { type stl; file "constant/geometry/tank.stl"; scale 0.001; }
//
// Sign convention: negative inside the solid, positive outside, |d| the
// distance to the surface. In 2D the solid is its section in the x-y plane:
// z is ignored and every distance is measured in that plane.
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "core/types.hpp"
#include "registry/RunTimeSelectionTable.hpp"

namespace Spume {

struct BoundBox {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
};

// Where a solid's data come from: files are named relative to caseDir
// (constant/geometry/*.stl by convention).
struct GeometrySource {
  int dimension = 3;
  std::filesystem::path caseDir = ".";
};

class Solid {
 public:
  static constexpr const char* familyName = "solid";
  static constexpr const char* pluginName = "geometry";
  using Table = RunTimeSelectionTable<Solid, const Dictionary&, const GeometrySource&>;

  // Select by the `type` entry of dict; the solid reads its other entries.
  static std::unique_ptr<Solid> New(const Dictionary& dict, const GeometrySource& src);

  virtual ~Solid() = default;
  // Exact for the analytic solids; for a tessellated one, the distance to
  // its triangles (or segments).
  virtual scalar signedDistance(const Vec3& x) const = 0;
  // d[i] = signedDistance(x[i]), over both threads; a solid overrides it
  // where batches are cheaper.
  virtual void signedDistances(const std::vector<Vec3>& x, std::vector<scalar>& d) const;
  // As signedDistances, exact only where |d| < band: elsewhere d is
  // -max(band, DBL_MIN) inside and +max(band, DBL_MIN) outside (band 0:
  // the sign alone). What a region needs to fill a solid, at a fraction of
  // the cost for a tessellated one.
  virtual void signedDistances(const std::vector<Vec3>& x, std::vector<scalar>& d, scalar /*band*/) const {
    signedDistances(x, d);
  }
  // A box holding the solid (z unused in 2D).
  virtual BoundBox bounds() const = 0;
  // Volume (area in 2D); none where it is not known.
  virtual std::optional<scalar> volume() const = 0;
};

}  // namespace Spume
