// boundary adami: the generalised wall boundary condition of Adami, Hu &
// Adams (2012, J. Comput. Phys. 231). Each wall or dummy particle w takes the
// pressure extrapolated from its fluid neighbours f, with the hydrostatic
// correction (g - a_w); walls are fixed here, a_w = 0:
//   p_w = (sum_f p_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf,
// its density from the inverse equation of state, and for the viscous terms
// the velocity 2 u_s - sum_f u_f W_wf / sum_f W_wf (no slip; u_s the wall's
// velocity at the mirror point, geometry/NoSlipMirror.hpp). The wall
// pressure is kept at or above the background pressure, so walls push the
// fluid away and never pull it in (clamp not in the paper). In a thin film
// the extrapolated pressure is zero and only the artificial viscosity against
// the mirrored velocity keeps fluid out: fine at rest (hydrostatic2D), but in
// a dam break films cross the floor (WcsphSolver.hpp); dynamic is the default.
#include "SphOptions.hpp"
#include "SphPairLoop.hpp"
#include "geometry/NoSlipMirror.hpp"

namespace Spume {

namespace {

// The row of a boundary particle holds only fluid particles.
struct AdamiTerm {
  const SphContext& c;
  const scalar* U;
  scalar* rho;
  scalar* p;
  Vec3* Uv;
  const Vec3* Omega;  // null without bodies in rigid motion
  bool wants(std::size_t i) const { return !c.isFluid(i); }
  // sum_f W_wf (x_f - x_w): the mirror point of a turning wall
  // (geometry/NoSlipMirror.hpp), zero for the others.
  template <int D>
  Vec3 toFluidCentroid(const SphRow& r) const {
    if (!Omega || Omega[r.i].isZero()) return Vec3::Zero();
    scalar sx = 0, sy = 0, sz = 0;
    for (std::size_t q = 0; q < r.n; ++q) {
      sx -= r.w[q] * r.dx[q];
      sy -= r.w[q] * r.dy[q];
      if constexpr (D == 3) sz -= r.w[q] * r.dz[q];
    }
    return {sx, sy, sz};
  }
  bool needsW() const { return true; }
  template <int D>
  void row(const SphRow& r) {
    const std::size_t w = r.i;
    scalar sumW = 0, sumP = 0, rx = 0, ry = 0, rz = 0, ux = 0, uy = 0, uz = 0;
#pragma omp simd reduction(+ : sumW, sumP, rx, ry, rz, ux, uy, uz)
    for (std::size_t q = 0; q < r.n; ++q) {
      const label f = r.j[q];
      const scalar wk = r.w[q], rw = rho[f] * wk;
      sumW += wk;
      sumP += p[f] * wk;
      rx += rw * r.dx[q];
      ry += rw * r.dy[q];
      if constexpr (D == 3) rz += rw * r.dz[q];
      ux += wk * U[3 * f];
      uy += wk * U[3 * f + 1];
      uz += wk * U[3 * f + 2];
    }
    const Vec3 Uw(U[3 * w], U[3 * w + 1], U[3 * w + 2]);
    if (sumW > 0) {
      const scalar pw = (sumP + c.g.dot(Vec3(rx, ry, rz))) / sumW;
      p[w] = pw > c.pb ? pw : c.pb;
      rho[w] = c.density(p[w]);
      Uv[w] = mirroredWallVelocity(Uw, Omega ? Omega[w] : Vec3::Zero(), toFluidCentroid<D>(r) / sumW,
                                   Vec3(ux, uy, uz) / sumW);
    } else {
      p[w] = c.pb;
      rho[w] = c.rho0;
      Uv[w] = Uw;
    }
  }
};

}  // namespace

class AdamiBoundary final : public SphBoundary {
 public:
  explicit AdamiBoundary(const Dictionary&) {}
  bool evolvesDensity() const override { return false; }
  bool readsRows() const override { return true; }
  void update(const SphContext& c, std::vector<scalar>& rho, std::vector<scalar>& p,
              std::vector<Vec3>& Uv) const override {
    // Boundary rows read fluid densities and pressures only, and write
    // boundary ones: no row reads what another writes.
    AdamiTerm t{c, c.U->data()->data(), rho.data(), p.data(), Uv.data(), c.Omega ? c.Omega->data() : nullptr};
    forEachRow(c, t);
  }
};

SPUME_REGISTER(SphBoundary, AdamiBoundary, "adami",
               "wall pressure extrapolated from the fluid (Adami, Hu & Adams 2012), no slip")

}  // namespace Spume
