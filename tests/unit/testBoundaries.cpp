// Open boundaries of constant/boundaries (libboundaries.so), end to end with
// both methods: water entering a 2D channel through an inflow buffer at
// 0.5 m/s (tests/cases/inflowChannel*2D). The fluid that has entered is
// exactly the lattice layers the buffer has carried over the inlet plane;
// it moves at the inflow speed and stays between the plates; a restart
// finds the buffer again and ends where the uninterrupted run does; an
// outflow plane removes what crosses it; a piston (movingWall, linear) pushes
// the water ahead of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "CaseRun.hpp"
#include "io/TimeDirectory.hpp"

using namespace Spume;
using namespace Spume::test;

namespace {

const scalar U = 0.5, l0 = 0.01, T = 0.4;
const long perLayer = 10;  // the channel is 0.1 m wide

struct Counts {
  long fluid = 0, wall = 0, dummy = 0;
};
Counts count(const ParticleSet& p) {
  Counts c;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::string& t = p.typeNames()[p.types()[i]];
    (t == "fluid" ? c.fluid : t == "wall" ? c.wall : c.dummy)++;
  }
  return c;
}

void generateAndRun(const fs::path& dir) {
  auto g = runInCase(bin + "spumeGen", dir);
  ASSERT_EQ(g.code, 0) << g.out << g.err;
  auto r = runInCase(bin + "spumeRun", dir, RunOptions::limited(300));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("inflow 'inlet': a buffer of 40 particles, 4 layers of 10"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("WARNING"), std::string::npos) << r.err;
}

class Inflow : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(Inflow, FluidEntersLayerByLayerAtTheInflowSpeed) {
  const fs::path dir = copyCase(GetParam(), "inflow", "spumeBoundaries");
  generateAndRun(dir);
  const ParticleSet start = readTimeDirectory(dir / "0");
  const ParticleSet end = readTimeDirectory(dir / "0.4");
  const Counts c0 = count(start), c = count(end);
  // Layer k (k = 1, 2, ...) starts at depth (k - 1/2) l0 and enters at (k - 1/2) l0 / U.
  const long layers = static_cast<long>(std::floor(U * T / l0 + 0.5));
  EXPECT_EQ(c.fluid, layers * perLayer);
  EXPECT_EQ(c.wall, c0.wall + 2 * perLayer);  // the buffer: 2 wall and 2 dummy layers
  EXPECT_EQ(c.dummy, c0.dummy + 2 * perLayer);
  const auto& x = end.positions();
  const auto& u = end.field<Vec3>("U");
  Vec3 mean = Vec3::Zero();
  std::vector<globalId> ids = end.ids();
  for (std::size_t i = 0; i < end.size(); ++i) {
    if (end.typeNames()[end.types()[i]] != "fluid") continue;
    EXPECT_GT(x[i].y(), 0) << i;
    EXPECT_LT(x[i].y(), 0.1) << i;
    EXPECT_GT(x[i].x(), -0.5 * l0) << i;
    EXPECT_LT(x[i].x(), U * T + 2 * l0) << i;
    mean += u[i];
  }
  mean /= static_cast<scalar>(c.fluid);
  EXPECT_NEAR(mean.x(), U, 0.05 * U) << GetParam();
  EXPECT_NEAR(mean.y(), 0, 0.02 * U) << GetParam();
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end()) << "two particles share an id";
}

// The speed from a table, 0 to U over 0.2 s, then held: by T = 0.4 s the buffer has travelled
// 0.2 U / 2 + 0.2 U = 0.15 m, 15 layers.
TEST_P(Inflow, AVelocityTableGivesTheTravel) {
  const fs::path dir = copyCase(GetParam(), "table", "spumeBoundaries");
  std::ofstream(dir / "constant" / "inletSpeed.dat") << "# t U\n0 0\n0.2 " << U << "\n";
  std::ofstream(dir / "constant" / "boundaries")
      << "inlet { type inflow; point (0 0 0); direction (1 0 0); velocityTable \"constant/inletSpeed.dat\";\n"
      << "        crossSection { type box; min (-1 0 0); max (1 0.1 0); } }\n";
  generateAndRun(dir);
  const ParticleSet end = readTimeDirectory(dir / "0.4");
  const Counts c = count(end);
  EXPECT_EQ(c.fluid, 15 * perLayer) << GetParam();
  const auto& u = end.field<Vec3>("U");
  scalar mean = 0;
  for (std::size_t i = 0; i < end.size(); ++i) {
    const Vec3& x = end.positions()[i];
    if (end.typeNames()[end.types()[i]] == "fluid") {
      mean += u[i].x() / static_cast<scalar>(c.fluid);
    } else if (x.x() < 0 && x.y() > 0 && x.y() < 0.1) {  // the buffer, between the plates
      EXPECT_NEAR(u[i].x(), U, 1e-12) << "the buffer moves at the table's speed";
    }
  }
  EXPECT_NEAR(mean, U, 0.1 * U) << GetParam();  // mps: 6 % fast, the free front still running ahead of the ramp
  // Bad tables are located errors.
  std::ofstream(dir / "constant" / "inletSpeed.dat") << "0 0\n0.2 -1\n";
  auto r = runInCase(bin + "spumeRun", dir, RunOptions::limited(60));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("a speed below 0 at t = 0.2"), std::string::npos) << r.err;
  std::ofstream(dir / "constant" / "inletSpeed.dat") << "0 0\n0.2\n";
  r = runInCase(bin + "spumeRun", dir, RunOptions::limited(60));
  EXPECT_NE(r.err.find("inletSpeed.dat, line 2"), std::string::npos) << r.err;
}

TEST_P(Inflow, ARestartFindsTheBufferAgain) {
  const fs::path whole = copyCase(GetParam(), "whole", "spumeBoundaries");
  setEntry(whole / "system" / "controlDict", "endTime", "0.2");
  generateAndRun(whole);
  const fs::path split = copyCase(GetParam(), "split", "spumeBoundaries");
  setEntry(split / "system" / "controlDict", "endTime", "0.1");
  generateAndRun(split);
  setEntry(split / "system" / "controlDict", "endTime", "0.2");
  auto r = runInCase(bin + "spumeRun", split, RunOptions::limited(300));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("a buffer of"), std::string::npos) << "a restart made a second buffer";
  const ParticleSet a = readTimeDirectory(whole / "0.2"), b = readTimeDirectory(split / "0.2");
  ASSERT_EQ(a.size(), b.size());
  std::map<globalId, Vec3> xa;
  for (std::size_t i = 0; i < a.size(); ++i) xa[a.ids()[i]] = a.positions()[i];
  for (std::size_t i = 0; i < b.size(); ++i) {
    ASSERT_TRUE(xa.count(b.ids()[i])) << "id " << b.ids()[i];
    // Equal to round-off: wcsph's AVX-512 pair loop sums each row in an order
    // set by when its lists were built, which a restart changes, and the
    // round-off grows over the steps. On an AVX-512 machine the restart is
    // 2.1e-8 l0 off after 0.1 s (the AVX-512 and scalar loops differ by 1.2e-7
    // l0 after 0.2 s); with SPUME_SIMD=off it is within 1e-9 l0, as mps is.
    EXPECT_NEAR((xa[b.ids()[i]] - b.positions()[i]).norm(), 0, 1e-7 * l0) << "id " << b.ids()[i];
  }
}

// An inlet along a direction that is not an axis (45 degrees, a segment 0.1 m long across it, no
// walls): the buffer is the inlet's own lattice, and the fluid enters layer by layer along the
// direction, at its speed, within the segment's width.
TEST_P(Inflow, AnObliqueInletFillsAlongItsDirection) {
  const fs::path dir = copyCase(GetParam(), "oblique", "spumeBoundaries");
  std::ofstream(dir / "system" / "particleDict")
      << "l0 0.01;\nregions { marker { type box; min (0.6 -0.4 0); max (0.64 -0.36 0); particleType wall; } }\n";
  std::ofstream(dir / "constant" / "boundaries")
      << "inlet { type inflow; point (0 0 0); direction (1 1 0); velocity 0.5;\n"
      << "        crossSection { type cylinder; point1 (0 0 0); radius 0.05; } }\n";
  generateAndRun(dir);
  const ParticleSet end = readTimeDirectory(dir / "0.4");
  const Counts c = count(end);
  EXPECT_EQ(c.fluid, 20 * perLayer) << GetParam();
  const scalar s = std::sqrt(0.5);
  const Vec3 along(s, s, 0), across(-s, s, 0);
  const auto& u = end.field<Vec3>("U");
  Vec3 mean = Vec3::Zero();
  for (std::size_t i = 0; i < end.size(); ++i) {
    if (end.typeNames()[end.types()[i]] != "fluid") continue;
    const Vec3& x = end.positions()[i];
    EXPECT_GT(x.dot(along), -0.5 * l0) << i;
    EXPECT_LT(x.dot(along), U * T + 2 * l0) << i;
    EXPECT_LT(std::abs(x.dot(across)), 0.05 + l0) << i;
    mean += u[i] / static_cast<scalar>(c.fluid);
  }
  EXPECT_NEAR(mean.dot(along), U, 0.05 * U) << GetParam();
  EXPECT_NEAR(mean.dot(across), 0, 0.02 * U) << GetParam();
  std::vector<globalId> ids = end.ids();
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end()) << "two particles share an id";
}

INSTANTIATE_TEST_SUITE_P(BothMethods, Inflow, ::testing::Values("inflowChannelMps2D", "inflowChannelSph2D"));

TEST(Outflow, RemovesTheFluidThatCrossesItsPlane) {
  const fs::path dir = copyCase("inflowChannelMps2D", "outflow", "spumeBoundaries");
  std::ofstream(dir / "constant" / "boundaries", std::ios::app)
      << "outlet { type outflow; point (0.1 0 0); direction (1 0 0); }\n";
  ASSERT_EQ(runInCase(bin + "spumeGen", dir).code, 0);
  const auto r = runInCase(bin + "spumeRun", dir, RunOptions::limited(300));
  ASSERT_EQ(r.code, 0) << r.err;
  const ParticleSet end = readTimeDirectory(dir / "0.4");
  long fluid = 0;
  for (std::size_t i = 0; i < end.size(); ++i)
    if (end.typeNames()[end.types()[i]] == "fluid") {
      ++fluid;
      EXPECT_LE(end.positions()[i].x(), 0.1);
    }
  // The 10 layers between the inlet and the outlet, to one layer; the log counts the rest.
  EXPECT_NEAR(fluid, 10 * perLayer, perLayer);
  const std::string tag = " in all)";
  const std::size_t at = r.out.rfind(tag);
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::size_t open = r.out.rfind('(', at);
  EXPECT_EQ(std::stol(r.out.substr(open + 1, at - open - 1)) + fluid, 20 * perLayer);
}

TEST(Inflow, BadInputIsLocated) {
  const fs::path dir = copyCase("inflowChannelMps2D", "badInflow", "spumeBoundaries");
  auto g = runInCase(bin + "spumeGen", dir);
  ASSERT_EQ(g.code, 0) << g.err;
  const auto runWith = [&](const std::string& inlet) {
    std::ofstream(dir / "constant" / "boundaries") << "inlet\n{\n" << inlet << "\n}\n";
    return runInCase(bin + "spumeRun", dir);
  };
  const std::string box = "crossSection { type box; min (-1 0 0); max (1 0.1 0); }";
  auto r = runWith("type inflow; point (0 0 0); velocity 0.5;\ndirection (0 0 0);\n" + box);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("direction must be a non-zero vector"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("constant/boundaries, line 4"), std::string::npos) << r.err;
  r = runWith("type inflow; point (0 0 0); velocity 0.5;\ndirection (1 0 1);\n" + box);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("direction must lie in the x-y plane in 2D"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("constant/boundaries, line 4"), std::string::npos) << r.err;
  r = runWith(
      "type inflow; point (0 0 0); direction (1 0 0); velocity 0.5;\n"
      "crossSection { type box; min (-1 0.0501 0); max (1 0.0549 0); }");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no lattice node of the inlet plane lies in the crossSection"), std::string::npos) << r.err;
  r = runWith("type inflow; point (0 0 0); direction (1 0 0); velocity -0.5; " + box);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("keyword 'velocity'"), std::string::npos) << r.err;
  r = runWith("type inflw;");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("did you mean 'inflow'"), std::string::npos) << r.err;
}

// "Push-in" (Tokura, Fig. 5): a piston of wall and dummy particles drives the
// water along the channel, with both methods.
class Piston : public ::testing::TestWithParam<const char*> {};

TEST_P(Piston, PushesTheWaterAheadOfIt) {
  const fs::path dir = copyCase(GetParam(), "piston", "spumeBoundaries");
  ASSERT_EQ(runInCase(bin + "spumeGen", dir).code, 0);
  auto r = runInCase(bin + "spumeRun", dir, RunOptions::limited(300));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("movingWall 'piston': 40 particles"), std::string::npos) << r.out;
  const ParticleSet end = readTimeDirectory(dir / "0.3");
  // Ramped over 0.1 s (10 acoustic times of the water for wcsph) to 0.5 m/s: by 0.3 s it has moved
  // 0.5 (0.3 - 0.05) m.
  const scalar moved = 0.5 * (0.3 - 0.05);
  scalar face = -1e9, back = 1e9, rear = 1e9;
  long fluid = 0;
  Vec3 centroid = Vec3::Zero();
  for (std::size_t i = 0; i < end.size(); ++i) {
    const Vec3& x = end.positions()[i];
    if (end.typeNames()[end.types()[i]] != "fluid") {
      if (x.y() > 0 && x.y() < 0.1) {  // the piston, between the plates
        face = std::max(face, x.x());
        back = std::min(back, x.x());
      }
      continue;
    }
    ++fluid;
    centroid += x;
    rear = std::min(rear, x.x());
  }
  EXPECT_NEAR(face, -0.005 + moved, 1e-9);
  EXPECT_NEAR(back, -0.035 + moved, 1e-9);
  EXPECT_EQ(fluid, 100);
  for (std::size_t i = 0; i < end.size(); ++i)
    if (end.typeNames()[end.types()[i]] == "fluid") {
      EXPECT_GT(end.positions()[i].x(), face) << "behind the piston";
    }
  // Pushed from behind: the water's centre (0.05 at the start) has moved at least as far as the
  // piston, and its rear is still at the piston's face. Ahead, the free front may run away.
  centroid /= static_cast<scalar>(fluid);
  std::cout << GetParam() << ": centre moved " << centroid.x() - 0.05 << " m, piston " << moved << " m, rear particle "
            << (rear - face) / 0.01 << " l0 ahead of the face\n";
  EXPECT_GT(centroid.x() - 0.05, 0.95 * moved) << GetParam();
  EXPECT_LT(centroid.x() - 0.05, 1.1 * moved) << GetParam() << ": the water bounced off the piston";
  EXPECT_LT(rear - face, 1.5 * 0.01) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(BothMethods, Piston, ::testing::Values("pistonChannelMps2D", "pistonChannelSph2D"));
