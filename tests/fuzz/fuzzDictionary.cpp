// Robustness of the dictionary parser: thousands of truncated and mutated
// versions of the sample dictionaries must only ever produce FatalError or
// FatalIOError — never a crash, a hang, an out-of-bounds read (ASan) or
// undefined behaviour (UBSan). Every input that parses must also print and
// parse back to the same text.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "dictionary/Dictionary.hpp"
#include "dictionary/DictionaryParser.hpp"

using namespace Spume;
namespace fs = std::filesystem;

namespace {

const fs::path samples = fs::path(SPUME_TEST_DATA_DIR) / "dictionaries";

// splitmix64: small, fast and the same sequence on every platform.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t state_;
};

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<fs::path> sampleFiles() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(samples)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

struct Outcome {
  std::size_t parsed = 0, rejected = 0;
};

void touchEveryValue(const Dictionary& d) {
  for (const auto& e : d.entries()) {
    if (e->isDict()) {
      touchEveryValue(e->dict());
      continue;
    }
    const auto attempt = [&](auto tag) {
      try {
        (void)Dictionary::convert<decltype(tag)>(*e);
      } catch (const FatalError&) {
      }
    };
    attempt(scalar{});
    attempt(label{});
    attempt(globalId{});
    attempt(bool{});
    attempt(word{});
    attempt(Vec3{});
    attempt(std::vector<scalar>{});
    attempt(std::vector<label>{});
    attempt(std::vector<word>{});
    attempt(std::vector<Vec3>{});
  }
}

// Parse one input; anything but a Spume error fails the test.
void feed(const std::string& text, const std::string& name, Outcome& out) {
  try {
    const Dictionary d = Dictionary::fromString(text, name);
    touchEveryValue(d);
    (void)d.unusedEntries();
    const std::string printed = d.toString();
    const Dictionary back = Dictionary::fromString(printed, name);
    ASSERT_EQ(back.toString(), printed) << "round trip differs for input:\n" << text;
    ++out.parsed;
  } catch (const FatalError&) {
    ++out.rejected;
  } catch (const std::exception& e) {
    FAIL() << "unexpected exception " << typeid(e).name() << ": " << e.what() << "\ninput:\n" << text;
  }
}

std::string mutate(const std::string& original, Random& rng) {
  static const char inserts[] = {';', '{', '}', '(', ')', '"', '/', '*', '$', '#', '\n', ' ', '[', ']', '\\'};
  std::string s = original;
  const std::size_t ops = 1 + rng.below(4);
  for (std::size_t k = 0; k < ops; ++k) {
    const std::size_t pos = rng.below(s.size() + 1);
    switch (rng.below(5)) {
      case 0:  // flip one bit of one byte
        if (!s.empty()) s[std::min(pos, s.size() - 1)] ^= static_cast<char>(1u << rng.below(8));
        break;
      case 1:  // delete a short run
        if (pos < s.size()) s.erase(pos, 1 + rng.below(8));
        break;
      case 2:  // insert a character that matters to the syntax
        s.insert(pos, 1, inserts[rng.below(sizeof inserts)]);
        break;
      case 3:  // duplicate a run
        if (pos < s.size()) s.insert(pos, s.substr(pos, 1 + rng.below(16)));
        break;
      default:  // truncate
        s.resize(pos);
        break;
    }
  }
  return s;
}

}  // namespace

TEST(FuzzDictionary, SamplesParseCleanly) {
  const auto files = sampleFiles();
  ASSERT_GE(files.size(), 5u);
  for (const auto& f : files) {
    Outcome out;
    feed(readText(f), f.string(), out);
    EXPECT_EQ(out.parsed, 1u) << f;
  }
}

TEST(FuzzDictionary, TruncatedAtEveryLength) {
  const fs::path f = samples / "blockMeshDict";
  const std::string text = readText(f);
  ASSERT_GT(text.size(), 1000u);
  Outcome out;
  for (std::size_t n = 0; n <= text.size(); ++n) {
    feed(text.substr(0, n), f.string(), out);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(out.parsed + out.rejected, text.size() + 1);
  EXPECT_GT(out.rejected, 0u);
  std::cout << "truncations: " << out.parsed << " parsed, " << out.rejected << " rejected\n";
}

TEST(FuzzDictionary, ThousandsOfMutations) {
  const auto files = sampleFiles();
  Random rng(20261213);
  Outcome out;
  const auto start = std::chrono::steady_clock::now();
  constexpr std::size_t perFile = 1200;
  for (const auto& f : files) {
    const std::string text = readText(f);
    for (std::size_t i = 0; i < perFile; ++i) {
      feed(mutate(text, rng), f.string(), out);
      if (HasFatalFailure()) return;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(out.parsed + out.rejected, perFile * files.size());
  EXPECT_GT(out.rejected, 0u);
  EXPECT_GT(out.parsed, 0u);
  std::cout << "mutations: " << out.parsed << " parsed, " << out.rejected << " rejected in " << seconds << " s\n";
}

TEST(FuzzDictionary, RandomBytes) {
  Random rng(7);
  Outcome out;
  for (int i = 0; i < 500; ++i) {
    std::string s(rng.below(300), '\0');
    for (char& c : s) c = static_cast<char>(rng.below(256));
    feed(s, "random", out);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(out.parsed + out.rejected, 500u);
}

TEST(FuzzDictionary, HostileNestingAndSizes) {
  Outcome out;
  feed(std::string(100000, '('), "deep", out);
  feed("a " + std::string(100000, '(') + ";", "deep", out);
  feed("a " + std::string(100000, '[') + ";", "deep", out);
  std::string dicts;
  for (int i = 0; i < 20000; ++i) dicts += "d { ";
  feed(dicts, "deep", out);
  feed(std::string(100000, '{'), "deep", out);
  feed(std::string(100000, '}'), "deep", out);
  feed("a \"" + std::string(100000, '\\') + "\";", "backslashes", out);
  feed("a $" + std::string(10000, '.') + "x;", "dots", out);
  feed("a 1; b $" + std::string(5000, '.') + "a;", "dots", out);
  feed("\"" + std::string(5000, '(') + "\" 1;", "regex", out);
  feed("a 999999999999{1};", "uniform", out);
  // Doubling macro copies must hit the size limit instead of the memory; a
  // low limit keeps this quick.
  const std::size_t limit = DictionaryParser::maxTokens;
  DictionaryParser::maxTokens = 200'000;
  std::string doubling = "l0 { x 1; }\n";
  for (int i = 1; i < 40; ++i) {
    doubling +=
        "l" + std::to_string(i) + " { a $l" + std::to_string(i - 1) + "; b $l" + std::to_string(i - 1) + "; }\n";
  }
  feed(doubling, "doubling", out);
  DictionaryParser::maxTokens = limit;
  EXPECT_EQ(out.parsed + out.rejected, 12u);
  EXPECT_GE(out.rejected, 10u);
}
