#pragma once
// explicitMps: weakly compressible MPS (Oochi et al. 2010, Proc. Comput. Eng.
// Conf. JSCES; Shakibaeinia & Jin 2010, Int. J. Numer. Meth. Fluids 63). The
// pressure follows from the number density through an equation of state,
//   p_i = c^2 rho (n*_i - n0) / n0      (rho = rho0 n/n0, linearised),
// clamped at zero on the free surface side; no linear system. The time step
// then obeys the acoustic limit dt <= C l0 / c (Tokura eq. 1) besides the
// Courant limit.
//
// constant/physicalProperties: soundSpeed c [m/s]; or maxVelocity U (the
// expected flow speed) and c = 10 U, so that density errors stay near 1%.
#include "MpsBase.hpp"

namespace Spume {

class ExplicitMpsSolver : public MpsBase {
 public:
  explicit ExplicitMpsSolver(Case& c);
  static std::vector<KeywordInfo> keywords();
  void checkDeltaT() const override;
  void pressureStep() override;
  bool runsInParallel() const override { return true; }
  // A wall particle's pressure is its own equation-of-state pressure, as a
  // dynamic SPH boundary's is, not one solved with the fluid's: a sensor
  // extrapolates the fluid's pressure instead.
  bool solvesWallPressure() const override { return false; }

 protected:
  scalar extraDeltaTLimit() const override { return case_.time().maxCourant() * l0_ / c_; }

 private:
  scalar c_;
  std::unique_ptr<MpsFreeSurface> surface_;
  std::vector<label> surfaceFlag_;
};

}  // namespace Spume
