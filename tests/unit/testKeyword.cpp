// Keyword<T>: one declaration reads a value, checks it and documents it.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "dictionary/Keyword.hpp"
#include "registry/PluginLoader.hpp"

using namespace Spume;

namespace {

const Keyword<scalar> delta{"delta", 0.1, "-", "a coefficient", Range::closed(0, 1)};
const Keyword<scalar> bound{"bound", std::numeric_limits<scalar>::infinity(), "s", "an upper bound",
                            Range::positive().orInfinity()};
const auto needed = Keyword<label>::required("needed", "steps", "a count", Range::atLeast(1));
const Keyword<word> mode{"mode", "fast", "fast | exact", {"fast", "exact"}};
const Keyword<Vec3> dir{"sub/dir", Vec3(1, 0, 0), "-", "a direction in a sub-dictionary"};

std::string errorOf(const std::function<void()>& f, int* line = nullptr) {
  try {
    f();
  } catch (const FatalIOError& e) {
    if (line) *line = e.line();
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Keyword, ReadsTheValueOrTheDefault) {
  const Dictionary d = Dictionary::fromString("delta 0.5;\nneeded 3;\nsub { dir (0 2 0); }\n", "dict");
  EXPECT_EQ(delta.read(d), 0.5);
  EXPECT_EQ(delta.read(Dictionary()), 0.1);
  EXPECT_EQ(needed.read(d), 3);
  EXPECT_EQ(dir.read(d), Vec3(0, 2, 0));
  EXPECT_EQ(mode.read(d), "fast");
  EXPECT_TRUE(std::isinf(bound.read(d)));
  EXPECT_TRUE(d.unusedEntries().empty());
}

TEST(Keyword, ValuesOutOfRangeOrNotFiniteAreLocatedErrors) {
  for (const char* bad : {"1.5", "-0.1", "nan", "inf", "-inf"}) {
    SCOPED_TRACE(bad);
    const Dictionary d = Dictionary::fromString(std::string("\n\ndelta ") + bad + ";\n", "dict");
    int line = 0;
    const std::string e = errorOf([&] { delta.read(d); }, &line);
    EXPECT_NE(e.find("keyword 'delta'"), std::string::npos) << e;
    EXPECT_NE(e.find("accepted: [0, 1]"), std::string::npos) << e;
    EXPECT_EQ(line, 3);
  }
  EXPECT_NE(errorOf([] { bound.read(Dictionary::fromString("bound 0;", "d")); }).find("> 0 or inf"), std::string::npos);
  EXPECT_TRUE(std::isinf(bound.read(Dictionary::fromString("bound inf;", "d"))));
  EXPECT_NE(errorOf([] { bound.read(Dictionary::fromString("bound nan;", "d")); }), "");
  EXPECT_NE(errorOf([] { dir.read(Dictionary::fromString("sub { dir (0 nan 0); }", "d")); }), "");
  EXPECT_NE(errorOf([] { needed.read(Dictionary::fromString("needed 0;", "d")); }).find(">= 1"), std::string::npos);
}

TEST(Keyword, ARequiredKeywordThatIsMissingIsALocatedError) {
  const std::string e = errorOf([] { needed.read(Dictionary::fromString("neded 3;", "d")); });
  EXPECT_NE(e.find("needed"), std::string::npos) << e;
}

TEST(Keyword, AWordOutsideItsChoicesSaysWhatWasMeant) {
  const std::string e = errorOf([] { mode.read(Dictionary::fromString("mode exat;", "d")); });
  EXPECT_NE(e.find("unknown value 'exat'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'exact'?"), std::string::npos) << e;
  EXPECT_NE(e.find("accepted: fast exact"), std::string::npos) << e;
}

TEST(Keyword, InfoGivesTheDefaultAndTheRangeItChecks) {
  EXPECT_EQ(delta.info().defaultValue, "0.1");
  EXPECT_EQ(delta.info().range, "[0, 1]");
  EXPECT_EQ(needed.info().defaultValue, "");
  EXPECT_EQ(bound.info().defaultValue, "inf");
  EXPECT_EQ(dir.info().defaultValue, "(1 0 0)");
  EXPECT_EQ(mode.info().range, "fast | exact");
}

// Every model of every plugin documents each keyword once, with a meaning.
TEST(Keyword, EveryRegisteredModelDocumentsItsKeywordsOnce) {
  auto& loader = PluginLoader::global();
  for (const auto& lib : loader.available()) loader.load(lib.string());
  std::size_t models = 0;
  for (const auto& fname : Registry::global().familyNames())
    for (const auto& [name, m] : Registry::global().findFamily(fname)->models) {
      ++models;
      std::set<std::string> seen;
      for (const auto& k : m.keywords()) {
        EXPECT_TRUE(seen.insert(k.name).second) << fname << " " << name << ": " << k.name << " twice";
        EXPECT_FALSE(k.meaning.empty()) << fname << " " << name << ": " << k.name;
      }
    }
  EXPECT_GT(models, 30u);
}
