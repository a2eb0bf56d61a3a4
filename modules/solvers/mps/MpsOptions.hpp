#pragma once
// The option families of the MPS solvers, each chosen by name in
// system/schemes and each a small class (no `if` chain in the solver):
//   sourceTerm    right-hand side of the pressure Poisson equation
//   freeSurface   which particles carry the Dirichlet condition p = 0
//   gradient      the pressure gradient (eq. 7a, 11)
//   laplacian     the Laplacian coefficients of the PPE (eq. 7c)
// They live in libmpsSolver.so, registered like every other model.
#include <Eigen/Core>
#include <memory>

#include "MpsContext.hpp"
#include "registry/RunTimeSelectionTable.hpp"

namespace Spume {

class MpsSourceTerm {
 public:
  static constexpr const char* familyName = "mpsSourceTerm";
  static constexpr const char* pluginName = "mpsSolver";
  using Table = RunTimeSelectionTable<MpsSourceTerm, const Dictionary&>;
  virtual ~MpsSourceTerm() = default;
  // b[row[i]] for every particle i with row[i] >= 0 (the unknowns).
  virtual void rhs(const MpsContext& c, const std::vector<label>& row, Eigen::VectorXd& b) const = 0;
};

class MpsFreeSurface {
 public:
  static constexpr const char* familyName = "mpsFreeSurface";
  static constexpr const char* pluginName = "mpsSolver";
  using Table = RunTimeSelectionTable<MpsFreeSurface, const Dictionary&>;
  virtual ~MpsFreeSurface() = default;
  // surface[i] = 1 for the particles on the free surface (fluid or wall).
  virtual void detect(const MpsContext& c, std::vector<label>& surface) const = 0;
};

class MpsGradient {
 public:
  static constexpr const char* familyName = "mpsGradient";
  static constexpr const char* pluginName = "mpsSolver";
  using Table = RunTimeSelectionTable<MpsGradient, const Dictionary&>;
  virtual ~MpsGradient() = default;
  // grad p at every fluid particle from fluid and wall neighbours.
  virtual void gradient(const MpsContext& c, const std::vector<scalar>& p, std::vector<Vec3>& grad) const = 0;
};

class MpsLaplacian {
 public:
  static constexpr const char* familyName = "mpsLaplacian";
  static constexpr const char* pluginName = "mpsSolver";
  using Table = RunTimeSelectionTable<MpsLaplacian, const Dictionary&>;
  virtual ~MpsLaplacian() = default;
  // Coefficient a_k per pair so that <lap phi>_i = sum_k a_k (phi_j - phi_i).
  virtual void coefficients(const MpsContext& c, std::vector<scalar>& a) const = 0;
};

}  // namespace Spume
