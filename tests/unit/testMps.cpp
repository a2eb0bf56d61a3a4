// The MPS plugin on hand-made particle sets: operators on exact fields
// (gradient of a linear field, Laplacian of a quadratic field), a compressed
// patch gets positive pressure, a closed box without a free surface stays
// solvable, and one pressure correction reduces the density error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>

#include "../../modules/solvers/mps/MpsOptions.hpp"
#include "numerics/Kernel.hpp"
#include "particles/NeighbourSearch.hpp"
#include "solver/ParticleSolver.hpp"

using namespace Spume;
namespace fs = std::filesystem;

namespace {

constexpr scalar l0 = 0.01;

class Mps : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { setenv("SPUME_PLUGIN_PATH", SPUME_BINARY_DIR "/lib/spume", 1); }
};

// Lattice of nx x ny fluid particles, surrounded by 2 wall + 2 dummy layers
// on every side (closed) or on the floor and sides only (open).
void lattice(ParticleSet& p, int nx, int ny, bool closed) {
  p = ParticleSet(2);
  p.setTypeNames({"fluid", "wall", "dummy"});
  const int L = 4;
  for (int i = -L; i < nx + L; ++i)
    for (int j = -L; j < ny + (closed ? L : 0); ++j) {
      const int out = std::max({-i, i - (nx - 1), -j, closed ? j - (ny - 1) : 0, 0});
      const std::size_t k = p.size();
      p.resize(k + 1);
      p.positions()[k] = Vec3((i + 0.5) * l0, (j + 0.5) * l0, 0);
      p.ids()[k] = static_cast<globalId>(k);
      p.types()[k] = out == 0 ? 0 : (out <= 2 ? 1 : 2);
    }
}

fs::path caseDir(const std::string& name, const std::string& schemes) {
  const fs::path dir = fs::temp_directory_path() / ("spumeMps_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "system");
  fs::create_directories(dir / "constant");
  std::ofstream(dir / "system" / "controlDict")
      << "solver mps; dimensions 2; endTime 1; deltaT 1e-3; writeInterval 1;\n";
  std::ofstream(dir / "system" / "schemes") << "kernel { type mps; }\n" << schemes;
  std::ofstream(dir / "system" / "solution") << "p { solver cg; tolerance 1e-10; maxIter 5000; }\n";
  std::ofstream(dir / "constant" / "physicalProperties") << "rho 1000; nu 0; g (0 0 0);\n";
  return dir;
}

// One full step of the solver's hooks, as spumeRun runs them.
void step(Case& c, ParticleSolver& s) {
  c.time().advance();
  s.checkDeltaT();
  s.preSolve();
  s.updateNeighbours();
  s.explicitStep();
  s.pressureStep();
  s.correct();
  s.postSolve();
}

std::unique_ptr<ParticleSolver> makeSolver(Case& c, int nx, int ny, bool closed) {
  c.setParticleSpacing(l0);
  lattice(c.particles(), nx, ny, closed);
  auto s = ParticleSolver::Table::New("mps", "", 0, c);
  s->initialise();
  return s;
}

scalar n0Of(const std::string& re = "2.1") {
  auto k = Kernel::New(Dictionary::fromString("type mps; re " + re + ";"), 2, l0);
  return latticeSums(*k).n0;
}

// RMS of (n - n0) / n0 over fluid particles at least `margin` cells inside.
scalar densityError(const ParticleSet& p, int nx, int ny, int margin) {
  NeighbourSearch search(2, 2.1 * l0);
  NeighbourList list;
  search.build(p.positions(), list);
  auto k = Kernel::New(Dictionary::fromString("type mps; re 2.1;"), 2, l0);
  std::vector<scalar> w;
  k->weights(list, w);
  const scalar n0 = n0Of();
  scalar err = 0;
  int count = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.positions()[i];
    if (p.types()[i] != 0 || x.x() < margin * l0 || x.x() > (nx - margin) * l0 || x.y() < margin * l0 ||
        x.y() > (ny - margin) * l0)
      continue;
    scalar n = 0;
    for (std::size_t a = list.begin(i); a < list.end(i); ++a) n += w[a];
    err += (n - n0) * (n - n0) / (n0 * n0);
    ++count;
  }
  return std::sqrt(err / count);
}

}  // namespace

TEST_F(Mps, GradientOfALinearFieldIsExactInside) {
  // Interior particles of a perfect lattice: sum_j (r_ij (x) r_ij) w / r^2 = n0/d I
  // by symmetry, so eq. 7a is exact for a linear field (without the minimum
  // shift, which a linear field's symmetric neighbourhood cancels).
  Case c(caseDir("gradient", ""));
  auto s = makeSolver(c, 20, 20, true);
  const ParticleSet& p = c.particles();
  NeighbourSearch search(2, 2.1 * l0);
  NeighbourList list;
  search.build(p.positions(), list);
  auto k = Kernel::New(Dictionary::fromString("type mps; re 2.1;"), 2, l0);
  std::vector<scalar> w;
  k->weights(list, w);
  std::vector<scalar> phi(p.size());
  const Vec3 a(3.0, -2.0, 0);
  for (std::size_t i = 0; i < p.size(); ++i) phi[i] = 5 + a.dot(p.positions()[i]);
  MpsContext ctx;
  ctx.dim = 2;
  ctx.l0 = l0;
  ctx.list = &list;
  ctx.wG = &w;
  ctx.n0G = n0Of();
  ctx.type = &p.types();
  ctx.fluid = 0;
  ctx.wall = 1;
  ctx.dummy = 2;
  for (const char* type : {"standard", "corrected"}) {
    auto grad = MpsGradient::Table::New(type, "", 0, Dictionary());
    std::vector<Vec3> g;
    grad->gradient(ctx, phi, g);
    int checked = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.positions()[i];
      if (p.types()[i] != 0 || x.x() < 3 * l0 || x.x() > 17 * l0 || x.y() < 3 * l0 || x.y() > 17 * l0) continue;
      EXPECT_NEAR((g[i] - a).norm(), 0.0, 1e-9 * a.norm()) << type << " " << i;
      ++checked;
    }
    EXPECT_GT(checked, 100);
  }
}

TEST_F(Mps, LaplacianOfAQuadraticFieldIsExactInside) {
  // eq. 7c with lambda from the lattice: lap(x^2 + 2 y^2) = 6 exactly on a
  // perfect lattice (lambda is defined to make it so).
  Case c(caseDir("laplacian", ""));
  auto s = makeSolver(c, 24, 24, true);
  const ParticleSet& p = c.particles();
  NeighbourSearch search(2, 3.1 * l0);
  NeighbourList list;
  search.build(p.positions(), list);
  auto k = Kernel::New(Dictionary::fromString("type mps; re 3.1;"), 2, l0);
  std::vector<scalar> w;
  k->weights(list, w);
  const LatticeSums sums = latticeSums(*k);
  MpsContext ctx;
  ctx.dim = 2;
  ctx.l0 = l0;
  ctx.list = &list;
  ctx.wL = &w;
  ctx.n0L = sums.n0;
  ctx.lambdaL = sums.lambda;
  ctx.reL = k->radius();
  // higherOrder is normalised on the lattice the same way (its published
  // constant would give 11.1 here).
  for (const char* type : {"standard", "higherOrder"}) {
    auto lap = MpsLaplacian::Table::New(type, "", 0, Dictionary());
    std::vector<scalar> a;
    lap->coefficients(ctx, a);
    int checked = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.positions()[i];
      if (x.x() < 4 * l0 || x.x() > 20 * l0 || x.y() < 4 * l0 || x.y() > 20 * l0) continue;
      scalar sum = 0;
      for (std::size_t q = list.begin(i); q < list.end(i); ++q) {
        const Vec3& y = p.positions()[list.j[q]];
        sum += a[q] * ((y.x() * y.x() + 2 * y.y() * y.y()) - (x.x() * x.x() + 2 * x.y() * x.y()));
      }
      EXPECT_NEAR(sum, 6.0, 1e-6) << type << " particle " << i;
      ++checked;
    }
    EXPECT_GT(checked, 100) << type;
  }
}

TEST_F(Mps, CompressedPatchGetsPositivePressure) {
  Case c(caseDir("compressed", ""));
  auto s = makeSolver(c, 20, 20, false);
  ParticleSet& p = c.particles();
  // Squeeze the particles around the centre towards it by 10%.
  const Vec3 centre(10 * l0, 10 * l0, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    Vec3& x = p.positions()[i];
    if (p.types()[i] == 0 && (x - centre).norm() < 3 * l0) x = centre + 0.9 * (x - centre);
  }
  step(c, *s);
  const auto& pr = p.field<scalar>("p");
  scalar inside = 0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if ((p.positions()[i] - centre).norm() < 2 * l0) {
      inside += pr[i];
      ++n;
    }
  ASSERT_GT(n, 0);
  EXPECT_GT(inside / n, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_TRUE(std::isfinite(pr[i]));
}

TEST_F(Mps, ClosedBoxWithoutFreeSurfaceIsSolvable) {
  Case c(caseDir("closed", "freeSurface { type numberDensity; beta 0.5; }\n"));
  auto s = makeSolver(c, 12, 12, true);
  ParticleSet& p = c.particles();
  std::mt19937 rng(3);
  std::uniform_real_distribution<scalar> jitter(-0.05 * l0, 0.05 * l0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.types()[i] == 0) p.positions()[i] += Vec3(jitter(rng), jitter(rng), 0);
  ::testing::internal::CaptureStdout();
  step(c, *s);
  const std::string log = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(log.find("Solving for p"), std::string::npos) << log;
  const auto& fs = p.field<label>("freeSurface");
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.types()[i] == 0) {
      EXPECT_EQ(fs[i], 0) << "no fluid particle may be on a free surface here";
    }
  }
  for (const auto& v : p.field<scalar>("p")) ASSERT_TRUE(std::isfinite(v));
}

// A closed box full of water under gravity fixes its pressure only up to a
// constant: the solver takes out the part of the source no incompressible
// flow can meet and sets the least pressure to 0, so that the pressure is the
// weight of the water above (rho g H at the bottom after a few steps), not
// the regularisation's huge constant.
TEST_F(Mps, ClosedBoxFullOfWaterHasAHydrostaticPressure) {
  Case c(caseDir("closedGravity", ""));
  std::ofstream(c.path() / "constant" / "physicalProperties") << "rho 1000; nu 1e-6; g (0 -9.81 0);\n";
  Case g(c.path());
  auto s = makeSolver(g, 12, 12, true);
  ParticleSet& p = g.particles();
  ::testing::internal::CaptureStdout();
  for (int k = 0; k < 20; ++k) step(g, *s);
  ::testing::internal::GetCapturedStdout();
  const auto& pr = p.field<scalar>("p");
  const scalar H = 12 * l0, rhoGH = 1000 * 9.81 * H;
  scalar least = 1e300, bottom = 0;
  int n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.types()[i] == 2) continue;
    least = std::min(least, pr[i]);
    if (p.types()[i] == 0 && p.positions()[i].y() < l0) {
      bottom += pr[i];
      ++n;
    }
  }
  bottom /= n;
  std::cout << "closed box: least p " << least << " Pa, bottom row " << bottom / rhoGH << " rho g H\n";
  EXPECT_EQ(least, 0);
  EXPECT_NEAR(bottom / rhoGH, 1, 0.25);
}

TEST_F(Mps, PressureCorrectionReducesTheDensityError) {
  const char* radii = std::getenv("SPUME_TEST_RADII");
  Case c(
      caseDir("correction", std::string("sourceTerm { type numberDensity; relaxation 1; }\n") + (radii ? radii : "")));
  auto s = makeSolver(c, 20, 20, true);
  ParticleSet& p = c.particles();
  std::mt19937 rng(7);
  std::uniform_real_distribution<scalar> jitter(-0.03 * l0, 0.03 * l0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.types()[i] == 0) p.positions()[i] += Vec3(jitter(rng), jitter(rng), 0);
  const scalar before = densityError(p, 20, 20, 3);
  ::testing::internal::CaptureStdout();
  step(c, *s);
  ::testing::internal::GetCapturedStdout();
  const scalar after = densityError(p, 20, 20, 3);
  EXPECT_LT(after, 0.7 * before) << "before " << before << " after " << after;
}
