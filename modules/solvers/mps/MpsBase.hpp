#pragma once
// What the two MPS solvers share (Koshizuka & Oka 1996, Nucl. Sci. Eng. 123;
// Tokura eq. 3-7, 11): the three operator radii with their kernels and lattice
// constants, the explicit prediction (viscosity eq. 7c, gravity), the
// neighbour lists, the pressure-gradient correction, the time-step limits.
// The pressure step is what differs: a Poisson equation (MpsSolver) or an
// equation of state (ExplicitMpsSolver).
//
// Particle types: fluid (moves), wall (in the pressure equation, fixed),
// dummy (number density only, fixed), named by the wall model.
//
// system/schemes:
//   kernel      { type mps; }              the weight function of every radius
//   radii       { numberDensity 2.1; gradient 2.1; laplacian 3.1; }   in l0
//   gradient    { type corrected; }        corrected (default: stable) | standard
//   wall        { type particles; }        the wall model (MpsOptions.hpp)
//   viscosity   { type laminar; }          the viscous acceleration
//   forces      { name { type ...; } ... } further accelerations (optional)
//   collision   { coefficient 0.2; distance 0.85; }   optional, l0 units
// constant/physicalProperties: rho, nu, g.
//
// In parallel (spumeRun -parallel) every rank runs the step on its own
// particles with the ghosts of Decomposition.hpp; the halo reaches the
// largest radius plus haloMargin l0, and the particles migrate when one may
// have drifted half the margin. The operators read the ghosts as any
// neighbour; only the owned particles move.
#include <memory>

#include "MpsContext.hpp"
#include "MpsOptions.hpp"
#include "core/PhaseTimer.hpp"
#include "models/BodyForce.hpp"
#include "numerics/Kernel.hpp"
#include "parallel/Decomposition.hpp"
#include "particles/NeighbourSearch.hpp"
#include "solver/ParticleSolver.hpp"

namespace Spume {

class MpsBase : public ParticleSolver {
 public:
  explicit MpsBase(Case& c);
  static std::vector<KeywordInfo> keywords();

  void initialise() override;
  void checkDeltaT() const override;
  void updateNeighbours() override;
  void explicitStep() override;
  void correct() override;
  void postSolve() override;

  scalar stableDeltaT() const override;
  scalar courantNumber() const override;
  std::size_t interactions() const override { return interactions_; }
  bool solvesWallPressure() const override { return wall_->solvesWallPressure(); }
  void report(std::ostream& os) const override { timer_.print(os, steps_); }
  std::vector<std::string> writeFields() const override { return {"U", "p", "n", "freeSurface"}; }
  void renumbered(const std::vector<label>&) override;

 protected:
  // Neighbours and weights at the present positions; fills n.
  void searchAndWeigh();
  // Sound speed or other limits of a derived solver (dt <= C l0 / c).
  virtual scalar extraDeltaTLimit() const { return std::numeric_limits<scalar>::max(); }
  scalar maxFluidSpeed() const;
  // A parallel run's decomposition (null: serial). A step works on the
  // owned particles, [0, owned()), and the ghosts appended after them by
  // updateNeighbours and removed by postSolve; each phase refreshes the
  // ghost values the next one reads (positions and U* after the
  // prediction, the free-surface flags and rows for the pressure equation,
  // the pressure before the correction).
  Decomposition* dd_ = nullptr;
  std::size_t owned() const { return dd_ ? dd_->owned() : case_.particles().size(); }

  int dim_;
  scalar l0_, rho_, nu_;
  Vec3 g_;
  std::unique_ptr<Kernel> kN_, kG_, kL_;
  std::unique_ptr<MpsGradient> gradient_;
  std::unique_ptr<MpsLaplacian> laplacian_;
  std::unique_ptr<MpsWall> wall_;
  std::unique_ptr<MpsViscosity> viscosity_;
  std::vector<std::unique_ptr<MpsForce>> forces_;
  std::vector<std::unique_ptr<BodyForce>> bodyForces_;  // constant/physicalProperties bodyForces
  std::vector<char> moves_;                             // fluid, for the body forces
  NeighbourSearch search_;
  NeighbourList list_;
  std::vector<scalar> wN_, wG_, wL_, lapCoeff_;
  std::vector<scalar> nStart_;
  std::vector<Vec3> Ustar_, gradP_, collisionDU_, accel_;
  scalar maxForceAcceleration_ = 0;  // of the forces, at the last prediction
  MpsContext ctx_;
  scalar accelerationCourant_ = 0.05;
  label reorderInterval_ = 20;
  scalar collisionCoeff_ = 0, collisionDistance_ = 0;
  std::size_t interactions_ = 0;
  PhaseTimer timer_;
  std::int64_t steps_ = 0;

 private:
  void collide();
  static scalar maxRadius(const Case& c);
};

}  // namespace Spume
