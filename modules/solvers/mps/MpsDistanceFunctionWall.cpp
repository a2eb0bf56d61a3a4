// wall distanceFunction: walls as a signed-distance field, not particles
// (Tokura eq. 12 and Fig. 3; the wall weight function of Yamada, Sakai,
// Mizutani & Koshizuka, "Numerical simulation of three-dimensional free-
// surface flows with explicit moving particle simulation", Trans. At.
// Energy Soc. Japan 10(3), 2011, and Mitsume, Yoshimura, Murotani &
// Yamada, "Improved MPS-FE fluid-structure interaction coupled method with
// MPS polygon wall boundary model", CMES 101(4), 2015). In system/schemes:
//
//   wall
//   {
//       type        distanceFunction;
//       gridSpacing 0.25;              // of the distance grid, in l0 (<= 0.25)
//       minDistance 0.25;              // no particle nearer the wall, in l0
//       solids
//       {
//           tank { type box; min (0 0 0); max (0.05 0.2 0); side outside; }   // the fluid's space
//           rock { type stl; file "constant/geometry/rock.stl"; side inside; } // a solid wall
//           gate { type box; min (0.1 0 0); max (0.12 0.1 0); side inside;
//                  motion { type linear; velocity (0.5 0 0); } }           // a moving wall
//       }
//   }
//
// A solid with a `motion` (spumeInfo -family motion: linear, rotating,
// table) has a grid of its own, sampled once where the solid is drawn (time
// 0) and moved rigidly with it: its distance at x is its grid's at the
// point of the body that is at x at the step's end time, its normal turned
// with the body. A particle takes the wall nearest to it, and that wall's
// velocity at the particle's foot point x - d n enters the no-slip term and
// the no-penetration condition in place of 0. Verified on a piston pushing
// water (tests/unit/testMpsDistanceWall.cpp); a rotor of this wall in a
// closed annulus (Taylor-Couette) diverges within 13 steps, which a rotor
// at omega = 0 does not: open.
//
// The distance d(x) from the wall is sampled once on a grid (the solids of
// libgeometry.so; side inside: the solid is wall, outside: the solid is the
// fluid's space; d the smallest over the solids) and interpolated, with the
// wall normal n = grad d. A flat wall at distance d stands for the lattice
// of virtual particles r_k = (a l0, -(d + (m + 1/2) l0), b l0), m >= 0,
// that wall particles would fill, and its sums over them are tabulated once
// (Fig. 3):
//
//   Z_N(d) = sum_k w_N(|r_k|)            number density
//   G(d)   = sum_k w_G(|r_k|) y / |r_k|^2   gradient, y = d + (m + 1/2) l0
//   Z_L(d) = sum_k w_L(|r_k|)            Laplacian
//
// and each fluid particle i at distance d_i gets, with the wall pressure
// of a virtual particle at r_k the fluid's extended hydrostatically,
// P_k = p_i + rho g . r_k (Mitsume et al. 2015's wall pressure):
//
//   n_i        += Z_N(d_i)
//   (grad p)_i += (dim / n0G) [ -(p_i - pmin_i) G(d_i) n
//                               + rho (T_nn(d_i) (g.n) n + T_tt(d_i) (g - (g.n) n)) ]     eq. 12
//   b_i        += (2 dim / (lambda n0L)) rho (-g.n) H_L(d_i)      the PPE -lap p = b
//   a_i        += nu (2 dim / (lambda n0L)) Z_L(d_i) (u_w - u_i)    no slip (u_w: the wall's velocity)
//
// with T_nn = sum_k w_G y^2 / r^2, T_tt = sum_k w_G t^2 / r^2 (t along a
// tangent), H_L = sum_k w_L y, and pmin_i the local minimum of eq. 11 over
// i's fluid neighbours. The virtual particles are not unknowns: the PPE is
// that of the fluid particles, the wall entering through n_i and b_i. A
// particle that comes nearer than minDistance is put back at minDistance
// along n and loses its velocity into the wall.
//
// Both terms of the hydrostatic wall pressure are needed: with P_k = p_i
// (a Neumann wall) water at rest is held up by too little pressure. On
// water at rest the time-averaged pressure is right, but the instantaneous
// pressure is far noisier than with wall particles (README, Verification).
// Suspects, not yet settled: the corners, where d is the distance to the
// nearer wall only and the other wall's virtual particles are missing; the
// free surface at a wall, where Z_N counts virtual particles above the
// water.
//
// With explicitMps the water at rest in a tank does not stay at rest (its
// surface at 1.5-2 m/s after 1 s, README). Suspect, not settled: the wall's
// gradient term pushes only by p_i - pmin_i, which vanishes for a particle
// of the least pressure among its neighbours however near the wall it comes
// (mps has its pressure equation besides). Use it with mps.
//
// Limits: the gradient term is added outside a `corrected` gradient's
// correction matrix (use `standard`); the neighbourDistribution surface test
// sees the wall side as empty (use `numberDensity`); the standard
// Laplacian's form is used for the wall's PPE term whatever the laplacian.
#include <cmath>
#include <sstream>

#include "MpsOptions.hpp"
#include "dictionary/Keyword.hpp"
#include "geometry/Motion.hpp"
#include "geometry/SignedDistanceGrid.hpp"
#include "geometry/Solid.hpp"

namespace Spume {
namespace {

const Keyword<word> fluidTypeKw{"fluidType", "fluid", "-", "the particle type that is the fluid"};
const Keyword<scalar> gridSpacingKw{"gridSpacing", 0.25, "l0", "spacing of the distance grid", Range::above(0, 0.25)};
const Keyword<scalar> minDistanceKw{"minDistance", 0.25, "l0", "no fluid particle nearer the wall than this",
                                    Range::open(0, 1)};
const Keyword<word> sideKw{"side",
                           "inside",
                           "solids: where the wall is (inside: the solid is wall; outside: the "
                           "solid is the fluid's space)",
                           {"inside", "outside"}};

// A function of the distance from the wall on [0, range], linear between samples.
struct WallTable {
  scalar step = 1, range = 0;
  std::vector<scalar> v;
  scalar operator()(scalar d) const {
    if (d >= range) return 0;
    const scalar s = std::max<scalar>(d, 0) / step;
    const auto k = static_cast<std::size_t>(s);
    if (k + 1 >= v.size()) return v.back();
    return v[k] + (s - static_cast<scalar>(k)) * (v[k + 1] - v[k]);
  }
};

class MpsDistanceFunctionWall final : public MpsWall {
 public:
  explicit MpsDistanceFunctionWall(const Dictionary& d)
      : dict_(d), fluid_(fluidTypeKw.read(d)), h_(gridSpacingKw.read(d)), dmin_(minDistanceKw.read(d)) {
    const Dictionary& s = d.subDict("solids");
    for (const auto& e : s.entries()) {
      if (!e->isDict()) throw FatalIOError("wall solids: '" + e->keyword() + "' is not a dictionary", *e);
      e->markUsed();
      solidDicts_.push_back(&e->dict());
    }
    if (solidDicts_.empty()) throw FatalIOError("wall distanceFunction: 'solids' names no solid", s);
  }
  static std::vector<KeywordInfo> keywords() {
    return {
        fluidTypeKw.info(),
        gridSpacingKw.info(),
        minDistanceKw.info(),
        {"solids", "", "-",
         "name { type box|cylinder|sphere|polygon|stl; ...; side inside|outside; motion { ... } (optional) } each", ""},
        sideKw.info()};
  }

  void assignTypes(ParticleSet& p, MpsContext& c) const override {
    c.fluid = p.typeIndex(fluid_);
    c.wall = c.dummy = -1;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.types()[i] != c.fluid) {
        std::ostringstream msg;
        msg << "mps: wall distanceFunction has no wall particles, but particle " << p.ids()[i] << " is of type '"
            << p.typeNames()[p.types()[i]] << "' (remove the walls from system/particleDict, or use wall "
            << "particles; " << dict_.name() << ")";
        throw FatalError(msg.str());
      }
    build(c);
  }

  void addNumberDensity(const MpsContext& c, std::vector<scalar>& n) const override {
    distances(c);
    const std::size_t np = n.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i)
      if ((*c.type)[i] == c.fluid) n[i] += zN_(d_[i]);
  }

  void addAcceleration(const MpsContext& c, std::vector<Vec3>& a) const override {
    if (!(c.nu > 0)) return;
    const auto& U = *c.Uk;
    const scalar k = c.nu * 2 * c.dim / (c.lambdaL * c.n0L);
    const std::size_t np = a.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i)
      if ((*c.type)[i] == c.fluid) a[i] -= k * zL_(d_[i]) * (U[i] - wallVelocity(i));
  }

  void addPressureGradient(const MpsContext& c, const std::vector<scalar>& p, std::vector<Vec3>& grad) const override {
    const auto& L = *c.list;
    const auto& w = *c.wG;
    const scalar scale = c.dim / c.n0G;
    const std::size_t np = p.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      if ((*c.type)[i] != c.fluid) continue;
      const scalar g = gG_(d_[i]);
      if (g == 0) continue;
      scalar pmin = p[i];
      for (std::size_t k = L.begin(i); k < L.end(i); ++k)
        if (w[k] > 0) pmin = std::min(pmin, p[L.j[k]]);
      const Vec3& n = normal_[i];
      const scalar gn = c.g.dot(n);
      grad[i] += scale * (-(p[i] - pmin) * g * n + c.rho * (tNN_(d_[i]) * gn * n + tTT_(d_[i]) * (c.g - gn * n)));
    }
  }

  void addToPressureEquation(const MpsContext& c, const std::vector<label>& row, Eigen::VectorXd& b) const override {
    const scalar k = 2 * c.dim / (c.lambdaL * c.n0L) * c.rho;
    const std::size_t np = row.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i)
      if (row[i] >= 0 && (*c.type)[i] == c.fluid) b[row[i]] -= k * c.g.dot(normal_[i]) * hL_(d_[i]);
  }

  // Each group's walls in turn (so that a particle in the corner between a fixed and a moving wall
  // keeps off both).
  void constrain(const MpsContext& c, std::vector<Vec3>& x, std::vector<Vec3>& U) const override {
    const scalar dmin = dmin_ * c.l0;
    const std::vector<RigidTransform> at = placements(c.time);
    std::vector<Motion::VelocityField> wall(groups_.size());
    for (std::size_t g = 1; g < groups_.size(); ++g) wall[g] = groups_[g].motion->velocityField(c.time);
    const std::size_t np = x.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      if ((*c.type)[i] != c.fluid) continue;
      for (std::size_t g = 0; g < groups_.size(); ++g) {
        if (!groups_[g].present) continue;
        Vec3 grad;
        const scalar d = groups_[g].grid.value(g == 0 ? x[i] : at[g].inverse(x[i]), grad);
        if (d >= dmin || !(grad.norm() > 0)) continue;
        const Vec3 n = (g == 0 ? grad : Vec3(at[g].R * grad)).normalized();
        x[i] += (dmin - d) * n;
        // No velocity into the wall, relative to the wall.
        const Vec3 uw = g > 0 ? wall[g](x[i] - dmin * n) : Vec3::Zero();
        const scalar un = (U[i] - uw).dot(n);
        if (un < 0) U[i] -= un * n;
      }
    }
  }

 private:
  // The distance grids over the solids (the fixed ones together, each moving one alone) and the
  // tables.
  void build(const MpsContext& c) const {
    const GeometrySource src{c.dim, c.caseDir};
    const scalar margin = std::max({c.reN, c.reG, c.reL}) + 2 * c.l0;
    struct Part {
      std::vector<std::unique_ptr<Solid>> solids;
      std::vector<scalar> sign;
      BoundBox box;
    };
    std::vector<Part> parts(1);  // parts[0]: the fixed solids
    groups_.clear();
    groups_.emplace_back();
    for (const Dictionary* d : solidDicts_) {
      std::size_t g = 0;
      if (d->found("motion")) {
        parts.emplace_back();
        groups_.emplace_back();
        groups_.back().motion = Motion::New(d->subDict("motion"), src);
        g = parts.size() - 1;
      }
      Part& part = parts[g];
      part.solids.push_back(Solid::New(*d, src));
      part.sign.push_back(sideKw.read(*d) == "inside" ? 1 : -1);
      BoundBox b = part.solids.back()->bounds();
      for (int k = 0; k < c.dim; ++k) {
        b.min[k] -= margin;
        b.max[k] += margin;
      }
      if (part.solids.size() == 1) {
        part.box = b;
      } else {
        part.box.min = part.box.min.cwiseMin(b.min);
        part.box.max = part.box.max.cwiseMax(b.max);
      }
    }
    for (std::size_t g = 0; g < parts.size(); ++g) {
      const Part& part = parts[g];
      if (part.solids.empty()) continue;  // no fixed solid
      const auto sampler = [&](const std::vector<Vec3>& x, std::vector<scalar>& d) {
        std::vector<scalar> di;
        d.assign(x.size(), std::numeric_limits<scalar>::max());
        for (std::size_t s = 0; s < part.solids.size(); ++s) {
          part.solids[s]->signedDistances(x, di);
          for (std::size_t i = 0; i < x.size(); ++i) d[i] = std::min(d[i], part.sign[s] * di[i]);
        }
      };
      groups_[g].grid = SignedDistanceGrid(sampler, part.box, h_ * c.l0, c.dim);
      groups_[g].present = true;
    }
    const auto weight = [](scalar w, scalar, scalar, scalar) { return w; };
    zN_ = table(c, *c.kernelN, weight);
    zL_ = table(c, *c.kernelL, weight);
    hL_ = table(c, *c.kernelL, [](scalar w, scalar, scalar y, scalar) { return w * y; });
    gG_ = table(c, *c.kernelG, [](scalar w, scalar r, scalar y, scalar) { return w * y / (r * r); });
    tNN_ = table(c, *c.kernelG, [](scalar w, scalar r, scalar y, scalar) { return w * y * y / (r * r); });
    tTT_ = table(c, *c.kernelG, [](scalar w, scalar r, scalar, scalar t) { return w * t * t / (r * r); });
  }

  // Sum of f(w(r), y, t) over the virtual lattice beyond a flat wall at
  // distance d (y: a virtual particle's depth d + (m + 1/2) l0 from the
  // particle along -n, t: its offset along one tangent, r = |(y, t, t2)|),
  // for d on [0, re].
  template <class F>
  static WallTable table(const MpsContext& c, const Kernel& k, F f) {
    WallTable t;
    const scalar re = k.radius(), l0 = c.l0;
    t.range = re;
    t.step = re / 400;
    const long reach = static_cast<long>(std::ceil(re / l0)) + 1;
    for (int s = 0; s <= 400; ++s) {
      const scalar d = s * t.step;
      scalar sum = 0;
      for (long m = 0; (d + (m + 0.5) * l0) < re; ++m) {
        const scalar y = d + (m + 0.5) * l0;
        for (long a = -reach; a <= reach; ++a)
          for (long b = (c.dim == 3 ? -reach : 0); b <= (c.dim == 3 ? reach : 0); ++b) {
            const scalar r = std::sqrt(y * y + (a * l0) * (a * l0) + (b * l0) * (b * l0));
            if (r < re) sum += f(k.w(r), r, y, a * l0);
          }
      }
      t.v.push_back(sum);
    }
    return t;
  }

  // Where each group's body is at time t (the identity for the fixed one).
  std::vector<RigidTransform> placements(scalar t) const {
    std::vector<RigidTransform> at(groups_.size());
    for (std::size_t g = 1; g < groups_.size(); ++g) at[g] = groups_[g].motion->at(t);
    return at;
  }
  // The distance to the nearest wall at x, its normal n, and its group w.
  scalar nearest(const std::vector<RigidTransform>& at, const Vec3& x, Vec3& n, int& w) const {
    scalar best = std::numeric_limits<scalar>::max();
    n = Vec3::Zero();
    w = 0;
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      if (!groups_[g].present) continue;
      Vec3 grad;
      const scalar d = groups_[g].grid.value(g == 0 ? x : at[g].inverse(x), grad);
      if (d >= best) continue;
      best = d;
      n = g == 0 ? grad : Vec3(at[g].R * grad);
      w = static_cast<int>(g);
    }
    const scalar gn = n.norm();
    if (gn > 0) n /= gn;
    return best;
  }
  // The velocity of the wall nearest particle i (after distances()).
  Vec3 wallVelocity(std::size_t i) const { return uw_.empty() ? Vec3::Zero() : uw_[i]; }

  // d_, normal_ (and the walls' velocities uw_ where some move) at the present positions.
  void distances(const MpsContext& c) const {
    const auto& x = *c.x;
    const std::size_t np = x.size();
    const std::vector<RigidTransform> at = placements(c.time);
    const bool moving = groups_.size() > 1;
    std::vector<Motion::VelocityField> wall(groups_.size());
    for (std::size_t g = 1; g < groups_.size(); ++g) wall[g] = groups_[g].motion->velocityField(c.time);
    d_.resize(np);
    normal_.resize(np);
    uw_.resize(moving ? np : 0);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      int w;
      d_[i] = nearest(at, x[i], normal_[i], w);
      if (moving) uw_[i] = w > 0 ? wall[w](x[i] - d_[i] * normal_[i]) : Vec3::Zero();
    }
  }

  const Dictionary& dict_;
  word fluid_;
  scalar h_, dmin_;
  std::vector<const Dictionary*> solidDicts_;
  // Built at assignTypes (when l0 and the kernels are known); the distances
  // follow the positions of the last number density.
  struct Group {
    SignedDistanceGrid grid;
    bool present = false;
    std::unique_ptr<Motion> motion;  // null for groups_[0], the fixed solids
  };
  mutable std::vector<Group> groups_;
  mutable WallTable zN_, zL_, hL_, gG_, tNN_, tTT_;
  mutable std::vector<scalar> d_;
  mutable std::vector<Vec3> normal_, uw_;
};

}  // namespace

SPUME_REGISTER(MpsWall, MpsDistanceFunctionWall, "distanceFunction",
               "walls as a distance field with tabulated wall weights (Tokura eq. 12; Yamada et al. 2011)")

}  // namespace Spume
