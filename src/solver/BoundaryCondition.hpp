#pragma once
// Open and moving boundaries that change the particle set between steps,
// for every solver alike: inflow buffers, outflow planes. Chosen by `type`
// in constant/boundaries (optional), from libboundaries.so:
//
//   inlet  { type inflow;  point (0 0 0); direction (1 0 0); velocity 0.5;
//            crossSection { type box; min (0 0 0); max (0 0.1 0); } }
//   outlet { type outflow; point (1 0 0); direction (1 0 0); }
//
// The driver calls initialise() once, before the solver initialises (so a
// boundary's new particles are initialised like all others), and apply()
// after every step. A solver learns of a change through renumbered(), of
// moved walls through particlesMoved().
#include <memory>
#include <string>
#include <vector>

#include "registry/RunTimeSelectionTable.hpp"
#include "solver/Case.hpp"

namespace Spume {

class BoundaryCondition {
 public:
  static constexpr const char* familyName = "boundaryCondition";
  static constexpr const char* pluginName = "boundaries";
  // (name, its dictionary, the case)
  using Table = RunTimeSelectionTable<BoundaryCondition, const std::string&, const Dictionary&, Case&>;

  // The boundaries of constant/boundaries in the order written; none without the file.
  static std::vector<std::unique_ptr<BoundaryCondition>> list(Case& c);

  BoundaryCondition(const std::string& name, const Dictionary& dict, Case& c);
  virtual ~BoundaryCondition() = default;
  const std::string& name() const { return name_; }

  // What one call changed, for the driver to tell the solver.
  struct Change {
    bool moved = false;    // positions of particles the solver does not move (buffer walls) only
    bool changed = false;  // types or count: the solver's neighbour data are stale
    // Set when particles were removed or reordered: new[i] = old[perm[i]];
    // particles appended at the end have perm -1. Empty: none removed.
    std::vector<label> perm;
  };
  virtual void initialise(ParticleSet&) {}
  // After the step just taken (case time and deltaT are that step's).
  virtual Change apply(ParticleSet& p) = 0;
  // True when the condition runs on a decomposed case (spumeRun -parallel):
  // on every rank with its own particles, initialise and apply called on all
  // ranks together, what they decide agreed by reductions (Communicator).
  virtual bool runsInParallel() const { return false; }

 protected:
  std::string name_;
  const Dictionary& dict_;
  Case& case_;
};

}  // namespace Spume
