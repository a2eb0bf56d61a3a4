// Signed distances of the solids spumeGen fills (libgeometry.so): points per
// second for the analytic sphere and for STL spheres (radius 0.5 m) of 1,280
// to 81,920 triangles, 100 k points in a box of 1.2 m around it, over the
// threads OMP_NUM_THREADS gives: exact (CGAL AABB tree closest point, then
// the pseudo-normal sign), exact within a band, and the sign alone (ray
// casting). Run with, e.g.,
//   OMP_NUM_THREADS=2 SPUME_PLUGIN_PATH=build/lib/spume build/bin/benchGeometry
#include <benchmark/benchmark.h>
#include <omp.h>

#include <random>

#include "../common/StlFiles.hpp"
#include "dictionary/Dictionary.hpp"
#include "geometry/Solid.hpp"

using namespace Spume;
namespace fs = std::filesystem;

namespace {

std::vector<Vec3> points(std::size_t n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::vector<Vec3> x(n);
  for (auto& p : x) p = Vec3(u(rng), u(rng), u(rng));
  return x;
}

// band < 0: exact distances everywhere; else exact within the band, the sign beyond.
void run(benchmark::State& state, const Solid& s, scalar band = -1) {
  const auto x = points(100000);
  std::vector<scalar> d;
  for (auto _ : state) {
    if (band < 0)
      s.signedDistances(x, d);
    else
      s.signedDistances(x, d, band);
    benchmark::DoNotOptimize(d.data());
  }
  state.counters["points/s"] =
      benchmark::Counter(static_cast<double>(x.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["threads"] = omp_get_max_threads();
}

void analyticSphere(benchmark::State& state) {
  const Dictionary d = Dictionary::fromString("type sphere; centre (0 0 0); radius 0.5;");
  run(state, *Solid::New(d, {3, "."}));
}

void stlSphere(benchmark::State& state) {
  const fs::path file = fs::temp_directory_path() / ("benchGeometry_" + std::to_string(state.range(0)) + ".stl");
  const auto facets = test::sphereFacets({0, 0, 0}, 0.5, static_cast<int>(state.range(0)));
  test::writeBinaryStl(file, facets);
  const Dictionary d = Dictionary::fromString("type stl; file \"" + file.string() + "\";");
  const auto s = Solid::New(d, {3, "/"});
  const scalar band = static_cast<scalar>(state.range(1)) * 1e-3;
  state.SetLabel(std::to_string(facets.size()) + " triangles" +
                 (band < 0 ? std::string(", exact") : ", band " + std::to_string(band) + " m"));
  run(state, *s, band);
  fs::remove(file);
}

}  // namespace

BENCHMARK(analyticSphere)->Unit(benchmark::kMillisecond);
// Exact; exact within 20 mm (4 layers at l0 = 5 mm), the sign beyond; the sign alone.
BENCHMARK(stlSphere)->ArgsProduct({{3, 4, 5, 6}, {-1000, 20, 0}})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
