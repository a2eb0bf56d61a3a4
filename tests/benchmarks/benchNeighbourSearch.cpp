// Neighbour-list build rate for 1 M particles on a jittered lattice of
// spacing l0, radius 2.1 l0 (about 12 neighbours in 2D, 32 in 3D) and 3.1 l0.
// "sorted": particles already in cell order (the steady state of a solver
// that reorders now and then); "lattice": generation order; "shuffled":
// random order. Run with, e.g.,
//   OMP_NUM_THREADS=2 OMP_WAIT_POLICY=PASSIVE bin/benchNeighbourSearch
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <random>
#include <tuple>

#include "particles/NeighbourSearch.hpp"

using namespace Spume;

namespace {

enum Order { sortedOrder, latticeOrder, shuffledOrder };
const char* orderName[] = {"sorted", "lattice", "shuffled"};

constexpr scalar l0 = 1e-3;

std::vector<Vec3> jitteredLattice(int dim, std::size_t n) {
  const int m = static_cast<int>(std::lround(std::pow(double(n), 1.0 / dim)));
  std::mt19937_64 gen(42);
  std::uniform_real_distribution<scalar> jitter(-0.05 * l0, 0.05 * l0);
  std::vector<Vec3> x;
  x.reserve(n);
  for (int k = 0; k < (dim == 3 ? m : 1); ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        x.emplace_back(i * l0 + jitter(gen), j * l0 + jitter(gen), dim == 3 ? k * l0 + jitter(gen) : 0);
  return x;
}

// Particles in the requested order; built once per configuration, since the
// benchmark function is entered several times.
const std::vector<Vec3>& particles(int dim, scalar radius, Order order) {
  static std::map<std::tuple<int, scalar, int>, std::vector<Vec3>> cache;
  auto key = std::make_tuple(dim, radius, int(order));
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  std::vector<Vec3> x = jitteredLattice(dim, 1000000);
  if (order == shuffledOrder) {
    std::shuffle(x.begin(), x.end(), std::mt19937_64(7));
  } else if (order == sortedOrder) {
    NeighbourSearch search(dim, radius);
    NeighbourList list;
    search.build(x, list);
    const auto perm = search.cellOrder();
    std::vector<Vec3> y(x.size());
    for (std::size_t k = 0; k < perm.size(); ++k) y[k] = x[perm[k]];
    x.swap(y);
  }
  return cache.emplace(key, std::move(x)).first->second;
}

void buildRate(benchmark::State& state, int dim, int r10, Order order) {
  const scalar radius = r10 / 10.0 * l0;
  const auto& x = particles(dim, radius, order);
  NeighbourSearch search(dim, radius);
  NeighbourList list;
  // The first build allocates the list; the timed ones reuse it.
  search.build(x, list);
  for (auto _ : state) {
    search.build(x, list);
    benchmark::DoNotOptimize(list.j.data());
    benchmark::ClobberMemory();
  }
  const double pairs = double(list.pairs());
  state.counters["pairs/s"] = benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["pairs/particle"] = pairs / double(x.size());
  state.SetLabel(std::to_string(x.size()) + " particles, " + std::to_string(omp_get_max_threads()) + " threads");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("omp_max_threads", std::to_string(omp_get_max_threads()));
  for (const char* var : {"OMP_NUM_THREADS", "OMP_WAIT_POLICY", "OMP_PROC_BIND"}) {
    const char* v = std::getenv(var);
    benchmark::AddCustomContext(var, v ? v : "(unset)");
  }
  // Fixed iteration counts: every entry into a benchmark pays a first build
  // that allocates the list (up to 4.5 GB for 3D at 3.1 l0).
  for (int dim : {2, 3})
    for (int r10 : {21, 31})
      for (Order order : {sortedOrder, latticeOrder, shuffledOrder}) {
        const std::string name = "NeighbourSearch/" + std::to_string(dim) + "D/r" + std::to_string(r10 / 10) + "." +
                                 std::to_string(r10 % 10) + "l0/" + orderName[order];
        const int iterations = dim == 2 ? 20 : r10 == 21 ? 10 : 4;
        benchmark::RegisterBenchmark(name.c_str(), buildRate, dim, r10, order)
            ->Iterations(iterations)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
      }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
