#include "geometry/Region.hpp"

#include <cmath>
#include <sstream>

#include "dictionary/Keyword.hpp"
#include "geometry/Lattice.hpp"
#include "solver/Case.hpp"

namespace Spume {

namespace {
const auto l0Kw = Keyword<scalar>::required("l0", "m", "particle spacing", Range::positive());
const Keyword<Vec3> latticeOriginKw{"latticeOrigin", Vec3::Zero(), "m",
                                    "the scene lattice's nodes are latticeOrigin + (i + 1/2) l0 (regions of solids)"};
const auto maxParticlesKw = Keyword<scalar>::computed(
    "maxParticles", "this machine's memory / 4 kB", "-",
    "the most particles spumeGen makes: more is an error before allocating, giving the count and memory",
    Range::positive());
}  // namespace

double Region::maxParticles(const Dictionary& particleDict) {
  return maxParticlesKw.read(particleDict, defaultParticleLimit());
}

scalar Region::spacing(const Dictionary& particleDict) { return l0Kw.read(particleDict); }

std::vector<std::unique_ptr<Region>> Region::list(const Case& c, const Dictionary& particleDict, scalar l0) {
  std::vector<std::unique_ptr<Region>> regions;
  for (const auto& e : particleDict.subDict("regions").entries()) {
    if (!e->isDict()) throw FatalIOError("regions: '" + e->keyword() + "' is not a dictionary", *e);
    e->markUsed();
    regions.push_back(New(c, e->dict(), e->keyword(), l0));
  }
  return regions;
}

std::vector<KeywordInfo> Region::particleDictKeywords() {
  return {l0Kw.info(),
          latticeOriginKw.info(),
          maxParticlesKw.info(),
          {"regions", "", "-", "name { type fluidBox|tank|...; ... } each (spumeInfo -family region), in order", ""}};
}

std::unique_ptr<Region> Region::New(const Case& c, const Dictionary& dict, const std::string& name, scalar l0) {
  return Table::New(dict, "type", c, dict, name, l0);
}

Region::Region(const Case& c, const Dictionary& dict, const std::string& name, scalar l0)
    : case_(c), dict_(dict), name_(name), l0_(l0), maxParticles_(maxParticles(dict.topDict())) {}

int Region::dimension() const { return case_.dimension(); }

// The region's dictionary sits in particleDict's `regions`.
Vec3 Region::latticeOrigin() const { return latticeOrigin(dict_.topDict(), dimension()); }

void Region::warnIfNotWholeSpacings(const Vec3& min, const Vec3& max, const std::string& what) const {
  static const char* axis[] = {"x", "y", "z"};
  for (int d = 0; d < dimension(); ++d) {
    const scalar cells = (max[d] - min[d]) / l0_;
    // The lattice's own tolerance (Lattice.cpp): 1e-9 of a cell.
    const scalar whole = std::floor(cells + 1e-9);
    if (!(whole >= 1) || cells - whole < 1e-6) continue;  // none: the region says it holds no particle
    std::ostringstream msg;
    msg << "region '" << name_ << "': the " << what << " is " << max[d] - min[d] << " m = " << cells << " l0 along "
        << axis[d] << ", not a whole number of l0: its particles fill " << whole << " l0 = " << whole * l0_ << " m";
    warning(msg.str(), dict_.file(), dict_.line());
  }
}

Vec3 Region::latticeOrigin(const Dictionary& particleDict, int dim) {
  Vec3 o = latticeOriginKw.read(particleDict);
  if (dim == 2) o.z() = 0;
  return o;
}

}  // namespace Spume
