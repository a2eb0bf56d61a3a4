#pragma once
// wcsph: weakly compressible SPH (Monaghan 1994, J. Comput. Phys. 110; Tokura
// eq. 1, 8-10). Density from the continuity equation
//   drho_i/dt = rho_i sum_j m_j/rho_j (u_i - u_j) . grad_i W_ij,
// pressure from the Tait equation of state p = B ((rho/rho0)^gamma - 1) + pb,
// B = c0^2 rho0 / gamma, and the symmetric pressure gradient
//   du_i/dt = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij + visc + g.
// Every particle has the mass rho0 l0^d. Fluid particles move; wall and
// dummy particles are both boundary particles, fixed, and get their pressure
// from the boundary model.
//
// constant/physicalProperties: rho, nu, g; soundSpeed c0, or maxVelocity U
//   (c0 = 10 U); optional gamma (7), backgroundPressure (0).
// system/schemes:
//   kernel           { type wendlandC2; h 1.5; }     h in l0 (kernels plugin)
//   boundary         { type dynamic; }               dynamic | adami
// Default boundary: dynamic particles (DualSPHysics' default). adami's wall
// pressure comes from the fluid, zero in a thin film, so only the artificial
// viscosity against its mirrored wall velocity holds films off: in the a/10
// dam break (alpha 0.02) fluid centres were below the floor in 164 of 3,791
// steps, and that same wall term slows the surge front (a/20: 10.8% below the
// experiment's speed, against 7.7% with dynamic particles).
//   densityDiffusion { type fourtakas; delta 0.1; }  none | molteni | fourtakas
//   viscosity        { type artificial; alpha 0.02; }  artificial | laminar
//   xsph             off;                            or { epsilon 0.5; }
//   timeIntegration  { type symplectic; }            symplectic | verlet
//   maxDensityVariation 0.1;                         |rho/rho0 - 1| that stops the run
//   neighbourSkin    0.3;                            Verlet skin, in kernel radii
//   pairMargin       0.05;                           margin of the AVX-512 rows' list (0: none)
//   pairPrecision    single;                         single | double: the AVX-512 pair terms
//   reorderInterval  100;                            steps between sorts of the particles by cell
//   fusedPairLoop    yes;                            one pass over the pairs (SphPressureTerm.hpp)
//   pairTerms        { name { type X; ... } ... }    other plugins' terms (SphPairTerm.hpp)
//
// Pairs come from a Verlet list: the neighbour search runs with the support
// radius plus a skin and its list serves until some particle has moved half
// the skin since (then no pair inside the support can be missing). The sums
// do not depend on the skin (up to sphCellSkin, 0.5: the cells of the search
// and of the reordering). The AVX-512 rows read a list of their own with a
// margin of pairMargin radii (SphTightList), rebuilt from the Verlet list (a
// pass over its pairs, no search) when a particle has moved half the margin:
// fewer pairs to test, so the skin sets the cost of the searches alone. The
// particles are sorted by cell every reorderInterval steps, each sort
// followed by a search. The defaults (skin 0.3, a sort every 100 steps) are
// the fastest of those measured on the 2D dam break (doc/benchmarks.md).

// The rates come from one pass over the half list (each pair once, adding
// to both particles: SphPairLoop.hpp) that does the pressure, the
// continuity, the viscosity and the density diffusion together, where this
// plugin has a fused evaluation for the pair of models (SphFusedRates.cpp);
// otherwise, or with fusedPairLoop no, a pass each. The rows go in fixed
// blocks to whichever thread is free and their sums are added in block order
// (SphBlocks.hpp): a run repeats bit for bit at any thread count.
//
// In parallel (spumeRun -parallel) each rank steps its own particles with
// the ghosts of its neighbours appended (Decomposition.hpp): the ghosts are
// in the lists as any particle, the integrator leaves them alone (moves_ and
// evolves_ are false for them) and the rates of the owned particles are
// those of a serial run up to the order of their sums. The halo reaches
// (1 + skin) radii plus the decomposition's margin of haloMarginFraction
// radii; the ghost values are refreshed before each evaluation of the rates.
#include <memory>

#include "SphBlocks.hpp"
#include "SphOptions.hpp"
#include "SphPressureTerm.hpp"
#include "XsphCorrection.hpp"
#include "core/PhaseTimer.hpp"
#include "models/BodyForce.hpp"
#include "numerics/Kernel.hpp"
#include "parallel/Decomposition.hpp"
#include "particles/NeighbourSearch.hpp"
#include "solver/ParticleSolver.hpp"

namespace Spume {

// The cells of the Verlet search and of the reordering have an edge of
// (1 + max(skin, sphCellSkin)) kernel radii (WcsphSolver.cpp).
inline constexpr scalar sphCellSkin = 0.5;

class WcsphSolver final : public ParticleSolver, public SphStepper {
 public:
  explicit WcsphSolver(Case& c);
  static std::vector<KeywordInfo> keywords();

  void initialise() override;
  void checkDeltaT() const override;
  void updateNeighbours() override;
  void explicitStep() override;
  void postSolve() override;

  scalar stableDeltaT() const override;
  scalar courantNumber() const override;
  std::size_t interactions() const override { return interactions_; }
  void renumbered(const std::vector<label>& perm) override;
  void particlesMoved() override { boundaryMoves_ = true; }
  bool runsInParallel() const override { return true; }
  void report(std::ostream& os) const override;
  std::vector<std::string> writeFields() const override;
  void writeState(Dictionary& d) const override;
  void readState(const Dictionary& d) override;

  // SphStepper
  void computeRates() override;
  ParticleSet& particles() override { return case_.particles(); }
  std::vector<Vec3>& positions() override { return case_.particles().positions(); }
  std::vector<Vec3>& velocities() override { return case_.particles().field<Vec3>("U"); }
  std::vector<scalar>& densities() override { return case_.particles().field<scalar>("rho"); }
  const std::vector<Vec3>& accelerations() const override { return dUdt_; }
  const std::vector<scalar>& densityRates() const override { return drhodt_; }
  const std::vector<Vec3>* positionCorrections() const override { return xsph_ ? &dxdt_ : nullptr; }
  const SphContext& context() const override { return ctx_; }
  const std::vector<char>& moves() const override { return moves_; }
  const std::vector<char>& evolves() const override { return evolves_; }

 private:
  // The pair terms' per-evaluation work and their rows passes.
  void preparePairTerms();
  // The Verlet list, rebuilt when a particle has moved half the skin.
  void ensurePairs();
  void buildPairs();
  void transposeRows(PairIndex& out, bool above, std::size_t& longest);
  scalar maxDisplacement() const;
  // p from rho (Tait), then bindContext().
  void equationOfState();
  // The context's pointers to the present fields and lists.
  void bindContext();
  void ensurePairs(scalar maxDisplacement2);
  void checkDensity(scalar largestVariation);
  scalar maxFluidSpeed() const;
  void reorderParticles();

  Case& c_;
  // A parallel run's decomposition (null: serial). The step works on the
  // owned particles and the ghosts appended after them (updateNeighbours),
  // the ghosts' values refreshed before each evaluation of the rates and
  // at the end of the step, when they are removed again (postSolve).
  Decomposition* dd_ = nullptr;
  bool ghostsFresh_ = false;  // appended or refreshed since the integrator last moved particles
  std::size_t ownedCount() const;
  void refreshGhosts();
  SphContext ctx_;
  std::unique_ptr<Kernel> kernel_;
  std::unique_ptr<SphBoundary> boundary_;
  std::unique_ptr<SphDensityDiffusion> diffusion_;
  std::unique_ptr<SphViscosity> viscosity_;
  std::unique_ptr<SphTimeIntegration> integration_;
  std::unique_ptr<XsphCorrection> xsph_;
  std::unique_ptr<SphFusedRates> fused_;  // null: a pass per model
  // Other plugins' pair terms (system/schemes pairTerms), joining the first
  // pass of each evaluation (SphPairTerm.hpp).
  std::vector<std::unique_ptr<SphPairTerm>> pairTerms_;
  std::vector<const SphPairTerm*> pairTermList_;
  std::string pairTermNames_;                           // " + name" each, for the log
  std::vector<std::unique_ptr<BodyForce>> bodyForces_;  // constant/physicalProperties bodyForces
  word fusedName_;
  NeighbourSearch search_;
  NeighbourSearch orderSearch_;  // the cell order of reorderParticles
  NeighbourList list_;
  PairIndex pairs_, half_;
  std::vector<unsigned char> needsRow_;  // of the search: fluid particles
  std::vector<std::size_t> fill_;
  std::vector<Vec3> xBuilt_;  // positions at the last build
  // The periodic directions (SphContext::image); periodic_ false: none.
  SphImage image_;
  bool periodic_ = false;
  // |a - b|^2, at the minimum image along the periodic directions: a
  // particle the driver wrapped across a face has not moved for the lists.
  scalar moved2(const Vec3& a, const Vec3& b) const {
    if (!periodic_) return (a - b).squaredNorm();
    scalar s = 0;
    for (int k = 0; k < 3; ++k) {
      const scalar d = SphImage::fold(a[k] - b[k], image_.L[k], image_.inv[k]);
      s += d * d;
    }
    return s;
  }
  // Set once a boundary condition moves walls: their displacement then
  // counts against the skins as the fluid's does.
  bool boundaryMoves_ = false;
  scalar boundaryDisplacement2(const std::vector<Vec3>& since) const;
  bool pairsValid_ = false;
  bool fullValid_ = false;     // pairs_ built (some model reads whole rows)
  bool pairsCurrent_ = false;  // checked at the present positions (ensurePairs)
  scalar skin_ = 0.3;          // in kernel radii
  long builds_ = 0;
  bool restarted_ = false;
  std::vector<scalar> drhodt_;
  SphBlocks blocks_;       // SphPairLoopState::blocks
  SphPairLoopState loop_;  // SphContext::loop
  // SphContext::tight: valid while no fluid particle has moved half of
  // pairMargin_ (kernel radii) since xTight_.
  SphTightList tight_;
  bool tightValid_ = false;
  std::vector<Vec3> xTight_;
  scalar pairMargin_ = 0.05;
  long tightBuilds_ = 0;
  void ensureTightList(scalar maxDisplacement2);
  // dxdt_: the XSPH correction of the position velocity (empty without XSPH).
  std::vector<Vec3> dUdt_, dxdt_, Uv_;
  std::vector<char> moves_, evolves_;
  PhaseTimer timer_;
  scalar maxDensityVariation_ = 0.1;
  bool densityWarned_ = false;
  scalar maxAcceleration_ = 0;
  scalar umax_ = 0;  // largest fluid speed, at the end of the last step (or the start)
  std::size_t interactions_ = 0;
  long steps_ = 0;
  int reorderInterval_ = 100;
};

}  // namespace Spume
