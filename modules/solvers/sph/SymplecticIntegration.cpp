// timeIntegration symplectic: the second-order position-Verlet scheme of
// DualSPHysics (Leimkuhler et al. 1996; Dominguez et al. 2022, Comput. Part.
// Mech. 9). A half step with the rates at t^n, the rates again at t^{n+1/2},
// then
//   u^{n+1} = u^n + dt a^{n+1/2},   x^{n+1} = x^n + dt (u^n + u^{n+1}) / 2,
//   rho^{n+1} = rho^n (2 - eps) / (2 + eps),  eps = -dt (drho/dt)^{n+1/2} / rho^{n+1/2},
// the XSPH correction (when on) added to the position update. Two
// evaluations of the rates per step.
#include "SphOptions.hpp"

namespace Spume {

class SymplecticIntegration final : public SphTimeIntegration {
 public:
  explicit SymplecticIntegration(const Dictionary&) {}
  int ratesPerStep() const override { return 2; }
  void step(SphStepper& s, scalar dt) override {
    auto& x = s.positions();
    auto& U = s.velocities();
    auto& rho = s.densities();
    const auto& moves = s.moves();
    const auto& evolves = s.evolves();
    const std::size_t np = x.size();
    s.computeRates();
    // The state at t^n is kept for the full step: the fields' storage moves
    // to x0_, U0_, rho0_ (a swap, no copy) and the half step is written into
    // the storage they held, every particle.
    x0_.swap(x);
    U0_.swap(U);
    rho0_.swap(rho);
    x.resize(np);
    U.resize(np);
    rho.resize(np);
    // The rates' arrays (the same vectors at both evaluations), and each
    // pass in two versions: with the XSPH correction c of the position
    // velocity, and without (no array to read).
    const auto& a = s.accelerations();
    const auto& drho = s.densityRates();
    const auto withXsph = [&](const auto& pass) {
      if (const auto* c = s.positionCorrections())
        pass(std::true_type{}, c->data());
      else
        pass(std::false_type{}, nullptr);
    };
    const auto half = [&](auto xsph, const Vec3* c) {
#pragma omp parallel
      s.forThreadRanges([&](std::size_t lo, std::size_t hi) {
        for (std::size_t i = lo; i < hi; ++i) {
          U[i] = moves[i] ? Vec3(U0_[i] + 0.5 * dt * a[i]) : U0_[i];
          if constexpr (decltype(xsph)::value)
            x[i] = moves[i] ? Vec3(x0_[i] + 0.5 * dt * (U0_[i] + c[i])) : x0_[i];
          else
            x[i] = moves[i] ? Vec3(x0_[i] + 0.5 * dt * U0_[i]) : x0_[i];
          rho[i] = evolves[i] ? rho0_[i] + 0.5 * dt * drho[i] : rho0_[i];
        }
      });
    };
    const auto full = [&](auto xsph, const Vec3* c) {
#pragma omp parallel
      s.forThreadRanges([&](std::size_t lo, std::size_t hi) {
        for (std::size_t i = lo; i < hi; ++i) {
          if (moves[i]) {
            const Vec3 Unew = U0_[i] + dt * a[i];
            if constexpr (decltype(xsph)::value)
              x[i] = x0_[i] + dt * (c[i] + 0.5 * (U0_[i] + Unew));
            else
              x[i] = x0_[i] + dt * (0.5 * (U0_[i] + Unew));
            U[i] = Unew;
          }
          // rho0 (2 - eps)/(2 + eps) with eps = -dt drho / rho, times rho over
          // rho: one division.
          if (evolves[i]) {
            const scalar e = dt * drho[i], r2 = 2 * rho[i];
            rho[i] = rho0_[i] * (r2 + e) / (r2 - e);
          }
        }
      });
    };
    withXsph(half);
    s.computeRates();
    withXsph(full);
  }

 private:
  std::vector<Vec3> x0_, U0_;
  std::vector<scalar> rho0_;
};

SPUME_REGISTER(SphTimeIntegration, SymplecticIntegration, "symplectic",
               "second-order symplectic predictor-corrector (DualSPHysics default)")

}  // namespace Spume
