#pragma once
// Base class of the solver plugins. spumeRun calls the hooks once per step in
// this order (DESIGN.md section 5): checkDeltaT, preSolve, updateNeighbours,
// explicitStep, pressureStep, correct, postSolve (then checkDeltaT again for a
// fixed step); then the function objects and, when due, the writer. The solver owns the physics; the driver owns time,
// I/O and error handling.
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "registry/RunTimeSelectionTable.hpp"
#include "solver/Case.hpp"

namespace Spume {

class ParticleSolver {
 public:
  static constexpr const char* familyName = "solver";
  static constexpr const char* pluginName = "{name}Solver";  // solver mps; -> libmpsSolver.so
  using Table = RunTimeSelectionTable<ParticleSolver, Case&>;

  explicit ParticleSolver(Case& c) : case_(c) {}
  virtual ~ParticleSolver() = default;

  // Called once the initial or restart particles are in case().particles().
  virtual void initialise() {}

  virtual void preSolve() {}
  virtual void updateNeighbours() {}
  virtual void explicitStep() {}
  virtual void pressureStep() {}
  virtual void correct() {}
  virtual void postSolve() {}

  // Largest stable step for the present state (method's limits with the
  // controlDict's maxCourant); used when adjustTimeStep is on.
  virtual scalar stableDeltaT() const { return std::numeric_limits<scalar>::max(); }
  // Throws a FatalError, naming the particle, when deltaT is beyond the
  // method's stability limit (Courant or acoustic) for the present state.
  // The driver calls it before every step, and after a fixed step
  // (adjustTimeStep no) on the state that step reached, before the state is
  // accepted or written: a fixed step that breaks the limit with its own
  // result (the first step from rest at a huge deltaT, or the last one) is
  // refused, not written.
  virtual void checkDeltaT() const {}
  // For the log: the Courant number of the last step (u_max dt / l0).
  virtual scalar courantNumber() const { return 0; }
  // Particle pairs evaluated in the last step (for interactions per second).
  virtual std::size_t interactions() const { return 0; }
  // True when the pressure field of the wall particles is the wall pressure
  // the method solves for (MPS: the pressure equation holds on the wall
  // particles), so that a sensor may read it; false when a wall particle's
  // pressure is a device of the boundary model (SPH's dynamic boundary: an
  // equation-of-state pressure; Adami's: an extrapolation to a point behind
  // the wall), and a sensor extrapolates the fluid's pressure itself.
  virtual bool solvesWallPressure() const { return false; }

  // The driver renumbered, removed, added or moved particles (a boundary
  // condition): new[i] = old[perm[i]], -1 for a particle added at the end;
  // perm may be shorter than the old size. Neighbour data are stale;
  // solvers keeping per-particle state across steps reorder it here.
  virtual void renumbered(const std::vector<label>&) {}
  // A boundary condition moved particles that the solver does not move
  // itself (an inflow's buffer walls; before renumbered() if it also changed
  // them): a solver keeping neighbour lists across steps must count their
  // displacement too.
  virtual void particlesMoved() {}

  // True when the solver runs on a decomposed case (spumeRun -parallel): it
  // then works on the rank's particles and the ghosts of Case::decomposition,
  // and agrees with the other ranks on what the driver asks of it
  // (stableDeltaT and courantNumber are reduced by the driver).
  virtual bool runsInParallel() const { return false; }

  // Printed at the end of the run: where the time went, solver statistics.
  virtual void report(std::ostream&) const {}

  // Fields written besides position, id and type; empty: every field.
  virtual std::vector<std::string> writeFields() const { return {}; }
  // Non-particle state (rigid bodies, counters) saved with each write.
  virtual void writeState(Dictionary&) const {}
  virtual void readState(const Dictionary&) {}

 protected:
  Case& case_;
};

}  // namespace Spume
