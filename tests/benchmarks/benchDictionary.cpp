// Dictionary parse rate (MB/s and entries/s) on a large generated dictionary
// in the style of a case's system files, and the rate of typed lookups.
#include <benchmark/benchmark.h>

#include <string>

#include "dictionary/Dictionary.hpp"

using namespace Spume;

namespace {

// `blocks` sub-dictionaries of ten entries each: numbers in several forms,
// words, a string with ';', a vector, a list, a dimensioned value, a macro and comments.
std::string generate(int blocks, std::size_t& entries) {
  std::string s =
      "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
      "    object      bench;\n}\n\nreference       1.5e-3;\n\n";
  entries = 2 + 4;
  for (int i = 0; i < blocks; ++i) {
    const std::string n = std::to_string(i);
    s += "block" + n + "\n{\n";
    s += "    // block " + n + "\n";
    s += "    type            solver" + std::to_string(i % 7) + ";\n";
    s += "    tolerance       1e-0" + std::to_string(1 + i % 8) + ";\n";
    s += "    relTol          ." + std::to_string(i % 10) + ";\n";
    s += "    maxIter         " + std::to_string(100 + i) + ";\n";
    s += "    enabled         " + std::string(i % 2 ? "yes" : "off") + ";\n";
    s += "    title           \"block " + n + "; generated\";\n";
    s += "    origin          (" + n + ".5 -9.81 0);\n";
    s += "    weights         (1 2 3 4 5 6 7 8);\n";
    s += "    nu              [0 2 -1 0 0 0 0] 1e-06; /* dimensioned */\n";
    s += "    scale           $reference;\n";
    s += "}\n\n";
    entries += 11;
  }
  return s;
}

void BM_ParseDictionary(benchmark::State& state) {
  std::size_t entries = 0;
  const std::string text = generate(static_cast<int>(state.range(0)), entries);
  for (auto _ : state) {
    const Dictionary d = Dictionary::fromString(text, "bench");
    benchmark::DoNotOptimize(d.size());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
  state.counters["entries/s"] =
      benchmark::Counter(static_cast<double>(entries), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}
BENCHMARK(BM_ParseDictionary)->Arg(1000)->Arg(50000)->Unit(benchmark::kMillisecond);

void BM_TypedLookup(benchmark::State& state) {
  std::size_t entries = 0;
  const Dictionary d = Dictionary::fromString(generate(1000, entries), "bench");
  int i = 0;
  for (auto _ : state) {
    const Dictionary& b = d.subDict("block" + std::to_string(i++ % 1000));
    benchmark::DoNotOptimize(b.get<scalar>("tolerance") + b.get<label>("maxIter") + b.get<Vec3>("origin")[0]);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * 4));
}
BENCHMARK(BM_TypedLookup);

}  // namespace

BENCHMARK_MAIN();
