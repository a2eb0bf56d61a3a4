// Stability at the extremes (issues 3 and 4): spumeGen and spumeRun on the
// small dam breaks of tests/cases/stability* (a / 10, 200 fluid particles)
// pushed past what the methods are made for: a fixed time step ten times over
// the Courant or acoustic limit, no viscosity, two particles at the same
// place, a particle thrown out of the tank, a sound speed too low for the
// flow. Each run either stays bounded (it ends, and the fluid is never much
// faster than the free-fall speed sqrt(2 g H)) or stops with a non-zero exit
// and a message naming what went wrong; no written time directory ever holds
// a non-finite value.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>

#include "CaseRun.hpp"
#include "dictionary/Dictionary.hpp"
#include "io/TimeDirectory.hpp"

using namespace Spume;
using namespace Spume::test;

namespace {

// The column of every case: a = 0.05715 m wide, H = 2a high, l0 = a / 10.
constexpr scalar a = 0.05715, H = 2 * a, l0 = a / 10;
const scalar freeFall = std::sqrt(2 * 9.81 * H);  // 1.50 m/s
// The surge front of a dam break runs at about 2 sqrt(g H) = 1.4 sqrt(2 g H)
// (Ritter's solution), splashes at the far wall a little faster: three times
// the free-fall speed is well above any sound run and far below a blow-up.
const scalar boundedSpeed = 3 * freeFall;

fs::path freshCase(const std::string& source, const std::string& name) {
  return copyCase(source, name, "spumeStability");
}

// stdout and stderr together (the log and the fatal message in order), with
// a time limit so that a hang fails the test.
RunResult run(const std::string& app, const fs::path& caseDir) {
  RunOptions o;
  o.mergeStderr = true;
  o.timeLimit = 120;
  return runInCase(bin + app, caseDir, o);
}

// The end of a log, for failure messages.
std::string tail(const std::string& log) { return log.size() > 3000 ? log.substr(log.size() - 3000) : log; }

struct Written {
  std::vector<std::string> names;  // the time directories, in time order
  scalar maxSpeed = 0;             // the fastest fluid particle in any of them (except `ignore`)
  std::size_t lastFluid = 0;       // fluid particles in the last one
};

// Read back every time directory of a case: every position and every
// floating-point field of every particle must be finite.
Written readWritten(const fs::path& c, globalId ignore = -1) {
  Written w;
  for (const auto& d : listTimeDirectories(c)) {
    w.names.push_back(d.name);
    const ParticleSet p = readTimeDirectory(c / d.name);
    std::size_t bad = 0;
    for (const auto& [name, data] : p.fields()) {
      std::visit(
          [&](const auto& v) {
            using T = typename std::decay_t<decltype(v)>::value_type;
            for (std::size_t i = 0; i < v.size(); ++i) {
              bool finite = true;
              if constexpr (std::is_same_v<T, scalar>) finite = std::isfinite(v[i]);
              if constexpr (std::is_same_v<T, Vec3>) finite = v[i].allFinite();
              if (!finite && bad++ < 5)
                ADD_FAILURE() << d.name << "/: field '" << name << "' of particle " << p.ids()[i] << " is not finite";
            }
          },
          data);
    }
    EXPECT_EQ(bad, 0u) << "non-finite values written in " << d.name << "/";
    const label fluid = p.findType("fluid");
    const auto& U = p.field<Vec3>("U");
    w.lastFluid = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.types()[i] != fluid) continue;
      ++w.lastFluid;
      if (p.ids()[i] != ignore) w.maxSpeed = std::max(w.maxSpeed, U[i].norm());
    }
  }
  return w;
}

// Change the particles of the initial time directory 0/ in place.
void editInitialState(const fs::path& c, const std::function<void(ParticleSet&)>& edit) {
  Dictionary state;
  ParticleSet p = readTimeDirectory(c / "0", &state);
  edit(p);
  // The writer adds these from the particles again.
  for (const char* k : {"dimensions", "typeNames", "sets"}) state.remove(k);
  writeTimeDirectory(c, "0", 0, p, state);
}

// The fluid particle nearest to x.
std::size_t nearestFluid(const ParticleSet& p, const Vec3& x,
                         std::size_t except = std::numeric_limits<std::size_t>::max()) {
  const label fluid = p.findType("fluid");
  std::size_t best = p.size();
  scalar dBest = std::numeric_limits<scalar>::max();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.types()[i] != fluid || i == except) continue;
    const scalar d = (p.positions()[i] - x).norm();
    if (d < dBest) {
      dBest = d;
      best = i;
    }
  }
  return best;
}

// Put a fluid particle in the middle of the column onto its right-hand
// neighbour (same position, same velocity and pressure); returns both ids.
std::pair<globalId, globalId> makeCoincident(const fs::path& c) {
  std::pair<globalId, globalId> ids{-1, -1};
  editInitialState(c, [&](ParticleSet& p) {
    const std::size_t i = nearestFluid(p, Vec3(a / 2, a, 0));
    const std::size_t j = nearestFluid(p, p.positions()[i] + Vec3(l0, 0, 0), i);
    ASSERT_NEAR((p.positions()[j] - p.positions()[i]).norm(), l0, 1e-9);
    p.positions()[j] = p.positions()[i];
    ids = {p.ids()[i], p.ids()[j]};
  });
  return ids;
}

// Give the top right fluid particle of the column the velocity U; its id.
globalId throwParticle(const fs::path& c, const Vec3& U) {
  globalId id = -1;
  editInitialState(c, [&](ParticleSet& p) {
    const std::size_t i = nearestFluid(p, Vec3(a, H, 0));
    p.field<Vec3>("U")[i] = U;
    id = p.ids()[i];
  });
  return id;
}

// A run that must end at endTime with every written state finite and the
// fluid (but `ignore`) below boundedSpeed.
void expectBounded(const fs::path& c, const RunResult& r, const std::string& endTime, globalId ignore = -1) {
  ASSERT_EQ(r.code, 0) << tail(r.out);
  EXPECT_EQ(r.out.find("FATAL"), std::string::npos) << tail(r.out);
  const Written w = readWritten(c, ignore);
  ASSERT_FALSE(w.names.empty());
  EXPECT_EQ(w.names.back(), endTime);
  EXPECT_LT(w.maxSpeed, boundedSpeed) << "fluid speed in the written states, free fall " << freeFall << " m/s";
  EXPECT_GT(w.maxSpeed, 0.5 * freeFall) << "the column did not collapse";
}

// A run that must stop: non-zero exit, a FATAL ERROR whose message contains
// every one of `words`, and only finite states written.
void expectClearStop(const fs::path& c, const RunResult& r, const std::vector<std::string>& words) {
  EXPECT_NE(r.code, 0) << tail(r.out);
  EXPECT_NE(r.code, 124) << "time limit reached: " << tail(r.out);
  const auto fatal = r.out.find("FATAL ERROR");
  ASSERT_NE(fatal, std::string::npos) << tail(r.out);
  const std::string message = r.out.substr(fatal);
  for (const auto& word : words) EXPECT_NE(message.find(word), std::string::npos) << word << " in: " << message;
  EXPECT_EQ(r.out.find("not finite"), std::string::npos) << "stopped by a NaN, not by the check: " << message;
  readWritten(c);
}

// The base cases of the two MPS solvers.
struct MpsCase {
  const char* solver;
  const char* dir;
};
const MpsCase mpsCases[] = {{"mps", "stabilityMps2D"}, {"explicitMps", "stabilityExplicitMps2D"}};

}  // namespace

// --- MPS --------------------------------------------------------------------

// The Courant limit dt <= C l0 / u with the free-fall speed: 0.2 l0 / 1.5 m/s
// = 7.6e-4 s; a fixed step of 7.6e-3 s moves the fastest particles more than
// a particle spacing per step once the column is falling.
TEST(Stability, MpsFixedStepOverTheCourantLimitStops) {
  const fs::path c = freshCase("stabilityMps2D", "mpsLargeDeltaT");
  setEntry(c / "system/controlDict", "adjustTimeStep", "no");
  setEntry(c / "system/controlDict", "deltaT", "7.6e-3");
  ASSERT_EQ(run("spumeGen", c).code, 0);
  const RunResult r = run("spumeRun", c);
  expectClearStop(c, r, {"exceeds the Courant limit", "at step ", "fluid particle ", "m/s", "adjustTimeStep yes"});
  fs::remove_all(c);
}

// explicitMps: the acoustic limit l0 / c = 0.005715 / 15 = 3.8e-4 s; ten times it.
TEST(Stability, ExplicitMpsFixedStepOverTheAcousticLimitStops) {
  const fs::path c = freshCase("stabilityExplicitMps2D", "explicitMpsLargeDeltaT");
  setEntry(c / "system/controlDict", "adjustTimeStep", "no");
  setEntry(c / "system/controlDict", "deltaT", "3.8e-3");
  ASSERT_EQ(run("spumeGen", c).code, 0);
  const RunResult r = run("spumeRun", c);
  expectClearStop(c, r, {"exceeds the acoustic limit", "c = 15 m/s", "at step ", "adjustTimeStep yes"});
  const Written w = readWritten(c);
  EXPECT_EQ(w.names, std::vector<std::string>{"0"});
  fs::remove_all(c);
}

// The relative floor: the falling column runs at maxDeltaT = 1e-3 s until
// its stable step 0.2 l0 / u falls below 0.95 of that (as the other test's
// below 9e-4 s); with minDeltaTRatio 0.95 that is a divergence, named with
// the ratio and the run's largest step.
TEST(Stability, MpsStepFarBelowTheRunsLargestStops) {
  const fs::path c = freshCase("stabilityMps2D", "mpsMinDeltaTRatio");
  std::ofstream(c / "system/controlDict", std::ios::app) << "minDeltaTRatio 0.95;\n";
  ASSERT_EQ(run("spumeGen", c).code, 0);
  const RunResult r = run("spumeRun", c);
  expectClearStop(c, r,
                  {"the solution is diverging at step ",
                   "below minDeltaTRatio 0.95 times the run's largest step 0.001 s", "Courant number"});
  fs::remove_all(c);
}

// minDeltaT above the step the falling column needs (0.2 l0 / u falls below
// 9e-4 s once u > 1.3 m/s): the driver stops naming the step and writes the
// last state it checked (every checkInterval = 10 steps), not the present one.
TEST(Stability, MpsCollapsingTimeStepStopsAtTheLastCheckedState) {
  const fs::path c = freshCase("stabilityMps2D", "mpsMinDeltaT");
  std::ofstream(c / "system/controlDict", std::ios::app) << "minDeltaT 9e-4;\n";
  ASSERT_EQ(run("spumeGen", c).code, 0);
  const RunResult r = run("spumeRun", c);
  expectClearStop(c, r, {"the solution is diverging at step ", "below minDeltaT = 0.0009 s", "Courant number"});
  const auto dirs = listTimeDirectories(c);
  ASSERT_GE(dirs.size(), 2u);
  Dictionary state;
  readTimeDirectory(c / dirs.back().name, &state);
  EXPECT_EQ(state.get<label>("timeIndex") % 10, 0) << dirs.back().name;
  EXPECT_GT(state.get<label>("timeIndex"), 0);
}

TEST(Stability, MpsWithoutViscosityRunsBounded) {
  for (const auto& m : mpsCases) {
    SCOPED_TRACE(m.solver);
    const fs::path c = freshCase(m.dir, std::string(m.solver) + "Inviscid");
    setEntry(c / "constant/physicalProperties", "nu", "0");
    ASSERT_EQ(run("spumeGen", c).code, 0);
    expectBounded(c, run("spumeRun", c), "0.4");
    fs::remove_all(c);
  }
}

// Every pressure source of mps (issue 16) at a Courant number of 0.5, a
// step well past what the number-density source's relaxation 0.2 was tuned
// for (the tutorials' 0.2), and without viscosity: bounded to the end, or a
// clear stop naming the step. All four run bounded today.
TEST(Stability, EveryMpsSourceAtCourantHalfInviscidIsBoundedOrStops) {
  for (const char* source : {"numberDensity", "mixed", "higherOrder", "errorCompensated"}) {
    SCOPED_TRACE(source);
    const fs::path c = freshCase("stabilityMps2D", std::string("mpsSource_") + source);
    setEntry(c / "system/controlDict", "maxCourant", "0.5");
    setEntry(c / "constant/physicalProperties", "nu", "0");
    setEntryInFile(c / "system/schemes", "sourceTerm/type", source);
    ASSERT_EQ(run("spumeGen", c).code, 0);
    const RunResult r = run("spumeRun", c);
    if (r.code == 0)
      expectBounded(c, r, "0.4");
    else
      expectClearStop(c, r, {"at step "});
    fs::remove_all(c);
  }
}

// The velocity-divergence sources need the collision model where the fluid
// has a free surface (MpsSourceTerm::needsCollision): without it mps warns at
// the start, naming system/schemes; the number-density source does not.
TEST(Stability, MpsSourceThatNeedsCollisionWarnsWithoutIt) {
  for (const char* source : {"numberDensity", "mixed", "higherOrder", "errorCompensated"}) {
    SCOPED_TRACE(source);
    const fs::path c = freshCase("stabilityMps2D", std::string("mpsNoCollision_") + source);
    setEntryInFile(c / "system/schemes", "sourceTerm/type", source);
    setEntryInFile(c / "system/schemes", "collision/coefficient", "0");
    ASSERT_EQ(run("spumeGen", c).code, 0);
    RunOptions o;
    o.mergeStderr = true;
    o.timeLimit = 60;
    const RunResult r = runInCase(bin + "spumeRun -steps 2", c, o);
    ASSERT_EQ(r.code, 0) << tail(r.out);
    const bool warned = r.out.find("without the collision model") != std::string::npos;
    EXPECT_EQ(warned, std::string(source) != "numberDensity") << tail(r.out);
    if (warned) {
      EXPECT_NE(r.out.find((c / "system" / "schemes").string()), std::string::npos) << tail(r.out);
    }
    fs::remove_all(c);
  }
}

// Two fluid particles at the same place in the initial state: MPS cannot
// part them (no direction, capped weight) and refuses the state, naming both.
TEST(Stability, MpsCoincidentParticlesStop) {
  for (const auto& m : mpsCases) {
    SCOPED_TRACE(m.solver);
    const fs::path c = freshCase(m.dir, std::string(m.solver) + "Coincident");
    ASSERT_EQ(run("spumeGen", c).code, 0);
    const auto [i, j] = makeCoincident(c);
    ASSERT_GE(j, 0);
    expectClearStop(c, run("spumeRun", c),
                    {"particles " + std::to_string(i) + " (fluid) and " + std::to_string(j) + " (fluid)",
                     "are 0 l0 apart at time 0", "coincident particles cannot be separated"});
    EXPECT_EQ(readWritten(c).names, std::vector<std::string>{"0"});
    fs::remove_all(c);
  }
}

// One particle of the column thrown upwards at 20 m/s (13 times the free
// fall) leaves the open tank. Without a domain box it flies on and the run
// ends; a domain box stops the run naming the particle, or removes it.
TEST(Stability, MpsParticleThrownOutOfTheDomain) {
  const Vec3 U(0, 20, 0);
  const std::string box = "domain { min (-0.05 -0.05 0); max (0.4 0.3 0);";
  for (const auto& m : mpsCases) {
    SCOPED_TRACE(m.solver);
    const fs::path c = freshCase(m.dir, std::string(m.solver) + "ThrownNoDomain");
    setEntry(c / "system/controlDict", "endTime", "0.1");
    ASSERT_EQ(run("spumeGen", c).code, 0);
    const globalId id = throwParticle(c, U);
    expectBounded(c, run("spumeRun", c), "0.1", id);
    fs::remove_all(c);

    const fs::path e = freshCase(m.dir, std::string(m.solver) + "ThrownDomainError");
    std::ofstream(e / "system/controlDict", std::ios::app) << box << " }\n";
    ASSERT_EQ(run("spumeGen", e).code, 0);
    const globalId idE = throwParticle(e, U);
    expectClearStop(e, run("spumeRun", e),
                    {"particle " + std::to_string(idE) + " (fluid) at (", "left the domain box", "at step "});
    fs::remove_all(e);

    const fs::path d = freshCase(m.dir, std::string(m.solver) + "ThrownDomainRemove");
    setEntry(d / "system/controlDict", "endTime", "0.1");
    std::ofstream(d / "system/controlDict", std::ios::app) << box << " outside remove; }\n";
    ASSERT_EQ(run("spumeGen", d).code, 0);
    const globalId idR = throwParticle(d, U);
    const RunResult r = run("spumeRun", d);
    expectBounded(d, r, "0.1", idR);
    EXPECT_NE(r.out.find("Removed 1 particles that left the domain"), std::string::npos) << tail(r.out);
    const ParticleSet p = readTimeDirectory(d / "0.1");
    EXPECT_EQ(std::count(p.ids().begin(), p.ids().end(), idR), 0);
    EXPECT_EQ(readWritten(d).lastFluid, 199u);
    fs::remove_all(d);
  }
}

// --- wcsph ------------------------------------------------------------------

// The acoustic limit h / c0 = 1.5 l0 / 15 m/s = 5.7e-4 s; ten times it.
TEST(Stability, SphFixedStepOverTheAcousticLimitStops) {
  const fs::path c = freshCase("stabilitySph2D", "sphLargeDeltaT");
  setEntry(c / "system/controlDict", "adjustTimeStep", "no");
  setEntry(c / "system/controlDict", "deltaT", "5.7e-3");
  ASSERT_EQ(run("spumeGen", c).code, 0);
  const RunResult r = run("spumeRun", c);
  expectClearStop(c, r, {"exceeds the acoustic limit", "c0 = 15 m/s", "adjustTimeStep yes"});
  EXPECT_EQ(readWritten(c).names, std::vector<std::string>{"0"});
  fs::remove_all(c);
}

// No artificial viscosity, and laminar viscosity with nu = 0.
TEST(Stability, SphWithoutViscosityRunsBounded) {
  for (const std::string viscosity : {"{ type artificial; alpha 0; }", "{ type laminar; }"}) {
    SCOPED_TRACE(viscosity);
    const fs::path c = freshCase("stabilitySph2D", "sphInviscid");
    setEntry(c / "system/schemes", "viscosity", viscosity);
    setEntry(c / "constant/physicalProperties", "nu", "0");
    ASSERT_EQ(run("spumeGen", c).code, 0);
    expectBounded(c, run("spumeRun", c), "0.3");
    fs::remove_all(c);
  }
}

// maxVelocity 0.05 m/s: c0 = 0.5 m/s for a flow of 1.5 m/s; the density runs
// away and the solver stops naming the particle and the sound speed.
TEST(Stability, SphSoundSpeedFarTooLowStops) {
  const fs::path c = freshCase("stabilitySph2D", "sphLowSoundSpeed");
  setEntry(c / "constant/physicalProperties", "maxVelocity", "0.05");
  ASSERT_EQ(run("spumeGen", c).code, 0);
  const RunResult r = run("spumeRun", c);
  expectClearStop(c, r, {"the density of fluid particle ", "% off rho0", "c0 = 0.5 m/s", "is too low for this flow"});
  fs::remove_all(c);
}

// maxVelocity 0.7 m/s: c0 = 7 m/s, under half of what the flow needs. The
// density varies by more than 1% (2% in the column at rest, g H / c0^2): the
// run goes on, bounded, and says so once. Until 0.2 s, before the impact on
// the far wall: there the density jumps by about u / c0 (water hammer), over
// the 10% limit for any c0 below 10 m/s in this case.
TEST(Stability, SphSoundSpeedLowIsReported) {
  const fs::path c = freshCase("stabilitySph2D", "sphLowishSoundSpeed");
  setEntry(c / "constant/physicalProperties", "maxVelocity", "0.7");
  setEntry(c / "system/controlDict", "endTime", "0.2");
  ASSERT_EQ(run("spumeGen", c).code, 0);
  const RunResult r = run("spumeRun", c);
  expectBounded(c, r, "0.2");
  const auto warning = r.out.find("wcsph: warning: at time ");
  ASSERT_NE(warning, std::string::npos) << tail(r.out);
  EXPECT_NE(r.out.find("(over 1%): the sound speed c0 = 7 m/s may be low", warning), std::string::npos)
      << r.out.substr(warning, 300);
  EXPECT_EQ(r.out.find("wcsph: warning", warning + 1), std::string::npos) << "reported more than once";
  fs::remove_all(c);
}

// wcsph: the pair would feel no force from each other (the kernel gradient
// vanishes at r = 0) and move as one particle of twice the mass; the state
// is refused, naming both.
TEST(Stability, SphCoincidentParticlesStop) {
  const fs::path c = freshCase("stabilitySph2D", "sphCoincident");
  ASSERT_EQ(run("spumeGen", c).code, 0);
  const auto [i, j] = makeCoincident(c);
  ASSERT_GE(j, 0);
  expectClearStop(c, run("spumeRun", c),
                  {"wcsph: particles " + std::to_string(i) + " (fluid) and " + std::to_string(j) + " (fluid)",
                   "are 0 l0 apart at time 0", "coincident particles cannot be separated"});
  EXPECT_EQ(readWritten(c).names, std::vector<std::string>{"0"});
  fs::remove_all(c);
}
