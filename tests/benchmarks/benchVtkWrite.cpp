// VTK output and restart rate for 1 M particles in 2D (fields U, p, n, id,
// type): a time directory written and read back, and one .vtp file written
// uncompressed, with zlib and with LZ4. Reported in particles/s and MB/s of
// file written or read; the target directory is under temp_directory_path(),
// so the rates are those of the page cache, not of the disk.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <random>

#include "io/TimeDirectory.hpp"
#include "io/VtpFile.hpp"

namespace fs = std::filesystem;
using namespace Spume;

namespace {

constexpr std::size_t nParticles = 1'000'000;

// A 1000 x 1000 lattice, jittered as particles are after a few steps, with a
// wall type interleaved for `wallFraction` of the particles (neighbour-search
// reordering mixes the types; 0 leaves them in one contiguous block).
ParticleSet makeParticles(double wallFraction) {
  ParticleSet ps(2);
  ps.typeIndex("fluid");
  ps.typeIndex("wall");
  auto& U = ps.addField<Vec3>("U", Vec3::Zero());
  auto& p = ps.addField<scalar>("p", 0.0);
  auto& n = ps.addField<scalar>("n", 0.0);
  ps.resize(nParticles);
  std::mt19937_64 rng(1);
  std::normal_distribution<scalar> normal;
  std::uniform_real_distribution<scalar> uniform;
  const scalar l0 = 1e-3;
  for (std::size_t i = 0; i < nParticles; ++i) {
    ps.positions()[i] = Vec3(l0 * ((i % 1000) + 0.01 * normal(rng)), l0 * ((i / 1000) + 0.01 * normal(rng)), 0.0);
    ps.ids()[i] = static_cast<globalId>(i);
    ps.types()[i] = uniform(rng) < wallFraction ? 1 : 0;
    U[i] = Vec3(normal(rng), normal(rng), 0.0);
    p[i] = 1000.0 * 9.81 * l0 * (i / 1000) + normal(rng);
    n[i] = 6.0 + 0.1 * normal(rng);
  }
  return ps;
}

const ParticleSet& particles(double wallFraction) {
  static const ParticleSet oneType = makeParticles(0.0);
  static const ParticleSet twoTypes = makeParticles(0.1);
  return wallFraction == 0.0 ? oneType : twoTypes;
}

fs::path scratchDir() {
  static const fs::path dir = [] {
    auto d = fs::temp_directory_path() / ("spumeBenchVtkWrite-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::uintmax_t directoryBytes(const fs::path& dir) {
  std::uintmax_t bytes = 0;
  for (const auto& entry : fs::directory_iterator(dir)) bytes += entry.file_size();
  return bytes;
}

void setRates(benchmark::State& state, std::size_t particlesPerIteration, std::uintmax_t bytesPerIteration) {
  state.counters["particles/s"] =
      benchmark::Counter(static_cast<double>(particlesPerIteration), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["MB/s"] =
      benchmark::Counter(1e-6 * static_cast<double>(bytesPerIteration), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["MB"] = 1e-6 * static_cast<double>(bytesPerIteration);
  state.counters["B/particle"] = static_cast<double>(bytesPerIteration) / static_cast<double>(particlesPerIteration);
}

// The whole write path: both sets, state file, atomic replacement.
void BM_WriteTimeDirectory(benchmark::State& state) {
  const auto& ps = particles(state.range(0) / 100.0);
  const auto caseDir = scratchDir() / "case";
  Dictionary timeState;
  for (auto _ : state) writeTimeDirectory(caseDir, "0.1", 0.1, ps, timeState);
  setRates(state, ps.size(), directoryBytes(caseDir / "0.1"));
}
BENCHMARK(BM_WriteTimeDirectory)->Arg(0)->Arg(10)->ArgName("wallPercent")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadTimeDirectory(benchmark::State& state) {
  const auto& ps = particles(state.range(0) / 100.0);
  const auto caseDir = scratchDir() / "case";
  writeTimeDirectory(caseDir, "0.2", 0.2, ps, Dictionary());
  for (auto _ : state) benchmark::DoNotOptimize(readTimeDirectory(caseDir / "0.2"));
  setRates(state, ps.size(), directoryBytes(caseDir / "0.2"));
}
BENCHMARK(BM_ReadTimeDirectory)->Arg(0)->Arg(10)->ArgName("wallPercent")->Unit(benchmark::kMillisecond)->UseRealTime();

// One set, one file: what the compressors cost and save.
void BM_WriteVtp(benchmark::State& state, VtkCompression compression) {
  const auto& ps = particles(0.0);
  std::vector<std::size_t> rows(ps.size());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  const auto file = scratchDir() / ("fluid" + std::to_string(static_cast<int>(compression)) + ".vtp");
  const std::vector<std::string> fields{"id", "type", "U", "n", "p"};
  // Removed first, as writeTimeDirectory does with the directory it replaces:
  // ext4 flushes a file truncated and written again (auto_da_alloc), which
  // would time the disk instead of the writer.
  for (auto _ : state) {
    fs::remove(file);
    writeVtpFile(file, ps, rows, fields, 0.1, compression);
  }
  setRates(state, ps.size(), fs::file_size(file));
}
BENCHMARK_CAPTURE(BM_WriteVtp, none, VtkCompression::none)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_WriteVtp, lz4, VtkCompression::lz4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_WriteVtp, zlib, VtkCompression::zlib)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadVtp(benchmark::State& state, VtkCompression compression) {
  const auto& ps = particles(0.0);
  std::vector<std::size_t> rows(ps.size());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  const auto file = scratchDir() / ("read" + std::to_string(static_cast<int>(compression)) + ".vtp");
  writeVtpFile(file, ps, rows, {"id", "type", "U", "n", "p"}, 0.1, compression);
  for (auto _ : state) benchmark::DoNotOptimize(readVtpFile(file));
  setRates(state, ps.size(), fs::file_size(file));
}
BENCHMARK_CAPTURE(BM_ReadVtp, none, VtkCompression::none)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ReadVtp, lz4, VtkCompression::lz4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ReadVtp, zlib, VtkCompression::zlib)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fs::remove_all(scratchDir());
  return 0;
}
