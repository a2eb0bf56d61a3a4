// Dictionary syntax, typed access, patterns, printing and usage tracking.
#include <gtest/gtest.h>

#include <limits>

#include "dictionary/Dictionary.hpp"

using namespace Spume;

namespace {

Dictionary parse(const std::string& text) { return Dictionary::fromString(text, "test"); }

}  // namespace

TEST(DictionarySyntax, KeywordValueAndSubDictionaries) {
  const Dictionary d = parse(
      "FoamFile { version 2.0; format ascii; class dictionary; object test; }\n"
      "a 1;\n"
      "b   two words ;\n"
      "sub\n{\n  x 3;\n  inner { y 4; }\n}\n"
      "empty;\n");
  EXPECT_EQ(d.keys(), (std::vector<std::string>{"FoamFile", "a", "b", "sub", "empty"}));
  EXPECT_EQ(d.get<label>("a"), 1);
  EXPECT_EQ(d.lookupEntry("b").valueString(), "two words");
  EXPECT_TRUE(d.isDict("sub"));
  EXPECT_TRUE(d.isDict("FoamFile"));
  EXPECT_EQ(d.subDict("FoamFile").get<word>("object"), "test");
  EXPECT_EQ(d.get<label>("sub/inner/y"), 4);
  EXPECT_EQ(d.subDict("sub").subDict("inner").name(), "test/sub/inner");
  EXPECT_TRUE(d.lookupEntry("empty").tokens().empty());
  EXPECT_FALSE(d.found("nothing"));
  EXPECT_EQ(d.findDict("a"), nullptr);
  EXPECT_NE(d.findDict("sub"), nullptr);
}

TEST(DictionarySyntax, LinesAndFilesOfEntries) {
  const Dictionary d = parse("// comment\n/* block\n comment */ a 1;\n\nsub\n{\n  b 2;\n}\n");
  EXPECT_EQ(d.lookupEntry("a").line(), 3);
  EXPECT_EQ(d.lookupEntry("sub").line(), 5);
  EXPECT_EQ(d.subDict("sub").line(), 5);
  EXPECT_EQ(d.lookupEntry("sub/b").line(), 7);
  EXPECT_EQ(d.lookupEntry("sub/b").file(), "test");
  EXPECT_EQ(d.lookupEntry("a").tokens()[0].line, 3);
}

TEST(DictionarySyntax, CommentsInsideValuesAndWords) {
  const Dictionary d = parse("a (1 // one\n 2 /* two */ 3);\nb x//y\n;\n");
  EXPECT_EQ(d.get<std::vector<label>>("a"), (std::vector<label>{1, 2, 3}));
  EXPECT_EQ(d.get<word>("b"), "x");
}

TEST(DictionarySyntax, NumbersInEveryFormStrtodReads) {
  const Dictionary d = parse("a 1e-5; b .5; c 5.; d -3; e inf; f -inf; g 0x1A; h +2.5E+3; i 1.5e; j 2ndOrder;");
  EXPECT_DOUBLE_EQ(d.get<scalar>("a"), 1e-5);
  EXPECT_DOUBLE_EQ(d.get<scalar>("b"), 0.5);
  EXPECT_DOUBLE_EQ(d.get<scalar>("c"), 5.0);
  EXPECT_EQ(d.get<label>("d"), -3);
  EXPECT_EQ(d.get<scalar>("e"), std::numeric_limits<scalar>::infinity());
  EXPECT_EQ(d.get<scalar>("f"), -std::numeric_limits<scalar>::infinity());
  EXPECT_EQ(d.get<label>("g"), 26);
  EXPECT_DOUBLE_EQ(d.get<scalar>("h"), 2500.0);
  EXPECT_EQ(d.lookupEntry("i").tokens()[0].kind, Token::Kind::Word);
  EXPECT_EQ(d.get<word>("j"), "2ndOrder");
  EXPECT_TRUE(d.lookupEntry("d").tokens()[0].isInteger());
  EXPECT_FALSE(d.lookupEntry("c").tokens()[0].isInteger());
  EXPECT_FALSE(d.lookupEntry("e").tokens()[0].isInteger());
}

TEST(DictionarySyntax, QuotedStringsWithSemicolonsAndEscapes) {
  const Dictionary d = parse(R"(title "water; at 20 C"; q "say \"hi\""; path "a\\b"; libs ("x;y.so" "z.so");)");
  EXPECT_EQ(d.get<word>("title"), "water; at 20 C");
  EXPECT_EQ(d.get<word>("q"), "say \"hi\"");
  EXPECT_EQ(d.get<word>("path"), "a\\\\b");
  EXPECT_EQ(d.get<std::vector<word>>("libs"), (std::vector<word>{"x;y.so", "z.so"}));
  EXPECT_EQ(d.lookupEntry("title").tokens()[0].kind, Token::Kind::String);
}

TEST(DictionarySyntax, WordsKeepBalancedParentheses) {
  const Dictionary d = parse("div(phi,U) Gauss linearUpwind grad(U);\ndiv((nuEff*dev2(T(grad(U))))) Gauss linear;");
  EXPECT_EQ(d.lookupEntry("div(phi,U)").valueString(), "Gauss linearUpwind grad(U)");
  EXPECT_TRUE(d.found("div((nuEff*dev2(T(grad(U)))))"));
}

TEST(DictionarySyntax, DimensionBracketsAndVerbatim) {
  const Dictionary d = parse("nu [0 2 -1 0 0 0 0] 1e-6;\nrho rho [1 -3 0 0 0 0 0] 1000;\ncode #{ int x; #};");
  EXPECT_DOUBLE_EQ(d.get<scalar>("nu"), 1e-6);
  EXPECT_DOUBLE_EQ(d.get<scalar>("rho"), 1000.0);
  EXPECT_EQ(d.lookupEntry("nu").valueString(), "[0 2 -1 0 0 0 0] 1e-6");
  EXPECT_EQ(d.lookupEntry("nu").tokens().size(), 10u);
  EXPECT_EQ(d.lookupEntry("code").tokens()[0].kind, Token::Kind::Verbatim);
  EXPECT_EQ(d.lookupEntry("code").tokens()[0].text, " int x; ");
}

TEST(DictionarySyntax, ValuesWithBracesInsideLists) {
  const Dictionary d = parse("boundary ( wall { type wall; faces ((0 1 2 3)); } );\nnext 1;");
  EXPECT_EQ(d.lookupEntry("boundary").valueString(), "(wall { type wall; faces ((0 1 2 3)); })");
  EXPECT_EQ(d.get<label>("next"), 1);
}

TEST(DictionarySyntax, DuplicatesOverrideAndSubDictionariesMerge) {
  const Dictionary d = parse("a 1; s { x 1; y 2; } b 2; a 3; s { y 5; z 6; }");
  EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "s", "b"}));
  EXPECT_EQ(d.get<label>("a"), 3);
  EXPECT_EQ(d.subDict("s").keys(), (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_EQ(d.get<label>("s/y"), 5);
  EXPECT_EQ(d.lookupEntry("a").line(), 1);
}

TEST(DictionaryTyped, SwitchesWordsVectorsAndLists) {
  const Dictionary d = parse(
      "s1 on; s2 off; s3 yes; s4 no; s5 true; s6 false; s7 y; s8 n;\n"
      "w name; g (0 -9.81 0); sl (1 2.5 -3); ll (1 2 3); sized 3(1 2 3); uni 2{7}; wl (a \"b c\");\n"
      "vl ((0 0 0) (1 2 3)); emptyList (); zero 0(); big 123456789012;");
  for (const char* k : {"s1", "s3", "s5", "s7"}) EXPECT_TRUE(d.get<bool>(k)) << k;
  for (const char* k : {"s2", "s4", "s6", "s8"}) EXPECT_FALSE(d.get<bool>(k)) << k;
  EXPECT_EQ(d.get<word>("w"), "name");
  EXPECT_EQ(d.get<Vec3>("g"), Vec3(0, -9.81, 0));
  EXPECT_EQ(d.get<std::vector<scalar>>("sl"), (std::vector<scalar>{1, 2.5, -3}));
  EXPECT_EQ(d.get<std::vector<label>>("ll"), (std::vector<label>{1, 2, 3}));
  EXPECT_EQ(d.get<std::vector<label>>("sized"), (std::vector<label>{1, 2, 3}));
  EXPECT_EQ(d.get<std::vector<label>>("uni"), (std::vector<label>{7, 7}));
  EXPECT_EQ(d.get<std::vector<word>>("wl"), (std::vector<word>{"a", "b c"}));
  const auto vl = d.get<std::vector<Vec3>>("vl");
  ASSERT_EQ(vl.size(), 2u);
  EXPECT_EQ(vl[1], Vec3(1, 2, 3));
  EXPECT_TRUE(d.get<std::vector<scalar>>("emptyList").empty());
  EXPECT_TRUE(d.get<std::vector<word>>("zero").empty());
  EXPECT_EQ(d.get<globalId>("big"), 123456789012LL);
}

TEST(DictionaryTyped, GetOrDefaultUsesTheDefaultOnlyWhenAbsent) {
  const Dictionary d = parse("a 2.5;");
  EXPECT_DOUBLE_EQ(d.getOrDefault<scalar>("a", 1.0), 2.5);
  EXPECT_DOUBLE_EQ(d.getOrDefault<scalar>("b", 1.0), 1.0);
  EXPECT_EQ(d.getOrDefault<word>("c", "x"), "x");
}

TEST(DictionaryPatterns, ExactFirstThenPatternsLastToFirst) {
  const Dictionary d = parse(
      "\".*\" { v 0; }\n"
      "\"(U|k|epsilon)\" { v 1; }\n"
      "\"(U|k)\" { v 2; }\n"
      "U { v 3; }\n");
  EXPECT_EQ(d.get<label>("U/v"), 3);
  EXPECT_EQ(d.get<label>("k/v"), 2);
  EXPECT_EQ(d.get<label>("epsilon/v"), 1);
  EXPECT_EQ(d.get<label>("omega/v"), 0);
  EXPECT_TRUE(d.lookupEntry("(U|k)").isPattern());
  EXPECT_FALSE(d.lookupEntry("U").isPattern());
  // Full match, not search.
  const Dictionary e = parse("\"a.\" 1;");
  EXPECT_TRUE(e.found("ab"));
  EXPECT_FALSE(e.found("xab"));
  EXPECT_FALSE(e.found("abc"));
}

TEST(DictionaryPrinting, ToStringParsesBackToTheSameEntries) {
  const std::string text =
      "FoamFile { version 2.0; format ascii; class dictionary; object x; }\n"
      "a 1e-5; b \"q; \\\"x\\\"\"; c (0 -9.81 0); d [0 2 -1 0 0 0 0] 1e-6;\n"
      "\"(U|k)\" { solver PCG; tol 1e-6; nested { deeper { x 3(1 2 3); } } }\n"
      "e; f div(phi,U) Gauss linear; g (a { b 1; } c); h #{ code; #};";
  const Dictionary d = parse(text);
  const std::string printed = d.toString();
  const Dictionary back = parse(printed);
  EXPECT_EQ(back.toString(), printed);
  ASSERT_EQ(back.keys(), d.keys());
  EXPECT_EQ(back.get<word>("b"), "q; \"x\"");
  EXPECT_TRUE(back.lookupEntry("(U|k)").isPattern());
  EXPECT_EQ(back.get<std::vector<label>>("k/nested/deeper/x"), (std::vector<label>{1, 2, 3}));
  for (const auto& e : d.entries()) {
    const Entry& other = back.lookupEntry(e->keyword());
    ASSERT_EQ(other.tokens().size(), e->tokens().size()) << e->keyword();
    for (std::size_t i = 0; i < e->tokens().size(); ++i) {
      EXPECT_EQ(other.tokens()[i].text, e->tokens()[i].text);
      EXPECT_EQ(other.tokens()[i].kind, e->tokens()[i].kind);
    }
  }
  EXPECT_NE(printed.find("a               1e-5;\n"), std::string::npos) << printed;
  EXPECT_NE(printed.find("    solver          PCG;\n"), std::string::npos) << printed;
}

TEST(DictionaryUsage, UnusedEntriesAreReportedOncePerKey) {
  const Dictionary d = parse(
      "FoamFile { version 2.0; }\n"
      "used 1;\n"
      "typo 2;\n"
      "model { coeff 3; unread 4; }\n"
      "untouched { a 1; b 2; }\n");
  d.get<label>("used");
  d.subDict("model").get<label>("coeff");
  const auto unused = d.unusedEntries();
  std::vector<std::string> names;
  for (const Entry* e : unused) names.push_back(e->keyword());
  EXPECT_EQ(names, (std::vector<std::string>{"typo", "unread", "untouched"}));
  testing::internal::CaptureStderr();
  d.reportUnused();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("keyword 'typo' in dictionary 'test' was not used (misspelt?)"), std::string::npos) << err;
  EXPECT_NE(err.find("keyword 'unread' in dictionary 'test/model' was not used"), std::string::npos) << err;
  EXPECT_NE(err.find("line 4"), std::string::npos) << err;
  d.markAllUsed();
  EXPECT_TRUE(d.unusedEntries().empty());
}

TEST(DictionaryUsage, ScopedLookupAndMacroSourcesCountAsUse) {
  const Dictionary d = parse("a { b { c 1; } } x 2; y $x;");
  d.get<label>("a/b/c");
  d.get<label>("y");
  EXPECT_TRUE(d.unusedEntries().empty());
  EXPECT_FALSE(parse("p 1;").lookupEntry("p").tokens().empty());
}

TEST(DictionaryBuild, AddAddDictRemoveAndCopies) {
  Dictionary d = parse("base 2;");
  d.add("x", "(1 2 3)");
  d.add("y", "$base");
  Dictionary& s = d.addDict("sub");
  s.add("z", "on");
  EXPECT_EQ(&d.addDict("sub"), &s);
  EXPECT_EQ(d.get<Vec3>("x"), Vec3(1, 2, 3));
  EXPECT_EQ(d.get<label>("y"), 2);
  EXPECT_TRUE(d.get<bool>("sub/z"));
  EXPECT_EQ(s.name(), "test/sub");
  EXPECT_EQ(s.parent(), &d);
  d.add("x", "4");
  EXPECT_EQ(d.get<label>("x"), 4);
  EXPECT_EQ(d.keys(), (std::vector<std::string>{"base", "x", "y", "sub"}));
  d.remove("sub/z");
  EXPECT_FALSE(d.found("sub/z"));
  d.remove("base");
  EXPECT_FALSE(d.found("base"));

  Dictionary copy = d;
  EXPECT_EQ(copy.subDict("sub").parent(), &copy);
  Dictionary moved = std::move(copy);
  EXPECT_EQ(moved.subDict("sub").parent(), &moved);
  EXPECT_EQ(moved.lookupEntry("x").owner(), &moved);
  EXPECT_THROW(d.add("bad", "1; 2"), FatalIOError);
}

TEST(DictionaryClosest, SuggestsNearNames) {
  const std::vector<std::string> names{"potential", "csf", "none", "deltaT"};
  EXPECT_EQ(closestMatches("potentail", names), (std::vector<std::string>{"potential"}));
  EXPECT_EQ(closestMatches("deltat", names).front(), "deltaT");
  EXPECT_TRUE(closestMatches("zzzzzz", names).empty());
}
