#pragma once
// forces: the force and moment the fluid exerts on a set of solid particles
// (the wall and dummy particles, of a box if one is given), split into the
// pressure and the viscous part, every step or every writeInterval.
//
// Both parts are the reaction, on the set's particles s, of the symmetric
// SPH pair forces between them and the fluid particles f, with the
// particles' lattice volumes V = l0^d and a kernel W of support 2h (the
// forces' own, wendlandC2 h = 1.5 l0 by default):
//
//   F_p = - sum_s sum_f V_s V_f (p_s + p_f) grad_s W_sf,
//   F_v =   sum_s sum_f V_s V_f 2 rho nu (x_sf . grad_s W_sf) / (r^2 + eta^2) (U_s - U_f),
//   eta^2 = 0.01 (R/2)^2, R the kernel's support (0.01 h^2 for a support of 2h),
//
// the pressure term of Monaghan 1992 and the laminar stress of Morris, Fox &
// Zhu 1997 (J. Comput. Phys. 136, 214-226), nu and rho from
// physicalProperties. U_s is the no-slip velocity of Adami et al. 2012
// (eq. 22-23), 2 u_s - the kernel average of the fluid's U around s, with u_s
// the particle's own velocity (0 at rest): the fluid's profile continued into
// the wall, so that the pairs across the surface see the shear the fluid has
// there.
//
// Summed over a solid that fills the kernel's reach, sum_s sum_f V_s V_f
// grad_s W is the surface integral of the normal, so F_p is the integral of
// p n over the wetted surface, corners included, without any normal of the
// wall being known. p_s is, by default, the pressure field of the set's wall
// particles as the solver sets it (pressureFrom wallParticles; the set's
// particles of other types, dummy ones, are extrapolated from the fluid):
// F_p is then the reaction of the pressure force the method's walls exert on
// the fluid, in SPH's symmetric form, whatever keeps the fluid off the wall.
// SPH's dynamic boundary holds it about 2 l0 off, and an extrapolated wall
// pressure (pressureFrom fluid: every p_s the fluid's, extrapolated to s by
// WallExtrapolation.hpp with weights W) misses most of the load there: a
// tenth of it on the MARIN dam break. The moment is sum_s (x_s - CofR) x F_s.
//
// Writes postProcessing/<name>/<startTime>/forces.dat: Time, then the
// pressure force, the viscous force, the pressure moment and the viscous
// moment, three components each (in 2D per metre of depth).
#include <fstream>
#include <memory>
#include <vector>

#include "FlushClock.hpp"
#include "SensorSupport.hpp"
#include "numerics/Kernel.hpp"
#include "particles/NeighbourSearch.hpp"
#include "solver/FunctionObject.hpp"

namespace Spume {

class Forces final : public FunctionObject {
 public:
  Forces(const std::string& name, const Dictionary& dict, Case& c);
  ~Forces() override;
  static std::vector<KeywordInfo> keywords();
  void execute() override;
  void write() override { out_->flush(); }
  void end() override { out_->flush(); }

  // The last step's values.
  const Vec3& pressureForce() const { return fp_; }
  const Vec3& viscousForce() const { return fv_; }
  const Vec3& pressureMoment() const { return mp_; }
  const Vec3& viscousMoment() const { return mv_; }

 private:
  void compute();

  std::vector<char> setType_, fluidType_, solvedType_;  // by type index
  bool hasBox_ = false;
  Vec3 boxMin_ = Vec3::Zero(), boxMax_ = Vec3::Zero();
  Vec3 cofr_ = Vec3::Zero();
  Vec3 g_ = Vec3::Zero();
  scalar rho_ = 0, nu_ = 0;
  sensors::RowClock rows_;
  std::unique_ptr<Kernel> kernel_;
  scalar eta2_ = 0;

  Vec3 fp_ = Vec3::Zero(), fv_ = Vec3::Zero(), mp_ = Vec3::Zero(), mv_ = Vec3::Zero();

  // compute(): the particles near the set, their search.
  // compute(): the set's particles and the fluid beside it (of every rank),
  // their positions, types, p, rho, U, and which are the set's.
  std::vector<Vec3> cx_, cU_;
  std::vector<label> cType_;
  std::vector<scalar> cP_, cRho_;
  std::vector<unsigned char> isSet_;
  std::unique_ptr<NeighbourSearch> search_;
  NeighbourList list_;
  std::unique_ptr<std::ofstream> out_;
  FlushClock flush_;
};

}  // namespace Spume
