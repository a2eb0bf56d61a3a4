#pragma once
// Lattice generators for the initial particles. Particles sit at cell
// centres of a square (2D) or cubic (3D) lattice of spacing l0 anchored at
// the region's min corner, so regions that share a face meet at exactly l0.
#include <vector>

#include "core/types.hpp"

namespace Spume {

// The most particles a scene may have by default: what this machine's memory
// holds at runBytesPerParticle (a 2D MPS run was measured at about 2.7 kB a
// particle; 4 kB leaves a margin). boxLattice and tankLattice count their
// particles before they allocate them, and more than maxNodes is a FatalError
// giving the count and the memory it would take (particleDict's
// maxParticles), not a bad_alloc after minutes.
double defaultParticleLimit();
inline constexpr double generateBytesPerParticle = 1000, runBytesPerParticle = 4000;
void checkLatticeSize(double nodes, scalar l0, double maxNodes);
// The most nodes latticeNodes enumerates for a bounding box by default (a
// solid then keeps its own): half this machine's memory in positions.
double boxNodeLimit();

// Points min + (i + 1/2) l0 inside [min, max] (z ignored in 2D).
std::vector<Vec3> boxLattice(const Vec3& min, const Vec3& max, scalar l0, int dim,
                             double maxNodes = defaultParticleLimit());

// The nodes origin + (i + 1/2) l0 of the scene's global lattice (i integer
// per axis) inside [lo, hi], bounds included to 1e-9 l0; z = 0 in 2D. So
// regions that fill solids land on one lattice wherever they are drawn.
// More than maxNodes nodes is a FatalError giving the count.
std::vector<Vec3> latticeNodes(const Vec3& lo, const Vec3& hi, const Vec3& origin, scalar l0, int dim,
                               double maxNodes = boxNodeLimit());

// Walls of an open-top tank whose inner (fluid) space is [min, max]: the
// lattice continued outside the floor and the side walls, up to max.y. Each
// point carries its layer: 1 for the layer touching the inner space, 2 for the
// next, ... up to `layers`.
struct LayeredPoint {
  Vec3 x;
  int layer;
};
std::vector<LayeredPoint> tankLattice(const Vec3& min, const Vec3& max, scalar l0, int dim, int layers,
                                      double maxNodes = defaultParticleLimit());

}  // namespace Spume
