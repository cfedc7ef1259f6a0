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

}  // namespace
}  // namespace aerie::edl
