#include "aerie/core/factory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "aerie/base/units.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/test/test_util.hpp"

namespace aerie::core {
namespace {

using testing::load_text;

// A player type with one slot of every kind, registered the way every type is.
class KitchenSink final : public Player {
 public:
  static void declare_slots(SlotTable<KitchenSink>& t) {
    t.distance("range", &KitchenSink::range_m, "a distance").range(0, 1e6);
    t.time("period", &KitchenSink::period_s, "a time");
    t.speed("cruise", &KitchenSink::cruise_mps, "a speed");
    t.frequency("rate", &KitchenSink::rate_hz, "a frequency").range(0.01, 1000);
    t.number("gain", &KitchenSink::gain, "a number");
    t.integer("count", &KitchenSink::count, "an integer").range(0, 10);
    t.boolean("armed", &KitchenSink::armed, "a bool");
    t.string("call", &KitchenSink::call, "a string");
    t.identifier("mode", &KitchenSink::mode, {{"loiter", 1}, {"route", 2}}, "a name");
    t.vector("weights", &KitchenSink::weights, "three numbers").size(3);
    t.component("sensor", &KitchenSink::sensor, "one system");
    t.integer("big", &KitchenSink::big, "a 64-bit integer, no range of its own");
    t.angle("tilt", &KitchenSink::tilt_rad, "an angle (bare number SI)");
  }
  double range_m = 0, period_s = 0, cruise_mps = 0, rate_hz = 1, gain = 0, tilt_rad = 0;
  int count = 0;
  std::int64_t big = 0;
  bool armed = false;
  std::string call;
  int mode = 0;
  std::vector<double> weights;
  System* sensor = nullptr;
};
const Registration<KitchenSink, Player> kSinkType{"KitchenSink", "test type"};

std::string wrap(const std::string& player_body) {
  return "( Simulation\n  players: {\n    p1: ( KitchenSink id: 1\n" + player_body +
         "\n    )\n  }\n)\n";
}

KitchenSink& sink(const testing::Loaded& l) {
  return static_cast<KitchenSink&>(*l.sim().players().at(0));
}

TEST(Factory, RegistrationAndInheritance) {
  const Factory& f = Factory::instance();
  const TypeInfo* t = f.find("KitchenSink");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(f.base_of(*t), f.find("Player"));
  EXPECT_TRUE(f.is_a(*t, f.find("Player")));
  EXPECT_FALSE(f.is_a(*f.find("Player"), t));
  // Player's slots are inherited, own slots found first.
  ASSERT_NE(f.find_slot(*t, "initAlt"), nullptr);
  ASSERT_NE(f.find_slot(*t, "range"), nullptr);
  EXPECT_EQ(f.find_slot(*f.find("Player"), "range"), nullptr);
  const auto all = f.all_slots(*t);
  EXPECT_EQ(all.front()->name, "id");  // base slots first
  EXPECT_EQ(all.back()->name, "tilt");
  for (const char* name : {"Station", "Simulation", "Player", "System"}) {
    EXPECT_NE(f.find(name), nullptr) << name;
  }
}

TEST(Factory, EveryKindAndEveryUnitConverts) {
  struct Case {
    std::string slot_text;
    double KitchenSink::*member;
    double expected;
  };
  const std::vector<Case> cases = {
      {"range: 12.5", &KitchenSink::range_m, 12.5},
      {"range: ( Meters 3 )", &KitchenSink::range_m, 3.0},
      {"range: ( Feet 1000 )", &KitchenSink::range_m, 304.8},
      {"range: ( NauticalMiles 2 )", &KitchenSink::range_m, 3704.0},
      {"range: ( Kilometers 1.5 )", &KitchenSink::range_m, 1500.0},
      {"tilt: ( Degrees 90 )", &KitchenSink::tilt_rad, units::kPi / 2},
      {"tilt: ( Radians 0.25 )", &KitchenSink::tilt_rad, 0.25},
      {"tilt: 0.5", &KitchenSink::tilt_rad, 0.5},
      {"period: ( Seconds 4 )", &KitchenSink::period_s, 4.0},
      {"period: ( MilliSeconds 20 )", &KitchenSink::period_s, 0.02},
      {"period: ( Minutes 2 )", &KitchenSink::period_s, 120.0},
      {"period: ( Hours 1.5 )", &KitchenSink::period_s, 5400.0},
      {"cruise: ( MetersPerSecond 20 )", &KitchenSink::cruise_mps, 20.0},
      {"cruise: ( Knots 100 )", &KitchenSink::cruise_mps, 100 * 1852.0 / 3600.0},
      {"cruise: ( FeetPerSecond 10 )", &KitchenSink::cruise_mps, 3.048},
      {"rate: ( Hertz 0.2 )", &KitchenSink::rate_hz, 0.2},
      {"rate: 5", &KitchenSink::rate_hz, 5.0},
      {"gain: -3.25", &KitchenSink::gain, -3.25},
  };
  for (const auto& c : cases) {
    auto l = load_text(wrap(c.slot_text));
    ASSERT_TRUE(l->station) << c.slot_text << "\n" << l->messages();
    EXPECT_NEAR(sink(*l).*(c.member), c.expected, 1e-12 * std::max(1.0, c.expected)) << c.slot_text;
  }
  auto l = load_text(wrap(R"(count: 7 armed: true call: "Alpha 1" mode: route
                             weights: [ 1 2.5 -3 ] sensor: ( System ) side: red type: "Rascal")"));
  ASSERT_TRUE(l->station) << l->messages();
  const KitchenSink& s = sink(*l);
  EXPECT_EQ(s.count, 7);
  EXPECT_TRUE(s.armed);
  EXPECT_EQ(s.call, "Alpha 1");
  EXPECT_EQ(s.mode, 2);
  EXPECT_EQ(s.weights, (std::vector<double>{1, 2.5, -3}));
  ASSERT_NE(s.sensor, nullptr);
  EXPECT_EQ(s.sensor->parent(), &s);
  EXPECT_EQ(s.side(), Side::Red);
  EXPECT_EQ(s.player_type(), "Rascal");
}

TEST(Factory, PlayerSlotsFollowOpenEaaglesUnits) {
  auto l =
      load_text(R"(( Station simulation: ( Simulation latitude: 39.0084648 longitude: -104.8887177
    frameRate: ( Hertz 60 ) numTcThreads: 2 numBgThreads: 1
    players: { p1: ( Player id: 101 initXPos: ( NauticalMiles 1 ) initYPos: ( Feet 100 )
      initAlt: ( Feet 14000 ) initHeading: 90 initVelocity: ( Knots 50 ) side: blue ) } ) ))");
  ASSERT_TRUE(l->station) << l->messages();
  const Simulation& sim = l->sim();
  EXPECT_NEAR(sim.ref_latitude_rad(), units::deg_to_rad(39.0084648), 1e-15);
  EXPECT_NEAR(sim.ref_longitude_rad(), units::deg_to_rad(-104.8887177), 1e-15);
  EXPECT_EQ(sim.frame_rate_hz(), 60.0);
  EXPECT_EQ(sim.tc_threads(), 2U);
  EXPECT_EQ(sim.bg_threads(), 1U);
  const Player& p = *sim.players().at(0);
  EXPECT_EQ(p.id(), 101U);
  EXPECT_DOUBLE_EQ(p.init_north_m(), 1852.0);
  EXPECT_DOUBLE_EQ(p.init_east_m(), 30.48);
  EXPECT_DOUBLE_EQ(p.init_alt_m(), 14000 * 0.3048);
  EXPECT_DOUBLE_EQ(p.init_heading_rad(), units::kPi / 2);  // bare heading: degrees
  EXPECT_DOUBLE_EQ(p.init_velocity_mps(), 50 * 1852.0 / 3600.0);
  EXPECT_EQ(p.label(), "p1");
}

TEST(Factory, DefaultsAreOpenEaaglesDefaults) {
  auto l = load_text("( Simulation )");
  ASSERT_TRUE(l->station) << l->messages();
  EXPECT_EQ(l->sim().frame_rate_hz(), 50.0);
  EXPECT_EQ(l->sim().tc_threads(), 1U);
  EXPECT_EQ(l->sim().bg_threads(), 0U);
  EXPECT_TRUE(l->sim().players().empty());
}

// One error case: the text, and the exact "file:line:col: error: message" expected.
void expect_error(const std::string& text, const std::string& expected) {
  auto l = load_text(text);
  EXPECT_FALSE(l->station) << text;
  EXPECT_NE(l->messages().find(expected), std::string::npos)
      << "expected: " << expected << "\ngot:\n"
      << l->messages();
}

TEST(FactoryErrors, UnknownTypeSuggestsClosest) {
  expect_error("( Simulation\n  players: { p1: ( Playr id: 1 ) }\n)\n",
               "test.edl:2:18: error: unknown type 'Playr'; did you mean 'Player'?");
}

TEST(FactoryErrors, UnknownSlotSuggestsClosest) {
  expect_error("( Simulation\n  players: { p1: ( Player id: 1\n    initAltt: 3 ) }\n)\n",
               "test.edl:3:5: error: unknown slot 'initAltt' in Player; did you mean 'initAlt'");
}

TEST(FactoryErrors, StringWhereDistanceExpected) {
  expect_error(wrap("      range: \"far\""),
               "test.edl:4:14: error: wrong value type for slot 'range': expected a distance "
               "(a number or Meters, Feet, NauticalMiles, Kilometers), got the string \"far\"");
}

TEST(FactoryErrors, SpeedUnitForAnAngle) {
  expect_error(wrap("      initHeading: ( Knots 3 )"),
               "test.edl:4:20: error: wrong value type for slot 'initHeading': expected a angle "
               "(a number or Degrees, Radians), got a speed ( Knots ... )");
}

TEST(FactoryErrors, MisspelledUnit) {
  expect_error(wrap("      range: ( Fet 3 )"),
               "test.edl:4:14: error: wrong value type for slot "
               "'range': expected a distance");
  expect_error(wrap("      range: ( Fet 3 )"), "got unknown unit 'Fet'; did you mean 'Feet'?");
}

TEST(FactoryErrors, ValueOutOfRange) {
  expect_error(wrap("      count: 11"),
               "test.edl:4:14: error: value out of range for slot 'count': 11 is not [0, 10]");
  expect_error("( Simulation frameRate: 0 )",
               "test.edl:1:25: error: value out of range for slot 'frameRate': 0 Hz is not "
               "[1, 10000] Hz");
}

TEST(FactoryErrors, WrongKindsOfValues) {
  expect_error(wrap("      count: 2.5"),
               "test.edl:4:14: error: wrong value type for slot 'count' "
               "of KitchenSink: expected an integer");
  expect_error(wrap("      armed: 1"), "expected true or false");
  expect_error(wrap("      mode: circle"),
               "test.edl:4:13: error: 'circle' is not a valid value for slot 'mode' (one of "
               "loiter, route)");
  expect_error(wrap("      side: blu"), "did you mean 'blue'?");
  expect_error(wrap("      weights: [ 1 2 ]"), "slot 'weights' needs 3 numbers, got 2");
  expect_error(wrap("      sensor: ( Simulation )"),
               "test.edl:4:15: error: type 'Simulation' is not a System");
  expect_error(wrap("      call: alpha"), "expected a string, got the name 'alpha'");
}

TEST(FactoryErrors, NumberOutOfRangeInEverySlotKind) {
  const std::string digits400 = "1" + std::string(400, '0');
  auto l =
      load_text(wrap("      range: 1e309\n"
                     "      period: ( Seconds 1e309 )\n"
                     "      cruise: -1e999\n"
                     "      rate: ( Hertz 1e400 )\n"
                     "      gain: 1e309\n"
                     "      count: " +
                     digits400 +
                     "\n"
                     "      tilt: ( Degrees 1e309 )\n"
                     "      weights: [ 1 1e309 2 ]\n"
                     "      big: 0x" +
                     std::string(300, 'F')));
  EXPECT_FALSE(l->station);
  const std::string m = l->messages();
  for (const char* where : {"test.edl:4:14: error: number out of range: 1e309 ",
                            "test.edl:5:25: error: number out of range: 1e309 ",
                            "test.edl:6:15: error: number out of range: -1e999 ",
                            "test.edl:7:21: error: number out of range: 1e400 ",
                            "test.edl:8:13: error: number out of range: 1e309 ",
                            "test.edl:9:14: error: number out of range: 1000000000",
                            "test.edl:10:23: error: number out of range: 1e309 ",
                            "test.edl:11:20: error: number out of range: 1e309 ",
                            "test.edl:12:12: error: number out of range: 0xFFFFFFFF"}) {
    EXPECT_NE(m.find(where), std::string::npos) << where << "\n" << m;
  }
  EXPECT_EQ(l->diags.error_count(), 9U) << m;  // once each, at the literal
  expect_error("( Simulation frameRate: 1e309 )",
               "test.edl:1:25: error: number out of range: 1e309 (the largest magnitude a number "
               "may have is about 1.8e308)");
}

TEST(FactoryErrors, IntegerSlotsReadWholeNumbersExactlyOrNotAtAll) {
  auto l = load_text(wrap("      big: -9007199254740992"));
  ASSERT_TRUE(l->station) << l->messages();
  EXPECT_EQ(sink(*l).big, -9007199254740992);
  expect_error(wrap("      big: 9223372036854775807"),
               "test.edl:4:12: error: value out of range for slot 'big': 9223372036854775807 is "
               "beyond 2^53 (9007199254740992), the largest whole number a slot reads exactly");
  expect_error(wrap("      big: 99999999999999999999"),
               "test.edl:4:12: error: value out of range for slot 'big': 1e+20 is not "
               "[-9223372036854775808, 9223372036854775808]");
  expect_error("( Simulation players: { p: ( Player id: 99999999999999999999 ) } )",
               "test.edl:1:41: error: value out of range for slot 'id': 1e+20 is not [1, 65535]");
}

TEST(FactoryErrors, ABadValueOfARequiredSlotIsNotAlsoMissing) {
  auto l = load_text("( Simulation players: { p: ( Player id: 0 ) } )");
  EXPECT_FALSE(l->station);
  EXPECT_EQ(l->diags.error_count(), 1U) << l->messages();
  EXPECT_EQ(l->messages(),
            "test.edl:1:41: error: value out of range for slot 'id': 0 is not [1, 65535]\n");
}

TEST(FactoryErrors, ErrorLimitStopsTheBuild) {
  std::string text = "( Simulation players: {\n";
  for (int i = 0; i < 2000; ++i) text += "  ( Player id: 1 tyep: 1 )\n";
  text += "} )\n";
  auto l = load_text(text);
  EXPECT_FALSE(l->station);
  EXPECT_EQ(l->diags.error_count(), 50U);
  const auto& all = l->diags.all();
  ASSERT_EQ(all.size(), 51U);
  EXPECT_EQ(all[49].location.line, 51U);  // the 50th player
  EXPECT_EQ(all[50].severity, edl::Severity::Note);
  EXPECT_EQ(all[50].message, "too many errors; stopping here");
  EXPECT_EQ(l->diags.suppressed_errors(), 0U);  // stopped, so nothing more was found
}

TEST(FactoryErrors, MessagesQuoteAtMostEightyBytesOfTheText) {
  const std::string big(1 << 20, 'Z');
  const std::string clipped = std::string(77, 'Z') + "...";
  auto l = load_text(wrap("      " + big + ": 1\n      count: \"" + big + "\"\n      mode: " + big +
                          "\n      range: ( " + big + " 3 )\n      sensor: ( " + big + " )"));
  EXPECT_FALSE(l->station);
  const std::string m = l->messages();
  EXPECT_LT(m.size(), 2000U) << m.substr(0, 2000);
  for (const std::string& expected : {
           "test.edl:4:7: error: unknown slot '" + clipped + "' in KitchenSink",
           "test.edl:5:14: error: wrong value type for slot 'count' of KitchenSink: expected an "
           "integer, got the string \"" +
               clipped + "\"",
           "test.edl:6:13: error: '" + clipped + "' is not a valid value for slot 'mode'",
           "got unknown unit '" + clipped + "'",
           "test.edl:8:15: error: unknown type '" + clipped + "'",
       }) {
    EXPECT_NE(m.find(expected), std::string::npos) << expected.substr(0, 200) << "\n" << m;
  }
}

TEST(FactoryErrors, DuplicatePlayerIdWithBothPlaces) {
  auto l =
      load_text("( Simulation players: {\n  a: ( Player id: 7 )\n  b: ( Player id: 7 )\n} )\n");
  EXPECT_FALSE(l->station);
  const std::string m = l->messages();
  EXPECT_NE(m.find("test.edl:3:6: error: duplicate player id 7 ('b')"), std::string::npos) << m;
  EXPECT_NE(m.find("test.edl:2:6: note: first used by 'a'"), std::string::npos) << m;
}

TEST(FactoryErrors, MissingRequiredSlot) {
  expect_error("( Simulation players: { a: ( Player initAlt: 3 ) } )",
               "test.edl:1:28: error: missing required slot 'id' in Player");
  expect_error("( Station )", "test.edl:1:1: error: missing required slot 'simulation' in Station");
}

TEST(FactoryErrors, PositionGivenTwoWays) {
  expect_error(
      "( Simulation players: { a: ( Player id: 1 initXPos: 3 initLatitude: 1 "
      "initLongitude: 2 ) } )",
      "give either initXPos/initYPos or initLatitude/initLongitude, not both");
}

TEST(FactoryErrors, AllProblemsOfAFileInOneRun) {
  auto l = load_text(
      "( Simulation\n"
      "  frameRate: -5\n"
      "  players: {\n"
      "    a: ( Player id: 1 initAlt: \"high\" )\n"
      "    b: ( Plyer id: 2 )\n"
      "    c: ( Player id: 1 speed: 3 )\n"
      "  }\n"
      ")\n");
  EXPECT_FALSE(l->station);
  EXPECT_EQ(l->diags.error_count(), 5U) << l->messages();
  const std::string m = l->messages();
  for (const char* where :
       {"test.edl:2:14:", "test.edl:4:32:", "test.edl:5:8:", "test.edl:6:23:", "test.edl:6:8:"}) {
    EXPECT_NE(m.find(where), std::string::npos) << where << "\n" << m;
  }
}

TEST(FactoryErrors, ReportsTheIncludeChain) {
  const auto dir = std::filesystem::temp_directory_path() / "aerie_core_factory_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "players.epp") << "a: ( Player id: 1 )\nb: ( Player id: 2 bogus: 1 )\n";
    std::ofstream(dir / "main.edl")
        << "( Simulation\n  players: {\n#include \"players.epp\"\n  }\n)\n";
  }
  testing::Loaded l;
  l.station = load_scenario(dir / "main.edl", {}, l.sources, l.diags);
  EXPECT_FALSE(l.station);
  const std::string m = l.messages();
  EXPECT_NE(m.find("players.epp:2:19: error: unknown slot 'bogus' in Player"), std::string::npos)
      << m;
  EXPECT_NE(m.find("included from"), std::string::npos) << m;
  EXPECT_NE(m.find("main.edl:3"), std::string::npos) << m;
  std::filesystem::remove_all(dir);
}

TEST(Factory, BareSimulationGetsAStation) {
  auto l = load_text("( Simulation )");
  ASSERT_TRUE(l->station);
  EXPECT_EQ(l->station->simulation()->parent(), l->station.get());
  EXPECT_EQ(l->station->simulation()->station(), l->station.get());
  expect_error("( Player id: 1 )", "the top-level form must be a Station or a Simulation");
}

}  // namespace
}  // namespace aerie::core
