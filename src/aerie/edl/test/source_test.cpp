#include "aerie/edl/source.hpp"

#include <gtest/gtest.h>

namespace aerie::edl {
namespace {

TEST(Diagnostics, FormatsOneLinePerProblemWithTheIncludeChain) {
  SourceManager sources;
  const std::uint32_t root = sources.add({"main.epp", "", Location{}});
  const std::uint32_t mid = sources.add({"players/all.epp", "", Location{root, 12, 5}});
  const std::uint32_t leaf = sources.add({"players/p01.epp", "", Location{mid, 3, 1}});
  Diagnostics diags;
  diags.error(Location{leaf, 7, 9}, "unknown slot 'tyep'");
  diags.note(Location{leaf, 7, 9}, "did you mean 'type'?");
  diags.warning(Location{root, 1, 1}, "something odd");
  diags.error(Location{}, "cannot open 'x.edl'");
  EXPECT_EQ(diags.format(sources),
            "players/p01.epp:7:9: error: unknown slot 'tyep'\n"
            "  included from players/all.epp:3:1\n"
            "  included from main.epp:12:5\n"
            "players/p01.epp:7:9: note: did you mean 'type'?\n"
            "  included from players/all.epp:3:1\n"
            "  included from main.epp:12:5\n"
            "main.epp:1:1: warning: something odd\n"
            "error: cannot open 'x.edl'\n");
  EXPECT_EQ(diags.error_count(), 2u);
  EXPECT_TRUE(diags.has_errors());
}

TEST(Diagnostics, RepeatsAreDropped) {
  Diagnostics diags;
  for (int i = 0; i < 3; ++i) diags.error(Location{0, 2, 3}, "same");
  diags.error(Location{0, 2, 4}, "same");  // another place: another problem
  EXPECT_EQ(diags.all().size(), 2u);
  EXPECT_EQ(diags.error_count(), 2u);
}

TEST(Diagnostics, PastTheErrorLimitMessagesAreCountedInOneLine) {
  SourceManager sources;
  sources.add({"a.edl", "", Location{}});
  Diagnostics diags;
  EXPECT_EQ(diags.error_limit(), kDefaultMaxErrors);
  diags.set_error_limit(2);
  diags.error(Location{0, 1, 1}, "one");
  EXPECT_FALSE(diags.at_error_limit());
  diags.error(Location{0, 2, 1}, "two");
  diags.note(Location{0, 2, 1}, "about two");  // still shown: it explains a shown error
  EXPECT_TRUE(diags.at_error_limit());
  diags.error(Location{0, 3, 1}, "three");
  diags.note(Location{0, 3, 1}, "about three");
  diags.warning(Location{0, 4, 1}, "four");
  diags.error(Location{0, 5, 1}, "five");
  EXPECT_EQ(diags.error_count(), 4u);  // every error counts, shown or not
  EXPECT_TRUE(diags.has_errors());
  EXPECT_EQ(diags.all().size(), 3u);
  EXPECT_EQ(diags.suppressed_errors(), 2u);
  EXPECT_EQ(diags.suppressed_warnings(), 1u);
  EXPECT_EQ(diags.format(sources),
            "a.edl:1:1: error: one\n"
            "a.edl:2:1: error: two\n"
            "a.edl:2:1: note: about two\n"
            "note: 2 more error(s) and 1 warning(s) not shown (at most 2 errors are reported)\n");
}

TEST(Diagnostics, NoErrorLimitWhenZero) {
  Diagnostics diags;
  diags.set_error_limit(0);
  for (int i = 0; i < 200; ++i) diags.error(Location{0, 1, static_cast<std::uint32_t>(i + 1)}, "x");
  EXPECT_FALSE(diags.at_error_limit());
  EXPECT_EQ(diags.all().size(), 200u);
}

TEST(Clip, ShortTextIsKeptLongTextIsCutWithAnEllipsis) {
  EXPECT_EQ(clip("type"), "type");
  EXPECT_EQ(clip(std::string(80, 'x')), std::string(80, 'x'));
  EXPECT_EQ(clip(std::string(81, 'x')), std::string(77, 'x') + "...");
  EXPECT_EQ(clip(std::string(50u << 20, 'x')).size(), 80u);
  // Never half a UTF-8 sequence: "é" is two bytes, and the cut falls between them.
  std::string accents = std::string(76, 'a') + "\xC3\xA9\xC3\xA9\xC3\xA9";
  EXPECT_EQ(clip(accents), std::string(76, 'a') + "...");
  EXPECT_EQ(clip("abcdef", 5), "ab...");
}

TEST(Diagnostics, MalformedLocationsDoNotCrash) {
  SourceManager sources;
  sources.add({"a.edl", "", Location{5, 1, 1}});  // included_from names a file that is not there
  Diagnostics diags;
  diags.error(Location{0, 1, 1}, "x");
  diags.error(Location{99, 1, 1}, "y");
  const std::string text = diags.format(sources);
  EXPECT_NE(text.find("a.edl:1:1: error: x\n"), std::string::npos) << text;
  EXPECT_NE(text.find("<unknown>:1:1: error: y\n"), std::string::npos) << text;
}

TEST(SourceManager, FormatLocation) {
  SourceManager sources;
  sources.add({"a.edl", "", Location{}});
  EXPECT_EQ(sources.format_location(Location{0, 3, 14}), "a.edl:3:14");
  EXPECT_EQ(sources.format_location(Location{0, 0, 0}), "a.edl");
}

TEST(ClosestNames, RanksByEditDistanceIgnoringCase) {
  const std::vector<std::string> known = {"type",     "side",     "initAlt", "initHeading",
                                          "initXPos", "initYPos", "id"};
  EXPECT_EQ(closest_names("tyep", known), std::vector<std::string>{"type"});  // transposition
  EXPECT_EQ(closest_names("initalt", known), std::vector<std::string>{"initAlt"});
  EXPECT_EQ(closest_names("initZPos", known), (std::vector<std::string>{"initXPos", "initYPos"}));
  EXPECT_TRUE(closest_names("frobnicate", known).empty());
  EXPECT_EQ(closest_names("initXPos", known, 1), std::vector<std::string>{"initXPos"});
  EXPECT_TRUE(closest_names("x", {}).empty());
}

TEST(ClosestNames, HugeNamesGetAndGiveNoHintsQuickly) {
  const std::string huge(50u << 20, 't');
  const std::vector<std::string> known = {"type", huge};
  EXPECT_TRUE(closest_names(huge, known).empty());
  EXPECT_EQ(closest_names("tyep", known), std::vector<std::string>{"type"});
}

TEST(DidYouMean, FormatsTheHintsAsMessagesEndWithThem) {
  const std::vector<std::string> known = {"initXPos", "initYPos", "type"};
  EXPECT_EQ(did_you_mean("tyep", known), "; did you mean 'type'?");
  EXPECT_EQ(did_you_mean("initZPos", known), "; did you mean 'initXPos' or 'initYPos'?");
  EXPECT_EQ(did_you_mean("frobnicate", known), "");
}

}  // namespace
}  // namespace aerie::edl
