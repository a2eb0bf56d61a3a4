#pragma once
// The solver's own pair term: the symmetric pressure gradient and the
// continuity equation (WcsphSolver.hpp),
//   du_i/dt   = -m sum_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij + g,
//   drho_i/dt =  m rho_i sum_j (u_i - u_j) . grad_i W_ij / rho_j,
// for fluid rows, and the density rate alone for boundary rows when the wall
// model evolves boundary densities (dynamic particles): a pair term of
// forEachPair, run first (SphSumsTo::set).
#include "SphOptions.hpp"
#include "SphPairLoop.hpp"

namespace Spume {

struct PressureContinuityTerm {
  template <int D, class T>
  [[gnu::always_inline]] void pair(const SphSideT<T>& a, const SphSideT<T>& b, const SphPairT<T>& p, SphSumsT<T>& si,
                                   SphSumsT<T>& sj) const {
    const T fx = p.f * p.dx, fy = p.f * p.dy;
    T d = (a.ux - b.ux) * fx + (a.uy - b.uy) * fy;
    const T pp = a.mpOverRho2 + b.mpOverRho2;
    si.ax -= pp * fx;
    si.ay -= pp * fy;
    sj.ax += pp * fx;
    sj.ay += pp * fy;
    if constexpr (D == 3) {
      const T fz = p.f * p.dz;
      d += (a.uz - b.uz) * fz;
      si.az -= pp * fz;
      sj.az += pp * fz;
    }
    // (u_j - u_i) . grad_j W_ji = (u_i - u_j) . grad_i W_ij
    si.r += b.invRho * d;
    sj.r += a.invRho * d;
  }
};

// A fused evaluation of the rates: the pressure term, a viscosity and a
// density diffusion in one pass over the pairs. Registered for each pair of
// models of this plugin by the name "viscosity+densityDiffusion"
// (SphFusedRates.cpp); for other pairs the solver runs each model's own pass.
class SphFusedRates {
 public:
  static constexpr const char* familyName = "sphFusedRates";
  static constexpr const char* pluginName = "sphSolver";
  using Table = RunTimeSelectionTable<SphFusedRates, const SphViscosity&, const SphDensityDiffusion&>;
  virtual ~SphFusedRates() = default;
  // Sets dUdt and drhodt (forEachPair's set pass).
  virtual SphPassResult evaluate(const SphContext& c, const PressureContinuityTerm& own, std::vector<Vec3>& dUdt,
                                 std::vector<scalar>& drhodt) const = 0;
};

}  // namespace Spume
