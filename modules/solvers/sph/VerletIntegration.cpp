// timeIntegration verlet: the Verlet scheme of Monaghan (1994, J. Comput.
// Phys. 110) as in DualSPHysics, one evaluation of the rates per step,
//   u^{n+1} = u^{n-1} + 2 dt a^n,  rho^{n+1} = rho^{n-1} + 2 dt (drho/dt)^n,
//   x^{n+1} = x^n + dt u^n + dt^2 a^n / 2,
// with an Euler step (u^n + dt a^n, rho^n + dt drho^n) every eulerInterval
// steps (default 40) to keep the two interleaved solutions together, and at
// the first step. u^{n-1} and rho^{n-1} are the particle fields Uprevious and
// rhoPrevious, written with every time directory, and the step count goes to
// the state file: a restart continues the same sequence.
#include <string>

#include "SphOptions.hpp"
#include "dictionary/Keyword.hpp"

namespace Spume {

class VerletIntegration final : public SphTimeIntegration {
 public:
  static inline const Keyword<label> eulerInterval{"eulerInterval", 40, "steps", "an Euler step every so many steps",
                                                   Range::atLeast(1)};
  // The state file's count of Verlet steps since the last Euler step.
  static inline const Keyword<long> verletSteps{"verletSteps", 0, "steps", "Verlet steps since the last Euler step",
                                                Range::nonNegative()};
  explicit VerletIntegration(const Dictionary& d) : interval_(eulerInterval.read(d)) {}
  static std::vector<KeywordInfo> keywords() { return {eulerInterval.info()}; }
  int ratesPerStep() const override { return 1; }
  std::vector<std::string> stateFields() const override { return {"Uprevious", "rhoPrevious"}; }
  void writeState(Dictionary& d) const override { d.add("verletSteps", std::to_string(count_)); }
  void readState(const Dictionary& d) override { count_ = verletSteps.read(d); }
  void step(SphStepper& s, scalar dt) override {
    ParticleSet& p = s.particles();
    const bool havePrevious = p.hasField("Uprevious") && p.hasField("rhoPrevious");
    auto& Uold = p.addField<Vec3>("Uprevious", Vec3::Zero());
    auto& rhoOld = p.addField<scalar>("rhoPrevious", 0);
    s.computeRates();
    auto& x = s.positions();
    auto& U = s.velocities();
    auto& rho = s.densities();
    const auto& moves = s.moves();
    const auto& evolves = s.evolves();
    const auto& a = s.accelerations();
    const auto& drho = s.densityRates();
    // The position velocity: U, plus the XSPH correction where there is one.
    const Vec3* c = s.positionCorrections() ? s.positionCorrections()->data() : nullptr;
    const bool euler = !havePrevious || count_ % interval_ == 0;
#pragma omp parallel
    s.forThreadRanges([&](std::size_t lo, std::size_t hi) {
      for (std::size_t i = lo; i < hi; ++i) {
        if (moves[i]) {
          const Vec3 Unew = euler ? Vec3(U[i] + dt * a[i]) : Vec3(Uold[i] + 2 * dt * a[i]);
          x[i] += dt * (c ? Vec3(U[i] + c[i]) : U[i]) + 0.5 * dt * dt * a[i];
          Uold[i] = U[i];
          U[i] = Unew;
        }
        if (evolves[i]) {
          const scalar rnew = euler ? rho[i] + dt * drho[i] : rhoOld[i] + 2 * dt * drho[i];
          rhoOld[i] = rho[i];
          rho[i] = rnew;
        }
      }
    });
    ++count_;
  }

 private:
  label interval_;
  long count_ = 0;
};

SPUME_REGISTER(SphTimeIntegration, VerletIntegration, "verlet",
               "Verlet (Monaghan 1994) with an Euler step every eulerInterval steps")

}  // namespace Spume
