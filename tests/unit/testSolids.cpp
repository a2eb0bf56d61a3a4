// The solids of libgeometry.so against exact signed distances: the analytic
// box, sphere and cylinder at points of every Voronoi region; a polygon and
// an STL box against the box solid (both exact, so equal to round-off); an
// STL sphere against the sphere within its faceting; the checks of a broken
// STL and polygon; and the distance grid, exact for a plane.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "StlFiles.hpp"
#include "core/error.hpp"
#include "dictionary/Dictionary.hpp"
#include "geometry/SignedDistanceGrid.hpp"
#include "geometry/Solid.hpp"

using namespace Spume;
using namespace Spume::test;
namespace fs = std::filesystem;

namespace {

class Solids : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { setenv("SPUME_PLUGIN_PATH", SPUME_BINARY_DIR "/lib/spume", 1); }
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("spumeSolids_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::unique_ptr<Solid> solid(const std::string& text, int dim = 3) {
    dicts_.push_back(std::make_unique<Dictionary>(Dictionary::fromString(text, "solidDict")));
    return Solid::New(*dicts_.back(), GeometrySource{dim, dir_});
  }
  // The message of the error making the solid gives ("" and a failure if none).
  std::string failure(const std::string& text, int dim = 3) {
    try {
      solid(text, dim);
    } catch (const FatalError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for: " << text;
    return "";
  }
  static std::vector<Vec3> randomPoints(const Vec3& lo, const Vec3& hi, int n, int dim = 3) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vec3> x(n);
    for (auto& p : x) {
      for (int k = 0; k < 3; ++k) p[k] = lo[k] + u(rng) * (hi[k] - lo[k]);
      if (dim == 2) p.z() = 0;
    }
    return x;
  }

  fs::path dir_;
  std::vector<std::unique_ptr<Dictionary>> dicts_;
};

}  // namespace

TEST_F(Solids, BoxIsExactInsideAtFacesEdgesAndCorners) {
  auto b = solid("type box; min (0 0 0); max (2 1 4);");
  EXPECT_DOUBLE_EQ(b->signedDistance({1, 0.5, 2}), -0.5);          // centre: the nearest faces are y = 0, 1
  EXPECT_DOUBLE_EQ(b->signedDistance({0.1, 0.5, 2}), -0.1);        // near x = 0
  EXPECT_DOUBLE_EQ(b->signedDistance({3, 0.5, 2}), 1);             // beyond a face
  EXPECT_DOUBLE_EQ(b->signedDistance({3, 2, 2}), std::sqrt(2.0));  // beyond an edge
  EXPECT_DOUBLE_EQ(b->signedDistance({-1, -2, 6}), 3);             // beyond a corner: (1, 2, 2)
  EXPECT_DOUBLE_EQ(*b->volume(), 8);
  auto r = solid("type box; min (0 0 5); max (2 1 -5);", 2);  // z unused in 2D
  EXPECT_DOUBLE_EQ(r->signedDistance({3, 2, 100}), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(*r->volume(), 2);
  EXPECT_NE(failure("type box; min (0 0 0); max (1 0 1);").find("max must exceed min"), std::string::npos);
}

TEST_F(Solids, SphereAndCylinderAreExact) {
  auto s = solid("type sphere; centre (1 2 3); radius 0.5;");
  EXPECT_DOUBLE_EQ(s->signedDistance({1, 2, 3}), -0.5);
  EXPECT_DOUBLE_EQ(s->signedDistance({1, 2 + 3, 3 + 4}), 4.5);
  EXPECT_NEAR(*s->volume(), 4.0 / 3 * std::numbers::pi / 8, 1e-15);
  auto disc = solid("type sphere; centre (0 0 9); radius 1;", 2);
  EXPECT_DOUBLE_EQ(disc->signedDistance({3, 4, -7}), 4);
  EXPECT_DOUBLE_EQ(*disc->volume(), std::numbers::pi);

  // Axis along (1 1 0)/sqrt2 from the origin, length 2 sqrt2, radius 1.
  auto c = solid("type cylinder; point1 (0 0 0); point2 (2 2 0); radius 1;");
  const Vec3 a = Vec3(1, 1, 0).normalized(), n = Vec3(0, 0, 1);
  const scalar L = 2 * std::sqrt(2.0);
  EXPECT_NEAR(c->signedDistance(0.5 * L * a), -1, 1e-14);               // on the axis, mid-length: the mantle
  EXPECT_NEAR(c->signedDistance(0.2 * a), -0.2, 1e-14);                 // near cap 1
  EXPECT_NEAR(c->signedDistance(0.5 * L * a + 3 * n), 2, 1e-14);        // beyond the mantle
  EXPECT_NEAR(c->signedDistance((L + 0.7) * a + 0.5 * n), 0.7, 1e-14);  // beyond cap 2, within the radius
  EXPECT_NEAR(c->signedDistance(-3 * a + 5 * n), 5, 1e-14);             // beyond the rim: (3, 4)
  EXPECT_NEAR(*c->volume(), std::numbers::pi * L, 1e-13);
  const BoundBox bb = c->bounds();
  EXPECT_NEAR(bb.max.x(), 2 + std::sqrt(0.5), 1e-14);
  EXPECT_NEAR(bb.max.z(), 1, 1e-14);
  auto c2 = solid("type cylinder; point1 (1 1 0); radius 0.5;", 2);
  EXPECT_DOUBLE_EQ(c2->signedDistance({1, 3, 0}), 1.5);
}

TEST_F(Solids, PolygonEqualsTheBoxItDraws) {
  auto box = solid("type box; min (-1 0 0); max (2 1 0);", 2);
  // Clockwise, the first vertex repeated at the end.
  auto poly = solid("type polygon; points ((-1 0 0) (-1 1 0) (2 1 0) (2 0 0) (-1 0 0));", 2);
  for (const Vec3& x : randomPoints({-3, -2, 0}, {4, 3, 0}, 2000, 2))
    EXPECT_NEAR(poly->signedDistance(x), box->signedDistance(x), 1e-12) << x.transpose();
  EXPECT_DOUBLE_EQ(*poly->volume(), 3);
  // An L: the notch's corner (1 1) is outside and concave.
  std::ofstream(dir_ / "L.dat") << "# an L\n0 0\n2 0\n2 1\n1 1\n1 2\n0 2\n";
  auto l = solid("type polygon; file \"L.dat\";", 2);
  EXPECT_DOUBLE_EQ(*l->volume(), 3);
  EXPECT_NEAR(l->signedDistance({1.5, 1.5, 0}), 0.5, 1e-14);
  EXPECT_NEAR(l->signedDistance({1.2, 1.6, 0}), 0.2, 1e-14);
  EXPECT_NEAR(l->signedDistance({0.9, 0.9, 0}), -std::sqrt(0.02), 1e-14);  // the notch's corner is nearest
}

TEST_F(Solids, BrokenPolygonsAreNamed) {
  EXPECT_NE(failure("type polygon; points ((0 0 0) (1 1 0) (1 0 0) (0 1 0));", 2).find("must not cross itself"),
            std::string::npos);
  EXPECT_NE(failure("type polygon; points ((0 0 0) (1 0 0) (1 0 0) (0 1 0));", 2).find("vertex 1 (1 0) is repeated"),
            std::string::npos);
  EXPECT_NE(failure("type polygon; points ((0 0 0) (1 0 0));", 2).find("at least 3"), std::string::npos);
  std::ofstream(dir_ / "bad.dat") << "0 0\n1 0\n1 x\n";
  try {
    solid("type polygon; file \"bad.dat\";", 2);
    ADD_FAILURE() << "no error for a bad vertex line";
  } catch (const FatalIOError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.file().find("bad.dat"), std::string::npos);
  }
  EXPECT_NE(failure("type polygon; points ((0 0 0) (1 0 0) (0 1 0));", 3).find("2D solid"), std::string::npos);
}

// Both exact: the STL's pseudo-normals must give the box's sign at every face, edge and corner.
TEST_F(Solids, StlBoxEqualsTheBoxSolidAsciiAndBinary) {
  const Vec3 lo(0.25, -0.5, 1), hi(1.5, 0.75, 2);
  writeAsciiStl(dir_ / "box.stl", boxFacets(lo, hi));
  writeBinaryStl(dir_ / "boxb.stl", boxFacets(lo, hi));
  auto box = solid("type box; min (0.25 -0.5 1); max (1.5 0.75 2);");
  for (const char* file : {"box.stl", "boxb.stl"}) {
    auto stl = solid(std::string("type stl; file \"") + file + "\";");
    EXPECT_NEAR(*stl->volume(), *box->volume(), 1e-12) << file;
    const auto x = randomPoints({-1, -2, 0}, {3, 2, 3}, 4000);
    std::vector<scalar> d;
    stl->signedDistances(x, d);  // the batch, over the threads
    for (std::size_t i = 0; i < x.size(); ++i) {
      ASSERT_NEAR(d[i], box->signedDistance(x[i]), 1e-12) << file << " at " << x[i].transpose();
      ASSERT_EQ(d[i], stl->signedDistance(x[i]));
    }
    // Within a band exact, beyond it the sign (by ray casting) times the band; band 0: the sign.
    for (const scalar band : {0.3, 0.0}) {
      std::vector<scalar> db;
      stl->signedDistances(x, db, band);
      for (std::size_t i = 0; i < x.size(); ++i) {
        const scalar e = box->signedDistance(x[i]);
        if (std::abs(e) < band)
          ASSERT_NEAR(db[i], e, 1e-12) << x[i].transpose();
        else
          ASSERT_EQ(db[i], std::copysign(std::max(band, std::numeric_limits<scalar>::min()), e)) << x[i].transpose();
      }
    }
  }
}

TEST_F(Solids, StlIsPlacedByScaleRotationAndTranslation) {
  // A box in mm, [0, 1000] x [0, 500] x [0, 200], turned 90 degrees about z and moved by (1 0 0).
  writeBinaryStl(dir_ / "mm.stl", boxFacets({0, 0, 0}, {1000, 500, 200}));
  auto stl =
      solid("type stl; file \"mm.stl\"; scale 0.001; rotationAxis (0 0 1); rotationAngle 90; translate (1 0 0);");
  const BoundBox b = stl->bounds();
  EXPECT_NEAR(b.min.x(), 0.5, 1e-12);
  EXPECT_NEAR(b.max.x(), 1, 1e-12);
  EXPECT_NEAR(b.max.y(), 1, 1e-12);
  EXPECT_NEAR(b.max.z(), 0.2, 1e-12);
  EXPECT_NEAR(*stl->volume(), 0.1, 1e-12);
  EXPECT_NEAR(stl->signedDistance({0.75, 0.5, 0.1}), -0.1, 1e-12);
}

TEST_F(Solids, StlSphereWithinItsFaceting) {
  const scalar r = 0.5;
  const auto facets = sphereFacets({0, 0, 0}, r, 4);  // 5120 triangles
  writeBinaryStl(dir_ / "sphere.stl", facets);
  auto stl = solid("type stl; file \"sphere.stl\";");
  auto exact = solid("type sphere; centre (0 0 0); radius 0.5;");
  // The polyhedron holds the ball of its smallest facet-plane distance: r - sag.
  scalar sag = 0;
  for (const auto& f : facets)
    sag = std::max(sag, r - std::abs((f[1] - f[0]).cross(f[2] - f[0]).normalized().dot(f[0])));
  sag += 1e-6;  // the binary file's float vertices
  for (const Vec3& x : randomPoints({-1, -1, -1}, {1, 1, 1}, 3000)) {
    const scalar d = stl->signedDistance(x), e = exact->signedDistance(x);
    ASSERT_GE(d, e - 1e-6) << x.transpose();
    ASSERT_LE(d, e + sag) << x.transpose();
  }
  EXPECT_NEAR(*stl->volume() / *exact->volume(), 1, 0.01);
}

// The distance grid a distance-function wall is built on, from STL files: within the grid
// spacing's interpolation error of the exact distance to the box and the sphere the files
// draw (a box: exact faces, so within 1e-6 away from its edges' O(h) cells; a sphere: within its
// faceting plus O(h^2 / R)).
TEST_F(Solids, DistanceGridOfAnStlBoxAndSphereIsTheExactDistance) {
  writeAsciiStl(dir_ / "box.stl", boxFacets({0, 0, 0}, {0.4, 0.3, 0.2}));
  const auto facets = sphereFacets({0, 0, 0}, 0.5, 4);
  writeBinaryStl(dir_ / "sphere.stl", facets);
  const scalar h = 0.02;
  auto box = solid("type stl; file \"box.stl\";");
  auto boxExact = solid("type box; min (0 0 0); max (0.4 0.3 0.2);");
  const SignedDistanceGrid gb(*box, {Vec3(-0.1, -0.1, -0.1), Vec3(0.5, 0.4, 0.3)}, h, 3);
  scalar worstBox = 0;
  for (const Vec3& x : randomPoints({-0.08, -0.08, -0.08}, {0.48, 0.38, 0.28}, 4000)) {
    const scalar e = boxExact->signedDistance(x);
    // Multilinear within a cell is exact where one face is nearest over the whole cell; near an
    // edge or a corner (and on the medial planes inside) the kink costs up to about h.
    EXPECT_NEAR(gb.value(x), e, h) << x.transpose();
    worstBox = std::max(worstBox, std::abs(gb.value(x) - e));
  }
  auto sphere = solid("type stl; file \"sphere.stl\";");
  auto sphereExact = solid("type sphere; centre (0 0 0); radius 0.5;");
  scalar sag = 0;
  for (const auto& f : facets)
    sag = std::max(sag, 0.5 - std::abs((f[1] - f[0]).cross(f[2] - f[0]).normalized().dot(f[0])));
  const SignedDistanceGrid gs(*sphere, {Vec3(-0.7, -0.7, -0.7), Vec3(0.7, 0.7, 0.7)}, h, 3);
  scalar worstSphere = 0;
  for (const Vec3& x : randomPoints({-0.65, -0.65, -0.65}, {0.65, 0.65, 0.65}, 4000)) {
    if (x.norm() < 0.25) continue;  // the centre, where every direction is nearest (a kink)
    const scalar e = sphereExact->signedDistance(x);
    EXPECT_NEAR(gs.value(x), e, sag + h * h / 0.25 + 1e-6) << x.transpose();
    if (std::abs(e) < 0.05) worstSphere = std::max(worstSphere, std::abs(gs.value(x) - e));
  }
  std::cout << "distance grid h = " << h << ": box within " << worstBox << " m, sphere within " << worstSphere
            << " m of the exact distance near its surface (faceting " << sag << " m)\n";
}

TEST_F(Solids, InwardWoundStlIsTurnedRound) {
  auto facets = boxFacets({0, 0, 0}, {1, 1, 1});
  for (auto& f : facets) std::swap(f[1], f[2]);
  writeAsciiStl(dir_ / "inward.stl", facets);
  auto stl = solid("type stl; file \"inward.stl\";");
  EXPECT_NEAR(*stl->volume(), 1, 1e-12);
  EXPECT_NEAR(stl->signedDistance({0.5, 0.5, 0.5}), -0.5, 1e-12);
}

TEST_F(Solids, BrokenStlNamesTheFileAndTheFirstBadTriangleOrEdge) {
  auto facets = boxFacets({0, 0, 0}, {1, 1, 1});
  auto open = facets;
  open.pop_back();
  writeAsciiStl(dir_ / "open.stl", open);
  std::string m = failure("type stl; file \"open.stl\";");
  EXPECT_NE(m.find("open.stl"), std::string::npos) << m;
  EXPECT_NE(m.find("open surface"), std::string::npos) << m;

  auto flipped = facets;
  std::swap(flipped[3][1], flipped[3][2]);
  writeAsciiStl(dir_ / "flipped.stl", flipped);
  m = failure("type stl; file \"flipped.stl\";");
  EXPECT_NE(m.find("inconsistent orientation"), std::string::npos) << m;

  auto degenerate = facets;
  degenerate.push_back({Vec3(0, 0, 0), Vec3(0.5, 0.5, 0.5), Vec3(1, 1, 1)});  // collinear
  writeAsciiStl(dir_ / "degenerate.stl", degenerate);
  m = failure("type stl; file \"degenerate.stl\";");
  EXPECT_NE(m.find("triangle 12 (0 0 0) (0.5 0.5 0.5) (1 1 1) is degenerate"), std::string::npos) << m;

  std::ofstream(dir_ / "text.stl") << "FoamFile { version 2.0; }\n";
  m = failure("type stl; file \"text.stl\";");
  EXPECT_NE(m.find("is not an STL file"), std::string::npos) << m;

  writeBinaryStl(dir_ / "short.stl", facets);
  fs::resize_file(dir_ / "short.stl", 84 + 50 * 11 + 20);
  m = failure("type stl; file \"short.stl\";");
  EXPECT_NE(m.find("12 triangles of its header"), std::string::npos) << m;

  m = failure("type stl; file \"missing.stl\";");
  EXPECT_NE(m.find("cannot open"), std::string::npos) << m;
  EXPECT_NE(failure("type stl; file \"open.stl\";", 2).find("3D solid"), std::string::npos);
}

TEST_F(Solids, GridIsExactForAPlaneAndItsGradientIsTheNormal) {
  // Far from the box's edges its distance is that of the plane y = 1.
  auto b = solid("type box; min (-10 -10 -10); max (10 1 10);");
  const SignedDistanceGrid g(*b, {Vec3(-1, -1, -1), Vec3(1, 2, 1)}, 0.1, 3);
  for (const Vec3& x : randomPoints({-0.9, -0.9, -0.9}, {0.9, 1.9, 0.9}, 500)) {
    Vec3 grad;
    EXPECT_NEAR(g.value(x, grad), x.y() - 1, 1e-6) << x.transpose();
    EXPECT_NEAR((grad - Vec3::UnitY()).norm(), 0, 1e-5);
  }
  // Beyond the grid: the border value moved away from the surface by the distance to the grid, on
  // either side (a point below the grid, inside the solid, stays inside).
  EXPECT_NEAR(g.value({0, 3, 0}), 1 + 1, 1e-6);
  EXPECT_NEAR(g.value({0, -3, 0}), -2 - 2, 1e-6);
  // In 2D a circle's distance is interpolated to O(h^2 / R).
  auto c = solid("type sphere; centre (0 0 0); radius 1;", 2);
  const SignedDistanceGrid g2(*c, {Vec3(-2, -2, 0), Vec3(2, 2, 0)}, 0.05, 2);
  for (const Vec3& x : randomPoints({-1.5, -1.5, 0}, {1.5, 1.5, 0}, 500, 2))
    if (x.norm() > 0.3) {
      EXPECT_NEAR(g2.value(x), x.norm() - 1, 0.05 * 0.05 / 0.3) << x.transpose();
    }
}
