// Regions of system/particleDict through the registry (libregions.so): the
// particle counts of fluidBox and tank against the lattice, their volumes,
// the located errors of an unknown type and of bad keywords, and spumeGen's
// report of each region.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <tuple>

#include "CaseRun.hpp"
#include "StlFiles.hpp"
#include "geometry/Region.hpp"
#include "solver/Case.hpp"

using namespace Spume;
using namespace Spume::test;

namespace {

// A case directory with a controlDict of the given dimension and water's
// physical properties, for the regions to read.
fs::path makeCase(int dim) {
  const fs::path dir =
      fs::temp_directory_path() / ("spumeRegions_" + std::to_string(getpid())) / ("case" + std::to_string(dim) + "D");
  fs::create_directories(dir / "system");
  fs::create_directories(dir / "constant");
  std::ofstream(dir / "system" / "controlDict")
      << "dimensions " << dim << ";\nendTime 1;\ndeltaT 1e-3;\nwriteInterval 1;\n";
  std::ofstream(dir / "constant" / "physicalProperties") << "rho 1000;\ng (0 -9.81 0);\n";
  return dir;
}

// Cells of spacing l0 across [a, b] (the lattice's rule, written out here).
long cells(scalar a, scalar b, scalar l0) { return static_cast<long>(std::floor((b - a) / l0 + 1e-9)); }

class Regions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { setenv("SPUME_PLUGIN_PATH", SPUME_BINARY_DIR "/lib/spume", 1); }

  // The region `name` of `particleDict` (text of system/particleDict), filled.
  std::unique_ptr<Region> fill(const Case& c, const std::string& particleDict, const std::string& name, scalar l0,
                               GeneratedParticles& g, int index = 0) {
    dicts_.push_back(std::make_unique<Dictionary>(Dictionary::fromString(particleDict, "system/particleDict")));
    auto r = Region::New(c, dicts_.back()->subDict("regions").subDict(name), name, l0);
    r->generate(index, g);
    return r;
  }
  // The FatalIOError selecting and filling the region `name` gives.
  FatalIOError failure(const Case& c, const std::string& particleDict, const std::string& name, scalar l0) {
    GeneratedParticles g;
    try {
      fill(c, particleDict, name, l0, g);
    } catch (const FatalIOError& e) {
      return e;
    }
    ADD_FAILURE() << "region '" << name << "' gave no error";
    return FatalIOError("", "", 0);
  }

  std::vector<std::unique_ptr<Dictionary>> dicts_;  // the regions keep references into them
};

// The first line of text that starts with prefix ("" if none), and its words.
std::string lineOf(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) return line;
  return "";
}
std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

}  // namespace

TEST_F(Regions, FluidBoxFillsTheLatticeAndItsVolume) {
  struct Box {
    int dim;
    Vec3 min, max;
    scalar l0;
  };
  // A box of whole cells, one that is not (the volume error shows it), and a 3D box.
  for (const Box& b :
       {Box{2, Vec3(0, 0, 0), Vec3(0.2, 0.4, 0), 0.01}, Box{2, Vec3(0.1, -0.05, 0), Vec3(0.3, 0.1, 0), 0.03},
        Box{3, Vec3(0, 0, 0), Vec3(0.1, 0.05, 0.07), 0.01}}) {
    const Case c(makeCase(b.dim));
    std::ostringstream text;
    text << "regions\n{\n  water\n  {\n    type fluidBox;\n    min (" << b.min.x() << ' ' << b.min.y() << ' '
         << b.min.z() << ");\n    max (" << b.max.x() << ' ' << b.max.y() << ' ' << b.max.z()
         << ");\n    velocity (0.5 0 0);\n    pressure hydrostatic;\n  }\n}\n";
    GeneratedParticles g;
    auto r = fill(c, text.str(), "water", b.l0, g, 3);
    const long nx = cells(b.min.x(), b.max.x(), b.l0), ny = cells(b.min.y(), b.max.y(), b.l0);
    const long nz = b.dim == 3 ? cells(b.min.z(), b.max.z(), b.l0) : 1;
    ASSERT_EQ(static_cast<long>(g.size()), nx * ny * nz) << b.dim << "D l0 = " << b.l0;
    ASSERT_EQ(g.U.size(), g.size());
    ASSERT_EQ(g.p.size(), g.size());
    ASSERT_EQ(g.region.size(), g.size());
    for (std::size_t i = 0; i < g.size(); ++i) {
      EXPECT_EQ(g.type[i], "fluid");
      EXPECT_EQ(g.region[i], 3);
      EXPECT_EQ(g.U[i], Vec3(0.5, 0, 0));
      for (int k = 0; k < b.dim; ++k) {
        EXPECT_GT(g.x[i][k], b.min[k]);
        EXPECT_LT(g.x[i][k], b.max[k]);
      }
      EXPECT_NEAR(g.p[i], 1000 * 9.81 * (b.max.y() - g.x[i].y()), 1e-8);
    }
    const Vec3 size = b.max - b.min;
    const scalar solid = b.dim == 3 ? size.x() * size.y() * size.z() : size.x() * size.y();
    ASSERT_TRUE(r->volume().has_value());
    EXPECT_NEAR(*r->volume(), solid, 1e-12 * solid);
  }
}

// A box that is not a whole number of l0 is filled to the whole cells, with a warning that says so.
TEST_F(Regions, BoxesOfPartCellsAreWarnedAbout) {
  const Case c(makeCase(2));
  GeneratedParticles g;
  testing::internal::CaptureStderr();
  fill(c, "regions\n{\n  water { type fluidBox; min (0 0 0); max (0.103 0.1 0); }\n}\n", "water", 0.01, g);
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(g.size(), 100u);
  EXPECT_NE(err.find("region 'water': the fluidBox is 0.103 m = 10.3 l0 along x, not a whole number of l0: its "
                     "particles fill 10 l0 = 0.1 m"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("line 3"), std::string::npos) << err;
  EXPECT_EQ(err.find("along y"), std::string::npos) << err;
  testing::internal::CaptureStderr();
  fill(c, "regions { tank { type tank; min (0 0 0); max (0.1 0.125 0); } }", "tank", 0.01, g);
  err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("the tank's inner space is 0.125 m = 12.5 l0 along y"), std::string::npos) << err;
  testing::internal::CaptureStderr();
  fill(c, "regions { w { type fluidBox; min (0 0 0); max (0.2 0.4 0); } }", "w", 0.01, g);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST_F(Regions, FluidBoxTakesAUniformPressureOrSaysWhatItExpected) {
  const Case c(makeCase(2));
  GeneratedParticles g;
  fill(c, "regions { water { type fluidBox; min (0 0 0); max (0.05 0.05 0); pressure 1234.5; } }", "water", 0.01, g);
  ASSERT_EQ(g.size(), 25u);
  for (scalar p : g.p) EXPECT_EQ(p, 1234.5);

  const FatalIOError e = failure(c,
                                 "regions\n{\n  water\n  {\n    type fluidBox; min (0 0 0); max (0.05 0.05 0);\n    "
                                 "pressure hydrostatc;\n  }\n}\n",
                                 "water", 0.01);
  EXPECT_NE(std::string(e.what()).find("a number or hydrostatic"), std::string::npos) << e.what();
  EXPECT_EQ(e.file(), "system/particleDict");
  EXPECT_EQ(e.line(), 6);
}

TEST_F(Regions, TankWallsMatchTheLatticeAndTheirVolume) {
  for (int dim : {2, 3}) {
    const Case c(makeCase(dim));
    const scalar l0 = 0.01;
    const long nx = 20, ny = 15, nz = dim == 3 ? 10 : 1;
    const int wall = 2, dummy = 3;
    std::ostringstream text;
    text << "regions { tank { type tank; min (0 0 0); max (" << nx * l0 << ' ' << ny * l0 << ' ' << nz * l0
         << "); wallLayers " << wall << "; dummyLayers " << dummy << "; } }";
    GeneratedParticles g;
    auto r = fill(c, text.str(), "tank", l0, g, 1);
    // Particles of a tank L layers thick around the inner space: the solid
    // block minus the inner space (open at the top).
    auto shell = [&](long L) {
      return dim == 3 ? (nx + 2 * L) * (ny + L) * (nz + 2 * L) - nx * ny * nz : (nx + 2 * L) * (ny + L) - nx * ny;
    };
    long walls = 0, dummies = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      walls += g.type[i] == "wall";
      dummies += g.type[i] == "dummy";
      EXPECT_EQ(g.region[i], 1);
      EXPECT_EQ(g.p[i], 0);
    }
    EXPECT_EQ(walls, shell(wall)) << dim << "D";
    EXPECT_EQ(dummies, shell(wall + dummy) - shell(wall)) << dim << "D";
    EXPECT_EQ(static_cast<long>(g.size()), walls + dummies);
    ASSERT_TRUE(r->volume().has_value());
    EXPECT_NEAR(*r->volume(), shell(wall + dummy) * std::pow(l0, dim), 1e-9 * *r->volume()) << dim << "D";
  }
}

TEST_F(Regions, UnknownTypeSaysWhereAndWhatWasMeant) {
  const Case c(makeCase(2));
  const FatalIOError e =
      failure(c, "regions\n{\n  water\n  {\n    type fluidBx;\n    min (0 0 0);\n    max (0.1 0.1 0);\n  }\n}\n",
              "water", 0.01);
  const std::string msg = e.what();
  EXPECT_NE(msg.find("unknown region 'fluidBx'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'fluidBox'?"), std::string::npos) << msg;
  EXPECT_NE(msg.find("registered: box cylinder fluidBox polygon sphere stl tank"), std::string::npos) << msg;
  EXPECT_EQ(e.file(), "system/particleDict");
  EXPECT_EQ(e.line(), 5);
}

TEST_F(Regions, KeywordsOutOfRangeFailAtTheirEntry) {
  const Case c(makeCase(2));
  for (const char* bad : {"wallLayers 0;", "dummyLayers -1;"}) {
    const FatalIOError e = failure(
        c,
        std::string("regions\n{\n  tank\n  {\n    type tank; min (0 0 0); max (0.1 0.1 0);\n    ") + bad + "\n  }\n}\n",
        "tank", 0.01);
    const std::string msg = e.what();
    const std::string keyword = std::string(bad).substr(0, std::string(bad).find(' '));
    EXPECT_NE(msg.find("keyword '" + keyword + "'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
    EXPECT_EQ(e.file(), "system/particleDict");
    EXPECT_EQ(e.line(), 6) << msg;
  }
  const FatalIOError nan =
      failure(c, "regions\n{\n  water\n  {\n    type fluidBox;\n    min (0 0 0);\n    max (0.1 nan 0);\n  }\n}\n",
              "water", 0.01);
  EXPECT_NE(std::string(nan.what()).find("keyword 'max'"), std::string::npos) << nan.what();
  EXPECT_EQ(nan.line(), 7);
}

TEST_F(Regions, EmptyRegionsNameThemselves) {
  const Case c(makeCase(2));
  // min > max in y, then a box thinner than one particle.
  for (const char* max : {"(0.1 -0.1 0)", "(0.1 0.005 0)"}) {
    const FatalIOError e = failure(
        c,
        std::string("regions\n{\n  water\n  {\n    type fluidBox;\n    min (0 0 0);\n    max ") + max + ";\n  }\n}\n",
        "water", 0.01);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("region 'water'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("holds no particle"), std::string::npos) << msg;
    EXPECT_EQ(e.file(), "system/particleDict");
    EXPECT_EQ(e.line(), 3);
  }
  const FatalIOError e = failure(
      c, "regions\n{\n  tank\n  {\n    type tank;\n    min (0 0 0);\n    max (-0.1 0.1 0);\n  }\n}\n", "tank", 0.01);
  EXPECT_NE(std::string(e.what()).find("region 'tank'"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), 3);
}

TEST_F(Regions, TankDefaultsAreTheDocumentedOnes) {
  const Case c(makeCase(2));
  const ModelInfo& info = Region::Table::lookup("tank");
  EXPECT_EQ(info.library, "libregions.so");
  long wall = -1, dummy = -1;
  for (const auto& k : info.keywords()) {
    if (k.name == "wallLayers") wall = std::stol(k.defaultValue);
    if (k.name == "dummyLayers") dummy = std::stol(k.defaultValue);
  }
  ASSERT_GE(wall, 1);
  ASSERT_GE(dummy, 0);
  GeneratedParticles g;
  fill(c, "regions { tank { type tank; min (0 0 0); max (0.1 0.05 0); } }", "tank", 0.01, g);
  long walls = 0;
  for (const auto& t : g.type) walls += t == "wall";
  EXPECT_EQ(walls, (10 + 2 * wall) * (5 + wall) - 10 * 5);
  EXPECT_EQ(static_cast<long>(g.size()), (10 + 2 * (wall + dummy)) * (5 + wall + dummy) - 10 * 5);
}

TEST_F(Regions, SpumeGenReportsEachRegionAndUnknownTypes) {
  const fs::path c = copyCase("falling2D", "report", "spumeRegions");
  auto r = runInCase(bin + "spumeGen", c);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // falling2D: water 0.1 x 0.1 at l0 = 0.01; a tank 0.2 x 0.15 inside, 2 + 1 layers.
  const long water = 10 * 10, tank = (20 + 2 * 3) * (15 + 3) - 20 * 15;
  EXPECT_EQ(words(lineOf(r.out, "  region water ")),
            (std::vector<std::string>{"region", "water", "fluidBox", std::to_string(water), "particles,", "volume",
                                      "error", "0", "%"}))
      << r.out;
  EXPECT_EQ(words(lineOf(r.out, "  region tank ")),
            (std::vector<std::string>{"region", "tank", "tank", std::to_string(tank), "particles,", "volume", "error",
                                      "0", "%"}))
      << r.out;
  EXPECT_NE(r.out.find("spumeGen: " + std::to_string(water + tank) + " particles"), std::string::npos) << r.out;

  const fs::path pd = c / "system" / "particleDict";
  std::string text = slurp(pd);
  const std::string from = "type        fluidBox;";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "type        fluidBx;");
  std::ofstream(pd) << text;
  fs::remove_all(c / "0");
  r = runInCase(bin + "spumeGen", c);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown region 'fluidBx'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'fluidBox'?"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("system/particleDict"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(c / "0"));
}

// Regions of solids (libgeometry.so) on the scene lattice.

std::vector<std::pair<Vec3, std::string>> sortedParticles(const GeneratedParticles& g) {
  std::vector<std::pair<Vec3, std::string>> v;
  for (std::size_t i = 0; i < g.size(); ++i) v.emplace_back(g.x[i], g.type[i]);
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
    return std::tie(a.first.z(), a.first.y(), a.first.x()) < std::tie(b.first.z(), b.first.y(), b.first.x());
  });
  return v;
}

TEST_F(Regions, BoxRegionIsTheFluidBoxOnTheSceneLattice) {
  for (int dim : {2, 3}) {
    const Case c(makeCase(dim));
    const std::string text =
        "regions { a { type fluidBox; min (0 0 0); max (0.2 0.4 0.1); pressure hydrostatic; velocity (1 0 0); }"
        "          b { type box; min (0 0 0); max (0.2 0.4 0.1); pressure hydrostatic; velocity (1 0 0); } }";
    GeneratedParticles ga, gb;
    fill(c, text, "a", 0.01, ga);
    auto r = fill(c, text, "b", 0.01, gb);
    ASSERT_EQ(ga.size(), gb.size()) << dim << "D";
    for (std::size_t i = 0; i < ga.size(); ++i) {
      ASSERT_NEAR((ga.x[i] - gb.x[i]).norm(), 0, 1e-12);
      ASSERT_NEAR(ga.p[i], gb.p[i], 1e-9);
      ASSERT_EQ(gb.U[i], Vec3(1, 0, 0));
      ASSERT_EQ(gb.type[i], "fluid");
    }
    ASSERT_TRUE(r->volume());
    EXPECT_NEAR(*r->volume(), dim == 3 ? 0.2 * 0.4 * 0.1 : 0.2 * 0.4, 1e-12);
  }
}

TEST_F(Regions, LatticeOriginShiftsTheNodesOfSolids) {
  const Case c(makeCase(2));
  GeneratedParticles g;
  fill(c, "latticeOrigin (0.003 0 0); regions { b { type box; min (0 0 0); max (0.1 0.1 0); particleType wall; } }",
       "b", 0.01, g);
  // x = 0.003 + (i + 1/2) 0.01 in [0, 0.1]: i = 0 .. 9 (0.008 .. 0.098); y = (j + 1/2) 0.01.
  ASSERT_EQ(g.size(), 100u);
  EXPECT_NEAR(g.x[0].x(), 0.008, 1e-12);
  EXPECT_NEAR(g.x[9].x(), 0.098, 1e-12);
  EXPECT_NEAR(g.x[0].y(), 0.005, 1e-12);
  EXPECT_EQ(g.type[0], "wall");
}

TEST_F(Regions, SolidsFillTheirVolume) {
  struct Shape {
    int dim;
    std::string text;
    scalar volume, tolerance;  // relative error of particles x l0^d allowed
  };
  const scalar pi = std::acos(-1.0);
  for (const Shape& s : {Shape{2, "type sphere; centre (0 0 0); radius 0.1;", pi * 0.01, 0.02},
                         Shape{3, "type sphere; centre (0 0 0); radius 0.1;", 4.0 / 3 * pi * 1e-3, 0.03},
                         Shape{3, "type cylinder; point1 (0 0 0); point2 (0.05 0.05 0.1); radius 0.05;",
                               pi * 0.0025 * std::sqrt(0.015), 0.05},
                         Shape{2, "type polygon; points ((0 0 0) (0.2 0 0) (0.1 0.1 0));", 0.01, 0.05}}) {
    const Case c(makeCase(s.dim));
    GeneratedParticles g;
    auto r = fill(c, "regions { s { " + s.text + " } }", "s", 0.005, g);
    ASSERT_TRUE(r->volume()) << s.text;
    EXPECT_NEAR(*r->volume(), s.volume, 1e-12) << s.text;
    const scalar filled = static_cast<scalar>(g.size()) * std::pow(0.005, s.dim);
    EXPECT_NEAR(filled / s.volume, 1, s.tolerance) << s.text;
  }
}

// exclude leaves out another solid's nodes: an annulus is the disc's nodes less the inner disc's,
// node for node, and has no volume of its own to report.
TEST_F(Regions, ExcludeLeavesOutAnotherSolid) {
  const Case c(makeCase(2));
  GeneratedParticles outer, inner, ring;
  fill(c, "regions { s { type cylinder; point1 (0 0 0); radius 0.04; } }", "s", 0.002, outer);
  fill(c, "regions { s { type cylinder; point1 (0 0 0); radius 0.02; } }", "s", 0.002, inner);
  auto r = fill(c,
                "regions { s { type cylinder; point1 (0 0 0); radius 0.04; "
                "exclude { type cylinder; point1 (0 0 0); radius 0.02; } } }",
                "s", 0.002, ring);
  EXPECT_EQ(ring.size(), outer.size() - inner.size());
  for (const Vec3& x : ring.x) {
    EXPECT_GT(x.norm(), 0.02);
    EXPECT_LT(x.norm(), 0.04);
  }
  EXPECT_FALSE(r->volume());
}

// One wall layer outside a box clipped at its top is the open tank of the same inner space.
TEST_F(Regions, BoxSurfaceClippedAtTheTopIsTheTank) {
  for (int dim : {2, 3}) {
    const Case c(makeCase(dim));
    const std::string text =
        "regions { t { type tank; min (0 0 0); max (0.1 0.08 0.06); wallLayers 1; dummyLayers 0; }"
        "          b { type box; min (0 0 0); max (0.1 0.08 0.06); fill surface; side outside; wallLayers 1;"
        "              dummyLayers 0; clip { min (-1 -1 -1); max (1 0.08 1); } } }";
    GeneratedParticles gt, gb;
    fill(c, text, "t", 0.01, gt);
    auto r = fill(c, text, "b", 0.01, gb);
    const auto a = sortedParticles(gt), b = sortedParticles(gb);
    ASSERT_EQ(a.size(), b.size()) << dim << "D";
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_NEAR((a[i].first - b[i].first).norm(), 0, 1e-12) << dim << "D";
      ASSERT_EQ(a[i].second, b[i].second);
    }
    EXPECT_FALSE(r->volume());  // clipped: no solid volume to compare with
  }
}

TEST_F(Regions, SurfaceLayersLieAtTheirDepth) {
  const Case c(makeCase(3));
  GeneratedParticles g;
  const scalar R = 0.1, l0 = 0.01;
  fill(c, "regions { s { type sphere; centre (0 0 0); radius 0.1; fill surface; wallLayers 2; dummyLayers 1; } }", "s",
       l0, g);
  long walls = 0, dummies = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const scalar depth = R - g.x[i].norm();
    if (g.type[i] == "wall") {
      ++walls;
      EXPECT_GT(depth, 0);
      EXPECT_LE(depth, 2 * l0 + 1e-12);
    } else {
      ++dummies;
      EXPECT_EQ(g.type[i], "dummy");
      EXPECT_GT(depth, 2 * l0 - 1e-12);
      EXPECT_LE(depth, 3 * l0 + 1e-12);
    }
  }
  // The shells' volumes over l0^3, to the lattice's few per cent.
  const scalar pi = std::acos(-1.0);
  const auto ball = [&](scalar r) { return 4.0 / 3 * pi * r * r * r / (l0 * l0 * l0); };
  EXPECT_NEAR(walls / (ball(R) - ball(R - 2 * l0)), 1, 0.05);
  EXPECT_NEAR(dummies / (ball(R - 2 * l0) - ball(R - 3 * l0)), 1, 0.08);
}

TEST_F(Regions, StlRegionFillsLikeTheBoxItDraws) {
  const fs::path dir = makeCase(3);
  fs::create_directories(dir / "constant" / "geometry");
  writeBinaryStl(dir / "constant" / "geometry" / "cube.stl", boxFacets({0, 0, 0}, {0.1, 0.05, 0.05}));
  const Case c(dir);
  const std::string text =
      "regions { s { type stl; file \"constant/geometry/cube.stl\"; fill surface; side outside; wallLayers 1; "
      "dummyLayers 1; }  b { type box; min (0 0 0); max (0.1 0.05 0.05); fill surface; side outside; wallLayers 1; "
      "dummyLayers 1; } }";
  GeneratedParticles gs, gb;
  fill(c, text, "s", 0.01, gs);
  fill(c, text, "b", 0.01, gb);
  const auto a = sortedParticles(gs), b = sortedParticles(gb);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_NEAR((a[i].first - b[i].first).norm(), 0, 1e-12);
    ASSERT_EQ(a[i].second, b[i].second);
  }
}

// A broken STL stops spumeGen naming the file, the dictionary line and the first bad edge; nothing is written.
TEST_F(Regions, SpumeGenRefusesABrokenStl) {
  const fs::path dir = makeCase(3);
  fs::create_directories(dir / "constant" / "geometry");
  auto facets = boxFacets({0, 0, 0}, {0.1, 0.1, 0.1});
  facets.erase(facets.begin() + 5);
  writeAsciiStl(dir / "constant" / "geometry" / "open.stl", facets);
  std::ofstream(dir / "system" / "particleDict")
      << "l0 0.01;\nregions\n{\n    water { type fluidBox; min (0 0 0); max (0.1 0.1 0.1); }\n"
         "    rock\n    {\n        type stl;\n        file \"constant/geometry/open.stl\";\n    }\n}\n";
  const auto r = runInCase(bin + "spumeGen", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("open.stl': open surface: the edge"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("system/particleDict, line 8"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "0"));
}

TEST_F(Regions, SolidRegionsSayWhatIsMissing) {
  const Case c(makeCase(2));
  FatalIOError e =
      failure(c, "regions\n{\n  out\n  {\n    type sphere; centre (0 0 0); radius 0.1;\n    fill outside;\n  }\n}\n",
              "out", 0.01);
  EXPECT_NE(std::string(e.what()).find("needs a clip box"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), 6);
  e = failure(c, "regions\n{\n  tiny\n  {\n    type sphere; centre (0 0 0); radius 0.001;\n  }\n}\n", "tiny", 0.01);
  EXPECT_NE(std::string(e.what()).find("region 'tiny': no lattice node"), std::string::npos) << e.what();
  e = failure(c, "regions { s { type sphere; centre (0 0 0); radius 0.1; fill inside; particleType fluids; } }", "s",
              0.01);
  EXPECT_NE(std::string(e.what()).find("particleType"), std::string::npos) << e.what();
  // spumeInfo's keywords of a shape region: its solid's and the region's.
  std::vector<std::string> names;
  for (const auto& k : Region::Table::lookup("cylinder").keywords()) names.push_back(k.name);
  for (const char* k : {"point1", "point2", "radius", "fill", "side", "wallLayers", "clip/max", "pressure"})
    EXPECT_NE(std::find(names.begin(), names.end(), k), names.end()) << k;
}

// A hydrostatic fill reads rho and g as every solver does: a g that is not
// finite stops at its line, not with NaN pressures.
TEST_F(Regions, HydrostaticPressureNeedsAFiniteGravity) {
  const fs::path dir = makeCase(2);
  std::ofstream(dir / "constant" / "physicalProperties") << "rho 1000;\ng (0 nan 0);\n";
  const Case c(dir);
  const FatalIOError e = failure(
      c, "regions { water { type fluidBox; min (0 0 0); max (0.1 0.1 0); pressure hydrostatic; } }", "water", 0.01);
  EXPECT_NE(std::string(e.what()).find("keyword 'g'"), std::string::npos) << e.what();
  EXPECT_NE(e.file().find("physicalProperties"), std::string::npos) << e.file();
  fs::remove_all(dir.parent_path());
}

// The particle spacing must be a positive finite length: 0, a negative
// number, nan or inf stop at the entry's line.
TEST(RegionsSpacing, AnImpossibleSpacingIsALocatedError) {
  for (const char* bad : {"0", "-0.01", "nan", "inf"}) {
    SCOPED_TRACE(bad);
    const Dictionary pd = Dictionary::fromString(std::string("\nl0 ") + bad + ";\n", "system/particleDict");
    try {
      Region::spacing(pd);
      ADD_FAILURE() << "accepted l0 " << bad;
    } catch (const FatalIOError& e) {
      EXPECT_EQ(e.line(), 2);
      EXPECT_NE(std::string(e.what()).find("keyword 'l0'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("accepted: > 0"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(Region::spacing(Dictionary::fromString("l0 0.01;", "system/particleDict")), 0.01);
}
