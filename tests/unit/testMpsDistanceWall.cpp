// The MPS distance-function wall (modules/solvers/mps/MpsDistanceFunctionWall)
// on water at rest in a tank with no wall particles
// (tests/cases/mpsDistanceWall2D, tutorials/mps/hydrostatic2D's water): the
// wall weight fills the number density of the particles next to the wall
// to n0, no particle comes nearer the wall than minDistance, and the
// time-averaged pressure at the probes settles to rho g (H - y).
#include <gtest/gtest.h>

#include <cmath>

#include "CaseRun.hpp"
#include "io/TimeDirectory.hpp"
#include "solver/Case.hpp"
#include "solver/ParticleSolver.hpp"

using namespace Spume;
using namespace Spume::test;

namespace {

const scalar rho = 1000, g = 9.81, H = 0.1, l0 = 0.005, W = 0.05;

// Time-averaged value of each probe column over t >= from.
std::vector<scalar> averages(const fs::path& file, scalar from) {
  std::ifstream in(file);
  std::vector<scalar> sum;
  long rows = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    scalar t, v;
    s >> t;
    if (t < from) continue;
    std::size_t k = 0;
    while (s >> v) {
      if (sum.size() <= k) sum.push_back(0);
      sum[k++] += v;
    }
    ++rows;
  }
  for (scalar& v : sum) v /= static_cast<scalar>(rows);
  return sum;
}

}  // namespace

// A distance-function wall that moves (a solid with a motion): a piston of the distance field, no
// particles, pushes water along a channel (tests/cases/pistonChannelMps2D with the walls as
// solids): the water's centre moves with it and no particle is ever behind its face (it keeps
// minDistance, l0/4).
TEST(MpsDistanceWall, AMovingWallPushesTheWater) {
  const fs::path dir = copyCase("pistonChannelMps2D", "movingWall", "spumeMpsDistanceWall");
  fs::remove(dir / "constant" / "boundaries");
  std::ofstream(dir / "system" / "particleDict")
      << "l0 0.01;\nregions { water { type box; min (0 0 0); max (0.1 0.1 0); } }\n";
  std::ofstream(dir / "system" / "schemes")
      << "kernel { type mps; }\nradii { numberDensity 2.1; gradient 2.1; laplacian 3.1; }\n"
      << "sourceTerm { type numberDensity; relaxation 0.2; }\nfreeSurface { type numberDensity; beta 0.97; }\n"
      << "gradient { type standard; }\nlaplacian { type standard; }\n"
      << "wall { type distanceFunction; solids {\n"
      << "  channel { type box; min (-1 0 0); max (1 0.1 0); side outside; }\n"
      << "  piston { type box; min (-0.05 -1 0); max (0 1 0); side inside;\n"
      << "           motion { type linear; velocity (0.5 0 0); rampTime 0.1; } } } }\n";
  ASSERT_EQ(runInCase(bin + "spumeGen", dir).code, 0);
  auto r = runInCase(bin + "spumeRun", dir, RunOptions::limited(300));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  for (const char* time : {"0.1", "0.2", "0.3"}) {
    const scalar t = std::stod(time);
    const scalar face = t < 0.1 ? 0.5 * t * t / (2 * 0.1) : 0.5 * (t - 0.05);  // the ramp, then 0.5 m/s
    const ParticleSet p = readTimeDirectory(dir / time);
    scalar centre = 0, rear = 1e9;
    for (const Vec3& x : p.positions()) {
      centre += x.x() / static_cast<scalar>(p.size());
      rear = std::min(rear, x.x());
    }
    std::cout << "t = " << time << ": piston face at " << face << " m, the water's centre moved " << centre - 0.05
              << " m, its rear " << (rear - face) / 0.01 << " l0 ahead of the face\n";
    EXPECT_GE(rear - face, 0.25 * 0.01 * (1 - 1e-6)) << time;
    EXPECT_NEAR(centre - 0.05, face, 0.1 * face + 0.002) << time;
  }
}

// The wall weight Z_N(d) is the number density the missing wall lattice would give: fluid particles
// on the lattice filling a box, whose outside is the distance-function wall, get n = n0 from their
// fluid neighbours plus Z_N at their distance from the floor, to the table's interpolation (1e-4),
// in 2D and 3D. A check of the table against a direct lattice sum.
TEST(MpsDistanceWall, WallWeightCompletesTheLatticeNumberDensity) {
  for (int dim : {2, 3}) {
    const fs::path dir = fs::temp_directory_path() / ("spumeMpsWallWeight_" + std::to_string(getpid())) /
                         ("case" + std::to_string(dim) + "D");
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
    fs::create_directories(dir / "constant");
    const int nx = 12, nz = dim == 3 ? 12 : 1;
    const scalar L = nx * l0;
    std::ofstream(dir / "system" / "controlDict")
        << "solver mps; dimensions " << dim << "; endTime 1; deltaT 1e-3; writeInterval 1;\n";
    std::ofstream(dir / "system" / "schemes")
        << "kernel { type mps; }\ngradient { type standard; }\nfreeSurface { type numberDensity; }\n"
        << "wall { type distanceFunction; solids { box { type box; min (0 0 0); max (" << L << ' ' << L << ' '
        << (dim == 3 ? L : 0) << "); side outside; } } }\n";
    std::ofstream(dir / "system" / "solution") << "p { solver cg; tolerance 1e-8; maxIter 1000; }\n";
    std::ofstream(dir / "constant" / "physicalProperties") << "rho 1000; nu 0; g (0 0 0);\n";
    setenv("SPUME_PLUGIN_PATH", pluginDir.c_str(), 1);
    Case c(dir);
    c.setParticleSpacing(l0);
    ParticleSet& p = c.particles();
    p = ParticleSet(dim);
    p.setTypeNames({"fluid"});
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < nx; ++j)
        for (int i = 0; i < nx; ++i) {
          const std::size_t q = p.size();
          p.resize(q + 1);
          p.positions()[q] = Vec3((i + 0.5) * l0, (j + 0.5) * l0, dim == 3 ? (k + 0.5) * l0 : 0);
          p.ids()[q] = static_cast<globalId>(q);
          p.types()[q] = 0;
        }
    auto solver = ParticleSolver::Table::New("mps", "", 0, c);
    testing::internal::CaptureStdout();
    solver->initialise();
    c.time().advance();
    solver->updateNeighbours();
    const std::string log = testing::internal::GetCapturedStdout();
    // n0 of the number-density radius 2.1, from the solver's log.
    const std::size_t at = log.find("n0 = ");
    ASSERT_NE(at, std::string::npos) << log;
    const scalar n0 = std::stod(log.substr(at + 5));
    const auto& n = p.field<scalar>("n");
    long checked = 0;
    scalar worst = 0;
    for (std::size_t q = 0; q < p.size(); ++q) {
      const Vec3& x = p.positions()[q];
      // Three rows next to the floor, 3 l0 or more from every other face: the floor's wall alone.
      bool inner = x.y() < 3 * l0;
      for (int d = 0; d < dim; ++d)
        if (d != 1) inner = inner && x[d] > 3 * l0 && x[d] < L - 3 * l0;
      if (!inner) continue;
      worst = std::max(worst, std::abs(n[q] / n0 - 1));
      ++checked;
    }
    EXPECT_GT(checked, dim == 3 ? 100 : 10);
    std::cout << dim << "D: n / n0 - 1 within " << worst << " over " << checked << " particles next to the floor\n";
    EXPECT_LT(worst, 1e-4) << dim << "D";
  }
}

TEST(MpsDistanceWall, WaterAtRestInATankWithoutWallParticles) {
  const fs::path dir = copyCase("mpsDistanceWall2D", "rest", "spumeDistanceWall");
  auto r = runInCase(bin + "spumeGen", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  r = runInCase(bin + "spumeRun", dir, RunOptions::limited(300));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // n0 of the MPS kernel at re = 2.1 l0 in 2D, from the log.
  const std::string tag = "n0 = ";
  const scalar n0 = std::stod(r.out.substr(r.out.find(tag) + tag.size()));
  for (const char* t : {"0.25", "1"}) {
    const ParticleSet p = readTimeDirectory(dir / t);
    ASSERT_EQ(p.size(), 200u);
    const auto& n = p.field<scalar>("n");
    scalar nBottom = 0;
    long bottom = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.positions()[i];
      const scalar d = std::min({x.x(), W - x.x(), x.y()});
      EXPECT_GE(d, 0.25 * l0 * (1 - 1e-6)) << "particle " << p.ids()[i] << " at t = " << t;
      // The bottom row away from the corners: fluid above, wall weight below.
      if (x.y() < 0.75 * l0 && x.x() > 3 * l0 && x.x() < W - 3 * l0) {
        nBottom += n[i];
        ++bottom;
      }
    }
    ASSERT_GT(bottom, 0);
    EXPECT_NEAR(nBottom / bottom / n0, 1, 0.01) << "t = " << t;
  }
  const std::vector<scalar> ys = {0.005, 0.025, 0.05, 0.075};
  const auto p = averages(dir / "postProcessing" / "bottom" / "0" / "p.dat", 0.5);
  ASSERT_EQ(p.size(), ys.size());
  for (std::size_t k = 0; k < ys.size(); ++k)
    EXPECT_NEAR(p[k], rho * g * (H - ys[k]), 0.05 * rho * g * H) << "probe at y = " << ys[k];
}

TEST(MpsDistanceWall, RefusesWallParticles) {
  const fs::path dir = copyCase("mpsDistanceWall2D", "withWalls", "spumeDistanceWall");
  std::ofstream(dir / "system" / "particleDict")
      << "l0 0.005;\nregions\n{\n    water { type fluidBox; min (0 0 0); max (0.05 0.1 0); }\n"
         "    tank { type tank; min (0 0 0); max (0.05 0.13 0); }\n}\n";
  auto r = runInCase(bin + "spumeGen", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  r = runInCase(bin + "spumeRun", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("wall distanceFunction has no wall particles"), std::string::npos) << r.err;
}
