// Dictionaries read from files: the OpenFOAM-style samples, #include,
// $macro scoping, and in-place editing with setEntryInFile.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "dictionary/Dictionary.hpp"

using namespace Spume;
namespace fs = std::filesystem;

namespace {

const fs::path samples = fs::path(SPUME_TEST_DATA_DIR) / "dictionaries";

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeText(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

class TempDir : public testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::temp_directory_path() / ("spumeDictTest_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
};

}  // namespace

TEST(DictionarySamples, ControlDict) {
  const Dictionary d = Dictionary::fromFile(samples / "controlDict");
  EXPECT_EQ(d.name(), (samples / "controlDict").string());
  EXPECT_EQ(d.get<word>("application"), "icoFoam");
  EXPECT_DOUBLE_EQ(d.get<scalar>("endTime"), 0.5);
  EXPECT_DOUBLE_EQ(d.get<scalar>("maxCo"), 0.5);
  EXPECT_DOUBLE_EQ(d.get<scalar>("maxDeltaT"), 1.0);
  EXPECT_TRUE(d.get<bool>("adjustTimeStep"));
  EXPECT_FALSE(d.get<bool>("writeCompression"));
  EXPECT_EQ(d.get<std::vector<word>>("libs"), (std::vector<word>{"libfieldFunctionObjects.so", "libmyBC;v2.so"}));
  const auto probes = d.get<std::vector<Vec3>>("functions/probes/probeLocations");
  ASSERT_EQ(probes.size(), 2u);
  EXPECT_EQ(probes[1], Vec3(0.1, 0.09, 0.005));
  EXPECT_EQ(d.lookupEntry("application").line(), 14);
  EXPECT_EQ(d.subDict("FoamFile").get<word>("location"), "system");
}

TEST(DictionarySamples, FvSchemesAndFvSolutionPatterns) {
  const Dictionary s = Dictionary::fromFile(samples / "fvSchemes");
  EXPECT_EQ(s.subDict("divSchemes").lookupEntry("div(phi,U)").valueString(), "Gauss linearUpwind grad(U)");
  EXPECT_EQ(s.subDict("divSchemes").lookupEntry("div(phi,epsilon)").valueString(), "Gauss upwind");
  // `default` is a keyword like any other, not a fallback of the lookup.
  EXPECT_FALSE(s.subDict("divSchemes").found("div(phi,nut)"));

  const Dictionary f = Dictionary::fromFile(samples / "fvSolution");
  EXPECT_EQ(f.get<word>("solvers/pFinal/solver"), "GAMG");
  EXPECT_DOUBLE_EQ(f.get<scalar>("solvers/pFinal/relTol"), 0.0);
  EXPECT_DOUBLE_EQ(f.get<scalar>("solvers/pFinal/tolerance"), 1e-6);
  EXPECT_EQ(f.get<word>("solvers/k/solver"), "smoothSolver");
  EXPECT_DOUBLE_EQ(f.get<scalar>("solvers/epsilonFinal/relTol"), 0.0);
  EXPECT_EQ(f.get<word>("solvers/epsilonFinal/smoother"), "symGaussSeidel");
  EXPECT_EQ(f.get<word>("solvers/T/solver"), "PBiCGStab");
  EXPECT_DOUBLE_EQ(f.get<scalar>("relaxationFactors/equations/k"), 1.0);
  EXPECT_TRUE(f.get<bool>("PISO/momentumPredictor"));
}

TEST(DictionarySamples, TransportPropertiesDimensionedValues) {
  const Dictionary d = Dictionary::fromFile(samples / "transportProperties");
  EXPECT_DOUBLE_EQ(d.get<scalar>("nu"), 1e-6);
  EXPECT_DOUBLE_EQ(d.get<scalar>("rho"), 1000.0);
  EXPECT_EQ(d.get<Vec3>("g"), Vec3(0, -9.81, 0));
  EXPECT_EQ(d.get<word>("title"), "water; at 20 C");
  EXPECT_DOUBLE_EQ(d.get<scalar>("BirdCarreauCoeffs/n"), 0.5);
  EXPECT_DOUBLE_EQ(d.get<scalar>("BirdCarreauCoeffs/nuInf"), 1e-6);
  EXPECT_EQ(d.subDict("BirdCarreauCoeffs").keys(), (std::vector<std::string>{"nu0", "nuInf", "m", "n", "k"}));
}

TEST(DictionarySamples, BlockMeshDictIncludesAndMacros) {
  const Dictionary d = Dictionary::fromFile(samples / "blockMeshDict");
  // The included file's FoamFile header does not replace this file's.
  EXPECT_EQ(d.get<word>("FoamFile/object"), "blockMeshDict");
  EXPECT_EQ(d.lookupEntry("xMax").file(), (samples / "blockMeshParameters").string());
  EXPECT_EQ(d.lookupEntry("xMax").line(), 13);
  EXPECT_FALSE(d.found("xMin")) << "#remove (xMin \"z.*\")";
  EXPECT_FALSE(d.found("zMin"));
  EXPECT_FALSE(d.found("edges"));
  EXPECT_EQ(d.get<label>("nx"), 20);
  EXPECT_EQ(d.get<label>("ny"), 20);
  const auto v = d.get<std::vector<Vec3>>("vertices");
  ASSERT_EQ(v.size(), 8u);
  EXPECT_EQ(v[2], Vec3(1, 5, -0.05));
  EXPECT_EQ(v[7], Vec3(0, 5, 0.05));
  EXPECT_EQ(d.lookupEntry("blocks").valueString(), "(hex (0 1 2 3 4 5 6 7) (20 20 1) simpleGrading (1 1 1))");
  EXPECT_EQ(d.get<Vec3>("geometry/box/max"), Vec3(1, 5, 0.05));
  EXPECT_EQ(d.get<label>("geometry/box/level"), 20);
  EXPECT_DOUBLE_EQ(d.get<scalar>("geometry/box/parentY"), 5.0);
  EXPECT_EQ(d.get<std::vector<label>>("geometry/box/nested/fromTop"), (std::vector<label>{1, 2, 3}));
  EXPECT_EQ(d.get<label>("geometry/box/nested/fourUp"), 0);
}

TEST(DictionaryMacros, EveryScopedForm) {
  const Dictionary d = Dictionary::fromString(
      "top 1;\n"
      "q { x 7; deep { y 8; } }\n"
      "a\n{\n"
      "  x 2;\n"
      "  b\n  {\n"
      "    plain $top;\n"  // searched up through the parents
      "    braces ${top};\n"
      "    slashUp $../x;\n"  // parent, no further search
      "    slashTop $/top;\n"
      "    slashTwoUp $../../top;\n"
      "    slashDown $/q/deep/y;\n"
      "    dotUp $..x;\n"
      "    dotTwoUp $...top;\n"
      "    colon $:q.deep.y;\n"
      "    colonBraces ${:q.x};\n"
      "    mixed ($top $:q.x ${../x});\n"
      "  }\n"
      "  here $.x;\n"
      "  down $b/plain;\n"
      "  downDot $b.dotUp;\n"
      "}\n"
      "copy $q;\n"
      "merged { $q; x 9; }\n",
      "macros");
  const Dictionary& b = d.subDict("a/b");
  EXPECT_EQ(b.get<label>("plain"), 1);
  EXPECT_EQ(b.get<label>("braces"), 1);
  EXPECT_EQ(b.get<label>("slashUp"), 2);
  EXPECT_EQ(b.get<label>("slashTop"), 1);
  EXPECT_EQ(b.get<label>("slashTwoUp"), 1);
  EXPECT_EQ(b.get<label>("slashDown"), 8);
  EXPECT_EQ(b.get<label>("dotUp"), 2);
  EXPECT_EQ(b.get<label>("dotTwoUp"), 1);
  EXPECT_EQ(b.get<label>("colon"), 8);
  EXPECT_EQ(b.get<label>("colonBraces"), 7);
  EXPECT_EQ(b.get<std::vector<label>>("mixed"), (std::vector<label>{1, 7, 2}));
  EXPECT_EQ(d.get<label>("a/here"), 2);
  EXPECT_EQ(d.get<label>("a/down"), 1);
  EXPECT_EQ(d.get<label>("a/downDot"), 2);
  EXPECT_TRUE(d.isDict("copy"));
  EXPECT_EQ(d.get<label>("copy/deep/y"), 8);
  EXPECT_EQ(d.subDict("copy/deep").name(), "macros/copy/deep");
  EXPECT_EQ(d.get<label>("merged/x"), 9);
  EXPECT_EQ(d.get<label>("merged/deep/y"), 8);
  // The macro copies are independent of their source.
  EXPECT_NE(&d.subDict("copy/deep"), &d.subDict("q/deep"));
}

TEST(DictionaryMacros, SlashScopesDoNotSearchParents) {
  // As foamDictionary (OpenFOAM v1912) does: "../x" is x in the parent itself.
  EXPECT_THROW(Dictionary::fromString("top 1; a { b { p $../top; } }", "m"), FatalIOError);
  EXPECT_THROW(Dictionary::fromString("a { x 2; b { p $.x; } }", "m"), FatalIOError);
}

TEST(DictionaryMacros, DictionaryMacroInsideAValue) {
  const Dictionary d = Dictionary::fromString("w { type wall; } boundary (inlet $w outlet $w);", "m");
  EXPECT_EQ(d.lookupEntry("boundary").valueString(), "(inlet { type wall; } outlet { type wall; })");
}

TEST_F(TempDir, IncludesAreRelativeToTheIncludingFile) {
  writeText(dir / "case/system/controlDict", "a 1;\n#include \"../constant/common\"\nc $b;\n");
  writeText(dir / "case/constant/common",
            "FoamFile { object common; }\nb 2;\n#include \"sub/more\"\n#includeIfPresent \"absent\"\n");
  writeText(dir / "case/constant/sub/more", "\n\nm (1 2 3);\n");
  writeText(dir / "case/system/valueInclude", "v #include \"../constant/sub/list\" ;\n");
  writeText(dir / "case/constant/sub/list", "(4 5 6)\n");
  const Dictionary d = Dictionary::fromFile(dir / "case/system/controlDict");
  EXPECT_EQ(d.get<label>("c"), 2);
  EXPECT_FALSE(d.found("FoamFile"));
  EXPECT_EQ(d.get<std::vector<label>>("m"), (std::vector<label>{1, 2, 3}));
  EXPECT_EQ(d.lookupEntry("m").line(), 3);
  EXPECT_EQ(fs::path(d.lookupEntry("m").file()), (dir / "case/constant/sub/more").lexically_normal());
  const Dictionary v = Dictionary::fromFile(dir / "case/system/valueInclude");
  EXPECT_EQ(v.get<std::vector<label>>("v"), (std::vector<label>{4, 5, 6}));
}

// #includeEtc (OpenFOAM's #includeEtc): a file of Spume's etc directories, $SPUME_ETC first, then the
// source tree's etc/ (the presets it ships) and the installation's; entries after it override its own.
TEST_F(TempDir, IncludeEtcFindsSpumesEtcFiles) {
  writeText(dir / "etc/caseDicts/test/preset", "a 1;\nb 2;\n");
  writeText(dir / "case/system/schemes",
            "#includeEtc \"caseDicts/test/preset\"\nb 3;\n#includeEtcIfPresent \"absent\"\n");
  ASSERT_EQ(setenv("SPUME_ETC", (dir / "etc").c_str(), 1), 0);
  const Dictionary d = Dictionary::fromFile(dir / "case/system/schemes");
  unsetenv("SPUME_ETC");
  EXPECT_EQ(d.get<label>("a"), 1);
  EXPECT_EQ(d.get<label>("b"), 3);
  EXPECT_EQ(fs::path(d.lookupEntry("a").file()), (dir / "etc/caseDicts/test/preset").lexically_normal());
  // The presets Spume ships, found without SPUME_ETC.
  const Dictionary mps = Dictionary::fromString("#includeEtc \"caseDicts/mps/violentFlow\"\n", "schemes");
  EXPECT_EQ(mps.get<word>("sourceTerm/type"), "numberDensity");
  EXPECT_EQ(
      Dictionary::fromString("#includeEtc \"caseDicts/mps/smoothPressure\"\n", "schemes").get<word>("sourceTerm/type"),
      "mixed");
}

TEST_F(TempDir, IncludeCycleAndErrorsInsideIncludedFiles) {
  writeText(dir / "a", "x 1;\n#include \"b\"\n");
  writeText(dir / "b", "y 2;\n\n#include \"a\"\n");
  try {
    Dictionary::fromFile(dir / "a");
    FAIL() << "no include cycle reported";
  } catch (const FatalIOError& e) {
    EXPECT_NE(std::string(e.what()).find("include cycle"), std::string::npos) << e.what();
    EXPECT_EQ(fs::path(e.file()), dir / "b");
    EXPECT_EQ(e.line(), 3);
  }
  writeText(dir / "c", "#include \"d\"\n");
  writeText(dir / "d", "ok 1;\nbad 2\nnext 3;\n");
  try {
    Dictionary::fromFile(dir / "c");
    FAIL() << "no syntax error reported";
  } catch (const FatalIOError& e) {
    EXPECT_EQ(fs::path(e.file()), dir / "d");
    EXPECT_EQ(e.line(), 2);
  }
  EXPECT_THROW(Dictionary::fromFile(dir / "missing"), FatalIOError);
}

TEST_F(TempDir, SetEntryInFileKeepsEveryOtherByte) {
  const std::string original =
      "FoamFile { version 2.0; object x; }\n"
      "// a comment that must survive\n"
      "deltaT   1e-3;   // trailing comment\n"
      "solvers\n"
      "{\n"
      "    p\n"
      "    {\n"
      "        tolerance 1e-6; /* keep */\n"
      "    }\n"
      "}\n"
      "inline { a 1; }\n"
      "empty;\n";
  const fs::path f = dir / "controlDict";
  writeText(f, original);
  setEntryInFile(f, "deltaT", "2e-4");
  std::string expected = original;
  expected.replace(expected.find("1e-3"), 4, "2e-4");
  EXPECT_EQ(readText(f), expected);

  setEntryInFile(f, "solvers/p/tolerance", "(1 2 3)");
  expected.replace(expected.find("1e-6"), 4, "(1 2 3)");
  EXPECT_EQ(readText(f), expected);

  setEntryInFile(f, "solvers/p/relTol", "0.01");
  expected.insert(expected.find("    }\n}"), "        relTol          0.01;\n");
  EXPECT_EQ(readText(f), expected);

  setEntryInFile(f, "inline/b", "2");
  expected.replace(expected.find("a 1; }"), 6, "a 1; b 2; }");
  EXPECT_EQ(readText(f), expected);

  setEntryInFile(f, "empty", "now");
  expected.replace(expected.find("empty;"), 6, "empty now;");
  EXPECT_EQ(readText(f), expected);

  setEntryInFile(f, "writeInterval", "20");
  expected += "writeInterval   20;\n";
  EXPECT_EQ(readText(f), expected);

  setEntryInFile(f, "functions/probes/type", "probes");
  const Dictionary d = Dictionary::fromFile(f);
  EXPECT_EQ(d.get<word>("functions/probes/type"), "probes");
  EXPECT_DOUBLE_EQ(d.get<scalar>("deltaT"), 2e-4);
  EXPECT_DOUBLE_EQ(d.get<scalar>("solvers/p/relTol"), 0.01);
  EXPECT_NE(readText(f).find("// a comment that must survive\n"), std::string::npos);
}

TEST_F(TempDir, SetEntryInFileRefusesIncludedMacroAndBrokenValues) {
  writeText(dir / "inc", "fromInclude 1;\n");
  const std::string original = "#include \"inc\"\nsrc { a 1; }\ncopy $src;\nx 1;\n";
  writeText(dir / "main", original);
  try {
    setEntryInFile(dir / "main", "fromInclude", "2");
    FAIL();
  } catch (const FatalError& e) {
    EXPECT_NE(std::string(e.what()).find("comes from file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(setEntryInFile(dir / "main", "copy/a", "2"), FatalError);
  EXPECT_THROW(setEntryInFile(dir / "main", "x", "(1 2"), FatalError);
  EXPECT_THROW(setEntryInFile(dir / "main", "x", "1; y 2"), FatalError);
  EXPECT_THROW(setEntryInFile(dir / "main", "x/y", "2"), FatalError);
  EXPECT_EQ(readText(dir / "main"), original);
}

TEST_F(TempDir, SpumeDictionaryApplication) {
  const fs::path app = fs::path(SPUME_BINARY_DIR) / "bin" / "spumeDictionary";
  if (!fs::exists(app)) GTEST_SKIP() << "spumeDictionary not built";
  const auto run = [&](const std::string& args) {
    const fs::path out = dir / "out.txt";
    const int rc = std::system((app.string() + " " + args + " > " + out.string() + " 2>&1").c_str());
    return std::make_pair(WEXITSTATUS(rc), readText(out));
  };
  const std::string bm = (samples / "blockMeshDict").string();
  auto [rc, text] = run("-entry geometry/box/max -value " + bm);
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(text, "(1 5. 0.05)\n");
  std::tie(rc, text) = run("-entry nx " + bm);
  EXPECT_EQ(text, "nx              20;\n");
  std::tie(rc, text) = run("-keywords " + (samples / "fvSolution").string());
  EXPECT_EQ(text, "FoamFile\nsolvers\nPISO\nrelaxationFactors\n");
  std::tie(rc, text) = run("-entry solvers -keywords " + (samples / "fvSolution").string());
  EXPECT_EQ(text, ".*\np\npFinal\n(U|k|epsilon)\n(U|k|epsilon)Final\n");
  std::tie(rc, text) = run("-expand " + bm);
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(Dictionary::fromString(text, "expanded").get<std::vector<Vec3>>("vertices").size(), 8u);
  std::tie(rc, text) = run("-entry nosuch " + bm);
  EXPECT_EQ(rc, 1);
  EXPECT_NE(text.find("keyword 'nosuch' is undefined"), std::string::npos) << text;
  fs::copy_file(samples / "controlDict", dir / "controlDict");
  std::tie(rc, text) = run("-entry endTime -set 2.5 " + (dir / "controlDict").string());
  EXPECT_EQ(rc, 0) << text;
  EXPECT_DOUBLE_EQ(Dictionary::fromFile(dir / "controlDict").get<scalar>("endTime"), 2.5);
  // -set changes an entry the file has; a mistyped one is an error naming
  // the entry (-add adds), and a value of more than one entry is refused.
  std::tie(rc, text) = run("-entry endTme -set 3 " + (dir / "controlDict").string());
  EXPECT_EQ(rc, 1);
  EXPECT_NE(text.find("endTme"), std::string::npos) << text;
  EXPECT_FALSE(Dictionary::fromFile(dir / "controlDict").found("endTme"));
  std::tie(rc, text) = run("-entry endTime -set '0.1; solver bogus' " + (dir / "controlDict").string());
  EXPECT_EQ(rc, 1);
  EXPECT_NE(text.find("is not the value of one entry"), std::string::npos) << text;
  EXPECT_DOUBLE_EQ(Dictionary::fromFile(dir / "controlDict").get<scalar>("endTime"), 2.5);
  std::tie(rc, text) = run("-entry newEntry -add 4 " + (dir / "controlDict").string());
  EXPECT_EQ(rc, 0) << text;
  EXPECT_DOUBLE_EQ(Dictionary::fromFile(dir / "controlDict").get<scalar>("newEntry"), 4);
  std::tie(rc, text) = run("-bogus " + bm);
  EXPECT_EQ(rc, 1);
}
