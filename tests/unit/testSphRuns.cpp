// wcsph end to end with spumeGen and spumeRun on the test cases
// tests/cases/sph*: no fluid particle crosses a wall in a coarse dam break,
// a run with a sound speed far too low or a time step over the acoustic
// limit stops with a message that says so, and (label verification, run by
// tests/sph/CMakeLists.txt with SPUME_VERIFICATION=1) the hydrostatic
// pressure of a tank at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "CaseRun.hpp"
#include "core/simd.hpp"
#include "io/TimeDirectory.hpp"

using namespace Spume;
using namespace Spume::test;

namespace {

// stdout and stderr together: the solver's messages in the order written.
RunResult run(const std::string& cmd, const fs::path& caseDir, const std::string& env = "") {
  RunOptions o;
  o.mergeStderr = true;
  o.env = env;
  return runInCase(cmd, caseDir, o);
}

fs::path freshCase(const std::string& source, const std::string& name) { return copyCase(source, name, "spumeSph"); }

// Where useAvx512() is false (a CPU without it, or SPUME_SIMD=off) spumeRun
// takes the scalar rows whatever pairPrecision says, so a comparison of
// AVX-512 builds would compare the scalar build with itself and pass.
const char* const noAvx512 = "no AVX-512 on this CPU (or SPUME_SIMD=off): only the scalar build runs";

// What spumeRun says of the build of its rows (WcsphSolver.cpp).
const std::string scalarRows = "pairs one at a time", doubleRows = "pairs eight at a time (AVX-512)",
                  singleRows = "pairs sixteen at a time (AVX-512, single-precision terms)";

}  // namespace

// The tank's inner space is [0, 0.3429] x [0, inf): a fluid particle centre
// outside it has crossed a wall.
TEST(SphRun, DamBreakFluidStaysInsideTheWalls) {
  const fs::path c = freshCase("sphDamBreak2D", "damBreak");
  auto gen = run(bin + "spumeGen", c);
  ASSERT_EQ(gen.code, 0) << gen.out;
  auto r = run(bin + "spumeRun", c);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto dirs = listTimeDirectories(c);
  ASSERT_GE(dirs.size(), 21u);
  EXPECT_EQ(dirs.back().name, "0.4");
  std::size_t fluidSeen = 0;
  for (const auto& d : dirs) {
    const ParticleSet p = readTimeDirectory(c / d.name);
    const label fluid = p.findType("fluid");
    std::size_t behind = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.types()[i] != fluid) continue;
      ++fluidSeen;
      const Vec3& x = p.positions()[i];
      if (x.x() < 0 || x.x() > 0.3429 || x.y() < 0) ++behind;
    }
    EXPECT_EQ(behind, 0u) << "fluid particles behind a wall at t = " << d.name;
  }
  EXPECT_EQ(fluidSeen, dirs.size() * 200u);
  // Between the writes too: the case counts the fluid behind each wall after
  // every step (particleCount); every count must be zero.
  for (const std::string name : {"behindLeftWall", "behindRightWall", "belowFloor"}) {
    std::istringstream in(slurp(c / "postProcessing" / name / "0" / "particleCount.dat"));
    std::string line;
    std::size_t steps = 0, worst = 0;
    std::string worstTime;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream row(line);
      std::string t;
      std::size_t n = 0;
      row >> t >> n;
      ++steps;
      if (n > worst) {
        worst = n;
        worstTime = t;
      }
    }
    EXPECT_GT(steps, 1000u) << name;
    EXPECT_EQ(worst, 0u) << name << ": " << worst << " fluid particles at t = " << worstTime;
  }
  fs::remove_all(c);
}

TEST(SphRun, StopsWhenTheSoundSpeedIsFarTooLow) {
  const fs::path c = freshCase("sphDamBreak2D", "lowSoundSpeed");
  setEntry(c / "constant/physicalProperties", "maxVelocity", "0.05");  // c0 = 0.5 m/s, flow 1.5 m/s
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  auto r = run(bin + "spumeRun", c);
  EXPECT_NE(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("is too low for this flow"), std::string::npos) << r.out.substr(r.out.size() - 2000);
  EXPECT_EQ(r.out.find("not finite"), std::string::npos);
  fs::remove_all(c);
}

TEST(SphRun, StopsWhenTheTimeStepExceedsTheAcousticLimit) {
  const fs::path c = freshCase("sphDamBreak2D", "largeDeltaT");
  setEntry(c / "system/controlDict", "adjustTimeStep", "no");
  setEntry(c / "system/controlDict", "deltaT", "1e-3");  // h/c0 = 0.0086/15 = 5.7e-4
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  auto r = run(bin + "spumeRun", c);
  EXPECT_NE(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("exceeds the acoustic limit"), std::string::npos) << r.out;
  fs::remove_all(c);
}

// Time average over t in [0.2, 0.5] s of the pressure of each fluid row
// against rho g (H - y) (within 3% at the bottom and along the profile), and
// the instantaneous RMS deviation of every row (within 8%).
TEST(SphVerification, HydrostaticPressure) {
  if (!std::getenv("SPUME_VERIFICATION")) GTEST_SKIP() << "label verification (tests/sph/CMakeLists.txt)";
  const fs::path c = freshCase("sphHydrostatic2D", "hydrostatic");
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  auto r = run(bin + "spumeRun", c);
  ASSERT_EQ(r.code, 0) << r.out;
  const scalar l0 = 0.005, H = 0.1, rhoG = 1000 * 9.81;
  const int rows = 20;
  std::vector<scalar> sum(rows, 0), sumSq(rows, 0);
  int samples = 0;
  for (const auto& d : listTimeDirectories(c)) {
    if (d.time < 0.2 - 1e-9) continue;
    const ParticleSet p = readTimeDirectory(c / d.name);
    const label fluid = p.findType("fluid");
    const auto& pr = p.field<scalar>("p");
    std::vector<scalar> rowP(rows, 0);
    std::vector<int> rowN(rows, 0);
    // Rows by the initial lattice row of each particle (ids are row by row).
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.types()[i] != fluid) continue;
      const int row = static_cast<int>(p.ids()[i] / 10);
      ASSERT_LT(row, rows);
      rowP[row] += pr[i];
      ++rowN[row];
    }
    for (int k = 0; k < rows; ++k) {
      const scalar expected = rhoG * (H - (k + 0.5) * l0);
      const scalar dev = rowP[k] / rowN[k] - expected;
      sum[k] += dev;
      sumSq[k] += dev * dev;
    }
    ++samples;
  }
  ASSERT_GE(samples, 15);
  const scalar pBottom = rhoG * H;
  for (int k = 0; k < rows; ++k) {
    const scalar mean = sum[k] / samples, rms = std::sqrt(sumSq[k] / samples);
    EXPECT_LT(std::abs(mean), 0.03 * pBottom) << "time-averaged pressure of row " << k;
    EXPECT_LT(rms, 0.08 * pBottom) << "RMS pressure error of row " << k;
    if (k == 0)
      std::cout << "bottom row: mean error " << mean / pBottom * 100 << "%, RMS " << rms / pBottom * 100
                << "% of rho g H\n";
  }
  fs::remove_all(c);
}

// Both time integrators continue a run exactly: the Verlet scheme's
// u^{n-1}, rho^{n-1} and step count, the step count that paces the
// reordering and the last acceleration (time-step limit) are written with
// the state, and the Verlet list's rebuild times do not change any sum.
TEST(SphRun, RestartGivesTheSameParticlesBitForBit) {
  for (const std::string scheme : {"symplectic", "verlet"}) {
    SCOPED_TRACE(scheme);
    const fs::path a = freshCase("sphDamBreak2D", "straight_" + scheme);
    const fs::path b = freshCase("sphDamBreak2D", "restarted_" + scheme);
    for (const auto& c : {a, b}) {
      setEntry(c / "system/schemes", "timeIntegration", "{ type " + scheme + "; eulerInterval 7; }");
      setEntry(c / "system/controlDict", "endTime", "0.12");
      ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
    }
    ASSERT_EQ(run(bin + "spumeRun", a).code, 0);
    setEntry(b / "system/controlDict", "endTime", "0.06");
    ASSERT_EQ(run(bin + "spumeRun", b).code, 0);
    setEntry(b / "system/controlDict", "endTime", "0.12");
    const RunResult r = run(bin + "spumeRun", b);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("Starting from time 0.06"), std::string::npos) << r.out;
    const ParticleSet pa = readTimeDirectory(a / "0.12"), pb = readTimeDirectory(b / "0.12");
    ASSERT_EQ(pa.size(), pb.size());
    EXPECT_EQ(pa.ids(), pb.ids());
    EXPECT_EQ(pa.positions(), pb.positions());
    EXPECT_EQ(pa.field<Vec3>("U"), pb.field<Vec3>("U"));
    EXPECT_EQ(pa.field<scalar>("rho"), pb.field<scalar>("rho"));
    if (scheme == "verlet") {
      EXPECT_TRUE(pa.hasField("Uprevious") && pa.hasField("rhoPrevious"));
    }
    fs::remove_all(a);
    fs::remove_all(b);
  }
}

// The fused pair loop (one pass for the pressure, the viscosity and the
// density diffusion: SphFusedRates; pair terms in double, where the order of
// additions is all that differs) and a pass per model (fusedPairLoop no,
// the path a model from another plugin takes) give the same motion, for each
// pair of models and both wall treatments, in 2D and 3D: the two differ only
// in the order of the additions, so after 0.05 s (about 1,500 steps in 2D, 370
// in the coarse 3D case tests/cases/sphDamBreak3D) positions, velocities
// and densities agree far below any physical difference. That a physical
// difference shows: switching the viscosity off moves them by much more.
namespace {

struct Combo {
  std::string viscosity, diffusion, boundary, source;
};

// Each pair of models of the plugin with both wall treatments, 2D and 3D.
const std::vector<Combo> combos{
    {"{ type artificial; alpha 0.02; }", "{ type fourtakas; delta 0.1; }", "{ type dynamic; }", "sphDamBreak2D"},
    {"{ type laminar; }", "{ type molteni; delta 0.1; }", "{ type dynamic; }", "sphDamBreak2D"},
    {"{ type artificial; alpha 0.05; }", "{ type none; }", "{ type adami; }", "sphDamBreak2D"},
    {"{ type artificial; alpha 0.02; }", "{ type fourtakas; delta 0.1; }", "{ type dynamic; }", "sphDamBreak3D"},
    {"{ type laminar; }", "{ type fourtakas; delta 0.1; }", "{ type adami; }", "sphDamBreak3D"}};

// The state after 0.05 s with the models of m, the pair loop fused or not,
// the AVX-512 pair terms in the given precision (pairPrecision), in the
// environment env; log receives spumeRun's output.
ParticleSet runWith(const Combo& m, const std::string& fused, const std::string& name, const std::string& env,
                    std::string& log, const std::string& precision = "double") {
  const fs::path c = freshCase(m.source, name);
  setEntry(c / "system/schemes", "viscosity", m.viscosity);
  setEntry(c / "system/schemes", "densityDiffusion", m.diffusion);
  setEntry(c / "system/schemes", "boundary", m.boundary);
  std::ofstream(c / "system/schemes", std::ios::app)
      << "fusedPairLoop " << fused << ";\npairPrecision " << precision << ";\n";
  setEntry(c / "system/controlDict", "endTime", "0.05");
  setEntry(c / "system/controlDict", "writeInterval", "0.05");
  setEntry(c / "constant/physicalProperties", "nu", "1e-4");
  EXPECT_EQ(run(bin + "spumeGen", c).code, 0);
  const RunResult r = run(bin + "spumeRun", c, env);
  EXPECT_EQ(r.code, 0) << r.out;
  log = r.out;
  ParticleSet p = readTimeDirectory(c / "0.05");
  fs::remove_all(c);
  return p;
}

// Field f of run b in the particle order of run a (by id: where a difference
// in the last digits moved a particle across a cell, the reordering puts it
// elsewhere).
template <class T>
std::vector<T> inOrderOf(const ParticleSet& a, const ParticleSet& b, const std::vector<T>& f) {
  std::map<label, std::size_t> at;
  for (std::size_t k = 0; k < b.size(); ++k) at[b.ids()[k]] = k;
  std::vector<T> out;
  for (const label id : a.ids()) out.push_back(f[at.at(id)]);
  return out;
}

// Largest difference of a field over its largest magnitude (densities: of
// their departure from 1000).
template <class Field>
scalar differ(const Field& a, const Field& b) {
  scalar d = 0, s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if constexpr (std::is_same_v<std::decay_t<decltype(a[i])>, Vec3>) {
      d = std::max(d, (a[i] - b[i]).norm());
      s = std::max(s, a[i].norm());
    } else {
      d = std::max(d, std::abs(a[i] - b[i]));
      s = std::max(s, std::abs(a[i] - 1000));
    }
  }
  return d / s;
}

}  // namespace

TEST(SphRun, FusedPairLoopEqualsAPassPerModel) {
  const auto runWith = [](const Combo& m, const std::string& fused, const std::string& name) {
    std::string log;
    ParticleSet p = ::runWith(m, fused, name, "", log);
    const bool saysFused = log.find("one pass over the pairs") != std::string::npos;
    EXPECT_EQ(saysFused, fused == "yes") << log;
    return p;
  };
  int k = 0;
  for (const Combo& m : combos) {
    SCOPED_TRACE(m.source + " " + m.viscosity + " " + m.diffusion + " " + m.boundary);
    const ParticleSet f = runWith(m, "yes", "fused" + std::to_string(k));
    const ParticleSet s = runWith(m, "no", "separate" + std::to_string(k));
    ++k;
    ASSERT_EQ(f.size(), s.size());
    ASSERT_EQ(f.ids(), s.ids());
    std::cout << m.source << " " << m.viscosity << " " << m.diffusion << " " << m.boundary
              << ": relative differences x " << differ(f.positions(), s.positions()) << ", U "
              << differ(f.field<Vec3>("U"), s.field<Vec3>("U")) << ", rho "
              << differ(f.field<scalar>("rho"), s.field<scalar>("rho")) << "\n";
    EXPECT_LT(differ(f.positions(), s.positions()), 1e-9);
    EXPECT_LT(differ(f.field<Vec3>("U"), s.field<Vec3>("U")), 1e-9);
    EXPECT_LT(differ(f.field<scalar>("rho"), s.field<scalar>("rho")), 1e-9);
    if (k == 1) {
      Combo inviscid = m;
      inviscid.viscosity = "{ type artificial; alpha 0; }";
      const ParticleSet v = runWith(inviscid, "yes", "inviscid");
      std::cout << "without viscosity: U differs by " << differ(f.field<Vec3>("U"), v.field<Vec3>("U")) << "\n";
      EXPECT_GT(differ(f.field<Vec3>("U"), v.field<Vec3>("U")), 1e-4);
    }
  }
}

// The double-precision AVX-512 build of the pair loop (pairPrecision double,
// SphPairSimd.hpp: eight pairs a vector, records transposed in registers,
// padded rows) and the scalar one (SPUME_SIMD=off) give the same motion for
// every combination of models, fused or a pass per model: they differ in the
// order of the additions (and fused multiply-adds) only. Skipped on a CPU
// without AVX-512, where only the scalar build runs. (The single-precision
// build: SinglePrecisionPairsAgreeWithDouble.)
TEST(SphRun, Avx512PairsEqualTheScalarPairs) {
  if (!useAvx512()) GTEST_SKIP() << noAvx512;
  std::string log;
  int k = 0;
  for (const Combo& m : combos) {
    for (const std::string fused : {"yes", "no"}) {
      SCOPED_TRACE(m.source + " " + m.viscosity + " " + m.diffusion + " " + m.boundary + " fused " + fused);
      const ParticleSet s = runWith(m, fused, "scalar" + std::to_string(k), "SPUME_SIMD=off", log);
      EXPECT_NE(log.find(scalarRows), std::string::npos) << log;
      const ParticleSet v = runWith(m, fused, "avx512" + std::to_string(k), "", log);
      ++k;
      ASSERT_NE(log.find(doubleRows), std::string::npos) << log;
      ASSERT_EQ(v.size(), s.size());
      ASSERT_EQ(v.ids(), s.ids());
      std::cout << m.source << " " << m.viscosity << " " << m.diffusion << " " << m.boundary << " fused " << fused
                << ": relative differences x " << differ(v.positions(), s.positions()) << ", U "
                << differ(v.field<Vec3>("U"), s.field<Vec3>("U")) << ", rho "
                << differ(v.field<scalar>("rho"), s.field<scalar>("rho")) << "\n";
      EXPECT_LT(differ(v.positions(), s.positions()), 1e-9);
      EXPECT_LT(differ(v.field<Vec3>("U"), s.field<Vec3>("U")), 1e-9);
      EXPECT_LT(differ(v.field<scalar>("rho"), s.field<scalar>("rho")), 1e-9);
    }
  }
}

// The default single-precision AVX-512 pair terms (SphPairSingle.hpp:
// sixteen floats a vector, sums in float slots, the state and integration in
// double) against double ones (pairPrecision double): after 0.05 s of the
// dam break (about 1,500 steps in 2D, 370 in 3D) every combination of models
// agrees to the limits below, particles matched by id. Measured: x 7e-10 to
// 1.2e-9, U 2.4e-8 to 6.3e-8, rho 6e-8 to 5.3e-7; the limits are about ten
// times the largest, and far below any physical difference (without viscosity U moves
// by 0.7: FusedPairLoopEqualsAPassPerModel). Skipped without AVX-512.
TEST(SphRun, SinglePrecisionPairsAgreeWithDouble) {
  if (!useAvx512()) GTEST_SKIP() << noAvx512;
  std::string logD, logF;
  int k = 0;
  for (const Combo& m : combos) {
    SCOPED_TRACE(m.source + " " + m.viscosity + " " + m.diffusion + " " + m.boundary);
    const ParticleSet d = runWith(m, "yes", "double" + std::to_string(k), "", logD, "double");
    const ParticleSet f = runWith(m, "yes", "single" + std::to_string(k), "", logF, "single");
    ++k;
    ASSERT_NE(logD.find(doubleRows), std::string::npos) << logD;
    ASSERT_NE(logF.find(singleRows), std::string::npos) << logF;
    ASSERT_EQ(d.size(), f.size());
    const scalar dx = differ(d.positions(), inOrderOf(d, f, f.positions()));
    const scalar du = differ(d.field<Vec3>("U"), inOrderOf(d, f, f.field<Vec3>("U")));
    const scalar dr = differ(d.field<scalar>("rho"), inOrderOf(d, f, f.field<scalar>("rho")));
    std::cout << m.source << " " << m.viscosity << " " << m.diffusion << " " << m.boundary
              << ": single against double, relative differences x " << dx << ", U " << du << ", rho " << dr << "\n";
    EXPECT_LT(dx, 1e-8);
    EXPECT_LT(du, 5e-7);
    EXPECT_LT(dr, 5e-6);
  }
}

// The pair loop's row blocks go to whichever thread is free, and their sums
// are added up in block order (SphBlocks.hpp): the motion is the same to the
// last bit whatever the thread count, for the three builds of the rows
// (AVX-512 single and double, scalar) and both wall treatments, 2D and 3D;
// the AVX-512 builds are skipped where useAvx512() is false.
TEST(SphRun, ResultsDoNotDependOnTheThreadCount) {
  std::string log;
  int k = 0;
  for (const std::size_t c : {std::size_t{0}, std::size_t{2}, std::size_t{4}}) {
    // AVX-512 single and double, and the scalar rows: the pairPrecision,
    // the environment and what spumeRun says of its rows.
    struct Build {
      std::string name, precision, simd, says;
    };
    for (const Build& b :
         {Build{"AVX-512 single", "single", "", singleRows}, Build{"AVX-512 double", "double", "", doubleRows},
          Build{"scalar", "double", "SPUME_SIMD=off ", scalarRows}}) {
      const Combo& m = combos[c];
      const std::string variant = m.source + " " + m.viscosity + " " + m.diffusion + " " + m.boundary + " " + b.name;
      SCOPED_TRACE(variant);
      if (b.simd.empty() && !useAvx512()) {
        std::cout << "[ SKIPPED  ] " << variant << ": " << noAvx512 << "\n";
        continue;
      }
      const ParticleSet one =
          runWith(m, "yes", "threads1_" + std::to_string(k), b.simd + "OMP_NUM_THREADS=1", log, b.precision);
      EXPECT_NE(log.find(b.says), std::string::npos) << log;
      const ParticleSet three =
          runWith(m, "yes", "threads3_" + std::to_string(k), b.simd + "OMP_NUM_THREADS=3", log, b.precision);
      ++k;
      ASSERT_EQ(one.size(), three.size());
      EXPECT_EQ(one.ids(), three.ids());
      EXPECT_EQ(one.positions(), three.positions());
      EXPECT_EQ(one.field<Vec3>("U"), three.field<Vec3>("U"));
      EXPECT_EQ(one.field<scalar>("rho"), three.field<scalar>("rho"));
    }
  }
}

// Nor on when the Verlet list was built: a larger skin rebuilds it less often
// and holds more pairs outside the support, yet the sums are the same to the
// last bit (the pair blocks are fixed by the particles, not by the list),
// with the AVX-512 single-precision rows (skipped where useAvx512() is
// false) and the scalar ones.
TEST(SphRun, ResultsDoNotDependOnTheNeighbourSkin) {
  for (const std::string simd : {"", "SPUME_SIMD=off "}) {
    SCOPED_TRACE(simd);
    if (simd.empty() && !useAvx512()) {
      std::cout << "[ SKIPPED  ] the AVX-512 rows: " << noAvx512 << "\n";
      continue;
    }
    std::vector<ParticleSet> runs;
    for (const std::string skin : {"0.05", "0.4"}) {
      const fs::path c = freshCase("sphDamBreak2D", "skin" + skin + (simd.empty() ? "" : "scalar"));
      std::ofstream(c / "system/schemes", std::ios::app) << "neighbourSkin " << skin << ";\n";
      setEntry(c / "system/controlDict", "endTime", "0.05");
      setEntry(c / "system/controlDict", "writeInterval", "0.05");
      ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
      const RunResult r = run(bin + "spumeRun", c, simd + "OMP_NUM_THREADS=2");
      ASSERT_EQ(r.code, 0) << r.out;
      EXPECT_NE(r.out.find(simd.empty() ? singleRows : scalarRows), std::string::npos) << r.out;
      runs.push_back(readTimeDirectory(c / "0.05"));
      fs::remove_all(c);
    }
    ASSERT_EQ(runs[0].size(), runs[1].size());
    EXPECT_EQ(runs[0].positions(), runs[1].positions());
    EXPECT_EQ(runs[0].field<Vec3>("U"), runs[1].field<Vec3>("U"));
    EXPECT_EQ(runs[0].field<scalar>("rho"), runs[1].field<scalar>("rho"));
  }
}

// The AVX-512 rows' own list with a margin (pairMargin, SphTightList) holds
// the same pairs inside the support as the Verlet list, in the same order:
// with it and without it (pairMargin 0) the motion is the same to the last
// bit, in 2D and in 3D.
TEST(SphRun, PairLoopListGivesTheSameResultsAsTheVerletList) {
  if (!useAvx512()) GTEST_SKIP() << noAvx512 << ": the pair loop's own list is not used";
  for (const std::string source : {"sphDamBreak2D", "sphDamBreak3D"}) {
    for (const std::string precision : {"single", "double"}) {
      SCOPED_TRACE(source + " " + precision);
      std::vector<ParticleSet> runs;
      for (const std::string margin : {"0", "0.05", "0.15"}) {
        const fs::path c = freshCase(source, "margin" + margin + precision);
        std::ofstream(c / "system/schemes", std::ios::app)
            << "pairMargin " << margin << ";\npairPrecision " << precision << ";\n";
        setEntry(c / "system/controlDict", "endTime", "0.05");
        setEntry(c / "system/controlDict", "writeInterval", "0.05");
        ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
        const RunResult r = run(bin + "spumeRun", c, "OMP_NUM_THREADS=2");
        ASSERT_EQ(r.code, 0) << r.out;
        ASSERT_NE(r.out.find(precision == "single" ? singleRows : doubleRows), std::string::npos) << r.out;
        if (margin != "0") {
          EXPECT_NE(r.out.find("builds of the pair loop's list"), std::string::npos) << r.out;
        }
        runs.push_back(readTimeDirectory(c / "0.05"));
        fs::remove_all(c);
      }
      for (std::size_t k = 1; k < runs.size(); ++k) {
        ASSERT_EQ(runs[0].size(), runs[k].size());
        EXPECT_EQ(runs[0].positions(), runs[k].positions());
        EXPECT_EQ(runs[0].field<Vec3>("U"), runs[k].field<Vec3>("U"));
        EXPECT_EQ(runs[0].field<scalar>("rho"), runs[k].field<scalar>("rho"));
      }
    }
  }
}

TEST(SphRun, PairMarginOutsideItsRangeIsALocatedError) {
  const fs::path c = freshCase("sphDamBreak2D", "badMargin");
  std::ofstream(c / "system/schemes", std::ios::app) << "pairMargin 0.5;\n";
  ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
  const RunResult r = run(bin + "spumeRun", c);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("pairMargin must not exceed neighbourSkin"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("system/schemes"), std::string::npos) << r.out;
  fs::remove_all(c);
}

TEST(SphRun, BadPairPrecisionOrReorderIntervalIsALocatedError) {
  for (const auto& [entry, message] :
       {std::pair<std::string, std::string>{"pairPrecision half;", "keyword 'pairPrecision' in dictionary '"},
        {"pairPrecision half;", "unknown value 'half'"},
        {"pairPrecision half;", "accepted: single double"},
        {"reorderInterval -5;", "-5 is out of range; accepted: >= 0"}}) {
    SCOPED_TRACE(entry);
    const fs::path c = freshCase("sphDamBreak2D", "badSchemesEntry");
    std::ofstream(c / "system/schemes", std::ios::app) << entry << "\n";
    ASSERT_EQ(run(bin + "spumeGen", c).code, 0);
    const RunResult r = run(bin + "spumeRun", c);
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.out.find(message), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("system/schemes"), std::string::npos) << r.out;
    fs::remove_all(c);
  }
}
