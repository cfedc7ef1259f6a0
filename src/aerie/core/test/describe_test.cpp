#include "aerie/core/describe.hpp"

#include <gtest/gtest.h>

#include "aerie/core/test/test_util.hpp"

namespace aerie::core {
namespace {

TEST(Dump, ShowsTypesSiValuesDefaultsAndOrigins) {
  auto l = testing::load_text(
      "( Station simulation: ( Simulation latitude: 45\n"
      "  players: { p1: ( Player id: 3 initAlt: ( Feet 1000 ) systems: { r: ( System ) } ) } ) )");
  ASSERT_TRUE(l->station) << l->messages();
  const std::string d = dump_tree(*l->station, Factory::instance());
  EXPECT_NE(d.find("Station  [test.edl:1:1]"), std::string::npos) << d;
  EXPECT_NE(d.find("simulation: Simulation  [test.edl:1:23]"), std::string::npos) << d;
  EXPECT_NE(d.find("latitude = 0.7853981633974483 rad\n"), std::string::npos) << d;
  EXPECT_NE(d.find("frameRate = 50 Hz  (default)"), std::string::npos) << d;
  EXPECT_NE(d.find("p1: Player  [test.edl:2:18]"), std::string::npos) << d;
  EXPECT_NE(d.find("initAlt = 304.8 m\n"), std::string::npos) << d;
  EXPECT_NE(d.find("side = blue  (default)"), std::string::npos) << d;
  EXPECT_NE(d.find("r: System"), std::string::npos) << d;
  EXPECT_NE(d.find("ioHandlers: (none)"), std::string::npos) << d;
}

TEST(TypesMarkdown, ListsEveryTypeAndSlotWithUnitsAndDefaults) {
  const std::string md = types_markdown(Factory::instance());
  EXPECT_NE(md.find("## Player\n"), std::string::npos);
  EXPECT_NE(md.find("## Simulation\n"), std::string::npos);
  EXPECT_NE(md.find("| `frameRate` | frequency | Hz | 50 Hz | [1, 10000] |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| `id` | integer |  | required | [1, 65535] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `initHeading` | angle | rad (bare number: Degrees) | 0 rad |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| distance | m | `Meters`, `Feet`, `NauticalMiles`, `Kilometers` |"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace aerie::core
