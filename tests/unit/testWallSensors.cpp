// The wall sensors of libfunctionObjects.so on hand-made particle sets:
// wallPressure (the extrapolated fluid pressure and the wall particles'
// pressure on an exactly hydrostatic field, dry sensors, the interval mean of
// a row, 3D discs and rectangles, located errors) and waterGauge (a still
// layer between the lattice's columns, a sheet flying over the station, 3D,
// errors). Selected by name, which loads the plugin.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "solver/FunctionObject.hpp"

using namespace Spume;
namespace fs = std::filesystem;

namespace {

constexpr scalar l0 = 0.1;
constexpr scalar rho = 1000, g = 10, H = 1;  // the water's depth

fs::path freshCaseDir(const std::string& name, int dimensions, bool gravity = true) {
  const fs::path dir = fs::temp_directory_path() / ("spumeWallSensors_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "system");
  std::ofstream(dir / "system" / "controlDict")
      << "solver none;\ndimensions " << dimensions << ";\nendTime 1;\ndeltaT 0.1;\nwriteInterval 1;\n";
  if (gravity) {
    fs::create_directories(dir / "constant");
    std::ofstream(dir / "constant" / "physicalProperties") << "rho " << rho << ";\ng (0 -" << g << " 0);\n";
  }
  return dir;
}

void add(ParticleSet& p, const Vec3& x, const std::string& type) {
  const std::size_t i = p.size();
  p.resize(i + 1);
  p.positions()[i] = x;
  p.ids()[i] = static_cast<globalId>(i);
  p.types()[i] = p.typeIndex(type);
}

scalar hydrostatic(scalar y) { return rho * g * (H - y); }

// Water [0, 1] x [0, H] (x [0, 1] in z in 3D) on the lattice of spacing l0,
// against a wall at x = 1: two wall layers and two dummy layers beyond it,
// the lattice continued. Every particle holds p = rho g (H - y), the wall
// particles too (what MPS's pressure equation gives them at rest).
void tankScene(Case& c, int dim) {
  c.setParticleSpacing(l0);
  c.particles() = ParticleSet(dim);
  ParticleSet& p = c.particles();
  p.setTypeNames({"fluid", "wall", "dummy"});
  const int nz = dim == 3 ? 10 : 1;
  for (int k = 0; k < nz; ++k) {
    const scalar z = dim == 3 ? (k + 0.5) * l0 : 0;
    for (int j = 0; j < 14; ++j) {
      for (int i = 0; i < 14; ++i) {
        const Vec3 x((i + 0.5) * l0, (j + 0.5) * l0, z);
        if (i >= 10)
          add(p, x, i < 12 ? "wall" : "dummy");
        else if (j < 10)
          add(p, x, "fluid");
      }
    }
  }
  auto& pr = p.addField<scalar>("p", 0);
  for (std::size_t i = 0; i < p.size(); ++i) pr[i] = hydrostatic(p.positions()[i].y());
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

std::vector<std::vector<double>> rows(const fs::path& file) {
  std::vector<std::vector<double>> out;
  for (const auto& l : lines(file)) {
    if (l.empty() || l[0] == '#') continue;
    std::istringstream ss(l);
    std::vector<double> row;
    for (double v; ss >> v;) row.push_back(v);
    out.push_back(row);
  }
  return out;
}

fs::path output(Case& c, const std::string& name, const std::string& file) {
  return c.path() / "postProcessing" / name / "0" / file;
}

// The last row of a sensor's file after one step: Time p pLast wet particles.
std::vector<double> lastRow(Case& c, FunctionObject& f, const std::string& file) {
  f.execute();
  f.end();
  const auto r = rows(output(c, f.name(), file));
  EXPECT_FALSE(r.empty());
  return r.empty() ? std::vector<double>{} : r.back();
}

class WallSensors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { setenv("SPUME_PLUGIN_PATH", SPUME_BINARY_DIR "/lib/spume", 1); }
  static void TearDownTestSuite() {
    fs::remove_all(fs::temp_directory_path() / ("spumeWallSensors_" + std::to_string(getpid())));
  }
};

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

// The extrapolation adds rho g . (q - x_f) to each fluid particle's pressure:
// on a hydrostatic field every term is rho g (H - y_q), whatever the weights,
// so the sensor reads the exact wall pressure, the mean over its area.
TEST_F(WallSensors, ExtrapolatedFluidPressureIsExactOnAHydrostaticField) {
  Case c(freshCaseDir("hydrostatic2D", 2));
  tankScene(c, 2);
  // A segment centred at y = 0.37 (off the lattice), 0.2 long: the mean of a
  // linear field is its value at the centre.
  auto f = make(c, "P", "type wallPressure; centre (1 0.37 0); normal (-1 0 0); width 0.2; pressureFrom fluid;");
  const auto r = lastRow(c, *f, "wallPressure.dat");
  ASSERT_EQ(r.size(), 5u);
  EXPECT_NEAR(r[1], hydrostatic(0.37), 1e-9 * rho * g);
  EXPECT_NEAR(r[2], hydrostatic(0.37), 1e-9 * rho * g);
  EXPECT_EQ(r[3], 1);   // wet
  EXPECT_GT(r[4], 10);  // the fluid particles within 3 l0 of the segment
  // Without the hydrostatic term (g = 0) the one-sided average would read
  // the fluid's mean pressure, about rho g l0 too low next to the wall:
  // not what is read here.
  const auto header = lines(output(c, "P", "wallPressure.dat"));
  ASSERT_GE(header.size(), 4u);
  EXPECT_NE(header[0].find("area 0.2 m^2 per m of depth"), std::string::npos) << header[0];
  EXPECT_NE(header[1].find("extrapolated"), std::string::npos) << header[1];
  EXPECT_EQ(header[3], "# Time p pLast wet particles");
}

// From the wall particles: each sample point takes its nearest wall
// particle's pressure. The 8 points of a segment 0.2 long centred between two
// lattice rows split evenly between them.
TEST_F(WallSensors, WallParticlePressureIsTheAreaAverageOfTheParticlesUnderTheSensor) {
  Case c(freshCaseDir("wallParticles", 2));
  tankScene(c, 2);
  auto f = make(c, "P", "type wallPressure; centre (1 0.5 0); normal (-1 0 0); width 0.2; pressureFrom wallParticles;");
  const auto r = lastRow(c, *f, "wallPressure.dat");
  ASSERT_EQ(r.size(), 5u);
  EXPECT_NEAR(r[1], (hydrostatic(0.45) + hydrostatic(0.55)) / 2, 1e-9 * rho * g);
  EXPECT_EQ(r[4], 2);  // the wall particles at y = 0.45 and 0.55
  // A sensor smaller than a particle reads the one under it.
  auto small = make(c, "small",
                    "type wallPressure; centre (1 0.52 0); normal (-1 0 0); width 0.01; "
                    "pressureFrom wallParticles;");
  const auto s = lastRow(c, *small, "wallPressure.dat");
  EXPECT_NEAR(s[1], hydrostatic(0.55), 1e-9 * rho * g);
  EXPECT_EQ(s[4], 1);
  // auto without a solver (no method that solves the wall pressure): fluid.
  auto deflt = make(c, "auto", "type wallPressure; centre (1 0.5 0); normal (-1 0 0); width 0.2;");
  EXPECT_NEAR(lastRow(c, *deflt, "wallPressure.dat")[1], hydrostatic(0.5), 1e-9 * rho * g);
}

// Above the water no fluid lies within the radius: the sensor reads 0, not
// the pressure of the wall particles (here still holding p = rho g (H - y)).
// Half in the water, half the area is wet.
TEST_F(WallSensors, ADrySensorReadsZero) {
  Case c(freshCaseDir("dry", 2));
  tankScene(c, 2);
  for (const char* from : {"fluid", "wallParticles"}) {
    auto dry = make(
        c, std::string("dry_") + from,
        std::string("type wallPressure; centre (1 1.35 0); normal (-1 0 0); width 0.1; pressureFrom ") + from + ";");
    const auto r = lastRow(c, *dry, "wallPressure.dat");
    ASSERT_EQ(r.size(), 5u);
    EXPECT_EQ(r[1], 0) << from;
    EXPECT_EQ(r[3], 0) << from;
    EXPECT_EQ(r[4], 0) << from;
  }
  // Fluid up to y = 1; the radius 3 l0 reaches y = 1.25 from the top row's
  // centres at 0.95. A sensor over [1.1, 1.4] is wet below 1.25: half of it.
  auto half = make(c, "half", "type wallPressure; centre (1 1.25 0); normal (-1 0 0); width 0.3; radius 3;");
  const auto r = lastRow(c, *half, "wallPressure.dat");
  EXPECT_NEAR(r[3], 0.5, 1e-12);
}

// A row every 0.3 s holds the time mean since the previous row: with
// p = 10 t on the wall, the trapezoidal mean over [0, 0.3] is 1.5, over
// [0.3, 0.6] 4.5, where the last step's value is 3 and 6.
TEST_F(WallSensors, ARowHoldsTheMeanSinceThePreviousRow) {
  Case c(freshCaseDir("interval", 2));
  tankScene(c, 2);
  auto& p = c.particles().field<scalar>("p");
  std::fill(p.begin(), p.end(), 0);
  auto f = make(c, "P",
                "type wallPressure; centre (1 0.5 0); normal (-1 0 0); width 0.2; "
                "pressureFrom wallParticles; writeInterval 0.3;");
  for (int step = 1; step <= 7; ++step) {
    c.time().advance();
    std::fill(p.begin(), p.end(), 10 * c.time().value());
    f->execute();
  }
  f->end();
  const auto r = rows(output(c, "P", "wallPressure.dat"));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0][0], 0.3, 1e-12);
  EXPECT_NEAR(r[0][1], 1.5, 1e-9);
  EXPECT_NEAR(r[0][2], 3, 1e-9);
  EXPECT_NEAR(r[1][0], 0.6, 1e-12);
  EXPECT_NEAR(r[1][1], 4.5, 1e-9);
  EXPECT_NEAR(r[1][2], 6, 1e-9);
}

TEST_F(WallSensors, DiscsAndRectanglesIn3D) {
  Case c(freshCaseDir("sensors3D", 3));
  tankScene(c, 3);
  auto disc = make(c, "disc", "type wallPressure; centre (1 0.43 0.5); normal (-1 0 0); width 0.3;");
  const auto d = lastRow(c, *disc, "wallPressure.dat");
  EXPECT_NEAR(d[1], hydrostatic(0.43), 1e-9 * rho * g);
  const auto header = lines(output(c, "disc", "wallPressure.dat"));
  std::ostringstream area;
  area << "area " << std::setprecision(12) << std::numbers::pi * 0.3 * 0.3 / 4 << " m^2";
  EXPECT_NE(header[0].find(area.str()), std::string::npos) << header[0];
  // A rectangle 0.2 wide along z and 0.4 high, centred at y = 0.6: its points
  // fall on the wall rows 0.45, 0.55, 0.65 and 0.75 in equal numbers, so the
  // wall particles give the value at the centre too.
  auto rect = make(c, "rect",
                   "type wallPressure; centre (1 0.6 0.5); normal (-1 0 0); shape rectangle; "
                   "width 0.2; height 0.4; tangent (0 0 1); pressureFrom wallParticles;");
  EXPECT_NEAR(lastRow(c, *rect, "wallPressure.dat")[1], hydrostatic(0.6), 1e-9 * rho * g);
}

TEST_F(WallSensors, BadSensorsAreLocatedErrors) {
  Case c(freshCaseDir("bad", 2));
  tankScene(c, 2);
  expectIOError(c,
                "type wallPressure;\nnormal (-1 0 0);\nwidth 0.1;\ncentre (0.5 0.5 0);\npressureFrom wallParticles;\n",
                4, "no wall particle within l0");
  expectIOError(c, "type wallPressure;\ncentre (1 0.5 0);\nnormal (0 0 1);\nwidth 0.1;\n", 3, "zero vector");
  expectIOError(c, "type wallPressure;\ncentre (1 0.5 0);\nnormal (-1 0 0);\nwidth 0;\n", 4, "out of range");
  expectIOError(c, "type wallPressure;\ncentre (1 0.5 0);\nnormal (-1 0 0);\nwidth 0.1;\nshape disc;\n", 5,
                "a 2D sensor is a segment");
  expectIOError(c, "type wallPressure;\ncentre (1 0.5 0);\nnormal (-1 0 0);\nwidth 0.1;\nwallTypes (wal);\n", 5,
                "unknown particle type 'wal'");
  expectIOError(c, "type wallPressure;\ncentre (1 0.5 0);\nnormal (-1 0 0);\nwidth 0.1;\npressureFrom wall;\n", 5,
                "wallParticles");
  expectIOError(c, "type wallPressure;\ncentre (1 0.5 0);\nnormal (-1 0 0);\nwidth 0.1;\nwriteInterval -1;\n", 5,
                "out of range");
  Case c3(freshCaseDir("bad3D", 3));
  tankScene(c3, 3);
  expectIOError(c3, "type wallPressure;\ncentre (1 0.5 0.5);\nnormal (-1 0 0);\nwidth 0.1;\ntangent (1 0 0);\n", 5,
                "for shape rectangle");
  expectIOError(c3,
                "type wallPressure;\ncentre (1 0.5 0.5);\nnormal (-1 0 0);\nwidth 0.1;\nshape rectangle;\n"
                "tangent (2 0 0);\n",
                6, "along the normal");
}

// A still layer of 5 rows reads 5 l0 wherever the station stands, between
// the lattice's columns or on one; a sheet one row thick flying at y = 2
// over the station adds l0 to the volume depth, where the highest particle
// would read 2.05.
TEST_F(WallSensors, WaterGaugeReadsTheVolumeNotTheHighestParticle) {
  Case c(freshCaseDir("gauge", 2));
  c.setParticleSpacing(l0);
  c.particles() = ParticleSet(2);
  ParticleSet& p = c.particles();
  p.setTypeNames({"fluid", "wall"});
  for (int i = -1; i < 31; ++i) {
    add(p, Vec3((i + 0.5) * l0, -0.5 * l0, 0), "wall");
    for (int j = 0; j < 5; ++j) add(p, Vec3((i + 0.5) * l0, (j + 0.5) * l0, 0), "fluid");
  }
  for (const char* x : {"1.037", "1.05", "2"}) {
    auto f = make(c, std::string("still") + x, std::string("type waterGauge; position (") + x + " 0 0);");
    const auto r = lastRow(c, *f, "waterGauge.dat");
    ASSERT_EQ(r.size(), 4u);
    EXPECT_NEAR(r[1], 5 * l0, 1e-12) << x;
    EXPECT_NEAR(r[2], 5 * l0, 1e-12) << x;
  }
  for (int i = 8; i < 13; ++i) add(p, Vec3((i + 0.5) * l0, 2.0, 0), "fluid");
  auto f = make(c, "sheet", "type waterGauge; position (1.037 0 0); width 3;");
  const auto r = lastRow(c, *f, "waterGauge.dat");
  EXPECT_NEAR(r[1], 6 * l0, 1e-12);
  EXPECT_NEAR(r[2], 2.05, 1e-12);
  // A dry station reads 0.
  auto dry = make(c, "dry", "type waterGauge; position (5 0 0);");
  const auto d = lastRow(c, *dry, "waterGauge.dat");
  EXPECT_EQ(d[1], 0);
  EXPECT_EQ(d[2], 0);
  EXPECT_EQ(d[3], 0);
}

TEST_F(WallSensors, WaterGaugeIn3DAndItsErrors) {
  Case c(freshCaseDir("gauge3D", 3));
  tankScene(c, 3);  // water 1 deep in [0, 1] x [0, 1]
  auto f = make(c, "g", "type waterGauge; position (0.42 0 0.61); width 2.5;");
  const auto r = lastRow(c, *f, "waterGauge.dat");
  EXPECT_NEAR(r[1], H, 1e-12);
  EXPECT_NEAR(r[2], H, 1e-12);
  expectIOError(c, "type waterGauge;\nposition (0.5 0 0.5);\nwidth 0.5;\n", 3, "out of range");
  expectIOError(c, "type waterGauge;\nposition (0.5 0 0.5);\nup (0 0 0);\n", 3, "zero vector");
  expectIOError(c, "type waterGauge;\nposition (0.5 0 0.5);\nfluidTypes (fluids);\n", 3, "unknown particle type");
  Case noG(freshCaseDir("noGravity", 3, false));
  tankScene(noG, 3);
  expectIOError(noG, "type waterGauge;\nposition (0.5 0 0.5);\n", 1, "give up");
  auto up = make(noG, "up", "type waterGauge; position (0.5 0 0.5); up (0 1 0);");
  EXPECT_NEAR(lastRow(noG, *up, "waterGauge.dat")[1], H, 1e-12);
}

namespace {

// Water [0, 1] x [0, H] in a tank: a floor 4 layers deep under x in
// [-0.4, 1.4] and walls 4 layers thick (2 wall, 2 dummy) up to y = 1.4, the
// lattice of spacing l0 continued; p = rho g (H - y) everywhere, U = (gamma
// y, 0, 0) in the fluid, 0 in the walls.
void closedTankScene(Case& c, scalar gamma) {
  c.setParticleSpacing(l0);
  c.particles() = ParticleSet(2);
  ParticleSet& p = c.particles();
  p.setTypeNames({"fluid", "wall", "dummy"});
  for (int i = -4; i < 14; ++i) {
    for (int j = -4; j < 14; ++j) {
      const Vec3 x((i + 0.5) * l0, (j + 0.5) * l0, 0);
      const int depth = std::max({-1 - i, i - 10, -1 - j});  // layers into the solid, from 0
      if (depth >= 0)
        add(p, x, depth < 2 ? "wall" : "dummy");
      else if (j < 10)
        add(p, x, "fluid");
    }
  }
  auto& pr = p.addField<scalar>("p", 0);
  auto& U = p.addField<Vec3>("U", Vec3::Zero());
  const label fluid = p.findType("fluid");
  for (std::size_t i = 0; i < p.size(); ++i) {
    pr[i] = hydrostatic(p.positions()[i].y());
    if (p.types()[i] == fluid) U[i] = Vec3(gamma * p.positions()[i].y(), 0, 0);
  }
}

}  // namespace

// At rest the walls carry the water's weight, rho g H per metre of floor, and
// the side wall rho g H^2 / 2 at H / 3 above the floor. The pair sum is a
// discrete surface integral, off at the corners, where the lattice's kernel
// sums are one-sided in two directions: 0.26 % low in both forces and 0.7 %
// in the moment here.
TEST_F(WallSensors, ForcesOfAHydrostaticTankAreItsWeightAndTheSideWallsLoad) {
  Case c(freshCaseDir("forces", 2));
  closedTankScene(c, 0);
  for (const char* from : {"fluid", "wallParticles"}) {
    SCOPED_TRACE(from);
    const std::string f = std::string(" pressureFrom ") + from + ";";
    auto all = make(c, std::string("all_") + from, "type forces;" + f);
    auto right = make(c, std::string("right_") + from, "type forces; box ((1 -1 0) (2 2 0)); CofR (1 0 0);" + f);
    const auto a = lastRow(c, *all, "forces.dat");
    const auto r = lastRow(c, *right, "forces.dat");
    ASSERT_EQ(a.size(), 13u);
    ASSERT_EQ(r.size(), 13u);
    const scalar weight = rho * g * H * 1.0;
    EXPECT_NEAR(a[1], 0, 1e-9 * weight);  // the side walls' loads cancel
    EXPECT_NEAR(a[2], -weight, 0.005 * weight);
    EXPECT_NEAR(r[1], rho * g * H * H / 2, 0.005 * rho * g * H * H / 2);
    EXPECT_NEAR(r[9], -rho * g * H * H * H / 6, 0.015 * rho * g * H * H * H / 6);  // M_z about the foot
    for (int k = 4; k <= 6; ++k) EXPECT_EQ(a[k], 0);                               // nu = 0 here
  }
}

// A shear flow U = gamma y over the floor drags it with mu gamma per metre.
// The wall's velocity is Adami's mirror of the fluid's kernel average, not
// the profile continued exactly: the reading is 3.4 % low.
TEST_F(WallSensors, ForcesOfAShearFlowDragTheFloor) {
  const fs::path dir = freshCaseDir("shear", 2);
  std::ofstream(dir / "constant" / "physicalProperties") << "rho " << rho << ";\nnu 1e-3;\ng (0 -" << g << " 0);\n";
  Case c(dir);
  const scalar gamma = 2;
  closedTankScene(c, gamma);
  auto floor = make(c, "floor", "type forces; box ((-1 -1 0) (2 0 0));");
  const auto r = lastRow(c, *floor, "forces.dat");
  const scalar mu = rho * 1e-3;
  EXPECT_NEAR(r[4], mu * gamma * 1.0, 0.05 * mu * gamma);
}

TEST_F(WallSensors, BadForcesAreLocatedErrors) {
  Case c(freshCaseDir("badForces", 2));
  closedTankScene(c, 0);
  expectIOError(c, "type forces;\nbox ((0 0 0));\n", 2, "two corners");
  expectIOError(c, "type forces;\nparticleTypes (wall fluid);\n", 2, "both in the set and the fluid");
  expectIOError(c, "type forces;\nparticleTypes (wal);\n", 2, "unknown particle type 'wal'");
  expectIOError(c, "type forces;\nkernel { type mps; }\n", 2, "no gradient");
}
