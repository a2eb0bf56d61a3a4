#pragma once
// What the viscosity models' pair terms share: their coefficient, the
// 0.01 h^2 that keeps 1/r^2 finite, and the viscous velocity and density of
// particle i, read once a row (forEachPair).
#include "SphPairLoop.hpp"

namespace Spume {

struct SphViscousTerm {
  scalar k, eta2;
  const scalar* Uv;  // x, y, z of each particle's viscous velocity (walls: the wall model's)
  const scalar* rho;
  struct I {
    scalar ux, uy, uz, rho;
  };
  SphViscousTerm(const SphContext& c, scalar coefficient)
      : k(coefficient), eta2(0.01 * c.h * c.h), Uv(c.Uv->data()->data()), rho(c.rho->data()) {}
  I load(std::size_t i) const { return {Uv[3 * i], Uv[3 * i + 1], Uv[3 * i + 2], rho[i]}; }
};

}  // namespace Spume
