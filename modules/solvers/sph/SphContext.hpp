#pragma once
// What the SPH option classes see of the solver at one instant: the constants
// of the equation of state, the pair list and the kernel, the particle
// fields. Plain data, filled by WcsphSolver before each evaluation of the
// rates.
//
// The pair list is a Verlet list (kept over several steps, with a skin): a
// row of a fluid particle holds every particle within the support radius
// plus the skin, a row of a boundary particle only its fluid neighbours
// (boundary-boundary pairs play no part in any model). forEachRow
// (SphPairLoop.hpp) drops the skin's pairs and gives each row's separations
// x_ij = x_i - x_j and kernel values, with grad_i W_ij = f x_ij, f = w'(r)/r.
#include <omp.h>

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "numerics/Kernel.hpp"
#include "particles/NeighbourList.hpp"

namespace Spume {

class SphPairTerm;
struct SphPairLoopState;

// The periodic directions of the domain (Domain.hpp): a separation is
// folded to its minimum image, d - L round(d / L), with L the period and
// inv = 1 / L along each (both 0 along a direction that is not periodic, so
// the fold leaves it alone).
struct SphImage {
  scalar L[3] = {0, 0, 0};
  scalar inv[3] = {0, 0, 0};
  // Round to nearest by the 1.5 2^52 trick: exact for |d / L| < 2^51, and
  // no libm call on a baseline x86-64 build (std::nearbyint is one there).
  static scalar fold(scalar d, scalar L, scalar inv) {
    constexpr scalar shift = 6755399441055744.0;
    return d - L * ((d * inv + shift) - shift);
  }
};

// Ranges [first, second) of particles.
using SphParticleRanges = std::array<std::pair<std::size_t, std::size_t>, 3>;
// The particles of np that thread t of n takes in a per-particle pass
// (SphBlocks.cpp: from the pair loop's blocks; equal parts before the loop
// has any).
SphParticleRanges sphThreadRanges(const SphPairLoopState* loop, std::size_t t, std::size_t n, std::size_t np);

struct SphContext {
  int dim = 2;
  scalar l0 = 0;
  scalar h = 0;      // smoothing length: half the kernel's support
  scalar rho0 = 0;   // reference density
  scalar c0 = 0;     // numerical sound speed
  scalar gamma = 7;  // Tait exponent
  scalar B = 0;      // c0^2 rho0 / gamma
  scalar pb = 0;     // background pressure
  scalar mass = 0;   // rho0 l0^d, the same for every particle
  scalar nu = 0;     // kinematic viscosity
  Vec3 g = Vec3::Zero();
  // The highest and the lowest fluid particle along -g (-g . x), at the
  // present positions.
  scalar fluidTop = 0, fluidBottom = 0;

  const PairIndex* pairs = nullptr;      // full rows: j in the row of i and i in that of j (only for
                                         // models that read rows: SphBoundary::readsRows, XSPH)
  const PairIndex* halfPairs = nullptr;  // each pair once, in the row of the lower index
  // The pair loop's own state (its blocks and lists: SphBlocks.hpp), which
  // only the loop reads.
  const SphPairLoopState* loop = nullptr;
  const std::vector<char>* moves = nullptr;    // position and velocity advance (fluid)
  const std::vector<char>* evolves = nullptr;  // density advances
  const Kernel* kernel = nullptr;
  // The pair terms of other plugins (SphPairTerm.hpp) that the first pass of
  // an evaluation (SphSumsTo::set) runs besides its own, or null.
  const std::vector<const SphPairTerm*>* pairTerms = nullptr;

  const std::vector<label>* type = nullptr;
  label fluid = 0;
  const std::vector<Vec3>* x = nullptr;
  // Null without periodic directions; else every x_ij the loops give is the
  // minimum image.
  const SphImage* image = nullptr;
  const std::vector<Vec3>* U = nullptr;  // velocity (boundaries: their own, zero when fixed)
  // Velocity seen by the viscous terms (boundaries: the wall model's; U
  // itself when the wall model says they are the same).
  const std::vector<Vec3>* Uv = nullptr;
  const std::vector<scalar>* rho = nullptr;
  const std::vector<scalar>* p = nullptr;
  // Angular velocity of the body each particle belongs to (walls in rigid
  // motion, geometry/NoSlipMirror.hpp); null when the case has none.
  const std::vector<Vec3>* Omega = nullptr;

  bool isFluid(std::size_t i) const { return (*type)[i] == fluid; }

  // Inside a parallel region: f(lo, hi) for each range of the particles of
  // np that the calling thread takes in a per-particle pass. Any split gives
  // the same results; this one keeps each thread on the particles it touched
  // in the pair loop.
  template <class F>
  void forThreadRanges(std::size_t np, F&& f) const {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto n = static_cast<std::size_t>(omp_get_num_threads());
    for (const auto& [lo, hi] : sphThreadRanges(loop, t, n, np)) f(lo, hi);
  }

  // Tait: p = B ((rho/rho0)^gamma - 1) + pb, and its inverse.
  scalar pressure(scalar rho) const {
    const scalar r = rho / rho0;
    if (gamma == 7) {
      const scalar r2 = r * r, r3 = r2 * r;
      return B * (r3 * r3 * r - 1) + pb;
    }
    return B * (std::pow(r, gamma) - 1) + pb;
  }
  scalar density(scalar p) const {
    const scalar s = (p - pb) / B + 1;
    return rho0 * std::pow(s > 0 ? s : 0, 1 / gamma);
  }
};

}  // namespace Spume
