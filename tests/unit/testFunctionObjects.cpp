// The function objects of libfunctionObjects.so on hand-made particle sets:
// surgeFront on a block with splash particles ahead of it, probes of a linear
// field on a lattice (exact at lattice-symmetric points), and located errors
// for bad keywords. Each is selected by name, which loads the plugin.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "solver/FunctionObject.hpp"

// Only the registered names are used: the test is not linked to the plugin.

using namespace Spume;
namespace fs = std::filesystem;

namespace {

constexpr scalar l0 = 0.1;

fs::path freshCaseDir(const std::string& name, int dimensions = 2) {
  const fs::path dir = fs::temp_directory_path() / ("spumeFunctionObjects_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "system");
  std::ofstream(dir / "system" / "controlDict")
      << "solver none;\ndimensions " << dimensions << ";\nendTime 1;\ndeltaT 0.1;\nwriteInterval 1;\n";
  return dir;
}

struct Builder {
  ParticleSet& p;
  void add(const Vec3& x, const std::string& type) {
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.positions()[i] = x;
    p.ids()[i] = static_cast<globalId>(i);
    p.types()[i] = p.typeIndex(type);
  }
};

void prepare(Case& c) {
  c.setParticleSpacing(l0);
  c.particles() = ParticleSet(c.dimension());
  c.particles().setTypeNames({"fluid", "wall", "dummy"});
}

std::unique_ptr<FunctionObject> make(Case& c, const std::string& name, const std::string& text) {
  const Dictionary d = Dictionary::fromString(text, "system/controlDict");
  return FunctionObject::Table::New(d, "type", name, d, c);
}

std::vector<std::string> lines(const fs::path& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << file;
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// Data rows as numbers; "(a b c)" becomes three numbers, "nan" a NaN.
std::vector<std::vector<double>> rows(const fs::path& file) {
  std::vector<std::vector<double>> out;
  for (auto l : lines(file)) {
    if (l.empty() || l[0] == '#') continue;
    for (char& ch : l)
      if (ch == '(' || ch == ')') ch = ' ';
    std::istringstream ss(l);
    std::vector<double> row;
    for (std::string w; ss >> w;) row.push_back(w == "nan" ? std::nan("") : std::stod(w));
    out.push_back(row);
  }
  return out;
}

std::string headerLine(const fs::path& file, const std::string& start) {
  for (const auto& l : lines(file))
    if (l.rfind(start, 0) == 0) return l;
  return "";
}

class FunctionObjects : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { setenv("SPUME_PLUGIN_PATH", SPUME_BINARY_DIR "/lib/spume", 1); }
  static void TearDownTestSuite() {
    fs::remove_all(fs::temp_directory_path() / ("spumeFunctionObjects_" + std::to_string(getpid())));
  }
};

// A water column [0, 1] x [0, 2] at l0 = 0.1 on a floor of two wall layers
// reaching x = 10, and ahead of it: a pair of touching particles on the floor
// at x = 4.0 and 4.1 (one neighbour each), a lone splash particle on the
// floor at x = 6.0, a particle 0.35 above the floor at x = 8.0 (above the
// default band of 2 l0) and one in the air at x = 9.
void damBreakScene(Case& c) {
  prepare(c);
  Builder b{c.particles()};
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 20; ++j) b.add(Vec3((i + 0.5) * l0, (j + 0.5) * l0, 0), "fluid");
  for (int i = -2; i < 100; ++i)
    for (int j = 1; j <= 2; ++j) b.add(Vec3((i + 0.5) * l0, (0.5 - j) * l0, 0), j == 1 ? "wall" : "dummy");
  b.add(Vec3(4.0, 0.05, 0), "fluid");
  b.add(Vec3(4.1, 0.05, 0), "fluid");
  b.add(Vec3(6.0, 0.05, 0), "fluid");
  b.add(Vec3(8.0, 0.35, 0), "fluid");
  b.add(Vec3(9.0, 1.0, 0), "fluid");
}

scalar frontOf(Case& c, const std::string& name, const std::string& keywords) {
  auto f = make(c, name, "type surgeFront; " + keywords);
  f->execute();
  const auto r = rows(c.path() / "postProcessing" / name / "0" / "surgeFront.dat");
  EXPECT_EQ(r.size(), 1u);
  return r.empty() ? -1 : r[0].at(1);
}

}  // namespace

TEST_F(FunctionObjects, SurgeFrontIgnoresSplashUnlessAskedNotTo) {
  Case c(freshCaseDir("surgeFront"));
  damBreakScene(c);
  // The column's last particle centre is 0.95: the fluid ends half a spacing further.
  EXPECT_NEAR(frontOf(c, "front", ""), 1.0, 1e-12);
  EXPECT_NEAR(frontOf(c, "pair", "minNeighbours 1;"), 4.15, 1e-12);
  EXPECT_NEAR(frontOf(c, "all", "minNeighbours 0;"), 6.05, 1e-12);
  EXPECT_NEAR(frontOf(c, "highBand", "minNeighbours 0; bandHeight 4;"), 8.05, 1e-12);
  EXPECT_NEAR(frontOf(c, "highBandIsolated", "bandHeight 4;"), 1.0, 1e-12);
  // Measured the other way from x = 2: the column's back face at x = 0.
  EXPECT_NEAR(frontOf(c, "back", "origin (2 0 0); direction (-1 0 0);"), 2.0, 1e-12);
  const fs::path file = c.path() / "postProcessing" / "front" / "0" / "surgeFront.dat";
  EXPECT_EQ(headerLine(file, "# Time"), "# Time front");
}

TEST_F(FunctionObjects, SurgeFrontWritesDimensionlessColumnsEveryNSteps) {
  const fs::path dir = freshCaseDir("surgeFrontZT");
  fs::create_directories(dir / "constant");
  std::ofstream(dir / "constant" / "physicalProperties") << "rho 1000;\ng (0 -9.81 0);\n";
  Case c(dir);
  damBreakScene(c);
  auto given = make(c, "given", "type surgeFront; columnWidth 0.5; g 9.81; writeEvery 2;");
  auto fromProperties = make(c, "fromProperties", "type surgeFront; columnWidth 0.5;");
  for (int step = 0; step <= 4; ++step) {
    given->execute();
    fromProperties->execute();
    c.time().advance();
  }
  given->end();
  fromProperties->end();
  const fs::path file = c.path() / "postProcessing" / "given" / "0" / "surgeFront.dat";
  EXPECT_EQ(headerLine(file, "# Time"), "# Time front Z T");
  const auto r = rows(file);
  ASSERT_EQ(r.size(), 3u);
  const double times[] = {0, 0.2, 0.4};
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(r[k].size(), 4u);
    EXPECT_NEAR(r[k][0], times[k], 1e-12);
    EXPECT_NEAR(r[k][1], 1.0, 1e-9);
    EXPECT_NEAR(r[k][2], 2.0, 1e-9);
    EXPECT_NEAR(r[k][3], times[k] * std::sqrt(2 * 9.81 / 0.5), 1e-9);
  }
  const auto every = rows(c.path() / "postProcessing" / "fromProperties" / "0" / "surgeFront.dat");
  ASSERT_EQ(every.size(), 5u);
  EXPECT_NEAR(every[4][3], r[2][3], 1e-12);
}

TEST_F(FunctionObjects, SurgeFrontWithNoFluidOnTheFloorWritesNan) {
  Case c(freshCaseDir("surgeFrontAirborne"));
  prepare(c);
  Builder b{c.particles()};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) b.add(Vec3((i + 0.5) * l0, 1 + j * l0, 0), "fluid");
  auto f = make(c, "front", "type surgeFront;");
  f->execute();
  const fs::path file = c.path() / "postProcessing" / "front" / "0" / "surgeFront.dat";
  const auto r = rows(file);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(std::isnan(r[0][1]));
  EXPECT_EQ(lines(file).back(), "0 nan");
}

TEST_F(FunctionObjects, SurgeFrontIn3DAlongAnyFloorDirection) {
  Case c(freshCaseDir("surgeFront3D", 3));
  prepare(c);
  Builder b{c.particles()};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 5; ++k) b.add(Vec3((i + 0.5) * l0, (j + 0.5) * l0, (k + 0.5) * l0), "fluid");
  b.add(Vec3(0.15, 2.0, 0.05), "fluid");  // splash on the floor, ahead in y
  EXPECT_NEAR(frontOf(c, "front", "direction (0 1 0); floorNormal (0 0 1);"), 0.3, 1e-12);
  EXPECT_NEAR(frontOf(c, "all", "direction (0 1 0); floorNormal (0 0 1); minNeighbours 0;"), 2.05, 1e-12);
}

namespace {

// A 2 x 2 fluid lattice at l0 = 0.1 over a floor of two wall layers and one
// dummy layer, all carrying p = 3 + 5 y and U = (1 + 2x, -y, 0), and dummy
// particles coincident with the fluid around (1, 1) carrying 1e6: they must
// not be sampled.
void linearFieldScene(Case& c) {
  prepare(c);
  Builder b{c.particles()};
  for (int i = 0; i < 20; ++i) {
    for (int j = -3; j < 20; ++j) {
      const Vec3 x((i + 0.5) * l0, (j + 0.5) * l0, 0);
      b.add(x, j >= 0 ? "fluid" : j >= -2 ? "wall" : "dummy");
      if (j >= 0 && (x - Vec3(1, 1, 0)).norm() < 0.3) b.add(x, "dummy");
    }
  }
  auto& p = c.particles().addField<scalar>("p", 0);
  auto& U = c.particles().addField<Vec3>("U", Vec3::Zero());
  const auto& x = c.particles().positions();
  const auto& t = c.particles().types();
  const label dummy = c.particles().findType("dummy");
  for (std::size_t i = 0; i < c.particles().size(); ++i) {
    const bool fake = t[i] == dummy;
    p[i] = fake ? 1e6 : 3 + 5 * x[i].y();
    U[i] = fake ? Vec3::Constant(1e6) : Vec3(1 + 2 * x[i].x(), -x[i].y(), 0);
  }
}

double linearP(double y) { return 3 + 5 * y; }

}  // namespace

TEST_F(FunctionObjects, ProbesAreExactForALinearFieldAtLatticeSymmetricPoints) {
  Case c(freshCaseDir("probes"));
  linearFieldScene(c);
  // A cell corner, a particle centre (z ignored in 2D), a point whose radius
  // reaches the wall layer (exact only with the walls), and empty space.
  auto f = make(c, "probes", "type probes; probeLocations ((1 1 0) (0.55 1.25 0.7) (1 0.1 0) (5 5 0));");
  auto fluidOnly = make(c, "fluidOnly", "type probes; fields (p); particleTypes (fluid); probeLocations ((1 0.1 0));");
  f->execute();
  fluidOnly->execute();
  const fs::path dir = c.path() / "postProcessing" / "probes" / "0";
  EXPECT_EQ(headerLine(dir / "p.dat", "# Probe 0"), "# Probe 0 (1 1 0)");
  EXPECT_EQ(headerLine(dir / "p.dat", "# Probe 1"), "# Probe 1 (0.55 1.25 0.7)");
  EXPECT_EQ(headerLine(dir / "p.dat", "# Time"), "# Time p0 p1 p2 p3");
  EXPECT_EQ(headerLine(dir / "U.dat", "# Time"), "# Time U0 U1 U2 U3");
  EXPECT_NE(headerLine(dir / "p.dat", "# nan"), "");

  // Written with 12 significant digits; the sums themselves are exact to round-off.
  const double tol = 1e-9;
  const auto p = rows(dir / "p.dat");
  ASSERT_EQ(p.size(), 1u);
  ASSERT_EQ(p[0].size(), 5u);
  EXPECT_NEAR(p[0][1], linearP(1.0), tol);
  EXPECT_NEAR(p[0][2], linearP(1.25), tol);
  EXPECT_NEAR(p[0][3], linearP(0.1), tol);
  EXPECT_TRUE(std::isnan(p[0][4]));

  const auto U = rows(dir / "U.dat");
  ASSERT_EQ(U.size(), 1u);
  ASSERT_EQ(U[0].size(), 13u);
  const Vec3 expected[] = {{3, -1, 0}, {2.1, -1.25, 0}, {3, -0.1, 0}};
  for (int k = 0; k < 3; ++k)
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(U[0][1 + 3 * k + d], expected[k][d], tol) << k << ' ' << d;
  for (int d = 0; d < 3; ++d) EXPECT_TRUE(std::isnan(U[0][10 + d]));
  EXPECT_NE(lines(dir / "U.dat").back().find("(nan nan nan)"), std::string::npos);

  // Without the wall layer the average near the floor is one-sided: too high.
  const fs::path fluidOnlyDir = c.path() / "postProcessing" / "fluidOnly" / "0";
  EXPECT_FALSE(fs::exists(fluidOnlyDir / "U.dat"));
  const auto pf = rows(fluidOnlyDir / "p.dat");
  ASSERT_EQ(pf.size(), 1u);
  EXPECT_GT(pf[0][1], linearP(0.1) + 1e-3);  // 3.5118 against 3.5
}

TEST_F(FunctionObjects, ProbesWriteEveryNStepsWhatTheParticlesHoldNow) {
  Case c(freshCaseDir("probesMoving"));
  linearFieldScene(c);
  auto f = make(c, "probes", "type probes; fields (p); writeEvery 3; probeLocations ((1 1 0));");
  for (int step = 0; step <= 3; ++step) {
    // The lattice moves off the probe's symmetry, so only a uniform field is
    // still exact: p = step on every sampled particle.
    for (auto& x : c.particles().positions()) x.y() += 0.013;
    auto& p = c.particles().field<scalar>("p");
    const auto& t = c.particles().types();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (t[i] != c.particles().findType("dummy")) p[i] = step;
    f->execute();
    c.time().advance();
  }
  // Rows reach the file at least once a second and at every write and the
  // end (FlushClock.hpp), as the runner calls them.
  f->end();
  const auto r = rows(c.path() / "postProcessing" / "probes" / "0" / "p.dat");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0][0], 0, 1e-12);
  EXPECT_NEAR(r[1][0], 0.3, 1e-12);
  EXPECT_NEAR(r[0][1], 0, 1e-12);
  EXPECT_NEAR(r[1][1], 3, 1e-9);
}

namespace {

void expectIOError(Case& c, const std::string& text, int line, const std::string& message) {
  try {
    make(c, "bad", text);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const FatalIOError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), "system/controlDict") << text;
    EXPECT_EQ(e.line(), line) << text << "\n" << e.what();
  }
}

}  // namespace

TEST_F(FunctionObjects, BadKeywordsAreLocatedErrors) {
  Case c(freshCaseDir("bad"));
  linearFieldScene(c);
  expectIOError(c, "type particleCount;\nbox ((0 0 0) (1 1 1) (2 2 2));\n", 2, "two corners");
  expectIOError(c, "type probes;\nprobeLocations ((1 1 0));\nfields (p UU);\n", 3, "unknown field 'UU'");
  expectIOError(c, "type probes;\nprobeLocations ((1 1 0));\nfields (p UU);\n", 3, "did you mean 'U'?");
  expectIOError(c, "type probes;\nprobeLocations ((1 1 0));\nfields (type);\n", 3, "not a scalar or vector");
  expectIOError(c, "type probes;\nfields (p);\nprobeLocations ();\n", 3, "no point");
  expectIOError(c, "type probes;\nprobeLocations ((1 1 0));\n\nparticleTypes (fluid wal);\n", 4,
                "unknown particle type 'wal'");
  expectIOError(c, "type probes;\nprobeLocations ((1 1 0));\nradius -1;\n", 3,
                "keyword 'radius' in dictionary 'system/controlDict': -1 is out of range; accepted: > 0");
  expectIOError(c, "type probes;\nprobeLocations ((1 1) (2 2));\n", 2, "list of vectors");
  expectIOError(c, "type surgeFront;\ndirection (0 0 0);\n", 2, "zero vector");
  expectIOError(c, "type surgeFront;\n\ndirection (0 1 0);\n", 3, "perpendicular to floorNormal");
  expectIOError(c, "type surgeFront;\nminNeighbours -1;\n", 2, "minNeighbours");
  expectIOError(c, "type surgeFront;\nbandHeight 0;\n", 2,
                "keyword 'bandHeight' in dictionary 'system/controlDict': 0 is out of range; accepted: > 0");
  expectIOError(c, "type surgeFront;\nwriteEvery 0;\n", 2, "writeEvery");
  // No g here and no constant/physicalProperties in this case.
  expectIOError(c, "type surgeFront;\ncolumnWidth 0.5;\n", 2, "needs g");
  expectIOError(c, "type surgeFrnt;\n", 1, "did you mean 'surgeFront'?");
}

// fieldMinMax on the linear field: the fluid spans x, y in (0, 2) at cell
// centres 0.05 .. 1.95, so p = 3 + 5 y runs from 3.25 to 12.75 and the
// fastest fluid is at the far corner, |U| = |(1 + 2 x, -y)| with x = y = 1.95.
// The dummy particles' 1e6 is outside the default types; asked for, it shows.
TEST_F(FunctionObjects, FieldMinMaxOverTheChosenTypes) {
  Case c(freshCaseDir("fieldMinMax"));
  linearFieldScene(c);
  make(c, "fluidOnly", "type fieldMinMax;")->execute();
  const fs::path file = c.path() / "postProcessing" / "fluidOnly" / "0" / "fieldMinMax.dat";
  EXPECT_EQ(headerLine(file, "# Time"), "# Time U_magMax p_min p_max");
  const auto r = rows(file);
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].size(), 4u);
  EXPECT_NEAR(r[0][1], std::hypot(1 + 2 * 1.95, 1.95), 1e-9);
  EXPECT_NEAR(r[0][2], 3.25, 1e-9);
  EXPECT_NEAR(r[0][3], 12.75, 1e-9);
  make(c, "withDummies", "type fieldMinMax; fields (p); particleTypes (fluid dummy);")->execute();
  const auto d = rows(c.path() / "postProcessing" / "withDummies" / "0" / "fieldMinMax.dat");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].at(2), 1e6);
  expectIOError(c, "type fieldMinMax;\nfields (p q);\n", 2, "no scalar or vector field 'q'");
  expectIOError(c, "type fieldMinMax;\nparticleTypes (fluid wal);\n", 2, "unknown particle type 'wal'");
}
