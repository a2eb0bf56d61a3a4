// spumeRun -parallel end to end (mpirun, 1 to 4 ranks on this 2-core
// machine: --oversubscribe), each against the serial run: the wcsph dam
// break (positions after 200 steps, the surge front to T = 3), with adami
// walls and across periodic faces, mps (to the linear solver's tolerance)
// and explicitMps; a restart on another number of ranks, spumeReconstruct,
// a case in which every particle migrates (each owned once at every step),
// the output ParaView reads (the .pvtp of each set, the .pvd), every
// function object's output; and the errors: a linear solver or a boundary
// condition without a parallel version, a diverging run, a killed rank, and
// SIGUSR1's clean stop.
#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPPolyDataReader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

#include "CaseRun.hpp"
#include "io/TimeDirectory.hpp"

using namespace Spume;
using namespace Spume::test;

namespace {

// Root may run mpirun (CI runs as root); ranks beyond the cores allowed;
// shared-memory messages copied through a buffer (cross-memory attach needs
// ptrace rights a container may not give).
const std::string mpiEnv =
    "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 "
    "OMPI_MCA_btl_vader_single_copy_mechanism=none OMP_NUM_THREADS=1";

RunResult serial(const std::string& args, const fs::path& c) {
  RunOptions o = RunOptions::limited(300);
  o.mergeStderr = true;
  return runInCase(bin + "spumeRun " + args, c, o);
}

RunResult parallel(int ranks, const std::string& args, const fs::path& c, const std::string& env = "") {
  RunOptions o = RunOptions::limited(300);
  o.mergeStderr = true;
  o.env = mpiEnv + " " + env;
  return runInCase("mpirun -np " + std::to_string(ranks) + " --oversubscribe " + bin + "spumeRun -parallel " + args, c,
                   o);
}

fs::path generated(const std::string& source, const std::string& name) {
  const fs::path c = copyCase(source, name, "spumeParallel");
  RunOptions o;
  o.mergeStderr = true;
  const auto gen = runInCase(bin + "spumeGen", c, o);
  EXPECT_EQ(gen.code, 0) << gen.out;
  return c;
}

// The largest distance between the positions of the same particle (by id)
// in two sets, which must hold the same particles, each once.
scalar largestSeparation(const ParticleSet& a, const ParticleSet& b) {
  EXPECT_EQ(a.size(), b.size());
  std::map<globalId, std::size_t> at;
  for (std::size_t i = 0; i < b.size(); ++i) EXPECT_TRUE(at.emplace(b.ids()[i], i).second) << "id twice";
  scalar d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto found = at.find(a.ids()[i]);
    if (found == at.end()) {
      ADD_FAILURE() << "particle " << a.ids()[i] << " missing";
      return std::numeric_limits<scalar>::infinity();
    }
    d = std::max(d, (a.positions()[i] - b.positions()[found->second]).norm());
  }
  return d;
}

// Rows "t front Z T" of a surgeFront.dat.
std::vector<std::array<double, 2>> frontRows(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::array<double, 2>> rows;  // (T, Z)
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    double t, front, Z, T;
    if (is >> t >> front >> Z >> T && std::isfinite(Z)) rows.push_back({T, Z});
  }
  return rows;
}

double interpolate(const std::vector<std::array<double, 2>>& rows, double T) {
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (rows[k][0] >= T) {
      const double s = (T - rows[k - 1][0]) / (rows[k][0] - rows[k - 1][0]);
      return rows[k - 1][1] + s * (rows[k][1] - rows[k - 1][1]);
    }
  return std::numeric_limits<double>::quiet_NaN();
}

const scalar tankLength = 0.3429;  // tests/cases/parallelDamBreak2D

// Runs `source` serially and on each number of `ranks` with the same
// arguments (after `prepare` on each copy), and expects every parallel run
// to end at the serial run's time, its particles within `tolerance` (m) of
// the serial ones by id; prints each separation over `length`.
void expectAgreement(const std::string& source, const std::string& args, std::initializer_list<int> ranks,
                     scalar tolerance, scalar length, const std::function<void(const fs::path&)>& prepare = {}) {
  const auto made = [&](const std::string& name) {
    const fs::path c = generated(source, name);
    if (prepare) prepare(c);
    return c;
  };
  const fs::path s = made(source + "Serial");
  ASSERT_EQ(serial(args, s).code, 0);
  const auto end = listTimeDirectories(s).back();
  const ParticleSet reference = readTimeDirectory(s / end.name);
  for (const int n : ranks) {
    SCOPED_TRACE(source + ", " + std::to_string(n) + " ranks");
    const fs::path c = made(source + std::to_string(n));
    const auto r = parallel(n, args, c);
    ASSERT_EQ(r.code, 0) << r.out;
    const auto written = listTimeDirectories(c).back();
    ASSERT_NEAR(written.time, end.time, 1e-9 * end.time) << written.name;
    const scalar d = largestSeparation(reference, readTimeDirectory(c / written.name));
    std::cout << source << ", " << n << " ranks (" << args << "): largest separation " << d / length << "\n";
    EXPECT_LT(d, tolerance);
  }
}

}  // namespace

// 200 steps on 1, 2 and 4 ranks end where the serial run does, to 1e-9 of
// the tank's length (the sums of a rank's particles come in another order:
// rounding, which the single-precision AVX-512 pair terms make 1e-7 of a
// rate); the directories are in pieces that VTK's parallel reader joins.
TEST(Parallel, DamBreakAgreesWithTheSerialRunOnOneTwoAndFourRanks) {
  const fs::path s = generated("parallelDamBreak2D", "serial");
  const auto rs = serial("-steps 200", s);
  ASSERT_EQ(rs.code, 0) << rs.out;
  const auto times = listTimeDirectories(s);
  const ParticleSet reference = readTimeDirectory(s / times.back().name);
  for (const int ranks : {1, 2, 4}) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    const fs::path c = generated("parallelDamBreak2D", "ranks" + std::to_string(ranks));
    const auto r = parallel(ranks, "-steps 200", c);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("Ranks: " + std::to_string(ranks) + " x 1 threads"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Decomposition: " + std::to_string(ranks) + " ranks"), std::string::npos) << r.out;
    const auto written = listTimeDirectories(c).back();
    // The same steps, up to the rounding of the time step's reduction.
    ASSERT_NEAR(written.time, times.back().time, 1e-9 * times.back().time) << written.name;
    Dictionary state;
    const ParticleSet p = readTimeDirectory(c / written.name, &state);
    EXPECT_EQ(state.get<label>("pieces"), ranks);
    const scalar d = largestSeparation(reference, p);
    std::cout << ranks << " ranks: largest separation from the serial run " << d / tankLength << " tank lengths\n";
    EXPECT_LT(d, 1e-9 * tankLength);
    // ParaView's view: the .pvtp of each set holds all its particles.
    for (const std::string set : {"fluid", "wall"}) {
      for (int k = 0; k < ranks; ++k)
        EXPECT_TRUE(fs::is_regular_file(c / written.name / (set + "_" + std::to_string(k) + ".vtp")));
      vtkNew<vtkXMLPPolyDataReader> reader;
      reader->SetFileName((c / written.name / (set + ".pvtp")).c_str());
      reader->Update();
      const label type = p.findType(set);
      const auto count = std::count(p.types().begin(), p.types().end(), type);
      EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), count) << set;
      EXPECT_NE(reader->GetOutput()->GetPointData()->GetArray("p"), nullptr);
    }
    const std::string pvd = slurp(c / (c.filename().string() + ".pvd"));
    EXPECT_NE(pvd.find("file=\"" + written.name + "/fluid.pvtp\""), std::string::npos) << pvd;
    EXPECT_NE(pvd.find("file=\"0/fluid.vtp\""), std::string::npos) << pvd;
  }
}

// In 3D: the coarse wcsph dam break (a/5), 200 steps on 2 and 3 ranks.
TEST(Parallel, DamBreak3DAgreesWithTheSerialRun) {
  expectAgreement("sphDamBreak3D", "-steps 200", {2, 3}, 1e-9 * tankLength, tankLength);
}

// The surge front to T = 3 (t = 0.162 s) on 2 ranks within 0.5 % of the
// serial run's, at every T.
TEST(Parallel, DamBreakFrontAgreesWithTheSerialRunToT3) {
  const fs::path s = generated("parallelDamBreak2D", "frontSerial");
  const fs::path c = generated("parallelDamBreak2D", "frontParallel");
  for (const auto& dir : {s, c}) setEntry(dir / "system" / "controlDict", "endTime", "0.165");
  const auto rs = serial("", s);
  ASSERT_EQ(rs.code, 0) << rs.out;
  const auto r = parallel(2, "", c);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto a = frontRows(s / "postProcessing" / "front" / "0" / "surgeFront.dat");
  const auto b = frontRows(c / "postProcessing" / "front" / "0" / "surgeFront.dat");
  ASSERT_GT(a.size(), 100u);
  ASSERT_GT(b.size(), 100u);
  EXPECT_GT(a.back()[0], 3.0);
  double worst = 0;
  for (const auto& row : a) {
    if (row[0] > 3.0 || row[0] < b.front()[0]) continue;
    worst = std::max(worst, std::abs(interpolate(b, row[0]) / row[1] - 1));
  }
  std::cout << "largest relative difference of the front to T = 3: " << worst << "\n";
  EXPECT_LT(worst, 0.005);
  EXPECT_GT(worst, 0.0) << "identical fronts: was the parallel run parallel?";
}

// The adami boundary (its wall values extrapolated from the fluid, then
// the ghosts' from their owners, where the ranks' cuts cross the tank's
// walls): 200 steps of the dam break on 2 and 3 ranks against serial; and
// plane Poiseuille flow (adami plates, periodic along x).
TEST(Parallel, AdamiWallsAgreeWithTheSerialRun) {
  expectAgreement("parallelDamBreak2D", "-steps 200", {2, 3}, 1e-9 * tankLength, tankLength,
                  [](const fs::path& c) { setEntry(c / "system" / "schemes", "boundary", "{ type adami; }"); });
  const scalar gap = 0.02;  // the plates' gap and the period
  expectAgreement("poiseuilleSph2D", "-steps 200", {2, 3}, 1e-9 * gap, gap);
}

namespace {
// The largest distance from a particle of `a` to the nearest of `b` of its
// type (the sets hold the same particles but not the same ids: an inflow
// numbers its new particles rank by rank).
scalar largestNearestDistance(const ParticleSet& a, const ParticleSet& b) {
  EXPECT_EQ(a.size(), b.size());
  scalar worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scalar best = std::numeric_limits<scalar>::infinity();
    for (std::size_t j = 0; j < b.size(); ++j)
      if (b.types()[j] == a.types()[i]) best = std::min(best, (a.positions()[i] - b.positions()[j]).norm());
    worst = std::max(worst, best);
  }
  return worst;
}
}  // namespace

// constant/boundaries on 2 ranks against serial: a piston (movingWall)
// pushing fluid along a channel, by id; an inflow filling a channel with an
// outflow downstream, by position (the inflow's new particles get other ids
// in parallel), with the outflow's count. The pair terms in double: the
// runs then agree to rounding (1e-16 m; in single precision the sums'
// order shows, 1e-9 m after 0.1-0.3 s).
TEST(Parallel, BoundaryConditionsAgreeWithTheSerialRun) {
  {
    const fs::path s = generated("pistonChannelSph2D", "pistonSerial");
    const fs::path c = generated("pistonChannelSph2D", "piston2");
    for (const auto& d : {s, c}) {
      setEntry(d / "system" / "controlDict", "endTime", "0.1");
      std::ofstream(d / "system" / "schemes", std::ios::app) << "pairPrecision double;\n";
    }
    ASSERT_EQ(serial("", s).code, 0);
    const auto r = parallel(2, "", c);
    ASSERT_EQ(r.code, 0) << r.out;
    const scalar d = largestSeparation(readTimeDirectory(s / "0.1"), readTimeDirectory(c / "0.1"));
    std::cout << "piston: largest separation " << d << " m\n";
    EXPECT_LT(d, 1e-12 * 0.5);
  }
  const std::string outlet = "outlet { type outflow; point (0.1 0 0); direction (1 0 0); }\n";
  const fs::path s = generated("inflowChannelSph2D", "inflowSerial");
  const fs::path c = generated("inflowChannelSph2D", "inflow2");
  for (const auto& d : {s, c}) {
    std::ofstream(d / "constant" / "boundaries", std::ios::app) << outlet;
    std::ofstream(d / "system" / "schemes", std::ios::app) << "pairPrecision double;\n";
    setEntry(d / "system" / "controlDict", "endTime", "0.3");
  }
  const auto rs = serial("", s);
  ASSERT_EQ(rs.code, 0) << rs.out;
  const auto r = parallel(2, "", c, "SPUME_CHECK_DECOMPOSITION=1");
  ASSERT_EQ(r.code, 0) << r.out;
  const ParticleSet a = readTimeDirectory(s / "0.3"), b = readTimeDirectory(c / "0.3");
  const scalar d = largestNearestDistance(a, b);
  std::cout << "inflow and outflow: " << a.size() << " particles, largest distance to the nearest " << d << " m\n";
  EXPECT_LT(d, 1e-12 * 0.5);
  // The outflow removed the same particles (its last count line).
  const auto count = [](const std::string& out) {
    const auto at = out.rfind("in all)");
    return at == std::string::npos ? std::string() : out.substr(out.rfind('(', at), at - out.rfind('(', at));
  };
  EXPECT_FALSE(count(rs.out).empty()) << rs.out;
  EXPECT_EQ(count(rs.out), count(r.out));
  // New particles' ids are unique over the ranks (readTimeDirectory of the
  // pieces keeps them all; SPUME_CHECK_DECOMPOSITION checked every step).
  std::vector<globalId> ids = b.ids();
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end());
}

// mps: the pressure equation one system over the ranks (hypre). 200 steps
// on 2 and 3 ranks end where the serial run does to the linear solver's
// tolerance (the ranks' AMG hierarchies differ, and so do the iterates),
// also across a restart from 2 ranks on 3:
// within five times the distance the serial run moves when its tolerance
// is tightened from 1e-6 to 1e-8 (two runs, each that close to the
// exact solution, differ by up to twice as much, and the difference grows
// over the steps); at 1e-8 on both sides they come together; and the surge front to T = 3 within 0.5 %.
TEST(Parallel, MpsDamBreakAgreesWithTheSerialRun) {
  const fs::path s = generated("parallelMpsDamBreak2D", "mpsSerial");
  for (const auto& dir : {s}) setEntry(dir / "system" / "controlDict", "endTime", "0.165");
  const auto rs = serial("", s);
  ASSERT_EQ(rs.code, 0) << rs.out;
  const auto a = frontRows(s / "postProcessing" / "front" / "0" / "surgeFront.dat");
  const fs::path s200 = generated("parallelMpsDamBreak2D", "mpsSerial200");
  ASSERT_EQ(serial("-steps 200", s200).code, 0);
  const auto end = listTimeDirectories(s200).back();
  const ParticleSet reference = readTimeDirectory(s200 / end.name);
  // The scale of "the linear solver's tolerance": how far the serial run
  // moves when its tolerance goes from 1e-6 to 1e-8.
  const fs::path tight = generated("parallelMpsDamBreak2D", "mpsSerialTight");
  setEntry(tight / "system" / "solution", "    tolerance", "1e-8");
  ASSERT_EQ(serial("-steps 200", tight).code, 0);
  const scalar byTolerance =
      largestSeparation(reference, readTimeDirectory(tight / listTimeDirectories(tight).back().name));
  std::cout << "mps: the serial run at tolerance 1e-8 against 1e-6, after 200 steps: " << byTolerance / tankLength
            << " tank lengths\n";
  for (const int ranks : {2, 3}) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    const fs::path c = generated("parallelMpsDamBreak2D", "mps" + std::to_string(ranks));
    const auto r = parallel(ranks, "-steps 200", c);
    ASSERT_EQ(r.code, 0) << r.out;
    const auto written = listTimeDirectories(c).back();
    ASSERT_NEAR(written.time, end.time, 1e-9 * end.time) << written.name;
    const scalar d = largestSeparation(reference, readTimeDirectory(c / written.name));
    std::cout << "mps, " << ranks << " ranks: largest separation from the serial run after 200 steps " << d / tankLength
              << " tank lengths\n";
    EXPECT_LT(d, 5 * byTolerance);
    if (ranks == 3) {
      // A restart on another number of ranks: 100 steps on 2, 100 on 3.
      const fs::path rr = generated("parallelMpsDamBreak2D", "mpsRestart");
      ASSERT_EQ(parallel(2, "-steps 100", rr).code, 0);
      ASSERT_EQ(parallel(3, "-steps 100", rr).code, 0);
      const auto last = listTimeDirectories(rr).back();
      ASSERT_NEAR(last.time, end.time, 1e-9 * end.time) << last.name;
      const scalar dr = largestSeparation(reference, readTimeDirectory(rr / last.name));
      std::cout << "mps, 2 then 3 ranks: largest separation from the serial run " << dr / tankLength
                << " tank lengths\n";
      EXPECT_LT(dr, 5 * byTolerance);
    }
    if (ranks != 2) continue;
    // The same equation: at tolerance 1e-8 on both sides the runs come
    // together (to a tenth of the 1e-6 runs' distance or closer).
    const fs::path t2 = generated("parallelMpsDamBreak2D", "mpsTight2");
    setEntry(t2 / "system" / "solution", "    tolerance", "1e-8");
    ASSERT_EQ(parallel(2, "-steps 200", t2).code, 0);
    const scalar dTight = largestSeparation(readTimeDirectory(tight / listTimeDirectories(tight).back().name),
                                            readTimeDirectory(t2 / listTimeDirectories(t2).back().name));
    std::cout << "mps, 2 ranks, both at tolerance 1e-8: " << dTight / tankLength << " tank lengths\n";
    EXPECT_LT(dTight, 0.1 * d);
    const fs::path f = generated("parallelMpsDamBreak2D", "mpsFront");
    setEntry(f / "system" / "controlDict", "endTime", "0.165");
    const auto rf = parallel(2, "", f);
    ASSERT_EQ(rf.code, 0) << rf.out;
    const auto b = frontRows(f / "postProcessing" / "front" / "0" / "surgeFront.dat");
    ASSERT_GT(b.size(), 50u);
    double worst = 0;
    for (const auto& row : a) {
      if (row[0] > 3.0 || row[0] < b.front()[0]) continue;
      worst = std::max(worst, std::abs(interpolate(b, row[0]) / row[1] - 1));
    }
    std::cout << "mps: largest relative difference of the front to T = 3: " << worst << "\n";
    EXPECT_LT(worst, 0.005);
  }
}

// mps in 3D (the tutorial's 25.6 k particles): 20 steps on 2 ranks within
// five times the serial run's own move between tolerance 1e-6 and 1e-8.
TEST(Parallel, Mps3DAgreesWithTheSerialRun) {
  std::vector<fs::path> c;
  for (const std::string name : {"mps3DSerial", "mps3DTight", "mps3D2"})
    c.push_back(generated("parallelMpsDamBreak3D", name));
  setEntry(c[1] / "system" / "solution", "    tolerance", "1e-8");
  ASSERT_EQ(serial("-steps 20", c[0]).code, 0);
  ASSERT_EQ(serial("-steps 20", c[1]).code, 0);
  const auto r = parallel(2, "-steps 20", c[2]);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto last = [](const fs::path& d) { return readTimeDirectory(d / listTimeDirectories(d).back().name); };
  const ParticleSet reference = last(c[0]);
  const scalar byTolerance = largestSeparation(reference, last(c[1]));
  const scalar d = largestSeparation(reference, last(c[2]));
  std::cout << "mps 3D: 2 ranks " << d / tankLength << ", serial 1e-8 against 1e-6 " << byTolerance / tankLength
            << " tank lengths\n";
  EXPECT_GT(byTolerance, 0.0);
  EXPECT_LT(d, 5 * byTolerance);
}

// explicitMps: every operator local, so 300 steps on 2 and 3 ranks end
// where the serial run does up to rounding.
TEST(Parallel, ExplicitMpsAgreesWithTheSerialRun) {
  expectAgreement("stabilityExplicitMps2D", "-steps 300", {2, 3}, 1e-9 * tankLength, tankLength);
}

// 100 steps on 2 ranks, 100 more on 3 from the pieces, against 200 serial
// steps; spumeReconstruct then joins the pieces into one file per set.
TEST(Parallel, RestartsOnAnotherNumberOfRanksAndReconstructs) {
  const fs::path s = generated("parallelDamBreak2D", "restartSerial");
  const auto rs = serial("-steps 200", s);
  ASSERT_EQ(rs.code, 0) << rs.out;
  const auto serialEnd = listTimeDirectories(s).back();
  const fs::path c = generated("parallelDamBreak2D", "restartParallel");
  const auto r2 = parallel(2, "-steps 100", c);
  ASSERT_EQ(r2.code, 0) << r2.out;
  const auto r3 = parallel(3, "-steps 100", c);
  ASSERT_EQ(r3.code, 0) << r3.out;
  EXPECT_NE(r3.out.find("Starting from time"), std::string::npos);
  const std::string last = listTimeDirectories(c).back().name;
  ASSERT_NEAR(listTimeDirectories(c).back().time, serialEnd.time, 1e-9 * serialEnd.time) << r3.out;
  Dictionary state;
  const ParticleSet p = readTimeDirectory(c / last, &state);
  EXPECT_EQ(state.get<label>("pieces"), 3);
  const scalar d = largestSeparation(readTimeDirectory(s / serialEnd.name), p);
  std::cout << "2 then 3 ranks: largest separation from the serial run " << d / tankLength << " tank lengths\n";
  EXPECT_LT(d, 1e-9 * tankLength);

  RunOptions o;
  o.mergeStderr = true;
  const auto rec = runInCase(bin + "spumeReconstruct", c, o);
  ASSERT_EQ(rec.code, 0) << rec.out;
  EXPECT_NE(rec.out.find("Reconstructed " + last + "/"), std::string::npos) << rec.out;
  EXPECT_TRUE(fs::is_regular_file(c / last / "fluid.vtp"));
  EXPECT_FALSE(fs::exists(c / last / "fluid_0.vtp"));
  EXPECT_FALSE(fs::exists(c / last / "fluid.pvtp"));
  Dictionary joinedState;
  const ParticleSet joined = readTimeDirectory(c / last, &joinedState);
  EXPECT_FALSE(joinedState.found("pieces"));
  EXPECT_EQ(largestSeparation(p, joined), 0.0);
  const auto& id = joined.ids();
  const label fluid = joined.findType("fluid");
  for (std::size_t i = 1; i < joined.size(); ++i)
    if (joined.types()[i] == fluid && joined.types()[i - 1] == fluid) ASSERT_LT(id[i - 1], id[i]) << "not in id order";
  // A serial run continues from the reconstructed directory.
  const auto more = serial("-steps 10", c);
  EXPECT_EQ(more.code, 0) << more.out;
}

// Every particle crosses the subdomain boundaries (a uniform translation
// over 1.25 box lengths); each is owned by exactly one rank at every step
// (SPUME_CHECK_DECOMPOSITION), and all end where the exact translation puts
// them.
TEST(Parallel, EveryParticleMigratesAndNoneIsLostOrDuplicated) {
  for (const int ranks : {2, 3}) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    const fs::path c = generated("parallelTranslation2D", "translation" + std::to_string(ranks));
    const ParticleSet start = readTimeDirectory(c / "0");
    const auto r = parallel(ranks, "", c, "SPUME_CHECK_DECOMPOSITION=1");
    ASSERT_EQ(r.code, 0) << r.out;
    const ParticleSet end = readTimeDirectory(c / "0.25");
    ASSERT_EQ(end.size(), start.size());
    // Expected: x + u t, folded into the periodic box [0, 0.02) x [0, 0.01).
    ParticleSet expected = start;
    for (auto& x : expected.positions()) {
      x.x() = std::fmod(x.x() + 0.1 * 0.25, 0.02);
    }
    EXPECT_LT(largestSeparation(expected, end), 1e-9);
    // The halo was rebuilt as the particles went.
    const auto at = r.out.find("halo builds");
    ASSERT_NE(at, std::string::npos) << r.out;
    const auto from = r.out.rfind(';', at);
    EXPECT_GE(std::stol(r.out.substr(from + 1)), 5);
    // Every particle changed ranks at least once.
    const auto m = r.out.find(" migrations", at);
    ASSERT_NE(m, std::string::npos) << r.out;
    EXPECT_GE(std::stod(r.out.substr(r.out.rfind(", ", m) + 2)), static_cast<double>(start.size()));
  }
}

namespace {
// The numbers of a function object's .dat file, row by row (comments and
// the parentheses of vectors left out).
std::vector<std::vector<double>> table(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), '(', ' ');
    std::replace(line.begin(), line.end(), ')', ' ');
    std::istringstream is(line);
    std::vector<double> row;
    for (std::string w; is >> w;) row.push_back(w == "nan" ? std::nan("") : std::stod(w));
    rows.push_back(row);
  }
  return rows;
}
}  // namespace

// What the function objects write on 2 ranks is what they write serially
// (each rank's share reduced, or the few particles near a sensor gathered):
// every row, to 1e-6 of each column's largest magnitude.
TEST(Parallel, FunctionObjectsWriteWhatASerialRunWrites) {
  const std::string functions =
      "functions {\n"
      "  count { type particleCount; particleType fluid; box ((0 0 -1) (0.1 0.05 1)); }\n"
      "  sensor { type wallPressure; centre (0 0.01 0); normal (1 0 0); width 0.01; }\n"
      "  gauge { type waterGauge; position (0.03 0 0); width 2; }\n"
      "  probe { type probes; fields (p U); probeLocations ((0.03 0.03 0) (0.05 0.06 0)); }\n"
      "  load { type forces; box ((-1 -1 -1) (0 1 1)); CofR (0 0 0); }\n"
      "}\n";
  std::vector<fs::path> cases;
  for (const std::string name : {"functionsSerial", "functionsParallel"}) {
    const fs::path c = generated("parallelDamBreak2D", name);
    std::ofstream(c / "system" / "controlDict", std::ios::app) << functions;
    cases.push_back(c);
  }
  const auto rs = serial("-steps 200", cases[0]);
  ASSERT_EQ(rs.code, 0) << rs.out;
  const auto rp = parallel(2, "-steps 200", cases[1]);
  ASSERT_EQ(rp.code, 0) << rp.out;
  for (const std::string file :
       {"count/0/particleCount.dat", "sensor/0/wallPressure.dat", "gauge/0/waterGauge.dat", "probe/0/p.dat",
        "probe/0/U.dat", "front/0/surgeFront.dat", "extremes/0/fieldMinMax.dat"}) {
    SCOPED_TRACE(file);
    const auto a = table(cases[0] / "postProcessing" / file), b = table(cases[1] / "postProcessing" / file);
    ASSERT_GT(a.size(), 10u);
    ASSERT_EQ(a.size(), b.size());
    std::vector<double> scale(a[0].size(), 0);
    for (const auto& row : a)
      for (std::size_t k = 0; k < row.size() && k < scale.size(); ++k)
        if (std::isfinite(row[k])) scale[k] = std::max(scale[k], std::abs(row[k]));
    for (std::size_t r = 0; r < a.size(); ++r) {
      ASSERT_EQ(a[r].size(), b[r].size()) << "row " << r;
      for (std::size_t k = 1; k < a[r].size(); ++k) {
        if (std::isnan(a[r][k])) {
          EXPECT_TRUE(std::isnan(b[r][k])) << "row " << r << " column " << k;
          continue;
        }
        EXPECT_NEAR(a[r][k], b[r][k], 1e-6 * scale[k] + 1e-300) << "row " << r << " column " << k;
      }
    }
  }
}

namespace {
// `what` in a run's output exactly once: an error every rank has is said by
// the first rank alone.
void expectOnce(const std::string& out, const std::string& what) {
  const auto at = out.find(what);
  ASSERT_NE(at, std::string::npos) << out;
  EXPECT_EQ(at, out.rfind(what)) << out;
}
}  // namespace

TEST(Parallel, ALinearSolverWithoutAParallelVersionIsRefused) {
  // mps with a linear solver of one process (cg)
  const fs::path m = generated("parallelMpsDamBreak2D", "mpsCg");
  setEntry(m / "system" / "solution", "    solver", "cg");
  const auto r = parallel(2, "", m);
  EXPECT_EQ(r.code, 1) << r.out;
  expectOnce(r.out, "linear solver cg of system/solution does not solve a pressure equation spread");
  EXPECT_FALSE(fs::exists(m / "0.01"));
}

// A run that diverges (the sound speed far too low) stops on every rank with
// one message, and the last good state is on disk.
TEST(Parallel, ADivergingRunStopsEveryRankWithOneMessage) {
  const fs::path c = generated("parallelDamBreak2D", "diverging");
  setEntry(c / "constant" / "physicalProperties", "maxVelocity", "0.05");
  const auto r = parallel(2, "", c);
  EXPECT_EQ(r.code, 1) << r.out;
  expectOnce(r.out, "over maxDensityVariation");
  const auto times = listTimeDirectories(c);
  ASSERT_FALSE(times.empty());
  EXPECT_NO_THROW(readTimeDirectory(c / times.back().name));
}

namespace {
// mpirun -np 2 on the case in the background; once its time directory 0.03
// is written, `signal` (a shell line; $m is mpirun's pid) is sent. The exit
// code of mpirun is left in <case>/code; the shell's own exit status (124
// when the time limit ends it: a hang) is returned.
int runAndSignal(const fs::path& c, const std::string& signal) {
  const std::string run = "mpirun -np 2 --oversubscribe " + bin + "spumeRun -parallel -case " + c.string();
  {
    std::ofstream script(c / "signal.sh");
    script << "cd " << c.string() << "\n"
           << mpiEnv << " SPUME_PLUGIN_PATH=" << pluginDir << " " << run << " > log.out 2>&1 &\n"
           << "m=$!\n"
           << "for i in $(seq 600); do [ -d 0.03 ] && break; sleep 0.1; done\n"
           << signal << "\n"
           << "wait $m\necho $? > code\n";
  }
  const int status = std::system(("timeout -k 5 120 sh " + (c / "signal.sh").string()).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

// A rank killed mid-run stops the others (mpirun ends the job: no hang), and
// the last complete time directory reads back.
TEST(Parallel, AKilledRankStopsTheRunAndLeavesTheWrittenTimesReadable) {
  const fs::path c = generated("parallelDamBreak2D", "killed");
  EXPECT_NE(runAndSignal(c, "pkill -9 -n -f 'spumeRun -parallel -case " + c.string() + "'"), 124) << "the run hung";
  const std::string code = slurp(c / "code");
  ASSERT_FALSE(code.empty()) << slurp(c / "log.out");
  EXPECT_NE(std::stoi(code), 0) << slurp(c / "log.out");
  const auto times = listTimeDirectories(c);
  ASSERT_GE(times.size(), 2u);
  for (const auto& t : times) EXPECT_NO_THROW(readTimeDirectory(c / t.name)) << t.name;
}

// SIGUSR1 to mpirun (which forwards it to every rank) stops the run as
// SIGINT stops a serial one: every rank at the same step, the present state
// written, exit 128 + 10.
TEST(Parallel, SigUsr1ToMpirunWritesThePresentStateAndStops) {
  const fs::path c = generated("parallelDamBreak2D", "usr1");
  setEntry(c / "system" / "controlDict", "endTime", "5");
  EXPECT_NE(runAndSignal(c, "kill -USR1 $m"), 124) << "the run hung";
  const std::string code = slurp(c / "code");
  ASSERT_FALSE(code.empty()) << slurp(c / "log.out");
  EXPECT_EQ(std::stoi(code), 128 + 10) << slurp(c / "log.out");
  const std::string out = slurp(c / "log.out");
  EXPECT_NE(out.find("Signal 10 received: writing the current state and stopping"), std::string::npos) << out;
  const auto last = listTimeDirectories(c).back();
  EXPECT_GT(last.time, 0.03);
  EXPECT_LT(last.time, 5.0);
  Dictionary state;
  EXPECT_NO_THROW(readTimeDirectory(c / last.name, &state));
  EXPECT_EQ(state.get<label>("pieces"), 2);
}
