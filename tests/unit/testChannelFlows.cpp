// Periodic channel flows between plates, end to end with both methods
// (tests/cases/poiseuille*2D: plates at y = 0 and L = 0.02 m, periodic along
// x over 0.02 m through controlDict's domain, L / 20, nu = 1e-3 m^2/s).
//
// Poiseuille: driven from rest by a uniform acceleration F = 0.2 m/s^2 (a
// mean pressure gradient), against the series solution of Morris, Fox & Zhu
// (1997, J. Comput. Phys. 136, eq. 21):
//   u(y, t) = F / (2 nu) y (L - y)
//           - sum_n 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / L) exp(-(2n+1)^2 pi^2 nu t / L^2),
// at two instants of the start-up and at steady state.
// Couette: the upper plate (movingWall, motion linear) set moving at U =
// 0.01 m/s at time 0, no force:
//   u(y, t) = U y / L - sum_n 2 U (-1)^(n+1) / (n pi) sin(n pi y / L) exp(-n^2 pi^2 nu t / L^2).
// The criterion: 2 % of the profile (relative L2 over the fluid particles).
// The particles stay in the period: every fluid x in [0, 0.02).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "CaseRun.hpp"
#include "io/TimeDirectory.hpp"

using namespace Spume;
using namespace Spume::test;

namespace {

const scalar L = 0.02, nu = 1e-3, F = 0.2, U = 0.01, pi = std::numbers::pi;

scalar poiseuille(scalar y, scalar t) {
  scalar u = F / (2 * nu) * y * (L - y);
  for (int n = 0; n < 100; ++n) {
    const scalar k = 2 * n + 1;
    u -= 4 * F * L * L / (nu * pi * pi * pi * k * k * k) * std::sin(k * pi * y / L) *
         std::exp(-k * k * pi * pi * nu * t / (L * L));
  }
  return u;
}

scalar couette(scalar y, scalar t) {
  scalar u = U * y / L;
  for (int n = 1; n < 200; ++n)
    u -= 2 * U * (n % 2 ? 1 : -1) / (n * pi) * std::sin(n * pi * y / L) * std::exp(-n * n * pi * pi * nu * t / (L * L));
  return u;
}

// The relative L2 error of the fluid's u_x at time t (directory name) against the profile.
template <class Profile>
scalar profileError(const fs::path& dir, const std::string& time, Profile profile) {
  const ParticleSet p = readTimeDirectory(dir / time);
  const auto& Ux = p.field<Vec3>("U");
  const scalar t = std::stod(time);
  scalar e2 = 0, r2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.typeNames()[p.types()[i]] != "fluid") continue;
    const Vec3& x = p.positions()[i];
    EXPECT_GE(x.x(), 0) << "particle " << p.ids()[i] << " outside the period at " << time;
    EXPECT_LT(x.x(), 0.02) << "particle " << p.ids()[i] << " outside the period at " << time;
    const scalar ua = profile(std::clamp(x.y(), scalar(0), L), t);
    e2 += (Ux[i].x() - ua) * (Ux[i].x() - ua);
    r2 += ua * ua;
  }
  return std::sqrt(e2 / r2);
}

class Poiseuille : public ::testing::TestWithParam<const char*> {};

TEST_P(Poiseuille, StartUpAndSteadyProfileAreTheSeriesSolution) {
  const fs::path dir = copyCase(GetParam(), "poiseuille", "spumeChannels");
  ASSERT_EQ(runInCase(bin + "spumeGen", dir).code, 0);
  auto r = runInCase(bin + "spumeRun", dir, RunOptions::limited(300));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // u reaches 45 % and 90 % of the steady profile's mean at 0.02 s and 0.06 s.
  for (const char* t : {"0.02", "0.06", "0.3"}) {
    const scalar e = profileError(dir, t, poiseuille);
    std::cout << GetParam() << ": t = " << t << " s, L2 error " << 100 * e << " %\n";
    EXPECT_LT(e, 0.02) << GetParam() << " at " << t;
  }
}

INSTANTIATE_TEST_SUITE_P(BothMethods, Poiseuille, ::testing::Values("poiseuilleMps2D", "poiseuilleSph2D"));

class Couette : public ::testing::TestWithParam<const char*> {};

TEST_P(Couette, SteadyProfileIsLinear) {
  const fs::path dir = copyCase(GetParam(), "couette", "spumeChannels");
  setEntry(dir / "constant" / "physicalProperties", "bodyForces", "{}");
  // The upper plate's particles, found in a solid as long as the run's travel: they wrap round
  // the period.
  std::ofstream(dir / "constant" / "boundaries")
      << "lid { type movingWall; solid { type box; min (-100 0.02 0); max (100 1 0); }\n"
      << "      motion { type linear; velocity (" << U << " 0 0); } }\n";
  ASSERT_EQ(runInCase(bin + "spumeGen", dir).code, 0);
  auto r = runInCase(bin + "spumeRun", dir, RunOptions::limited(300));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  for (const char* t : {"0.06", "0.3"}) {
    const scalar e = profileError(dir, t, couette);
    std::cout << GetParam() << ": t = " << t << " s, L2 error " << 100 * e << " %\n";
    EXPECT_LT(e, 0.02) << GetParam() << " at " << t;
  }
  // The lid has travelled U t and wrapped: its particles are all in the period, moving at U.
  const ParticleSet end = readTimeDirectory(dir / "0.3");
  const auto& Uw = end.field<Vec3>("U");
  long lid = 0;
  for (std::size_t i = 0; i < end.size(); ++i)
    if (end.typeNames()[end.types()[i]] != "fluid" && end.positions()[i].y() > L) {
      ++lid;
      EXPECT_NEAR(Uw[i].x(), U, 1e-15);
      EXPECT_GE(end.positions()[i].x(), 0);
      EXPECT_LT(end.positions()[i].x(), 0.02);
    }
  EXPECT_EQ(lid, 4 * 20);
}

INSTANTIATE_TEST_SUITE_P(BothMethods, Couette, ::testing::Values("poiseuilleMps2D", "poiseuilleSph2D"));

// A periodic domain the solvers cannot use stops the run before the first step, naming the entry or
// the length.
TEST(PeriodicDomain, BadPeriodsAreRefused) {
  struct Bad {
    std::string domain, message;
  };
  for (const char* method : {"poiseuilleMps2D", "poiseuilleSph2D"}) {
    const fs::path dir = copyCase(method, "bad", "spumeChannels");
    ASSERT_EQ(runInCase(bin + "spumeGen", dir).code, 0);
    for (const Bad& b :
         {Bad{"{ min (0 -0.01 0); max (0.02 0.03 0); periodic (q); }", "x, y or z, not 'q'"},
          Bad{"{ min (0 -0.01 0); max (0.02 0.03 0); periodic (z); }", "in a case of dimensions 2"},
          Bad{"{ min (0 -0.01 0); max (0 0.03 0); periodic (x); }", "needs max > min"},
          Bad{"{ min (0 -0.01 0); max (0.005 0.03 0); periodic (x); }", "less than two interaction radii"}}) {
      setEntry(dir / "system" / "controlDict", "domain", b.domain);
      auto r = runInCase(bin + "spumeRun", dir, RunOptions::limited(60));
      EXPECT_NE(r.code, 0) << method << ": " << b.domain;
      EXPECT_NE(r.err.find(b.message), std::string::npos) << method << ": " << r.err;
      if (b.message.find("radii") == std::string::npos) {
        EXPECT_NE(r.err.find("controlDict"), std::string::npos) << r.err;
      }
    }
  }
}

}  // namespace
