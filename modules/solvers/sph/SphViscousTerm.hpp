#pragma once
// What the viscosity models' pair terms share: their coefficient and the
// eta^2 (default (0.1 h)^2) that keeps 1/r^2 finite (forEachPair gives them
// the particles' viscous velocities and densities).
#include "SphPairLoop.hpp"

namespace Spume {

struct SphViscousTerm {
  scalar k, eta2;
  // eta^2 in h^2: 0.01 written as such (0.1 * 0.1 is not 0.01 in double).
  SphViscousTerm(const SphContext& c, scalar coefficient, scalar eta2InH2 = 0.01)
      : k(coefficient), eta2(eta2InH2 * c.h * c.h) {}
};

}  // namespace Spume
