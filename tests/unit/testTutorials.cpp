// Every tutorial is self-contained: copied alone into an empty folder, as a
// user copies one to start a case of their own, spumeGen fills it (no
// #include reaches outside it, every file it names is inside it).
#include <gtest/gtest.h>

#include "CaseRun.hpp"
#include "dictionary/Dictionary.hpp"

using namespace Spume::test;

TEST(Tutorials, TutorialsRunCopiedAlone) {
  const fs::path root = fs::path(SPUME_SOURCE_DIR) / "tutorials";
  const fs::path tmp = fs::temp_directory_path() / ("spumeTutorials_" + std::to_string(getpid()));
  int count = 0;
  for (const auto& method : fs::directory_iterator(root))
    for (const auto& tutorial : fs::directory_iterator(method.path())) {
      if (!fs::exists(tutorial.path() / "system" / "particleDict")) continue;
      const fs::path copy = tmp / (method.path().filename().string() + "_" + tutorial.path().filename().string());
      fs::create_directories(copy);
      for (const char* part : {"system", "constant"})
        fs::copy(tutorial.path() / part, copy / part, fs::copy_options::recursive);
      const auto r = runInCase(bin + "spumeGen", copy);
      EXPECT_EQ(r.code, 0) << tutorial.path() << "\n" << r.err;
      EXPECT_TRUE(fs::exists(copy / "0" / "state")) << tutorial.path();
      ++count;
    }
  EXPECT_GE(count, 9);
  fs::remove_all(tmp);
}

// The studies of tutorials/studies run copies of tutorials (and of the
// Poiseuille test cases): each study is self-contained, as a tutorial is,
// and the copies must stay what the originals are, file for file.
TEST(Tutorials, StudyCasesAreCopiesOfTheTutorials) {
  const fs::path root = fs::path(SPUME_SOURCE_DIR) / "tutorials";
  const std::vector<std::pair<std::string, std::string>> copies{
      {"studies/damBreakMethods/mps", "mps/damBreak2D"},
      {"studies/damBreakMethods/wcsph", "sph/damBreak2D"},
      {"studies/damBreakStabilityMps/mps", "mps/damBreak2D"},
      {"studies/damBreakStabilityWcsph/wcsph", "sph/damBreak2D"},
      {"studies/hydrostaticMethods/mps", "mps/hydrostatic2D"},
      {"studies/hydrostaticMethods/wcsph", "sph/hydrostatic2D"},
      {"studies/marinImpact/mps", "mps/marinDamBreak2D"},
      {"studies/marinImpact/wcsph", "sph/marinDamBreak2D"},
      {"studies/poiseuilleMethods/mps", "../tests/cases/poiseuilleMps2D"},
      {"studies/poiseuilleMethods/wcsph", "../tests/cases/poiseuilleSph2D"}};
  for (const auto& [copy, original] : copies) {
    int files = 0;
    for (const char* part : {"system", "constant"})
      for (const auto& f : fs::recursive_directory_iterator(root / original / part)) {
        if (!f.is_regular_file()) continue;
        const fs::path rel = fs::relative(f.path(), root / original);
        EXPECT_EQ(slurp(root / copy / rel), slurp(f.path()))
            << copy << "/" << rel.string() << " differs from " << original << "/" << rel.string();
        ++files;
      }
    EXPECT_GE(files, 4) << original;
    for (const char* part : {"system", "constant"})
      for (const auto& f : fs::recursive_directory_iterator(root / copy / part))
        EXPECT_TRUE(fs::exists(root / original / fs::relative(f.path(), root / copy)))
            << f.path() << " is not in " << original;
  }
}

// The mps tutorials hold the schemes of the presets Spume ships (etc/caseDicts/mps,
// #includeEtc), written out so that a reader sees them: every entry of the preset, with its
// value, besides what the tutorial adds (the dam break's compressibility).
TEST(Tutorials, MpsTutorialsHoldThePresets) {
  const fs::path root = fs::path(SPUME_SOURCE_DIR);
  const std::vector<std::pair<std::string, std::string>> uses{{"mps/damBreak2D", "violentFlow"},
                                                              {"mps/hydrostatic2D", "violentFlow"},
                                                              {"mps/marinDamBreak2D", "smoothPressure"}};
  for (const auto& [tutorial, preset] : uses) {
    const auto t = Spume::Dictionary::fromFile(root / "tutorials" / tutorial / "system" / "schemes");
    const auto p = Spume::Dictionary::fromFile(root / "etc/caseDicts/mps" / preset);
    EXPECT_GE(p.keys().size(), 7u) << preset;
    for (const auto& k : p.keys()) {
      ASSERT_TRUE(t.found(k)) << tutorial << " lacks " << k << " of " << preset;
      const std::string want = p.isDict(k) ? p.subDict(k).toString() : p.lookupEntry(k).valueString();
      const std::string have = t.isDict(k) ? t.subDict(k).toString() : t.lookupEntry(k).valueString();
      EXPECT_EQ(have, want) << tutorial << ": " << k << " differs from " << preset;
    }
  }
}
