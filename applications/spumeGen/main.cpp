// spumeGen: system/particleDict -> the initial particles in <startTime>/.
//
//   l0        0.01;                  // particle spacing
//   regions
//   {
//       water { type fluidBox; min (0 0 0); max (0.2 0.4 0);
//               velocity (0 0 0); pressure hydrostatic; }   // or a number
//       tank  { type tank; min (0 0 0); max (0.8 0.6 0);
//               wallLayers 2; dummyLayers 2; }               // open top
//   }
//
// Types written: fluid, wall (in the pressure equation), dummy (number
// density only). Regions that overlap (particles closer than l0/2) are an
// error naming both; regions that leave a gap thinner than a particle layer
// between them are a warning.
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "geometry/Lattice.hpp"
#include "io/TimeDirectory.hpp"
#include "particles/NeighbourSearch.hpp"
#include "solver/Case.hpp"

using namespace Spume;
namespace fs = std::filesystem;

namespace {

struct Generated {
  std::vector<Vec3> x;
  std::vector<Vec3> U;
  std::vector<scalar> p;
  std::vector<std::string> type;
  std::vector<int> region;
};

std::string exact(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

void fluidBox(const Case& c, const Dictionary& d, scalar l0, int regionIndex, Generated& g) {
  const int dim = c.dimension();
  const Vec3 min = d.get<Vec3>("min"), max = d.get<Vec3>("max");
  const Vec3 U = d.getOrDefault<Vec3>("velocity", Vec3::Zero());
  const Entry* pe = d.findEntry("pressure");
  bool hydrostatic = false;
  scalar p0 = 0, rho = 0, surface = max.y();
  Vec3 gravity = Vec3::Zero();
  if (pe && !pe->tokens().empty() && pe->tokens()[0].text == "hydrostatic") {
    pe->markUsed();
    hydrostatic = true;
    const Dictionary& props = c.dict("constant/physicalProperties");
    rho = props.get<scalar>("rho");
    gravity = props.get<Vec3>("g");
    surface = d.getOrDefault<scalar>("surfaceLevel", max.y());
  } else if (pe) {
    p0 = d.get<scalar>("pressure");
  }
  for (const Vec3& x : boxLattice(min, max, l0, dim)) {
    g.x.push_back(x);
    g.U.push_back(U);
    // p = rho |g| depth below the free surface (gravity along -y).
    g.p.push_back(hydrostatic ? rho * gravity.norm() * std::max<scalar>(0, surface - x.y()) : p0);
    g.type.push_back("fluid");
    g.region.push_back(regionIndex);
  }
}

void tank(const Case& c, const Dictionary& d, scalar l0, int regionIndex, Generated& g) {
  const int wallLayers = d.getOrDefault<label>("wallLayers", 2);
  const int dummyLayers = d.getOrDefault<label>("dummyLayers", 2);
  if (wallLayers < 1 || dummyLayers < 0)
    throw FatalIOError("tank: wallLayers must be >= 1 and dummyLayers >= 0", d.file(), d.line());
  for (const auto& pt :
       tankLattice(d.get<Vec3>("min"), d.get<Vec3>("max"), l0, c.dimension(), wallLayers + dummyLayers)) {
    g.x.push_back(pt.x);
    g.U.push_back(Vec3::Zero());
    g.p.push_back(0);
    g.type.push_back(pt.layer <= wallLayers ? "wall" : "dummy");
    g.region.push_back(regionIndex);
  }
}

// Overlaps are fatal, gaps thinner than one layer are warned about.
void checkRegions(const Generated& g, const std::vector<const Entry*>& regions, scalar l0, int dim) {
  NeighbourSearch search(dim, 2 * l0);
  NeighbourList list;
  search.build(g.x, list);
  const std::size_t nr = regions.size();
  std::vector<scalar> minDist(nr * nr, 1e300);
  std::vector<std::size_t> where(nr * nr, 0);
  for (std::size_t i = 0; i < list.particles(); ++i)
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const int a = g.region[i], b = g.region[list.j[k]];
      if (a == b) {
        if (list.dist[k] < 0.5 * l0) {
          const Entry& e = *regions[a];
          throw FatalIOError("region '" + e.keyword() + "' has coincident particles (box thinner than l0?)", e.file(),
                             e.line());
        }
        continue;
      }
      const std::size_t idx = static_cast<std::size_t>(std::min(a, b)) * nr + std::max(a, b);
      if (list.dist[k] < minDist[idx]) {
        minDist[idx] = list.dist[k];
        where[idx] = i;
      }
    }
  for (std::size_t a = 0; a < nr; ++a)
    for (std::size_t b = a + 1; b < nr; ++b) {
      const scalar d = minDist[a * nr + b];
      const Vec3& x = g.x[where[a * nr + b]];
      std::ostringstream msg;
      msg << "regions '" << regions[a]->keyword() << "' and '" << regions[b]->keyword() << "' ";
      if (d < 0.5 * l0) {
        msg << "overlap: particles " << d / l0 << " l0 apart near (" << x.x() << ' ' << x.y() << ' ' << x.z()
            << "); make them share a face instead";
        throw FatalIOError(msg.str(), regions[b]->file(), regions[b]->line());
      }
      if (d > 1.0001 * l0 && d < 2 * l0 * 0.9999) {
        msg << "leave a gap: nearest particles " << d / l0 << " l0 apart near (" << x.x() << ' ' << x.y() << ' '
            << x.z() << "), less than one particle layer";
        warning(msg.str(), regions[b]->file(), regions[b]->line());
      }
    }
}

}  // namespace

int main(int argc, char** argv) {
  std::string caseDir = ".";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "-case") && i + 1 < argc) {
      caseDir = argv[++i];
    } else if (!std::strcmp(argv[i], "-help") || !std::strcmp(argv[i], "--help")) {
      std::cout << "Usage: spumeGen [-case DIR]\n  Fills the regions of system/particleDict with particles and "
                   "writes them to the start time directory.\n";
      return 0;
    } else {
      std::cerr << "spumeGen: unknown argument '" << argv[i] << "'\n";
      return 1;
    }
  }
  try {
    Case c(caseDir);
    const Dictionary& pd = c.dict("system/particleDict");
    const scalar l0 = pd.get<scalar>("l0");
    if (!(l0 > 0)) {
      const Entry& e = pd.lookupEntry("l0");
      throw FatalIOError("l0 must be positive", e.file(), e.line());
    }
    const Dictionary& regions = pd.subDict("regions");
    Generated g;
    std::vector<const Entry*> regionEntries;
    for (const auto& e : regions.entries()) {
      if (!e->isDict()) throw FatalIOError("regions: '" + e->keyword() + "' is not a dictionary", e->file(), e->line());
      e->markUsed();
      const Dictionary& d = e->dict();
      const int idx = static_cast<int>(regionEntries.size());
      regionEntries.push_back(e.get());
      const Entry& typeEntry = d.lookupEntry("type");
      const word type = Dictionary::convert<word>(typeEntry);
      if (type == "fluidBox")
        fluidBox(c, d, l0, idx, g);
      else if (type == "tank")
        tank(c, d, l0, idx, g);
      else {
        auto close = closestMatches(type, {"fluidBox", "tank"});
        throw FatalIOError("unknown region type '" + type + "'" +
                               (close.empty() ? "" : "\n    did you mean '" + close[0] + "'?") +
                               "  known: fluidBox tank",
                           typeEntry.file(), typeEntry.line());
      }
    }
    if (g.x.empty()) throw FatalIOError("particleDict: the regions hold no particle", pd.file(), pd.line());
    checkRegions(g, regionEntries, l0, c.dimension());

    ParticleSet& p = c.particles();
    for (const char* t : {"fluid", "wall", "dummy"}) p.typeIndex(t);
    p.resize(g.x.size());
    auto& U = p.addField<Vec3>("U", Vec3::Zero());
    auto& pressure = p.addField<scalar>("p", 0);
    for (std::size_t i = 0; i < g.x.size(); ++i) {
      p.positions()[i] = g.x[i];
      p.ids()[i] = static_cast<globalId>(i);
      p.types()[i] = p.typeIndex(g.type[i]);
      U[i] = g.U[i];
      pressure[i] = g.p[i];
    }
    Dictionary state;
    state.add("dimensions", std::to_string(c.dimension()));
    state.add("time", exact(c.time().startTime()));
    state.add("timeIndex", "0");
    state.add("particleSpacing", exact(l0));
    const std::string name = Time::timeName(c.time().startTime());
    auto sets = writeTimeDirectory(c.path(), name, c.time().startTime(), p, state);
    writePvdIndex(c.path());
    pd.reportUnused();
    std::cout << "spumeGen: " << p.size() << " particles (l0 = " << l0 << ") written to " << name << "/:";
    for (const auto& s : sets) std::cout << ' ' << s;
    std::cout << "\n";
    for (std::size_t t = 0; t < p.typeNames().size(); ++t) {
      std::size_t n = 0;
      for (auto ti : p.types()) n += ti == static_cast<label>(t);
      std::cout << "  " << std::left << std::setw(8) << p.typeNames()[t] << n << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    return reportFatal(e, "spumeGen");
  }
}
