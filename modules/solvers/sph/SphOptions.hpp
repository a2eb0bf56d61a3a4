#pragma once
// The option families of wcsph, each chosen by name in system/schemes and
// each a small class working on whole arrays (no virtual call per pair):
//   boundary          how wall particles get their pressure and density
//   densityDiffusion  the diffusive term added to the continuity equation
//   viscosity         the viscous acceleration
//   timeIntegration   how the rates advance positions, velocities, densities
// They live in libsphSolver.so, registered like every other model. A
// viscosity or density diffusion of this plugin also gives its pair term
// (SphPairLoop.hpp), which its own pass runs and which SphFusedRates.cpp
// joins with the pressure term in one pass over the pairs; a model from
// another plugin needs only add(), and runs as its own pass.
#include <limits>
#include <memory>

#include "SphContext.hpp"
#include "particles/ParticleSet.hpp"
#include "registry/RunTimeSelectionTable.hpp"

namespace Spume {

class SphBoundary {
 public:
  static constexpr const char* familyName = "sphBoundary";
  static constexpr const char* pluginName = "sphSolver";
  using Table = RunTimeSelectionTable<SphBoundary, const Dictionary&>;
  virtual ~SphBoundary() = default;
  // True when boundary particles carry their own density through the
  // continuity equation (dynamic boundary particles).
  virtual bool evolvesDensity() const = 0;
  // True when the viscous terms see every particle's own velocity (Uv = U):
  // the solver then gives them U itself and keeps no copy, and update()
  // leaves Uv alone.
  virtual bool viscousVelocityIsVelocity() const { return false; }
  // True when update() reads whole rows (forEachRow): the solver then keeps
  // the full pair list besides the half list.
  virtual bool readsRows() const { return false; }
  // True when update() sets a particle from its own values alone: it then
  // gives a ghost of a parallel run the value its owner computes. When it
  // reads the neighbours (Adami's extrapolation), a ghost near the halo's
  // edge would get the value of a part of them: the solver then gives the
  // ghosts their owners' rho, p and Uv after each update (an exchange).
  virtual bool updatesEachParticleAlone() const { return false; }
  // Set rho, p and (unless viscousVelocityIsVelocity) the viscous velocity
  // Uv of every boundary particle from the present state (fluid p already
  // follows from its density).
  virtual void update(const SphContext& c, std::vector<scalar>& rho, std::vector<scalar>& p,
                      std::vector<Vec3>& Uv) const = 0;
};

class SphDensityDiffusion {
 public:
  static constexpr const char* familyName = "sphDensityDiffusion";
  static constexpr const char* pluginName = "sphSolver";
  using Table = RunTimeSelectionTable<SphDensityDiffusion, const Dictionary&>;
  virtual ~SphDensityDiffusion() = default;
  // drho[i] += the diffusive term, for every fluid particle.
  virtual void add(const SphContext& c, std::vector<scalar>& drho) const = 0;
};

class SphViscosity {
 public:
  static constexpr const char* familyName = "sphViscosity";
  static constexpr const char* pluginName = "sphSolver";
  using Table = RunTimeSelectionTable<SphViscosity, const Dictionary&>;
  virtual ~SphViscosity() = default;
  // a[i] += the viscous acceleration, for every fluid particle.
  virtual void add(const SphContext& c, std::vector<Vec3>& a) const = 0;
  // Largest stable step of the viscous term alone.
  virtual scalar deltaTLimit(const SphContext&) const { return std::numeric_limits<scalar>::max(); }
};

// The solver as the time integrators see it: the state, and the rates at the
// present state on request.
class SphStepper {
 public:
  virtual ~SphStepper() = default;
  // dUdt, drhodt and the XSPH correction of the position velocity (when on)
  // from x, U, rho.
  virtual void computeRates() = 0;
  // Where an integrator keeps per-particle state across steps (as fields:
  // reordered with the particles and, when named in stateFields(), written
  // for restarts).
  virtual ParticleSet& particles() = 0;
  virtual std::vector<Vec3>& positions() = 0;
  virtual std::vector<Vec3>& velocities() = 0;
  virtual std::vector<scalar>& densities() = 0;
  virtual const std::vector<Vec3>& accelerations() const = 0;
  virtual const std::vector<scalar>& densityRates() const = 0;
  // The position velocity is U plus this (XSPH), or U alone where it is null
  // (no array to write and read when the case has no XSPH).
  virtual const std::vector<Vec3>* positionCorrections() const = 0;
  // The state and the pairs as the models see them (SphContext).
  virtual const SphContext& context() const = 0;
  // Inside a parallel region: f(lo, hi) for the ranges of particles that the
  // calling thread takes in a per-particle pass (SphContext::forThreadRanges).
  template <class F>
  void forThreadRanges(F&& f) {
    context().forThreadRanges(particles().size(), std::forward<F>(f));
  }
  // moves[i]: position and velocity advance (fluid); evolves[i]: density advances.
  virtual const std::vector<char>& moves() const = 0;
  virtual const std::vector<char>& evolves() const = 0;
};

class SphTimeIntegration {
 public:
  static constexpr const char* familyName = "sphTimeIntegration";
  static constexpr const char* pluginName = "sphSolver";
  using Table = RunTimeSelectionTable<SphTimeIntegration, const Dictionary&>;
  virtual ~SphTimeIntegration() = default;
  // Evaluations of the rates per step: above one, the particles move between
  // evaluations on the same neighbour list.
  virtual int ratesPerStep() const = 0;
  virtual void step(SphStepper& s, scalar dt) = 0;
  // Particle fields and counters the scheme needs to restart exactly.
  virtual std::vector<std::string> stateFields() const { return {}; }
  virtual void writeState(Dictionary&) const {}
  virtual void readState(const Dictionary&) {}
};

}  // namespace Spume
