// The rigid motions of libgeometry.so (family motion) against their exact
// placements and velocities: a linear ramp, a rotation about an axis off the
// origin (radius kept, velocity omega x (x - axis point), the velocity the
// derivative of the placement), and tables of displacement and angle with
// their located errors.
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>

#include "core/error.hpp"
#include "dictionary/Dictionary.hpp"
#include "geometry/Motion.hpp"
#include "geometry/NoSlipMirror.hpp"
#include "io/TimeTable.hpp"

using namespace Spume;
namespace fs = std::filesystem;

namespace {

class Motions : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { setenv("SPUME_PLUGIN_PATH", SPUME_BINARY_DIR "/lib/spume", 1); }
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("spumeMotion_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::unique_ptr<Motion> motion(const std::string& text, int dim = 3) {
    dicts_.push_back(std::make_unique<Dictionary>(Dictionary::fromString(text, "motionDict")));
    return Motion::New(*dicts_.back(), GeometrySource{dim, dir_});
  }
  std::string failure(const std::string& text, int dim = 3) {
    // The message, and "@ file:line" where it is located.
    try {
      motion(text, dim);
    } catch (const FatalIOError& e) {
      return std::string(e.what()) + " @ " + fs::path(e.file()).filename().string() + ":" + std::to_string(e.line());
    } catch (const FatalError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for: " << text;
    return "";
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  // The velocity of the body's point x0 at time t by a central difference of its placement.
  static Vec3 differenced(const Motion& m, const Vec3& x0, scalar t, scalar h = 1e-6) {
    return (m.at(t + h)(x0) - m.at(t - h)(x0)) / (2 * h);
  }
  fs::path dir_;
  std::vector<std::unique_ptr<Dictionary>> dicts_;
};

TEST_F(Motions, LinearRampsToItsVelocity) {
  auto m = motion("type linear; velocity (2 0 1); rampTime 0.5;");
  const Vec3 x0(1, 2, 3);
  EXPECT_NEAR((m->at(0)(x0) - x0).norm(), 0, 1e-15);
  EXPECT_NEAR((m->at(-1)(x0) - x0).norm(), 0, 1e-15);  // at rest before time 0
  // During the ramp c = U t^2 / (2 T); after it c = U (t - T/2).
  EXPECT_NEAR((m->at(0.25)(x0) - x0 - Vec3(2, 0, 1) * 0.0625).norm(), 0, 1e-14);
  EXPECT_NEAR((m->at(2)(x0) - x0 - Vec3(2, 0, 1) * 1.75).norm(), 0, 1e-14);
  for (scalar t : {0.1, 0.3, 0.7, 2.0}) {
    EXPECT_NEAR((m->velocity(m->at(t)(x0), t) - differenced(*m, x0, t)).norm(), 0, 1e-8) << t;
  }
  EXPECT_NEAR((m->velocity(x0, 1) - Vec3(2, 0, 1)).norm(), 0, 1e-15);
}

TEST_F(Motions, RotationKeepsRadiiAndMovesAtOmegaCrossR) {
  const Vec3 o(0.3, -0.2, 0.1), a = Vec3(1, 2, 2) / 3;
  auto m = motion("type rotating; origin (0.3 -0.2 0.1); axis (1 2 2); omega 3; rampTime 0.2;");
  const Vec3 x0(1, 0.5, -0.4);
  const auto radius = [&](const Vec3& x) { return ((x - o) - (x - o).dot(a) * a).norm(); };
  for (scalar t : {0.05, 0.15, 0.5, 3.0}) {
    const Vec3 x = m->at(t)(x0);
    EXPECT_NEAR(radius(x), radius(x0), 1e-14) << t;
    EXPECT_NEAR((x - o).dot(a), (x0 - o).dot(a), 1e-14) << t;
    const Vec3 w = m->angularVelocity(t);
    EXPECT_NEAR((m->velocity(x, t) - w.cross(x - o)).norm(), 0, 1e-14) << t;
    EXPECT_NEAR((m->velocity(x, t) - differenced(*m, x0, t)).norm(), 0, 1e-7) << t;
    EXPECT_NEAR((m->at(t).inverse(x) - x0).norm(), 0, 1e-14) << t;
  }
  EXPECT_NEAR((m->angularVelocity(1) - 3 * a).norm(), 0, 1e-15);
  EXPECT_NEAR((m->angularVelocity(0.1) - 1.5 * a).norm(), 0, 1e-15);  // half way up the ramp
  // Angle after the ramp: omega (t - T/2); a quarter turn about z in 2D.
  auto q = motion("type rotating; origin (1 1 0); omega 1;", 2);
  const Vec3 y = q->at(std::numbers::pi / 2)(Vec3(2, 1, 0));
  EXPECT_NEAR((y - Vec3(1, 2, 0)).norm(), 0, 1e-14);
  EXPECT_NE(failure("type rotating; origin (0 0 0); axis (1 0 0); omega 1;", 2).find("axis must be (0 0 1)"),
            std::string::npos);
  EXPECT_NE(failure("type rotating; origin (0 0 0); axis (0 0 0); omega 1;").find("no length"), std::string::npos);
}

TEST_F(Motions, TableOfDisplacementsIsLinearBetweenRows) {
  write("piston.dat", "# t dx dy dz\n0 0 0 0\n1 0.5 0 0\n\n3 0.5 1 0   # then up\n");
  auto m = motion("type table; file \"piston.dat\";");
  const Vec3 x0(0, 0, 0);
  EXPECT_NEAR((m->at(0.5)(x0) - Vec3(0.25, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((m->at(2)(x0) - Vec3(0.5, 0.5, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((m->at(10)(x0) - Vec3(0.5, 1, 0)).norm(), 0, 1e-15);  // held after the last row
  EXPECT_NEAR((m->velocity(x0, 0.5) - Vec3(0.5, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((m->velocity(x0, 2) - Vec3(0, 0.5, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR(m->velocity(x0, 10).norm(), 0, 1e-15);
  // Relative to time 0: a table that starts displaced moves the body by the difference only.
  write("offset.dat", "-1 1 1 1\n1 3 1 1\n");
  auto k = motion("type table; file \"offset.dat\";");
  EXPECT_NEAR((k->at(0)(x0)).norm(), 0, 1e-15);
  EXPECT_NEAR((k->at(1)(x0) - Vec3(1, 0, 0)).norm(), 0, 1e-15);
}

TEST_F(Motions, TableOfAnglesTurnsAboutItsAxis) {
  write("gear.dat", "0 0\n1 90\n");
  auto m = motion("type table; file \"gear.dat\"; quantity angle; origin (1 0 0);", 2);
  EXPECT_NEAR((m->at(1)(Vec3(2, 0, 0)) - Vec3(1, 1, 0)).norm(), 0, 1e-14);
  EXPECT_NEAR((m->angularVelocity(0.5) - Vec3(0, 0, std::numbers::pi / 2)).norm(), 0, 1e-14);
  const Vec3 x = m->at(0.5)(Vec3(2, 0, 0));
  EXPECT_NEAR((m->velocity(x, 0.5) - differenced(*m, Vec3(2, 0, 0), 0.5)).norm(), 0, 1e-7);
}

// The table under the motion and the inflow: linear between rows, held beyond them, and its
// integral exact (trapezoids and the held ends).
TEST_F(Motions, TimeTableInterpolatesAndIntegratesExactly) {
  write("speed.dat", "0 0\n0.2 0.5\n0.4 0.5\n");
  const Dictionary d = Dictionary::fromString("file \"speed.dat\";", "inflow");
  const TimeTable t = TimeTable::read(dir_ / "speed.dat", 1, "speed", d.lookupEntry("file"));
  EXPECT_EQ(t.rows(), 3u);
  EXPECT_NEAR(t.value(0.1).x(), 0.25, 1e-15);
  EXPECT_NEAR(t.value(-1).x(), 0, 1e-15);
  EXPECT_NEAR(t.value(1).x(), 0.5, 1e-15);
  EXPECT_NEAR(t.slope(0.1).x(), 2.5, 1e-12);
  EXPECT_NEAR(t.slope(0.3).x(), 0, 1e-15);
  EXPECT_NEAR(t.integral(0, 0.2).x(), 0.05, 1e-15);
  EXPECT_NEAR(t.integral(0.05, 0.15).x(), 0.025, 1e-15);       // the ramp's middle: 0.1 x 0.25
  EXPECT_NEAR(t.integral(0, 1).x(), 0.05 + 0.8 * 0.5, 1e-14);  // held at 0.5 after the last row
  EXPECT_NEAR(t.integral(-1, 0).x(), 0, 1e-15);
  // Sums over steps make the whole integral, whatever the steps.
  scalar sum = 0;
  for (int k = 0; k < 37; ++k) sum += t.integral(k / 37.0 * 0.5, (k + 1) / 37.0 * 0.5).x();
  EXPECT_NEAR(sum, t.integral(0, 0.5).x(), 1e-15);
}

TEST_F(Motions, BrokenTablesAreLocated) {
  write("short.dat", "0 0 0 0\n1 2 3\n");
  EXPECT_NE(failure("type table; file \"short.dat\";").find("short.dat:2"), std::string::npos);
  write("back.dat", "0 0 0 0\n1 1 0 0\n0.5 2 0 0\n");
  const std::string back = failure("type table; file \"back.dat\";");
  EXPECT_NE(back.find("back.dat:3"), std::string::npos) << back;
  EXPECT_NE(back.find("times must increase"), std::string::npos) << back;
  write("text.dat", "0 0\n1 ninety\n");
  EXPECT_NE(failure("type table; file \"text.dat\"; quantity angle; origin (0 0 0);").find("text.dat:2"),
            std::string::npos);
  write("empty.dat", "# nothing\n");
  EXPECT_NE(failure("type table; file \"empty.dat\";").find("holds no row"), std::string::npos);
  EXPECT_NE(failure("type table; file \"missing.dat\";").find("cannot open"), std::string::npos);
  EXPECT_NE(failure("type table; file \"gear.dat\"; quantity angle;").find("needs the origin"), std::string::npos);
  EXPECT_NE(failure("type rotation;").find("did you mean 'rotating'"), std::string::npos);
}

}  // namespace

// The no-slip mirror of a turning wall (geometry/NoSlipMirror.hpp): fluid that turns with the wall as
// one rigid body has no shear to continue, so a wall particle lends exactly its own velocity; fluid in
// a linear shear about the mirror point is continued linearly through it.
TEST(NoSlipMirror, FluidTurningWithItsWallSeesNoShear) {
  const Vec3 V(0.1, -0.2, 0.05), W(0.3, -1.0, 2.5), c(0.01, 0.02, -0.03);
  const auto body = [&](const Vec3& x) -> Vec3 { return V + W.cross(x - c); };
  const Vec3 xw(0.02, -0.01, 0.005), toCentroid(0.003, 0.002, -0.001);
  // Fluid in rigid motion: its kernel average is the body's velocity at its centroid.
  const Vec3 mirrored = mirroredWallVelocity(body(xw), W, toCentroid, body(xw + toCentroid));
  EXPECT_LT((mirrored - body(xw)).norm(), 1e-15);
  // Fluid at the body's surface velocity plus a shear s: the wall particle gets the surface's
  // velocity minus that shear, the linear profile through the mirror point.
  const Vec3 shear(0.004, 0.001, 0);
  const Vec3 surface = body(xw + toCentroid / 2);
  EXPECT_LT((mirroredWallVelocity(body(xw), W, toCentroid, surface + shear) - (surface - shear)).norm(), 1e-15);
  // A fixed wall: the plain reflection 2 u_w - ubar_f.
  EXPECT_EQ(mirroredWallVelocity(Vec3::Zero(), Vec3::Zero(), toCentroid, shear), Vec3(-shear));
}
