// Regions that fill a solid of libgeometry.so (spumeInfo -family solid):
// one region type per solid type, reading the solid's keywords and these:
//
//   cylinder { type cylinder; point1 (0.5 0.2 0); point2 (0.5 0.2 0.1); radius 0.05;
//              fill surface; side inside; wallLayers 2; dummyLayers 2; }
//   water    { type stl; file "constant/geometry/water.stl"; fill inside;
//              particleType fluid; pressure hydrostatic; }
//
// fill inside:  every lattice node the solid holds (d < 0), of particleType;
// fill outside: every node outside it (d > 0) within the clip box;
// fill surface: layers along the surface on `side` of it: the node at depth
//   delta (|d| on that side) is in layer k for delta in ((k-1) l0, k l0];
//   layers 1..wallLayers are wall particles, the next dummyLayers dummy.
// The nodes are those of the scene's lattice, latticeOrigin + (i + 1/2) l0
// (particleDict), so regions drawn anywhere meet at whole spacings.
// `clip { min (..); max (..); }` keeps the nodes of a box only (an open-top
// container: clip its top); `exclude { type ...; }` drops the nodes of
// another solid (water around an obstacle, in an annulus).
#include <cmath>
#include <limits>

#include "geometry/InitialState.hpp"
#include "geometry/Lattice.hpp"
#include "geometry/Region.hpp"
#include "geometry/Solid.hpp"
#include "solver/Case.hpp"

namespace Spume {
namespace {

const auto fillKw = Keyword<word>("fill", "inside",
                                  "which nodes: the solid's, those outside it (within clip), or "
                                  "layers along its surface",
                                  {"inside", "outside", "surface"});
const auto particleTypeKw =
    Keyword<word>("particleType", "fluid", "type of the particles of fill inside|outside", {"fluid", "wall", "dummy"});
const auto sideKw = Keyword<word>("side", "inside",
                                  "fill surface: the side of the surface the layers are on "
                                  "(inside: in the solid)",
                                  {"inside", "outside"});
const Keyword<label> wallLayersKw{"wallLayers", 2, "-", "fill surface: layers of wall particles next to the surface",
                                  Range::nonNegative()};
const Keyword<label> dummyLayersKw{"dummyLayers", 2, "-", "fill surface: layers of dummy particles beyond them",
                                   Range::nonNegative()};
const auto clipMinKw =
    Keyword<Vec3>::computed("clip/min", "unbounded", "m", "lower corner of the box nodes are kept in");
const auto clipMaxKw =
    Keyword<Vec3>::computed("clip/max", "unbounded", "m", "upper corner of the box nodes are kept in");

constexpr scalar unbounded = std::numeric_limits<scalar>::infinity();

class SolidRegion : public Region {
 public:
  SolidRegion(const Case& c, const Dictionary& dict, const std::string& name, scalar l0)
      : Region(c, dict, name, l0),
        solid_(Solid::New(dict, GeometrySource{c.dimension(), c.path()})),
        fill_(fillKw.read(dict)),
        clipMin_(clipMinKw.read(dict, Vec3::Constant(-unbounded))),
        clipMax_(clipMaxKw.read(dict, Vec3::Constant(unbounded))),
        origin_(latticeOrigin()) {
    if (dimension() == 2) clipMin_.z() = clipMax_.z() = 0;
    if (dict.found("exclude")) exclude_ = Solid::New(dict.subDict("exclude"), GeometrySource{c.dimension(), c.path()});
    if (fill_ == "outside" && !(dict.found(clipMinKw.name()) && dict.found(clipMaxKw.name())))
      throw FatalIOError("region '" + name + "': fill outside needs a clip box { min (..); max (..); } to end it",
                         dict.lookupEntry(fillKw.name()));
    if (fill_ == "surface") {
      side_ = sideKw.read(dict);
      wallLayers_ = wallLayersKw.read(dict);
      dummyLayers_ = dummyLayersKw.read(dict);
      if (wallLayers_ + dummyLayers_ == 0)
        throw FatalIOError("region '" + name + "': fill surface with no layer (wallLayers + dummyLayers = 0)", dict);
    } else {
      particleType_ = particleTypeKw.read(dict);
    }
    const BoundBox b = nodeBox();
    state_.emplace(c, dict, b.max.y());
  }

  static std::vector<KeywordInfo> keywordsOf(const char* solidType) {
    std::vector<KeywordInfo> k = Solid::Table::lookup(solidType).keywords();
    for (const auto* kw : {&fillKw, &particleTypeKw, &sideKw}) k.push_back(kw->info());
    k.push_back(wallLayersKw.info());
    k.push_back(dummyLayersKw.info());
    k.push_back(clipMinKw.info());
    k.push_back(clipMaxKw.info());
    k.push_back({"exclude", "none", "-", "a solid { type ...; } whose nodes are left out", ""});
    for (auto& i : InitialState::keywords()) k.push_back(i);
    return k;
  }

  void generate(int regionIndex, GeneratedParticles& g) const override {
    const BoundBox b = nodeBox();
    std::vector<Vec3> nodes;
    try {
      nodes = latticeNodes(b.min, b.max, origin_, spacing(), dimension());
    } catch (const FatalError& e) {
      throw FatalIOError("region '" + name() + "': " + e.what(), dict());
    }
    const scalar l0 = spacing(), sign = side_ == "inside" ? -1 : 1;
    // Exact distances are needed only within the layers (fill surface); elsewhere the sign.
    std::vector<scalar> d;
    solid_->signedDistances(nodes, d, fill_ == "surface" ? (wallLayers_ + dummyLayers_ + 1) * l0 : 0);
    std::vector<scalar> dx;
    if (exclude_) exclude_->signedDistances(nodes, dx, 0);
    const std::size_t before = g.size();
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (exclude_ && dx[i] < 0) continue;
      if (fill_ == "inside" ? d[i] < 0 : fill_ == "outside" ? d[i] > 0 : false) {
        g.add(nodes[i], state_->velocity(), state_->pressure(nodes[i]), particleType_, regionIndex);
      } else if (fill_ == "surface") {
        const scalar depth = sign * d[i];
        if (!(depth > 0)) continue;
        const auto layer = static_cast<long>(std::ceil(depth / l0 - 1e-9));
        if (layer <= wallLayers_)
          g.add(nodes[i], Vec3::Zero(), 0, "wall", regionIndex);
        else if (layer <= wallLayers_ + dummyLayers_)
          g.add(nodes[i], Vec3::Zero(), 0, "dummy", regionIndex);
      }
    }
    if (g.size() == before)
      throw FatalIOError("region '" + name() + "': no lattice node at l0 = " + std::to_string(l0) +
                             " falls in it (is the solid smaller than l0, or the clip box outside it?)",
                         dict());
  }

  // The solid's own volume, for fill inside unclipped: what the particles fill.
  std::optional<scalar> volume() const override {
    if (fill_ != "inside" || clipped() || exclude_) return std::nullopt;
    return solid_->volume();
  }

 private:
  bool clipped() const { return dict().found(clipMinKw.name()) || dict().found(clipMaxKw.name()); }
  // The box the nodes are taken from: the solid's (with the layers outside it for fill surface, side outside),
  // within the clip box.
  BoundBox nodeBox() const {
    BoundBox b = solid_->bounds();
    if (fill_ == "outside") b = {clipMin_, clipMax_};
    if (fill_ == "surface" && side_ == "outside") {
      Vec3 t = Vec3::Constant((wallLayers_ + dummyLayers_) * spacing());
      if (dimension() == 2) t.z() = 0;
      b.min -= t;
      b.max += t;
    }
    b.min = b.min.cwiseMax(clipMin_);
    b.max = b.max.cwiseMin(clipMax_);
    return b;
  }

  std::unique_ptr<Solid> solid_, exclude_;
  word fill_, side_ = "inside", particleType_ = "fluid";
  long wallLayers_ = 0, dummyLayers_ = 0;
  Vec3 clipMin_, clipMax_, origin_;
  std::optional<InitialState> state_;
};

// One region type per solid type, so that spumeInfo lists each with the keywords of its solid.
template <const char* const* Name>
class ShapeRegion final : public SolidRegion {
 public:
  using SolidRegion::SolidRegion;
  static std::vector<KeywordInfo> keywords() { return keywordsOf(*Name); }
};

constexpr const char* boxName = "box";
constexpr const char* cylinderName = "cylinder";
constexpr const char* sphereName = "sphere";
constexpr const char* polygonName = "polygon";
constexpr const char* stlName = "stl";

}  // namespace

SPUME_REGISTER(Region, ShapeRegion<&boxName>, "box", "a box of particles: filled, outside it, or wall layers")
SPUME_REGISTER(Region, ShapeRegion<&cylinderName>, "cylinder",
               "a capped cylinder of particles (a disc in 2D): filled, outside it, or wall layers")
SPUME_REGISTER(Region, ShapeRegion<&sphereName>, "sphere",
               "a ball of particles (a disc in 2D): filled, outside it, or wall layers")
SPUME_REGISTER(Region, ShapeRegion<&polygonName>, "polygon",
               "2D: a closed polyline's particles: filled, outside it, or wall layers")
SPUME_REGISTER(Region, ShapeRegion<&stlName>, "stl",
               "3D: an STL surface's particles: filled, outside it, or wall layers")

}  // namespace Spume
