#pragma once
// A closed, consistently oriented triangulated surface and its signed
// distance: what the `stl` solid is. Read from STL with VTK's vtkSTLReader
// (coincident vertices merged); the closest triangle to a point is found
// with CGAL's AABB tree.
//
// The sign comes from the angle-weighted pseudo-normal of the surface
// feature (face, edge or vertex) that holds the closest point: x is outside
// iff (x - closest) . n >= 0. For a closed, consistently oriented, manifold
// surface this is exact (Baerentzen & Aanaes, "Signed distance computation
// using the angle weighted pseudonormal", IEEE TVCG 11(3), 2005), with no
// ray casting and so no trouble with rays that graze an edge.
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "geometry/Solid.hpp"

namespace Spume {

class TriangleSurface {
 public:
  using Triangle = std::array<long, 3>;

  // The surface of an STL file (ASCII or binary), each vertex mapped by
  // `map`. A file that is not STL, or whose surface fails check(), is a
  // FatalError naming the file (and the first bad triangle or edge).
  static TriangleSurface readStl(const std::filesystem::path& file, const std::function<Vec3(const Vec3&)>& map);

  // Vertices and triangles (indices into points), checked: finite vertices,
  // no degenerate triangle, every edge shared by exactly two triangles that
  // run along it in opposite directions (closed and consistently oriented).
  // A surface wound inward (negative volume) is turned round with a warning.
  // Errors name `source`.
  TriangleSurface(std::vector<Vec3> points, std::vector<Triangle> triangles, std::string source);
  TriangleSurface(TriangleSurface&&) noexcept;
  ~TriangleSurface();

  // Safe to call from many threads.
  scalar signedDistance(const Vec3& x) const;
  // Exact where the distance is below `band`; elsewhere -max(band, DBL_MIN)
  // inside, +max(band, DBL_MIN) outside (the sign by ray casting: far points cost O(log n), not the
  // closest-point search over the many nearly equidistant triangles).
  scalar signedDistance(const Vec3& x, scalar band) const;
  bool inside(const Vec3& x) const;
  BoundBox bounds() const { return box_; }
  scalar volume() const { return volume_; }
  std::size_t triangles() const { return tri_.size(); }

 private:
  void check();
  void buildNormals();
  void buildSearch();

  std::string source_;
  std::vector<Vec3> x_;
  std::vector<Triangle> tri_;
  std::vector<Vec3> faceNormal_;    // unit
  std::vector<Vec3> edgeNormal_;    // 3 per triangle: edges (0,1), (1,2), (2,0); sum of the two faces
  std::vector<Vec3> vertexNormal_;  // angle-weighted sum of the faces around the vertex
  BoundBox box_;
  scalar volume_ = 0;
  struct Search;  // CGAL's AABB tree
  std::unique_ptr<Search> search_;
};

}  // namespace Spume
