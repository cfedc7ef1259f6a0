#include "aerie/edl/reader.hpp"

#include <gtest/gtest.h>

namespace aerie::edl {
namespace {

TEST(Reader, ThesisFigure10) {
  const char* text = R"(( Station
  tcPriority: 0.5
  ownship: player1
  simulation: ( Simulation
    latitude: 37.0
    longitude: -116.0
    players: {
      player1: ( Aircraft
        id: 101
        type: "F-16A"
        initAlt: ( Feet 20000 )
        side: blue
      )
    }
  )
))";
  SourceManager sources;
  Diagnostics diags;
  auto doc = read_string(text, "fig10.edl", ReadOptions{}, sources, diags);
  ASSERT_TRUE(doc) << diags.format(sources);
  ASSERT_EQ(doc->items.size(), 1u);
  const Node& station = *doc->items[0].value;
  EXPECT_EQ(station.kind, NodeKind::Form);
  EXPECT_EQ(station.text, "Station");
  ASSERT_EQ(station.slots.size(), 3u);
  EXPECT_EQ(station.slots[2].name, "simulation");
  const Node& sim = *station.slots[2].value;
  EXPECT_EQ(sim.slots[1].value->number, -116.0);
  const Node& players = *sim.slots[2].value;
  ASSERT_EQ(players.kind, NodeKind::List);
  ASSERT_EQ(players.items.size(), 1u);
  EXPECT_EQ(players.items[0].label, "player1");
  EXPECT_EQ(players.items[0].value->location.line, 8u);
  EXPECT_EQ(players.items[0].value->location.column, 16u);
}

}  // namespace
}  // namespace aerie::edl
