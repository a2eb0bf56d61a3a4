#pragma once
// mps: the semi-implicit MPS method of Koshizuka & Oka (1996, Nucl. Sci. Eng.
// 123): explicit prediction (viscosity, gravity), number density at the
// predicted positions, free-surface detection, a pressure Poisson equation
//   <lap p>_i - (rho alpha / dt^2) p_i = source_i            (Tokura eq. 7c)
// solved implicitly for fluid and wall particles (p = 0 on the free surface),
// then the pressure-gradient correction (eq. 11). The time step is limited by
// the flow speed, dt <= C l0 / u_max (Tokura eq. 2), not the sound speed.
//
// system/schemes (besides MpsBase's):
//   sourceTerm   { type numberDensity; relaxation 0.2; }
//                  numberDensity (Koshizuka & Oka 1996) | mixed (Tanaka &
//                  Masunaga 2010) | higherOrder (Khayyer & Gotoh 2009) |
//                  errorCompensated (Khayyer & Gotoh 2011)
//   freeSurface  { type neighbourDistribution; beta 0.97; threshold 0.1;
//                  betaSplash 0.8; } (n < beta n0 confirmed by a one-sided
//                  arrangement, ASA) | numberDensity (n < beta n0 alone)
//   compressibility 0;        alpha [1/Pa] on the diagonal (Ikeda et al. 2001),
//                  alpha = 1 / (rho c^2) for a sound speed c: the pressure
//                  answers a density error within about c dt of it, not
//                  over the whole fluid at once. With c about 8 times the
//                  fastest flow the dam-break wall pressure's noise falls
//                  from 21-61 % to 6-8 % of rho g 2a (tutorials/mps/
//                  damBreak2D). The price: at rest the fluid stands
//                  compressed by alpha p / w, w the source's weight of the
//                  number-density error (numberDensity: its relaxation; the
//                  velocity-divergence sources: gamma, so keep alpha 0
//                  there), and as MPS gives every particle the density rho
//                  its hydrostatic pressure falls by about as much.
//   clampNegativePressure yes;
// system/solution: p { solver iccg; tolerance 1e-8; maxIter 1000; }
//
// Defaults and why: the stabilised set the tutorials use and the
// verification cases measure, not the original method: the numberDensity
// source with relaxation 0.2, the neighbourDistribution surface and the
// corrected gradient (MpsBase). The original (relaxation 1, freeSurface
// numberDensity, gradient standard) stays selectable, but relaxation 1
// overshoots the density correction (period 2, growing) and the plain
// surface test puts p = 0 inside the disordered liquid (hydrostatic2D:
// bottom RMS error 47% -> 7%). The
// velocity-divergence sources (mixed, higherOrder, errorCompensated) need the
// collision model wherever the fluid has a free surface (their headers say
// why; without it the solver warns). A tiny
// compressibility (1e-9 of the diagonal scale, see below) is always added so
// that no cluster of unknowns makes the matrix singular.
//
// A closed domain: a cluster of unknowns holding fluid but coupled to no
// free-surface particle (water filling a closed container, a Taylor-Couette
// gap) fixes the pressure only up to a constant, and its equation has a
// solution only if its right-hand side sums to zero (the matrix is
// symmetric, its null space the constant). The number-density source of a
// whole closed domain rarely does: without compressibility its component
// along D 1 (D the diagonal) is taken out of the cluster's right-hand side,
// the part no incompressible flow can satisfy and the one the tiny
// regularisation would turn into a huge constant pressure (1e10 Pa, where
// round-off then swamps the gradients); the cluster's pressure is shifted
// after the solve so that its least value is 0. (Taking out the plain mean
// instead puts the excess on the rows next to walls, whose diagonal is
// small: a closed tank of distance-function walls then diverges within 13
// steps.) With a compressibility the equation is well posed as written and
// kept so.
#include "MpsBase.hpp"
#include "numerics/LinearSolver.hpp"

namespace Spume {

class MpsSolver : public MpsBase {
 public:
  explicit MpsSolver(Case& c);
  static std::vector<KeywordInfo> keywords();
  void initialise() override;
  void pressureStep() override;
  bool runsInParallel() const override { return true; }

  // The last PPE (for tests): matrix and right-hand side over the unknowns.
  const LinearSolver::Matrix& matrix() const { return A_; }

 private:
  void assemble();
  // In parallel: this rank's rows of the one pressure equation of all
  // ranks, numbered after the rows of the ranks before it (globalRow_: each
  // particle's row, ghosts' from their owners; -1: no unknown).
  void assembleDistributed();
  LinearSolver::DistributedMatrix distributed_;
  std::vector<std::int64_t> globalRow_;
  // The closed clusters (no free-surface coupling, some fluid): their mean
  // taken out of b_ (before the solve), their least pressure set to 0 (after).
  void findClosedClusters();
  void shiftClosedClusters();
  std::unique_ptr<MpsSourceTerm> source_;
  std::unique_ptr<MpsFreeSurface> surface_;
  std::unique_ptr<LinearSolver> linearSolver_;
  scalar alpha_;
  bool clamp_;
  std::vector<label> row_;  // unknown index of each particle, -1 if none
  std::vector<label> surfaceFlag_;
  LinearSolver::Matrix A_;
  LinearSolver::Vector b_, x_;
  std::vector<unsigned char> anchored_;  // per unknown: coupled to a free-surface particle
  std::vector<label> cluster_;           // per unknown: its closed cluster, -1 if in none
  label closedClusters_ = 0;
};

}  // namespace Spume
