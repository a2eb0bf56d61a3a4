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
// Each region is a Region selected by its `type` from libregions.so
// (`spumeInfo -family region` lists the types and their keywords). Types
// written: fluid, wall (in the pressure equation), dummy (number density
// only). Regions that overlap (particles closer than l0/2) are an
// error naming both; regions that leave a gap thinner than a particle layer
// between them are a warning.
#include <cmath>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/error.hpp"
#include "geometry/Lattice.hpp"
#include "geometry/Region.hpp"
#include "io/TimeDirectory.hpp"
#include "particles/NeighbourSearch.hpp"
#include "solver/Case.hpp"
#include "solver/CaseLock.hpp"

using namespace Spume;
namespace fs = std::filesystem;

namespace {

std::string exact(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

// Overlaps are fatal, gaps thinner than one layer are warned about.
void checkRegions(const GeneratedParticles& g, const std::vector<std::unique_ptr<Region>>& regions, scalar l0,
                  int dim) {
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
          const Region& r = *regions[a];
          throw FatalIOError("region '" + r.name() + "' has coincident particles (box thinner than l0?)", r.dict());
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
      msg << "regions '" << regions[a]->name() << "' and '" << regions[b]->name() << "' ";
      if (d < 0.5 * l0) {
        msg << "overlap: particles " << d / l0 << " l0 apart near (" << x.x() << ' ' << x.y() << ' ' << x.z()
            << "); make them share a face instead";
        throw FatalIOError(msg.str(), regions[b]->dict());
      }
      if (d > 1.0001 * l0 && d < 2 * l0 * 0.9999) {
        msg << "leave a gap: nearest particles " << d / l0 << " l0 apart near (" << x.x() << ' ' << x.y() << ' '
            << x.z() << "), less than one particle layer";
        warning(msg.str(), regions[b]->dict().file(), regions[b]->dict().line());
      }
    }
}

// "  region water      fluidBox   800 particles, volume error 0 %": the error
// of particles x l0^d against the volume the region fills, where it has one.
void reportRegions(const GeneratedParticles& g, const std::vector<std::unique_ptr<Region>>& regions, scalar l0,
                   int dim) {
  std::vector<std::size_t> count(regions.size(), 0);
  for (int r : g.region) ++count[r];
  for (std::size_t r = 0; r < regions.size(); ++r) {
    std::cout << "  region " << std::left << std::setw(10) << regions[r]->name() << ' ' << std::setw(10)
              << regions[r]->dict().get<word>("type") << ' ' << count[r] << " particles";
    if (const auto v = regions[r]->volume(); v && *v > 0) {
      const scalar percent = 100 * (count[r] * std::pow(l0, dim) - *v) / *v;
      // Two decimals, so that round-off in l0^d shows as 0, not -1e-14 (+ 0.0: not -0).
      std::cout << ", volume error " << std::round(100 * percent) / 100 + 0.0 << " %";
    }
    std::cout << "\n";
  }
}

// The time directories of an earlier run (from the start time on, but for
// the start directory spumeGen writes) belong to another initial state,
// perhaps another l0, and spumeRun's latestTime would start from them. They
// are refused, or with -clean listed here and removed by removeEarlierRun
// once the new particles are made (a bad particleDict removes nothing). One
// holding files Spume did not write is refused either way.
std::vector<std::string> earlierRun(const Case& c, bool clean) {
  const scalar start = c.time().startTime();
  std::vector<std::string> later;
  for (const auto& d : listTimeDirectories(c.path()))
    if (d.time >= start && d.name != Time::timeName(start)) later.push_back(d.name);
  for (const auto& f : foreignTimeDirectories(c.path()))
    if (f.time >= start && f.name != Time::timeName(start))
      throw FatalError("'" + (c.path() / f.name).string() + "' " + f.why +
                       ", so Spume did not write it: move it out of the case first (its files would be lost)");
  if (later.empty() || clean) return later;
  std::string names;
  for (std::size_t i = 0; i < later.size() && i < 5; ++i) names += " " + later[i];
  if (later.size() > 5) names += " ... " + later.back();
  throw FatalError("the case holds " + std::to_string(later.size()) + " time directories of an earlier run (" +
                   names.substr(1) + "): they would outlive the new particles and a latestTime restart would " +
                   "start from them. spumeGen -clean removes them first, or move them away");
}

void removeEarlierRun(const Case& c, const std::vector<std::string>& names) {
  for (const auto& name : names) removeTimeDirectory(c.path(), name);
  if (!names.empty())
    std::cout << "spumeGen -clean: removed " << names.size() << " time directories of an earlier run\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string caseDir = ".";
  bool clean = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "-case")) {
      if (i + 1 >= argc) {
        std::cerr << "spumeGen: -case needs a case directory\n";
        return 1;
      }
      caseDir = argv[++i];
    } else if (!std::strcmp(argv[i], "-clean")) {
      clean = true;
    } else if (!std::strcmp(argv[i], "-help") || !std::strcmp(argv[i], "--help")) {
      std::cout
          << "Usage: spumeGen [-case DIR] [-clean]\n  Fills the regions of system/particleDict with particles and "
             "writes them to the start time directory.\n  -clean  first removes the time directories of an "
             "earlier run (only those Spume wrote)\n";
      return 0;
    } else {
      std::cerr << "spumeGen: unknown argument '" << argv[i] << "'\n";
      return 1;
    }
  }
  try {
    Case c(caseDir);
    const CaseLock lock(c.path(), "spumeGen");
    const Dictionary& pd = c.dict("system/particleDict");
    const scalar l0 = Region::spacing(pd);
    const std::vector<std::string> earlier = earlierRun(c, clean);
    GeneratedParticles g;
    const std::vector<std::unique_ptr<Region>> regionModels = Region::list(c, pd, l0);
    for (std::size_t k = 0; k < regionModels.size(); ++k) {
      // An error without a location of its own (a lattice too large for the
      // memory) is the region's.
      try {
        regionModels[k]->generate(static_cast<int>(k), g);
      } catch (const FatalIOError&) {
        throw;
      } catch (const FatalError& e) {
        throw FatalIOError("region '" + regionModels[k]->name() + "': " + e.what(), regionModels[k]->dict());
      }
    }
    try {
      checkLatticeSize(static_cast<double>(g.size()), l0, Region::maxParticles(pd));
    } catch (const FatalError& e) {
      throw FatalIOError(std::string("the regions together: ") + e.what(), pd);
    }
    if (g.x.empty()) throw FatalIOError("particleDict: the regions hold no particle", pd);
    checkRegions(g, regionModels, l0, c.dimension());
    removeEarlierRun(c, earlier);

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
    reportRegions(g, regionModels, l0, c.dimension());
    return 0;
  } catch (const std::exception& e) {
    return reportFatal(e, "spumeGen");
  }
}
