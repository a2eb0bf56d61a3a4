#include "WallPressure.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>

#include "SensorSupport.hpp"
#include "WallExtrapolation.hpp"
#include "core/selectIndices.hpp"
#include "dictionary/Keyword.hpp"
#include "models/PhysicalProperties.hpp"
#include "parallel/Communicator.hpp"
#include "solver/ParticleSolver.hpp"

namespace Spume {

using sensors::isType;
using sensors::vectorText;

namespace {

const auto centreKw = Keyword<Vec3>::required("centre", "m", "centre of the sensor, on the wall's surface");
const auto normalKw = Keyword<Vec3>::required("normal", "-", "the wall's normal at the sensor, into the fluid");
const auto widthKw = Keyword<scalar>::required(
    "width", "m", "2D: the segment's length; 3D: the disc's diameter, or the rectangle's side along tangent",
    Range::positive());
const Keyword<word> shapeKw{"shape", "disc", "3D: the sensor's outline (2D: always a segment)", {"disc", "rectangle"}};
const auto heightKw =
    Keyword<scalar>::computed("height", "width", "m", "3D rectangle: its side across tangent", Range::positive());
const auto tangentKw =
    Keyword<Vec3>::computed("tangent", "any", "-", "3D rectangle: the direction of its width side (in the wall)");
const Keyword<scalar> radiusKw{"radius", 3, "l0",
                               "fluid within this distance wets a point of the sensor; the extrapolation's radius",
                               Range::positive()};
const Keyword<word> fromKw{"pressureFrom",
                           "auto",
                           "wallParticles (their solved pressure) | fluid (extrapolated, Adami et al. 2012) | auto "
                           "(wallParticles where the solver solves it: mps with wall particles)",
                           {"auto", "wallParticles", "fluid"}};
const Keyword<std::vector<word>> fluidTypesKw{"fluidTypes", {"fluid"}, "-", "the particle types that are the fluid"};
const Keyword<std::vector<word>> wallTypesKw{
    "wallTypes", {"wall"}, "-", "pressureFrom wallParticles: the types of the wall particles read"};
const Keyword<scalar> writeIntervalKw{
    "writeInterval", 0, "s", "a row this often, the mean since the previous row (0: every step)", Range::nonNegative()};

[[noreturn]] void badEntry(const Dictionary& dict, const char* key, const std::string& message) {
  if (const Entry* e = key ? dict.findEntry(key) : nullptr) throw FatalIOError("wallPressure: " + message, *e);
  throw FatalIOError("wallPressure: " + message, dict);
}

}  // namespace

WallPressure::WallPressure(const std::string& name, const Dictionary& dict, Case& c)
    : FunctionObject(name, dict, c), radius_(radiusKw.read(dict)), rows_(c.time().value(), writeIntervalKw.read(dict)) {
  const ParticleSet& p = c.particles();
  const int dim = p.dimension();
  const scalar l0 = c.particleSpacing();
  if (!(l0 > 0)) badEntry(dict, nullptr, "the particle spacing l0 is unknown (not in the initial state)");
  radius_ *= l0;

  Vec3 centre = centreKw.read(dict);
  Vec3 normal = normalKw.read(dict);
  if (dim == 2) {
    centre[2] = 0;
    normal[2] = 0;
  }
  if (!(normal.norm() > 0)) badEntry(dict, "normal", "normal must not be the zero vector (nor along z in 2D)");
  normal.normalize();
  const scalar width = widthKw.read(dict);

  // The sample points: a grid of cell centres over the patch, spacing at most
  // min(l0, size)/4, each the same share of the area.
  auto count = [&](scalar side) { return std::max<label>(4, static_cast<label>(std::ceil(side / (l0 / 4)))); };
  if (dim == 2) {
    if (dict.found("shape") || dict.found("height") || dict.found("tangent"))
      badEntry(dict,
               dict.found("shape")    ? "shape"
               : dict.found("height") ? "height"
                                      : "tangent",
               "a 2D sensor is a segment of the wall: width alone gives its length");
    const Vec3 t(-normal[1], normal[0], 0);
    const label n = count(width);
    for (label k = 0; k < n; ++k) points_.push_back(centre + t * width * ((k + 0.5) / n - 0.5));
    area_ = width;
  } else {
    const word shape = shapeKw.read(dict);
    const bool disc = shape == "disc";
    if (disc && (dict.found("height") || dict.found("tangent")))
      badEntry(dict, dict.found("height") ? "height" : "tangent",
               "height and tangent are for shape rectangle; a disc has its diameter, width");
    const scalar height = disc ? width : heightKw.read(dict, width);
    Vec3 t1 = tangentKw.read(dict, std::abs(normal[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0));
    t1 -= normal * normal.dot(t1);
    if (!(t1.norm() > 1e-9 * std::max<scalar>(1, t1.norm())))
      badEntry(dict, "tangent", "tangent must not be along the normal");
    t1.normalize();
    const Vec3 t2 = normal.cross(t1);
    const label n1 = count(width), n2 = count(height);
    for (label a = 0; a < n1; ++a) {
      for (label b = 0; b < n2; ++b) {
        const scalar u = width * ((a + 0.5) / n1 - 0.5), v = height * ((b + 0.5) / n2 - 0.5);
        if (disc && u * u + v * v > 0.25 * width * width) continue;
        points_.push_back(centre + t1 * u + t2 * v);
      }
    }
    area_ = disc ? std::numbers::pi * width * width / 4 : width * height;
  }

  fluidType_ = sensors::typeFlags(p, fluidTypesKw.read(dict), dict, "fluidTypes", "wallPressure");
  wallType_ = sensors::typeFlags(p, wallTypesKw.read(dict), dict, "wallTypes", "wallPressure");
  const word from = fromKw.read(dict);
  const ParticleSolver* solver = c.solver();
  fromWall_ = from == "wallParticles" || (from == "auto" && solver && solver->solvesWallPressure());

  if (c.hasDict("constant/physicalProperties")) {
    const PhysicalProperties props(c.dict("constant/physicalProperties"));
    g_ = props.g;
    rho_ = props.rho;
  }
  if (!fromWall_ && !p.hasField("rho") && !(rho_ > 0))
    badEntry(dict, "pressureFrom",
             "pressureFrom fluid needs the fluid's density: the particles have no rho field and "
             "constant/physicalProperties gives no rho");
  if (!p.hasField("p")) badEntry(dict, nullptr, "the particles have no pressure field p");

  // A sensor read from wall particles must lie on them: every point within
  // l0 of a wall particle (one under each point, for a wall at rest).
  if (fromWall_) {
    gather();
    const auto& type = p.types();
    const scalar l02 = l0 * l0;
    for (std::size_t k = 0; k < points_.size(); ++k) {
      const std::size_t a = inBox_.size() + k;
      bool near = false;
      for (std::size_t m = list_.begin(a); m < list_.end(a) && !near; ++m) {
        const std::size_t c = static_cast<std::size_t>(list_.j[m]);
        near = c < inBox_.size() && isType(wallType_, type[static_cast<std::size_t>(inBox_[c])]) &&
               list_.dist[m] * list_.dist[m] <= l02;
      }
      if (!near)
        badEntry(dict, "centre",
                 "no wall particle within l0 of the sensor's point " + vectorText(points_[k]) +
                     ": the sensor must lie on the wall's surface (pressureFrom wallParticles)");
    }
  }

  const scalar t0 = c.time().value();
  sample();
  tPrev_ = rowStart_ = t0;
  pPrev_ = pNow_;

  out_ = openOutput("wallPressure.dat");
  std::ostream& os = *out_;
  os << std::setprecision(12);
  os << "# wallPressure: the pressure on a sensor of area " << area_ << (dim == 2 ? " m^2 per m of depth" : " m^2")
     << " (" << (dim == 2 ? "segment" : shapeKw.read(dict)) << ", width " << width << " m), centre "
     << vectorText(centre) << ", normal " << vectorText(normal) << ", " << points_.size() << " sample points\n";
  os << "# pressure from "
     << (fromWall_ ? "the nearest wall particle's solved pressure"
                   : "the fluid, extrapolated to the wall (Adami et al. 2012)")
     << "; a point is wet with fluid within " << radius_ << " m (" << radius_ / l0 << " l0), a dry one reads 0\n";
  os << "# p: the area average, its mean since the previous row; pLast: the last step's; wet: the wet fraction of "
        "the area; particles: the particles read at the last step\n";
  os << "# Time p pLast wet particles\n";
  os.flush();
}

std::vector<KeywordInfo> WallPressure::keywords() {
  return {centreKw.info(),     normalKw.info(),    widthKw.info(),        shapeKw.info(),
          heightKw.info(),     tangentKw.info(),   radiusKw.info(),       fromKw.info(),
          fluidTypesKw.info(), wallTypesKw.info(), writeIntervalKw.info()};
}

// The particles within reach of the sensor's points (inBox_), and each
// point's neighbours among them: a search over those particles and the
// points, with rows for the points only (the points come after the
// particles in the search).
void WallPressure::gather() {
  const ParticleSet& p = case_.particles();
  const int dim = p.dimension();
  const auto& x = p.positions();
  const scalar reach = std::max(radius_, case_.particleSpacing());
  Vec3 lo = Vec3::Constant(std::numeric_limits<scalar>::infinity()), hi = -lo;
  for (const auto& q : points_) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  lo.array() -= reach;
  hi.array() += reach;
  static_assert(sizeof(Vec3) == 3 * sizeof(scalar));
  const scalar* xs = x.empty() ? nullptr : x[0].data();
  const scalar lz = dim == 3 ? lo[2] : -std::numeric_limits<scalar>::infinity();
  const scalar hz = dim == 3 ? hi[2] : std::numeric_limits<scalar>::infinity();
  const std::size_t n = selectIndices(p.size(), inBox_, [&](std::size_t i) {
    const scalar px = xs[3 * i], py = xs[3 * i + 1], pz = dim == 3 ? xs[3 * i + 2] : 0;
    return (px >= lo[0]) & (px <= hi[0]) & (py >= lo[1]) & (py <= hi[1]) & (pz >= lz) & (pz <= hz);
  });
  inBox_.resize(n);
  // Their values, of every rank in a parallel run (the sensor's few
  // particles): each rank then computes the same reading.
  const auto& type = p.types();
  const auto& pr = p.field<scalar>("p");
  const std::vector<scalar>* rho = p.hasField("rho") ? &p.field<scalar>("rho") : nullptr;
  boxX_.resize(n);
  boxType_.resize(n);
  boxP_.resize(n);
  boxRho_.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    const auto i = static_cast<std::size_t>(inBox_[c]);
    boxX_[c] = x[i];
    boxType_[c] = type[i];
    boxP_[c] = pr[i];
    boxRho_[c] = rho ? (*rho)[i] : rho_;
  }
  if (const Communicator& comm = Communicator::world(); comm.parallel()) {
    boxX_ = comm.allGather(boxX_);
    boxType_ = comm.allGather(boxType_);
    boxP_ = comm.allGather(boxP_);
    boxRho_ = comm.allGather(boxRho_);
  }
  const std::size_t all = boxX_.size();
  searchX_.resize(all + points_.size());
  needsRow_.assign(all + points_.size(), 0);
  for (std::size_t c = 0; c < all; ++c) searchX_[c] = boxX_[c];
  for (std::size_t k = 0; k < points_.size(); ++k) {
    searchX_[all + k] = points_[k];
    needsRow_[all + k] = 1;
  }
  if (!search_) search_ = std::make_unique<NeighbourSearch>(dim, reach);
  search_->build(searchX_, list_, needsRow_);
}

void WallPressure::sample() {
  gather();
  const std::size_t n = boxX_.size();
  used_.assign(n, 0);

  const scalar invR = 1 / radius_;
  const scalar l02 = case_.particleSpacing() * case_.particleSpacing();
  scalar sum = 0;
  label wet = 0;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const std::size_t a = n + k;
    WallExtrapolation e;
    scalar best = l02;
    std::size_t nearest = n;
    for (std::size_t m = list_.begin(a); m < list_.end(a); ++m) {
      const std::size_t c = static_cast<std::size_t>(list_.j[m]);
      if (c >= n) continue;  // another sample point
      const scalar r = list_.dist[m];
      if (fromWall_ && isType(wallType_, boxType_[c]) && r * r <= best) {
        best = r * r;
        nearest = c;
      }
      if (r >= radius_ || !isType(fluidType_, boxType_[c])) continue;
      const scalar s = r * invR, w = 1 - s;
      e.add(w * w * w * w * (1 + 4 * s), boxP_[c], boxRho_[c], g_, -list_.rij[m]);
      if (!fromWall_) used_[c] = 1;
    }
    if (!e.wet()) continue;  // dry: reads 0
    ++wet;
    if (fromWall_) {
      if (nearest == n) continue;
      sum += boxP_[nearest];
      used_[nearest] = 1;
    } else {
      sum += e.pressure();
    }
  }
  const scalar np = static_cast<scalar>(points_.size());
  pNow_ = sum / np;
  wetNow_ = wet / np;
  usedNow_ = static_cast<label>(std::count(used_.begin(), used_.end(), 1));
}

void WallPressure::execute() {
  const Time& time = case_.time();
  const scalar t = time.value();
  sample();
  integral_ += 0.5 * (pPrev_ + pNow_) * (t - tPrev_);
  tPrev_ = t;
  pPrev_ = pNow_;
  if (!rows_.due(time)) return;
  const scalar span = t - rowStart_;
  const scalar mean = span > 0 ? integral_ / span : pNow_;
  std::ostream& os = *out_;
  os << time.timeName() << ' ' << mean << ' ' << pNow_ << ' ' << wetNow_ << ' ' << usedNow_ << '\n';
  integral_ = 0;
  rowStart_ = t;
  if (flush_.due()) out_->flush();
}

SPUME_REGISTER(FunctionObject, WallPressure, "wallPressure",
               "pressure on a wall sensor (segment, disc, rectangle): area average, dry points 0")

}  // namespace Spume
