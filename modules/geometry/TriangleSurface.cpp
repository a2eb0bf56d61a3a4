#include "TriangleSurface.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "core/error.hpp"

namespace Spume {

namespace fs = std::filesystem;

namespace {

std::string text(const Vec3& v) {
  std::ostringstream s;
  s << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ')';
  return s.str();
}

// The closest point to p on triangle abc and the feature holding it:
// 0 the face, 1..3 the edges ab, bc, ca, 4..6 the vertices a, b, c. By the
// Voronoi regions of the triangle (Ericson, Real-Time Collision Detection,
// 2005, section 5.1.5).
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int& feature) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const scalar d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return feature = 4, a;
  const Vec3 bp = p - b;
  const scalar d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return feature = 5, b;
  const scalar vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return feature = 1, a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const scalar d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return feature = 6, c;
  const scalar vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return feature = 3, a + d2 / (d2 - d6) * ac;
  const scalar va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return feature = 2, b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const scalar denom = 1 / (va + vb + vc);
  return feature = 0, a + ab * (vb * denom) + ac * (vc * denom);
}

// Binary STL: an 80-byte header, a 32-bit little-endian triangle count, 50
// bytes per triangle. A file of exactly that size is binary; anything else
// must be ASCII text starting with "solid".
void checkStlFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FatalError("stl: cannot open '" + file.string() + "'");
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec || fs::is_directory(file)) throw FatalError("stl: '" + file.string() + "' is not a readable file");
  unsigned char head[84] = {};
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got == 84) {
    const std::uint64_t n = head[80] | head[81] << 8 | head[82] << 16 | static_cast<std::uint64_t>(head[83]) << 24;
    if (84 + 50 * n == size) {
      if (n == 0) throw FatalError("stl: '" + file.string() + "' holds no triangle");
      return;
    }
  }
  // Text: the first word is "solid" and no byte is a control character but white space.
  std::size_t i = 0;
  while (i < got && std::isspace(head[i])) ++i;
  const bool solid = got - i >= 5 && std::memcmp(head + i, "solid", 5) == 0;
  in.clear();
  in.seekg(0);
  bool textual = solid;
  for (char ch; textual && in.get(ch);) {
    const auto u = static_cast<unsigned char>(ch);
    textual = u >= 32 || u == '\n' || u == '\r' || u == '\t' || u == '\f' || u == '\v';
  }
  if (!textual) {
    std::ostringstream msg;
    msg << "stl: '" << file.string() << "' is not an STL file: not ASCII STL (text starting with 'solid'), and not "
        << "binary STL (" << size << " bytes";
    if (got == 84)
      msg << ", where the " << (head[80] | head[81] << 8 | head[82] << 16 | static_cast<std::uint64_t>(head[83]) << 24)
          << " triangles of its header need 84 + 50 x that";
    msg << ")";
    throw FatalError(msg.str());
  }
}

}  // namespace

// CGAL's AABB tree of the triangles (the closest one to a point; whether
// any lies in a box) and its point-in-solid test (ray casting through the
// surface mesh's own tree, random rays again where one grazes an edge).
// Both safe to query from many threads once built.
struct TriangleSurface::Search {
  using Kernel = CGAL::Simple_cartesian<double>;
  using Triangle3 = Kernel::Triangle_3;
  using Iterator = std::vector<Triangle3>::const_iterator;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, Iterator>>>;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  std::vector<Triangle3> triangles;
  Tree tree;
  Mesh mesh;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, Kernel>> side;
};

TriangleSurface TriangleSurface::readStl(const fs::path& file, const std::function<Vec3(const Vec3&)>& map) {
  checkStlFile(file);
  auto reader = vtkSmartPointer<vtkSTLReader>::New();
  reader->SetFileName(file.c_str());
  reader->MergingOn();
  // VTK reports through events; catch the first message instead of printing it.
  std::string vtkMessage;
  auto catcher = vtkSmartPointer<vtkCallbackCommand>::New();
  catcher->SetClientData(&vtkMessage);
  catcher->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    auto& m = *static_cast<std::string*>(client);
    if (m.empty() && call) m = static_cast<const char*>(call);
  });
  reader->AddObserver(vtkCommand::ErrorEvent, catcher);
  reader->AddObserver(vtkCommand::WarningEvent, catcher);
  const int display = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();  // the pipeline's own "returned failure" line
  reader->Update();
  vtkObject::SetGlobalWarningDisplay(display);
  vtkPolyData* poly = reader->GetOutput();
  if (!vtkMessage.empty() || !poly || poly->GetNumberOfPolys() == 0) {
    while (!vtkMessage.empty() && std::isspace(static_cast<unsigned char>(vtkMessage.back()))) vtkMessage.pop_back();
    throw FatalError("stl: cannot read '" + file.string() + "' as STL" +
                     (vtkMessage.empty() ? std::string(": it holds no triangle") : ": " + vtkMessage));
  }
  std::vector<Vec3> x(static_cast<std::size_t>(poly->GetNumberOfPoints()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    double p[3];
    poly->GetPoint(static_cast<vtkIdType>(i), p);
    x[i] = map(Vec3(p[0], p[1], p[2]));
  }
  std::vector<Triangle> tri;
  tri.reserve(static_cast<std::size_t>(poly->GetNumberOfPolys()));
  vtkCellArray* polys = poly->GetPolys();
  vtkIdType npts;
  const vtkIdType* pts;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);) {
    if (npts != 3) throw FatalError("stl: '" + file.string() + "' has a facet that is not a triangle");
    tri.push_back({pts[0], pts[1], pts[2]});
  }
  return TriangleSurface(std::move(x), std::move(tri), file.string());
}

TriangleSurface::TriangleSurface(std::vector<Vec3> points, std::vector<Triangle> triangles, std::string source)
    : source_(std::move(source)), x_(std::move(points)), tri_(std::move(triangles)) {
  check();
  buildNormals();
  buildSearch();
}

TriangleSurface::TriangleSurface(TriangleSurface&&) noexcept = default;
TriangleSurface::~TriangleSurface() = default;

void TriangleSurface::check() {
  const auto fail = [&](const std::string& what) { throw FatalError("stl: '" + source_ + "': " + what); };
  const auto triangle = [&](std::size_t t) {
    return "triangle " + std::to_string(t) + " " + text(x_[tri_[t][0]]) + " " + text(x_[tri_[t][1]]) + " " +
           text(x_[tri_[t][2]]);
  };
  if (tri_.empty()) fail("no triangle");
  box_.min = box_.max = x_[0];
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (!x_[i].allFinite()) fail("vertex " + std::to_string(i) + " is not finite: " + text(x_[i]));
    box_.min = box_.min.cwiseMin(x_[i]);
    box_.max = box_.max.cwiseMax(x_[i]);
  }
  for (const Triangle& t : tri_)
    for (long v : t)
      if (v < 0 || static_cast<std::size_t>(v) >= x_.size()) fail("a triangle names a vertex that does not exist");
  // Degenerate: an area below 1e-12 of the bounding box's squared diagonal (no normal to take the sign from).
  const scalar minArea = 1e-12 * (box_.max - box_.min).squaredNorm();
  for (std::size_t t = 0; t < tri_.size(); ++t) {
    const scalar area = 0.5 * (x_[tri_[t][1]] - x_[tri_[t][0]]).cross(x_[tri_[t][2]] - x_[tri_[t][0]]).norm();
    if (!(area > minArea)) {
      std::ostringstream a;
      a << area;
      fail(triangle(t) + " is degenerate (area " + a.str() + ")");
    }
  }
  // Each directed edge once; its reverse once, in another triangle.
  const auto key = [](long a, long b) { return static_cast<std::uint64_t>(a) << 32 | static_cast<std::uint64_t>(b); };
  std::unordered_map<std::uint64_t, std::size_t> owner;
  owner.reserve(3 * tri_.size());
  for (std::size_t t = 0; t < tri_.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const long a = tri_[t][e], b = tri_[t][(e + 1) % 3];
      const auto [it, fresh] = owner.emplace(key(a, b), t);
      if (!fresh)
        fail("the edge " + text(x_[a]) + " - " + text(x_[b]) + " runs the same way in triangle " +
             std::to_string(it->second) + " and " + triangle(t) +
             ": inconsistent orientation (or more than two triangles on one edge)");
    }
  for (std::size_t t = 0; t < tri_.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const long a = tri_[t][e], b = tri_[t][(e + 1) % 3];
      if (!owner.count(key(b, a)))
        fail("open surface: the edge " + text(x_[a]) + " - " + text(x_[b]) + " of " + triangle(t) +
             " belongs to no other triangle (a closed surface is needed)");
    }
  // Divergence theorem about the box centre (less round-off than about 0).
  const Vec3 o = 0.5 * (box_.min + box_.max);
  scalar six = 0;
  for (const Triangle& t : tri_) six += (x_[t[0]] - o).dot((x_[t[1]] - o).cross(x_[t[2]] - o));
  volume_ = six / 6;
  if (volume_ < 0) {
    warning("stl '" + source_ + "': the triangles are wound inward (negative volume); turned round");
    for (Triangle& t : tri_) std::swap(t[1], t[2]);
    volume_ = -volume_;
  }
}

void TriangleSurface::buildNormals() {
  const std::size_t nt = tri_.size();
  faceNormal_.resize(nt);
  vertexNormal_.assign(x_.size(), Vec3::Zero());
  for (std::size_t t = 0; t < nt; ++t) {
    const Vec3 &a = x_[tri_[t][0]], &b = x_[tri_[t][1]], &c = x_[tri_[t][2]];
    faceNormal_[t] = (b - a).cross(c - a).normalized();
    for (int k = 0; k < 3; ++k) {
      const Vec3 u = (x_[tri_[t][(k + 1) % 3]] - x_[tri_[t][k]]).normalized();
      const Vec3 v = (x_[tri_[t][(k + 2) % 3]] - x_[tri_[t][k]]).normalized();
      vertexNormal_[tri_[t][k]] += std::acos(std::clamp(u.dot(v), -1.0, 1.0)) * faceNormal_[t];
    }
  }
  std::unordered_map<std::uint64_t, std::size_t> owner;
  owner.reserve(3 * nt);
  const auto key = [](long a, long b) { return static_cast<std::uint64_t>(a) << 32 | static_cast<std::uint64_t>(b); };
  for (std::size_t t = 0; t < nt; ++t)
    for (int e = 0; e < 3; ++e) owner[key(tri_[t][e], tri_[t][(e + 1) % 3])] = t;
  edgeNormal_.resize(3 * nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int e = 0; e < 3; ++e)
      edgeNormal_[3 * t + e] = faceNormal_[t] + faceNormal_[owner.at(key(tri_[t][(e + 1) % 3], tri_[t][e]))];
}

void TriangleSurface::buildSearch() {
  search_ = std::make_unique<Search>();
  const auto point = [&](long v) { return Search::Kernel::Point_3(x_[v].x(), x_[v].y(), x_[v].z()); };
  search_->triangles.reserve(tri_.size());
  for (const Triangle& t : tri_) search_->triangles.emplace_back(point(t[0]), point(t[1]), point(t[2]));
  search_->tree.rebuild(search_->triangles.begin(), search_->triangles.end());
  // Built now, not lazily by the first (possibly concurrent) query.
  search_->tree.accelerate_distance_queries();
  auto& mesh = search_->mesh;
  std::vector<Search::Mesh::Vertex_index> v;
  v.reserve(x_.size());
  for (std::size_t i = 0; i < x_.size(); ++i) v.push_back(mesh.add_vertex(point(static_cast<long>(i))));
  for (std::size_t t = 0; t < tri_.size(); ++t)
    if (mesh.add_face(v[tri_[t][0]], v[tri_[t][1]], v[tri_[t][2]]) == Search::Mesh::null_face())
      throw FatalError("stl: '" + source_ + "': triangle " + std::to_string(t) +
                       " makes the surface non-manifold (two sheets touching at a vertex?)");
  search_->side = std::make_unique<CGAL::Side_of_triangle_mesh<Search::Mesh, Search::Kernel>>(mesh);
  (*search_->side)(Search::Kernel::Point_3(box_.min.x(), box_.min.y(), box_.min.z()));  // builds its tree
}

bool TriangleSurface::inside(const Vec3& x) const {
  return (*search_->side)(Search::Kernel::Point_3(x.x(), x.y(), x.z())) == CGAL::ON_BOUNDED_SIDE;
}

scalar TriangleSurface::signedDistance(const Vec3& x, scalar band) const {
  const scalar far = std::max(band, std::numeric_limits<scalar>::min());
  if (band > 0) {
    // No triangle in the cube around x: none in the ball of radius band either.
    const CGAL::Bbox_3 near(x.x() - band, x.y() - band, x.z() - band, x.x() + band, x.y() + band, x.z() + band);
    if (search_->tree.do_intersect(near)) {
      const scalar d = signedDistance(x);
      return std::abs(d) < band ? d : std::copysign(far, d);
    }
  }
  return inside(x) ? -far : far;
}

scalar TriangleSurface::signedDistance(const Vec3& x) const {
  const auto hit = search_->tree.closest_point_and_primitive(Search::Kernel::Point_3(x.x(), x.y(), x.z()));
  const auto t = static_cast<std::size_t>(hit.second - search_->triangles.begin());
  int feature;
  const Vec3 c = closestOnTriangle(x, x_[tri_[t][0]], x_[tri_[t][1]], x_[tri_[t][2]], feature);
  const Vec3& n = feature == 0   ? faceNormal_[t]
                  : feature <= 3 ? edgeNormal_[3 * t + (feature - 1)]
                                 : vertexNormal_[tri_[t][feature - 4]];
  const scalar d = (x - c).norm();
  return (x - c).dot(n) >= 0 ? d : -d;
}

}  // namespace Spume
