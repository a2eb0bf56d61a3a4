// STL robustness: truncated and mutated ASCII and binary STL files fed to
// the reader and the surface checks (modules/geometry/TriangleSurface),
// compiled in under AddressSanitizer and UndefinedBehaviorSanitizer. Every
// file must either give a surface whose distances are finite or a
// FatalError naming the file: never a crash, a hang or another exception.
#include <gtest/gtest.h>

#include <random>

#include "StlFiles.hpp"
#include "TriangleSurface.hpp"
#include "core/error.hpp"

using namespace Spume;
using namespace Spume::test;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The outcome of reading `bytes` as an STL file: "ok", or the FatalError's message.
std::string outcome(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  try {
    const TriangleSurface s = TriangleSurface::readStl(file, [](const Vec3& x) { return x; });
    const BoundBox b = s.bounds();
    const scalar d = s.signedDistance(0.5 * (b.min + b.max)) + s.signedDistance(b.max + Vec3::Ones());
    EXPECT_TRUE(std::isfinite(d));
    EXPECT_TRUE(std::isfinite(s.volume()) && s.volume() > 0);
    return "ok";
  } catch (const FatalError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file.string()), std::string::npos) << m;
    return m;
  }
}

}  // namespace

TEST(FuzzStl, MutatedFilesGiveCleanErrors) {
  const fs::path dir = fs::temp_directory_path() / ("spumeFuzzStl_" + std::to_string(getpid()));
  fs::create_directories(dir);
  writeAsciiStl(dir / "ascii.stl", boxFacets({0, 0, 0}, {1, 2, 3}));
  writeBinaryStl(dir / "binary.stl", sphereFacets({0, 0, 0}, 1, 1));
  std::mt19937 rng(2026);
  int ok = 0, errors = 0;
  for (const char* name : {"ascii.stl", "binary.stl"}) {
    const std::string original = read(dir / name);
    ASSERT_EQ(outcome(dir / "m.stl", original), "ok") << name;
    for (int k = 0; k < 150; ++k) {
      std::string m = original;
      switch (k % 5) {
        case 0:  // truncated
          m.resize(std::uniform_int_distribution<std::size_t>(0, m.size() - 1)(rng));
          break;
        case 1:  // bytes flipped
          for (int n = 0; n < 1 + k % 7; ++n)
            m[std::uniform_int_distribution<std::size_t>(0, m.size() - 1)(rng)] ^=
                static_cast<char>(1 << std::uniform_int_distribution<int>(0, 7)(rng));
          break;
        case 2:  // a random slice removed
        {
          const std::size_t a = std::uniform_int_distribution<std::size_t>(0, m.size() - 1)(rng);
          m.erase(a, std::uniform_int_distribution<std::size_t>(1, 200)(rng));
          break;
        }
        case 3:  // a slice duplicated
        {
          const std::size_t a = std::uniform_int_distribution<std::size_t>(0, m.size() - 1)(rng);
          m.insert(a, m.substr(a, std::uniform_int_distribution<std::size_t>(1, 200)(rng)));
          break;
        }
        case 4:  // numbers that are not, and random bytes
        {
          const std::size_t a = std::uniform_int_distribution<std::size_t>(0, m.size() - 1)(rng);
          static const char* junk[] = {"nan", "1e999", "-inf", "\x01\xff", "facet", "endsolid", "vertex 1 2"};
          m.insert(a, junk[k % 7]);
          break;
        }
      }
      (outcome(dir / "m.stl", m) == "ok" ? ok : errors)++;
    }
  }
  fs::remove_all(dir);
  EXPECT_GT(errors, 100);  // most mutations break the surface
  std::cout << "[ fuzz ] " << ok << " mutated files read as closed surfaces, " << errors << " clean errors\n";
}
