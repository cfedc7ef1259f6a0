#include "aerie/core/component.hpp"

#include <gtest/gtest.h>

#include "aerie/base/units.hpp"

#include "aerie/core/factory.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/test/test_util.hpp"

namespace aerie::core {
namespace {

TEST(Tree, ParentsChildrenLabelsAndOrigins) {
  auto l = testing::load_text(
      "( Station\n"
      "  simulation: ( Simulation\n"
      "    players: {\n"
      "      alpha: ( Player id: 1 systems: { radio: ( System ) ( System ) } )\n"
      "      bravo: ( Player id: 2 )\n"
      "    }\n"
      "  )\n"
      ")\n");
  ASSERT_TRUE(l->station) << l->messages();
  Station& st = *l->station;
  Simulation& sim = *st.simulation();
  EXPECT_EQ(st.parent(), nullptr);
  EXPECT_EQ(sim.parent(), &st);
  EXPECT_EQ(sim.slot_name(), "simulation");
  EXPECT_EQ(sim.type_name(), "Simulation");
  EXPECT_EQ(sim.origin(), "test.edl:2:15");
  ASSERT_EQ(sim.players().size(), 2U);
  Player& alpha = *sim.players()[0];
  EXPECT_EQ(alpha.label(), "alpha");
  EXPECT_EQ(alpha.slot_name(), "players");
  EXPECT_EQ(alpha.parent(), &sim);
  EXPECT_EQ(alpha.root(), &st);
  EXPECT_EQ(alpha.location().line, 4U);
  EXPECT_EQ(alpha.location().column, 14U);
  ASSERT_EQ(alpha.children().size(), 2U);
  EXPECT_EQ(alpha.children()[0]->label(), "radio");
  EXPECT_EQ(alpha.children()[1]->label(), "");
  EXPECT_TRUE(alpha.slot_given("id"));
  EXPECT_FALSE(alpha.slot_given("initAlt"));
  EXPECT_EQ(find_ancestor<Station>(alpha.children()[0].get()), &st);
}

TEST(Tree, SystemsReachOwnerSimulationAndStation) {
  auto l = testing::load_text(
      "( Station simulation: ( Simulation players: {\n"
      "  a: ( Player id: 1 systems: { s1: ( System ) s2: ( System ) } ) } ) )");
  ASSERT_TRUE(l->station) << l->messages();
  Simulation& sim = l->sim();
  Player& a = *sim.players()[0];
  auto* s1 = dynamic_cast<System*>(a.children()[0].get());
  ASSERT_NE(s1, nullptr);
  EXPECT_EQ(s1->owner(), nullptr);  // linked when the simulation is initialised
  sim.initialize(1);
  EXPECT_EQ(s1->owner(), &a);
  EXPECT_EQ(s1->simulation(), &sim);
  EXPECT_EQ(s1->station(), l->station.get());
  EXPECT_EQ(a.simulation(), &sim);
  EXPECT_EQ(a.station(), l->station.get());
  EXPECT_EQ(a.systems().size(), 2U);
}

TEST(Tree, PlayersStartWhereTheyAreTold) {
  auto l = testing::load_text(
      "( Simulation latitude: 39 longitude: -105 players: {\n"
      "  a: ( Player id: 1 initXPos: 1000 initYPos: -500 initAlt: 100 initHeading: 90 "
      "initVelocity: 20 )\n"
      "  b: ( Player id: 2 initLatitude: 39.01 initLongitude: -105 initAlt: 50 ) } )");
  ASSERT_TRUE(l->station) << l->messages();
  Simulation& sim = l->sim();
  sim.initialize(0);
  const Snapshot& s0 = sim.snapshot();
  ASSERT_EQ(s0.size(), 2U);
  // initXPos/initYPos place the point on the ellipsoid; 100 m straight up from there is a
  // centimetre off the tangent plane's vertical at 1 km.
  EXPECT_NEAR(s0[0].pos_ned_m.x, 1000.0, 0.02);
  EXPECT_NEAR(s0[0].pos_ned_m.y, -500.0, 0.01);
  EXPECT_NEAR(s0[0].alt_m, 100.0, 1e-6);
  EXPECT_NEAR(s0[0].vel_ned_mps.y, 20.0, 1e-12);
  EXPECT_NEAR(s0[0].vel_ned_mps.x, 0.0, 1e-12);
  EXPECT_NEAR(s0[1].lat_rad, 39.01 * units::kDegToRad, 1e-15);
  EXPECT_NEAR(s0[1].pos_ned_m.x, 0.01 * 111030.0, 15.0);  // ~1110 m north
  EXPECT_EQ(s0.index_of(2), 1U);
  EXPECT_EQ(s0.index_of(3), Snapshot::npos);
  EXPECT_EQ(s0.find(1)->id, 1U);
  // One second of constant-velocity flight east.
  const Vec3 start = s0[0].pos_ned_m;
  ManualClock clock;
  for (int i = 0; i < 50; ++i) sim.step(clock);
  EXPECT_EQ(sim.frame(), 50U);
  EXPECT_DOUBLE_EQ(sim.time_s(), 1.0);
  EXPECT_NEAR(sim.snapshot()[0].pos_ned_m.y - start.y, 20.0, 1e-9);
  EXPECT_NEAR(sim.snapshot()[0].time_s, 1.0, 1e-15);
}

// The tree and origin members live in a block behind a pointer (component.hpp): a component
// built in code, adopted and given an origin still reports all of them, each its own.
TEST(Tree, ColdMembersAreKeptPerComponent) {
  Component parent;
  auto* a = parent.adopt(std::make_unique<System>(), "systems", "radio");
  auto* b = parent.adopt(std::make_unique<System>(), "systems");
  a->set_origin(nullptr, edl::Location{3, 7, 11}, "x.edl:7:11", "/scenarios/x");
  a->note_slot_given("rate");
  EXPECT_EQ(a->label(), "radio");
  EXPECT_EQ(a->slot_name(), "systems");
  EXPECT_EQ(a->origin(), "x.edl:7:11");
  EXPECT_EQ(a->location().file_id, 3U);
  EXPECT_EQ(a->location().line, 7U);
  EXPECT_EQ(a->location().column, 11U);
  EXPECT_EQ(a->source_dir(), std::filesystem::path("/scenarios/x"));
  EXPECT_TRUE(a->slot_given("rate"));
  EXPECT_EQ(a->type_name(), "(unregistered)");
  // The sibling shares none of it.
  EXPECT_EQ(b->label(), "");
  EXPECT_EQ(b->origin(), "");
  EXPECT_EQ(b->location().line, 0U);
  EXPECT_TRUE(b->source_dir().empty());
  EXPECT_FALSE(b->slot_given("rate"));
  ASSERT_EQ(parent.children().size(), 2U);
  EXPECT_EQ(parent.children()[0].get(), a);
  EXPECT_EQ(a->parent(), &parent);
  EXPECT_TRUE(a->children().empty());
  // What every derived class's hot members come after: the vptr, parent, type and the block.
  EXPECT_LE(sizeof(Component), 4 * sizeof(void*));
}

}  // namespace
}  // namespace aerie::core
