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
//       }
//   }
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
//   a_i        += nu (2 dim / (lambda n0L)) Z_L(d_i) (0 - u_i)      no slip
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
// Limits: the gradient term is added outside a `corrected` gradient's
// correction matrix (use `standard`); the neighbourDistribution surface test
// sees the wall side as empty (use `numberDensity`); the standard
// Laplacian's form is used for the wall's PPE term whatever the laplacian.
#include <cmath>
#include <sstream>

#include "MpsOptions.hpp"
#include "dictionary/Keyword.hpp"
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
    return {fluidTypeKw.info(),
            gridSpacingKw.info(),
            minDistanceKw.info(),
            {"solids", "", "-", "name { type box|cylinder|sphere|polygon|stl; ...; side inside|outside; } each", ""},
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
      if ((*c.type)[i] == c.fluid) a[i] -= k * zL_(d_[i]) * U[i];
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

  void constrain(const MpsContext& c, std::vector<Vec3>& x, std::vector<Vec3>& U) const override {
    const scalar dmin = dmin_ * c.l0;
    const std::size_t np = x.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      if ((*c.type)[i] != c.fluid) continue;
      Vec3 g;
      const scalar d = grid_.value(x[i], g);
      if (d >= dmin || !(g.norm() > 0)) continue;
      const Vec3 n = g.normalized();
      x[i] += (dmin - d) * n;
      const scalar un = U[i].dot(n);
      if (un < 0) U[i] -= un * n;
    }
  }

 private:
  // The distance grid over the solids and the three tables.
  void build(const MpsContext& c) const {
    const GeometrySource src{c.dim, c.caseDir};
    std::vector<std::unique_ptr<Solid>> solids;
    std::vector<scalar> sign;
    BoundBox box;
    const scalar margin = std::max({c.reN, c.reG, c.reL}) + 2 * c.l0;
    for (const Dictionary* d : solidDicts_) {
      solids.push_back(Solid::New(*d, src));
      sign.push_back(sideKw.read(*d) == "inside" ? 1 : -1);
      BoundBox b = solids.back()->bounds();
      for (int k = 0; k < c.dim; ++k) {
        b.min[k] -= margin;
        b.max[k] += margin;
      }
      if (solids.size() == 1) {
        box = b;
      } else {
        box.min = box.min.cwiseMin(b.min);
        box.max = box.max.cwiseMax(b.max);
      }
    }
    const auto sampler = [&](const std::vector<Vec3>& x, std::vector<scalar>& d) {
      std::vector<scalar> di;
      d.assign(x.size(), std::numeric_limits<scalar>::max());
      for (std::size_t s = 0; s < solids.size(); ++s) {
        solids[s]->signedDistances(x, di);
        for (std::size_t i = 0; i < x.size(); ++i) d[i] = std::min(d[i], sign[s] * di[i]);
      }
    };
    grid_ = SignedDistanceGrid(sampler, box, h_ * c.l0, c.dim);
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

  // d_ and normal_ at the present positions.
  void distances(const MpsContext& c) const {
    const auto& x = *c.x;
    const std::size_t np = x.size();
    d_.resize(np);
    normal_.resize(np);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
      Vec3 g;
      d_[i] = grid_.value(x[i], g);
      const scalar gn = g.norm();
      normal_[i] = gn > 0 ? Vec3(g / gn) : Vec3::Zero();
    }
  }

  const Dictionary& dict_;
  word fluid_;
  scalar h_, dmin_;
  std::vector<const Dictionary*> solidDicts_;
  // Built at assignTypes (when l0 and the kernels are known); the distances
  // follow the positions of the last number density.
  mutable SignedDistanceGrid grid_;
  mutable WallTable zN_, zL_, hL_, gG_, tNN_, tTT_;
  mutable std::vector<scalar> d_;
  mutable std::vector<Vec3> normal_;
};

}  // namespace

SPUME_REGISTER(MpsWall, MpsDistanceFunctionWall, "distanceFunction",
               "walls as a distance field with tabulated wall weights (Tokura eq. 12; Yamada et al. 2011)")

}  // namespace Spume
