#pragma once
// What the viscosity models' pair terms share: their coefficient and the
// eta^2 (default (0.1 h)^2) that keeps 1/r^2 finite (forEachPair gives them
// the particles' viscous velocities and densities).
#include "SphPairLoop.hpp"

namespace Spume {

struct SphViscousTerm {
  scalar k, eta2;
  SphViscousTerm(const SphContext& c, scalar coefficient, scalar etaInH = 0.1)
      : k(coefficient), eta2(etaInH * etaInH * c.h * c.h) {}
};

}  // namespace Spume
