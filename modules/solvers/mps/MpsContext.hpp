#pragma once
// What the MPS option classes see of the solver at one instant: the
// neighbour list with the weights of each operator radius, the lattice
// constants, the particle types and fields. Plain data, filled by MpsBase.
#include <filesystem>
#include <functional>
#include <vector>

#include "numerics/Kernel.hpp"
#include "particles/NeighbourList.hpp"

namespace Spume {

struct MpsContext {
  int dim = 2;
  scalar l0 = 0, rho = 0, nu = 0, dt = 0;
  scalar time = 0;        // at the end of the step being taken (where moving walls are)
  Vec3 g = Vec3::Zero();  // gravity
  const NeighbourList* list = nullptr;
  // Weights per pair of the number-density, gradient and Laplacian radii
  // (zero beyond each radius) and their radii.
  const std::vector<scalar>* wN = nullptr;
  const std::vector<scalar>* wG = nullptr;
  const std::vector<scalar>* wL = nullptr;
  scalar reN = 0, reG = 0, reL = 0;
  // The kernels of the three radii (w(r) for models that sum their own weights).
  const Kernel* kernelN = nullptr;
  const Kernel* kernelG = nullptr;
  const Kernel* kernelL = nullptr;
  std::filesystem::path caseDir;  // files a model reads (STL) are relative to it
  // In a parallel run (spumeRun -parallel): gives each ghost the value its
  // owner holds, for a per-particle field a model computes from neighbours
  // that a ghost near the halo's edge lacks. Collective: every rank calls it.
  // Empty in a serial run.
  std::function<void(std::vector<Vec3>&)> refreshGhosts;
  // Lattice constants of the initial arrangement (eq. 6 and 7c).
  scalar n0N = 0, n0G = 0, n0L = 0, lambdaL = 0;
  long neighbours0 = 0;  // lattice neighbours within reN
  // Per particle. The type indices of the three parts the operators know
  // (MpsWall::assignTypes: from the names the case gives them; -1 where the
  // case has no such particle): fluid moves; wall is fixed (or moved by its
  // wall model) and in the pressure equation; dummy only adds to the number
  // density of others.
  const std::vector<label>* type = nullptr;
  label fluid = 0, wall = -1, dummy = -1;
  const std::vector<Vec3>* x = nullptr;         // positions
  const std::vector<scalar>* n = nullptr;       // number density at the predicted positions
  const std::vector<scalar>* nStart = nullptr;  // number density at the start of the step
  const std::vector<Vec3>* U = nullptr;         // predicted velocity u*
  const std::vector<Vec3>* Uk = nullptr;        // velocity u^k at the start of the step
  // Angular velocity of the body each particle belongs to (walls in rigid
  // motion, geometry/NoSlipMirror.hpp); null when the case has none.
  const std::vector<Vec3>* Omega = nullptr;

  bool inPressureEquation(std::size_t i) const { return (*type)[i] != dummy; }
};

}  // namespace Spume
