#pragma once
// Domain decomposition of a parallel run: each rank owns the particles in
// its region of space (the partitioner's, Zoltan RCB) and holds copies,
// ghosts, of the other ranks' particles near its own, so that its owned
// particles see every neighbour. Owned particles come first in the
// ParticleSet, [0, owned()); a solver step appends the ghosts after them,
// [owned(), owned() + ghosts()), and removes them again before the step
// ends, so that everything outside a step (boundary conditions, function
// objects, the writer) sees the owned particles only, as in a serial run.
//
// The invariant: while no particle has moved more than margin/2 since the
// last buildHalo, every particle within `interaction` (per coordinate) of an
// owned particle is owned or a ghost. buildHalo sends a particle to every
// rank whose region comes within interaction + margin of it; rebuildDue
// tells (collectively) when the invariant is about to break, and the solver
// then migrates the particles to the ranks whose regions now hold them and
// builds the halo anew. Between builds the same ghosts come back every step
// in the same order, with the values of the moment (refreshGhosts), so that
// the solver's neighbour lists, indices included, stay valid across steps.
//
// Periodic directions: a particle within reach of a periodic face is also
// sent to the ranks near the opposite face, at its own position; the
// solver's search and pair terms take the minimum image as in a serial run.
//
// Load balance: migrate repartitions when the largest rank's weight (by
// particle type, setTypeWeights: the solver's estimate of a particle's cost)
// exceeds imbalanceTolerance (1.1) times the mean.
#include <ostream>
#include <type_traits>
#include <vector>

#include "parallel/Communicator.hpp"
#include "particles/ParticleSet.hpp"
#include "solver/Domain.hpp"

namespace Spume {

class Decomposition {
 public:
  Decomposition(const Communicator& comm, int dimension, const Domain& domain);
  ~Decomposition();

  const Communicator& comm() const { return comm_; }
  // interaction: the largest distance at which the solver looks for a
  // neighbour (its list's radius); margin: the drift allowed between builds.
  void setWidths(scalar interaction, scalar margin);
  scalar margin() const { return margin_; }
  // The weights of the balance, by type index (fluid: 1; default 1).
  void setTypeWeights(std::vector<double> weights) { typeWeights_ = std::move(weights); }
  scalar imbalanceTolerance() const { return imbalanceTolerance_; }

  // Collective. Every rank holds the whole set as read from disk; each keeps
  // the particles of its region (a first partition). No ghosts.
  void distribute(ParticleSet& p);
  // Collective: true on every rank when some particle has moved more than
  // margin/2 - reserve since the last buildHalo (reserve: what a particle
  // can move before the next check), or the owned set changed since
  // (invalidate: a boundary condition removed or added particles).
  bool rebuildDue(const ParticleSet& p, scalar reserve) const;
  void invalidate() {
    stale_ = true;
    total_ = -1;  // particles removed or added: the check counts them afresh
  }
  // Collective: each particle to the rank whose region holds it, after a
  // new partition when the load is out of balance. p holds no ghosts.
  void migrate(ParticleSet& p);
  // Collective: the ghost lists from the present positions (no ghosts in p).
  void buildHalo(const ParticleSet& p);
  // Collective: the ghosts appended with their present values; their values
  // refreshed; the ghosts removed (not collective).
  void appendGhosts(ParticleSet& p);
  void refreshGhosts(ParticleSet& p);
  void removeGhosts(ParticleSet& p) const;
  // Collective: the ghosts' entries of an array of the solver's own, sized
  // owned() + ghosts(), set to their owners' values.
  template <class T>
  void refresh(std::vector<T>& v) {
    // (Eigen's fixed-size vectors are plain arrays, copyable byte by byte.)
    static_assert(std::is_trivially_copyable_v<T> || std::is_same_v<T, Vec3>);
    refreshArray(reinterpret_cast<char*>(v.data()), v.size(), sizeof(T));
  }
  std::size_t owned() const { return owned_; }
  std::size_t ghosts() const { return ghosts_; }
  bool hasGhosts(const ParticleSet& p) const { return ghosts_ > 0 && p.size() == owned_ + ghosts_; }

  // For the log at the end: ranks, ghosts, builds, repartitions, the time
  // and bytes of the exchanges.
  void report(std::ostream& os, double runSeconds) const;

 private:
  void refreshArray(char* data, std::size_t size, std::size_t bytes);

 public:
  // A field's values as bytes: its data and the size of one value.
  struct Column {
    char* data;
    std::size_t bytes;
  };

 private:
  void refreshColumns(const std::vector<Column>& c, std::size_t size);
  void partition(const ParticleSet& p);
  void moveToOwners(ParticleSet& p);
  double imbalance(const ParticleSet& p) const;
  // SPUME_CHECK_DECOMPOSITION=1 (tests): every step, each particle is
  // owned by exactly one rank (the ids of all ranks gathered: slow).
  void checkOwnership(const ParticleSet& p);

  const Communicator& comm_;
  int dimension_;
  Domain domain_;
  std::unique_ptr<Partitioner> partitioner_;
  scalar interaction_ = 0, margin_ = 0;
  scalar imbalanceTolerance_ = 1.1;
  std::vector<double> typeWeights_;
  std::size_t owned_ = 0, ghosts_ = 0;
  std::int64_t total_ = 0;  // particles distributed (the run has no inflow or outflow)
  bool check_ = false;
  bool stale_ = true;
  std::vector<Vec3> xBuilt_;                  // owned positions at the last build
  std::vector<std::vector<label>> sendList_;  // owned particles each rank gets as ghosts
  std::vector<std::size_t> recvCount_;        // ghosts from each rank, in rank order
  std::vector<std::vector<char>> send_, recv_;
  // Statistics
  long builds_ = 0, repartitions_ = 0, migrated_ = 0, refreshes_ = 0;
  double buildSeconds_ = 0, refreshSeconds_ = 0, refreshBytes_ = 0;
  double ghostSum_ = 0;  // ghosts summed over builds (the mean for the report)
};

}  // namespace Spume
