// viscosity laminar: the Newtonian viscous term with the Laplacian model of
// Koshizuka & Oka (1996), Tokura eq. 7c,
//   a_i = nu 2d / (lambda n0) sum_j w_L(r_ij) (u_j - u_i),
// nu from constant/physicalProperties. Wall particles take part, dummies do
// not. Explicit: dt <= 0.2 l0^2 / nu (Koshizuka & Oka 1996).
//
// The velocity a wall particle w lends the sum (noSlip):
//   wall (default): its own, u_w (Koshizuka & Oka 1996): the wall region
//           all at u_w, which puts the no-slip surface inside the wall
//           layers. The fluid then slips: a steady Poiseuille profile 13-75 %
//           too fast, a Taylor-Couette one 27 % off
//           (tests/unit/testChannelFlows.cpp, testMovingWalls.cpp);
//   mirror: 2 u_s - sum_f w_L u_f / sum_f w_L over its fluid neighbours f,
//           the fluid's velocity reflected at the wall (as Adami, Hu & Adams
//           2012 do for SPH; u_s the wall's velocity at the mirror point,
//           geometry/NoSlipMirror.hpp), so that the sum sees the shear
//           continued into the wall: 1 % and 5 % on the same flows. Not the
//           default: as the default it fails errorCompensated's dam-break
//           front speed (10.4 %, limit 10 %) and the higherOrder tank, and
//           on the hydrostatic tank (tutorials/mps/hydrostatic2D) its worst
//           frame is 10 % of rho g H against the verification's 8 % (4.7 %
//           with the dam break's compressibility 4e-6).
#include "MpsOptions.hpp"
#include "dictionary/Keyword.hpp"
#include "geometry/NoSlipMirror.hpp"

namespace Spume {

class MpsLaminarViscosity final : public MpsViscosity {
 public:
  static inline const Keyword<word> noSlipKw{
      "noSlip",
      "wall",
      "the velocity wall particles lend the viscous term: their own, or the fluid's mirrored",
      {"wall", "mirror"}};
  explicit MpsLaminarViscosity(const Dictionary& d) : mirror_(noSlipKw.read(d) == "mirror") {}
  static std::vector<KeywordInfo> keywords() { return {noSlipKw.info()}; }

  void addAcceleration(const MpsContext& c, std::vector<Vec3>& a) const override {
    if (c.nu == 0) return;
    const auto& L = *c.list;
    const auto& w = *c.wL;
    const auto& type = *c.type;
    const label fluid = c.fluid, dummy = c.dummy;
    const std::vector<Vec3>& U = mirror_ ? mirrored(c) : *c.Uk;
    const scalar k = c.nu * (2.0 * c.dim / (c.lambdaL * c.n0L));
    const std::size_t np = type.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      if (type[i] != fluid) continue;
      Vec3 lap = Vec3::Zero();
      for (std::size_t q = L.begin(i); q < L.end(i); ++q) {
        const label j = L.j[q];
        if (type[j] != dummy) lap += w[q] * (U[j] - U[i]);
      }
      a[i] += k * lap;
    }
  }
  scalar deltaTLimit(const MpsContext& c) const override {
    return c.nu > 0 ? 0.2 * c.l0 * c.l0 / c.nu : std::numeric_limits<scalar>::max();
  }

 private:
  // The velocities with each wall particle's replaced by the mirrored one
  // (its own where no fluid is near).
  const std::vector<Vec3>& mirrored(const MpsContext& c) const {
    const auto& L = *c.list;
    const auto& w = *c.wL;
    const auto& type = *c.type;
    const auto& U = *c.Uk;
    const auto& x = *c.x;
    const label fluid = c.fluid, wall = c.wall;
    const bool turning = c.Omega != nullptr;  // only a turning wall needs the fluid's centroid
    mirroredU_.assign(U.begin(), U.end());
    const std::size_t np = type.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      if (type[i] != wall) continue;
      Vec3 sum = Vec3::Zero(), centroid = Vec3::Zero();
      scalar sumW = 0;
      for (std::size_t q = L.begin(i); q < L.end(i); ++q) {
        const label j = L.j[q];
        if (type[j] != fluid) continue;
        sum += w[q] * U[j];
        if (turning) centroid += w[q] * x[j];
        sumW += w[q];
      }
      if (sumW == 0) continue;
      const Vec3 Omega = turning ? (*c.Omega)[i] : Vec3::Zero();
      mirroredU_[i] =
          mirroredWallVelocity(U[i], Omega, turning ? Vec3(centroid / sumW - x[i]) : Vec3::Zero(), sum / sumW);
    }
    // A ghost wall particle near the halo's edge misses some of its fluid.
    if (c.refreshGhosts) c.refreshGhosts(mirroredU_);
    return mirroredU_;
  }

  bool mirror_;
  mutable std::vector<Vec3> mirroredU_;
};

SPUME_REGISTER(MpsViscosity, MpsLaminarViscosity, "laminar",
               "Newtonian, nu of physicalProperties, Laplacian model (Koshizuka & Oka 1996, Tokura eq. 7c)")

}  // namespace Spume
