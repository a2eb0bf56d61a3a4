// No leaks through walls from STL files: the dam break of
// tutorials/mps/damBreakSTL3D (a column collapsing onto a wedge in a tank,
// both from STL files) at l0 = 0.02 m for 2 s, with mps and wall particles,
// mps and the distance-function wall built from the same two STL files, and
// wcsph. At every written state no fluid particle is behind a wall: more
// than l0 on the solid side of its surface (outside the tank below its open
// top, or inside the wedge), i.e. behind the first layer of wall particles,
// whose centres lie at depths (0, l0]. Less is no leak: on the staircase of
// wall particles along the wedge's slope a fluid particle sits in a notch up
// to 0.6 l0 past the face (mps). The largest depth on a solid side is
// printed. Labelled long (minutes at one thread).
#include <gtest/gtest.h>

#include <cstdio>

#include "CaseRun.hpp"
#include "dictionary/Dictionary.hpp"
#include "geometry/Solid.hpp"
#include "io/TimeDirectory.hpp"

using namespace Spume;
using namespace Spume::test;

namespace {

const std::string tutorial = std::string(SPUME_SOURCE_DIR) + "/tutorials/mps/damBreakSTL3D";

fs::path copyTutorial(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("spumeNoLeaks_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  // The case alone (a tutorial run in the source tree leaves time directories).
  for (const char* f : {"system", "constant"}) fs::copy(fs::path(tutorial) / f, dir / f, fs::copy_options::recursive);
  setEntry(dir / "system" / "particleDict", "l0", "0.02");
  setEntry(dir / "system" / "controlDict", "endTime", "2");
  setEntry(dir / "system" / "controlDict", "writeInterval", "0.05");
  return dir;
}

const scalar l0 = 0.02;

// The fluid particles behind a wall over every written state, and the largest depth on a solid
// side.
long leaked(const fs::path& dir, scalar& deepest) {
  setenv("SPUME_PLUGIN_PATH", pluginDir.c_str(), 1);
  const Dictionary tankDict = Dictionary::fromString("type stl; file \"constant/geometry/tank.stl\";", "tank");
  const Dictionary wedgeDict = Dictionary::fromString("type stl; file \"constant/geometry/obstacle.stl\";", "wedge");
  const auto tank = Solid::New(tankDict, GeometrySource{3, dir});
  const auto wedge = Solid::New(wedgeDict, GeometrySource{3, dir});
  long count = 0;
  int states = 0;
  for (const auto& t : listTimeDirectories(dir)) {
    const ParticleSet p = readTimeDirectory(dir / t.name);
    ++states;
    std::vector<Vec3> fluid;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.typeNames()[p.types()[i]] == "fluid") fluid.push_back(p.positions()[i]);
    std::vector<scalar> dTank, dWedge;
    tank->signedDistances(fluid, dTank);
    wedge->signedDistances(fluid, dWedge);
    for (std::size_t i = 0; i < fluid.size(); ++i) {
      const scalar depth = std::max(fluid[i].y() < 0.4 ? dTank[i] : scalar(0), -dWedge[i]);
      deepest = std::max(deepest, depth);
      const bool out = depth > l0;
      if (out && count < 5)
        ADD_FAILURE() << dir.filename() << " at " << t.name << ": fluid at (" << fluid[i].transpose()
                      << ") is behind a wall (tank " << dTank[i] << " m, wedge " << dWedge[i] << " m)";
      count += out;
    }
  }
  EXPECT_EQ(states, 41) << "the states 0, 0.05, ..., 2";
  return count;
}

void runAndCount(const fs::path& dir) {
  ASSERT_EQ(runInCase(bin + "spumeGen", dir).code, 0);
  auto r = runInCase(bin + "spumeRun", dir, RunOptions::limited(3000));
  ASSERT_EQ(r.code, 0) << r.out.substr(r.out.size() > 4000 ? r.out.size() - 4000 : 0) << r.err;
  scalar deepest = 0;
  const long n = leaked(dir, deepest);
  std::cout << dir.filename() << ": " << n << " fluid particles behind a wall over 2 s; the deepest on a solid side "
            << deepest / l0 << " l0\n";
  EXPECT_EQ(n, 0);
}

TEST(NoLeaks, MpsWithWallParticles) { runAndCount(copyTutorial("mpsParticles")); }

TEST(NoLeaks, MpsWithDistanceFunctionWalls) {
  const fs::path dir = copyTutorial("mpsDistanceFunction");
  std::ofstream(dir / "system" / "particleDict")
      << "l0 0.02;\nregions { water { type box; min (0 0 0); max (0.2 0.3 0.3); pressure hydrostatic; } }\n";
  std::ofstream(dir / "system" / "schemes", std::ios::app)
      << "wall { type distanceFunction; solids {\n"
      << "  tank { type stl; file \"constant/geometry/tank.stl\"; side outside; }\n"
      << "  wedge { type stl; file \"constant/geometry/obstacle.stl\"; side inside; } } }\n";
  runAndCount(dir);
}

TEST(NoLeaks, Wcsph) {
  const fs::path dir = copyTutorial("wcsph");
  setEntry(dir / "system" / "controlDict", "solver", "wcsph");
  std::ofstream(dir / "system" / "schemes") << "kernel { type wendlandC2; h 1.5; }\nboundary { type dynamic; }\n"
                                            << "densityDiffusion { type fourtakas; delta 0.1; }\n"
                                            << "viscosity { type artificial; alpha 0.02; }\nxsph off;\n";
  std::ofstream(dir / "constant" / "physicalProperties", std::ios::app) << "maxVelocity 2.5;\n";
  runAndCount(dir);
}

}  // namespace
