#pragma once
// Cell-linked list neighbour search: particles binned into cells of edge >=
// radius by a stable counting sort, candidate pairs from the 3^d surrounding
// cells, OpenMP over chunks of cells. Each pair is tested once: the neighbours
// found go to a buffer per chunk, then the CSR rows are written. Periodic
// directions optional (r_ij is the minimum image). The result is a CSR
// NeighbourList sorted by j within each particle's row, identical whatever the
// thread count. Fastest when the particles are in cellOrder().
#include <array>
#include <cstdint>
#include <vector>

#include "particles/NeighbourList.hpp"

namespace Spume {

struct SearchBox {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  std::array<bool, 3> periodic{false, false, false};
};

// What to do with a particle outside the box of a non-periodic direction.
enum class OutsidePolicy { Error, Ignore };

class NeighbourSearch {
 public:
  NeighbourSearch(int dimension, scalar radius);

  // The box (closed: a particle on its faces is inside); without one, the
  // bounding box of the particles is used at every build. Periodic directions
  // need a box; positions are wrapped into it for binning.
  void setBox(const SearchBox& box);
  void setOutsidePolicy(OutsidePolicy p) { outsidePolicy_ = p; }
  // Off: the list gets j only, rij and dist stay empty (for solvers that take
  // the separations from the present positions, as a Verlet list does).
  void setGeometry(bool on) { geometry_ = on; }
  // Cells of at least this edge (at least the radius; default the radius):
  // two searches of different radii with the same edge and box bin the same
  // particles into the same cells, so that the cellOrder() of one is the
  // fast path of the other.
  void setCellEdge(scalar edge);
  scalar cellEdge() const { return cellEdge_; }

  // All pairs with |x_j - x_i| < radius. A non-finite position always throws a
  // FatalError naming the particle; OutsidePolicy::Error throws one naming the
  // first particle outside the box (index and position); Ignore gives such
  // particles no neighbours and no one sees them. The list's memory is reused:
  // a build with stable sizes allocates nothing.
  void build(const std::vector<Vec3>& x, NeighbourList& list);
  // The same, with a row only for the particles i with needsRow[i] != 0: the
  // rows of the others are empty, yet they are found as neighbours j of the
  // rest (e.g. the dummy particles of MPS, which only add to the number
  // density of others). The rows skipped cost nothing to search. needsRow has
  // one entry per particle.
  void build(const std::vector<Vec3>& x, NeighbourList& list, const std::vector<unsigned char>& needsRow);

  // Permutation that sorts particles by cell (for ParticleSet::reorder) from
  // the last build: new[i] = old[perm[i]]. Ignored particles come last. After
  // reordering, the next build finds the particles in cell order, which is the
  // fast path.
  std::vector<label> cellOrder() const;

  int dimension() const { return dim_; }
  scalar radius() const { return radius_; }
  // Cells per direction of the last build (1 beyond the dimension).
  const std::array<long, 3>& cells() const { return nCells_; }

 private:
  // A run of particles in the sorted order seen from one cell, with the shift
  // that brings them next to it across a periodic face.
  struct Range {
    label begin;
    label end;
    std::array<scalar, 3> shift;
  };
  struct Scratch {
    std::vector<unsigned char> flag, rangeOf;
    std::vector<std::uint64_t> key;
  };

  int dim_;
  scalar radius_;
  scalar cellEdge_;
  bool haveBox_ = false;
  SearchBox box_;
  OutsidePolicy outsidePolicy_ = OutsidePolicy::Error;
  bool geometry_ = true;

  // Cell structure of the last build.
  std::array<long, 3> nCells_{1, 1, 1};
  Vec3 origin_ = Vec3::Zero();
  Vec3 invEdge_ = Vec3::Zero();
  Vec3 period_ = Vec3::Zero();
  // Periodic directions with fewer than 3 cells: the 3 neighbouring cells are
  // not distinct, so each cell is visited once and r_ij is folded pair by pair.
  std::array<bool, 3> minImage_{false, false, false};
  std::vector<label> cellOf_;     // per particle; -1 if ignored
  std::vector<label> cellStart_;  // per cell, into sorted_; size cells + 1
  std::vector<label> sorted_;     // particle indices grouped by cell
  std::vector<label> ignored_;
  std::vector<scalar> px_, py_, pz_;  // sorted (wrapped) positions
  std::vector<label> histogram_;      // per thread and cell
  std::vector<Scratch> scratch_;      // per thread
  // Pairs are found once, into a buffer per chunk of cells, then written out.
  std::vector<long> chunkCell_;                 // first cell of each chunk
  std::vector<std::vector<label>> chunkFound_;  // neighbours (sorted numbering)
  bool identity_ = false;                       // sorted_[k] == k for all particles

  void buildMasked(const std::vector<Vec3>& x, NeighbourList& list, const unsigned char* needsRow);
  template <int D>
  void buildDim(const std::vector<Vec3>& x, NeighbourList& list, const unsigned char* needsRow);
  template <int D>
  void setupGrid(const std::vector<Vec3>& x);
  template <int D>
  void bin(const std::vector<Vec3>& x);
  template <int D>
  int ranges(long cell, Range* out) const;
  void makeChunks();
  template <int D, bool MinImage>
  void candidatePass(std::size_t* rowCount, const unsigned char* needsRow);
  template <int D, bool MinImage>
  void fillPass(NeighbourList& list);
};

}  // namespace Spume
