#pragma once
// sphPairTerm: the pair terms and per-particle forces that other plugins add
// to wcsph, any number of them, each named in system/schemes
//   pairTerms { name { type X; ... } ... }
// A term joins the solver's own pass over the pairs (the pressure term with
// this plugin's viscosity and density diffusion, SphPairLoop.hpp): block by
// block, after the built-in terms have run through the block's rows, each
// row of the block is gathered once more in double precision (it is in the
// cache) and handed to every such term with one virtual call a row; what the
// terms add to i and to each j goes into the same slots of the block as the
// built-in sums, so the result stays independent of the thread count, and
// every force enters dU/dt before its largest value is taken for the
// body-force limit of the time step. This holds in every build of the rows
// (scalar, AVX-512 double and float: the terms themselves are double).
//
// A term declares the particle fields it reads (its own, which it adds in
// initialise(), or the solver's: U, rho, p, ...) and what it adds to
// (acceleration, density rate). A term that needs whole rows (every
// neighbour of i, each pair in both rows, to compute something of i's own,
// a normal or a curvature) says so: its rows() runs in a pass of its own
// before the pair pass, over the full list.
//
// A pair term sees the pairs of row i inside the support, j > i (each pair
// once): x_ij = x_i - x_j, r^2, w (when needsW) and f = w'(r)/r, so that
// grad_i W_ij = f x_ij = -grad_j W_ji. It adds to si what the row's pairs
// give i, and to sj[q] what pair q gives j: in the units of the sums, an
// acceleration (ax, ay, az) and a density rate over m rho (r, as
// SphPairLoop.hpp's SphSumsT).
#include <limits>
#include <string>
#include <vector>

#include "SphContext.hpp"
#include "particles/ParticleSet.hpp"
#include "registry/RunTimeSelectionTable.hpp"

namespace Spume {

// One row's pairs inside the support. dz is null in 2D; w is null unless the
// term needsW().
struct SphPairChunk {
  std::size_t i = 0;
  std::size_t n = 0;
  const label* j = nullptr;
  const scalar *dx = nullptr, *dy = nullptr, *dz = nullptr, *r2 = nullptr, *w = nullptr, *f = nullptr;
};

// What pairs add to a particle: acceleration and density rate over m rho.
struct SphTermSum {
  scalar ax = 0, ay = 0, az = 0, r = 0;
};

class SphPairTerm {
 public:
  static constexpr const char* familyName = "sphPairTerm";
  static constexpr const char* pluginName = "sphSolver";
  using Table = RunTimeSelectionTable<SphPairTerm, const Dictionary&>;
  virtual ~SphPairTerm() = default;

  // What the term adds to: the acceleration, the density rate, or neither
  // (a term that only computes fields of its own in rows()).
  struct Adds {
    bool acceleration = false, densityRate = false;
  };
  virtual Adds adds() const = 0;
  // The particle fields it reads (the solver checks that they exist).
  virtual std::vector<std::string> reads() const { return {}; }
  // Once, before the first step: add the term's own fields to p.
  virtual void initialise(const SphContext&, ParticleSet&) {}
  // Before every evaluation of the rates: per-particle work, and where its
  // fields are now (the particles may have been reordered).
  virtual void prepare(const SphContext&, ParticleSet&) {}
  virtual bool wantsRows() const { return false; }
  virtual bool needsW() const { return false; }
  // Whole row i (every neighbour inside the support, x_ij and f as above):
  // may write quantities of i only.
  virtual void rows(const SphContext&, const SphPairChunk&) {}
  // Row i's pairs j > i (see above).
  virtual void pairs(const SphContext&, const SphPairChunk&, SphTermSum& si, SphTermSum* sj) const = 0;
  // Fields to write with every time directory (restart), besides the solver's.
  virtual std::vector<std::string> stateFields() const { return {}; }
  // Largest stable step of the term alone (besides the body-force limit its
  // acceleration enters).
  virtual scalar deltaTLimit(const SphContext&) const { return std::numeric_limits<scalar>::max(); }
};

}  // namespace Spume
