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
    {
      const auto& a = s.accelerations();
      const auto& drho = s.densityRates();
      const auto& dxdt = s.positionVelocities();
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < np; ++i) {
        U[i] = moves[i] ? Vec3(U0_[i] + 0.5 * dt * a[i]) : U0_[i];
        x[i] = moves[i] ? Vec3(x0_[i] + 0.5 * dt * dxdt[i]) : x0_[i];
        rho[i] = evolves[i] ? rho0_[i] + 0.5 * dt * drho[i] : rho0_[i];
      }
    }
    s.computeRates();
    const auto& a = s.accelerations();
    const auto& drho = s.densityRates();
    const auto& dxdt = s.positionVelocities();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      if (moves[i]) {
        const Vec3 Unew = U0_[i] + dt * a[i];
        // dxdt - U is the XSPH part of the position velocity.
        x[i] = x0_[i] + dt * (dxdt[i] - U[i] + 0.5 * (U0_[i] + Unew));
        U[i] = Unew;
      }
      if (evolves[i]) {
        const scalar eps = -dt * drho[i] / rho[i];
        rho[i] = rho0_[i] * (2 - eps) / (2 + eps);
      }
    }
  }

 private:
  std::vector<Vec3> x0_, U0_;
  std::vector<scalar> rho0_;
};

SPUME_REGISTER(SphTimeIntegration, SymplecticIntegration, "symplectic",
               "second-order symplectic predictor-corrector (DualSPHysics default)")

}  // namespace Spume
