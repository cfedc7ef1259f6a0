// The hooks for players that stand for others (Component::build_slot, Player::expand), as a
// random swarm uses them: a template built many times at load, expanded at initialize.
#include <gtest/gtest.h>

#include <stdexcept>

#include "aerie/core/factory.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/test/test_util.hpp"

namespace aerie::core {
namespace {

class Copies final : public Player {
 public:
  static void declare_slots(SlotTable<Copies>& t) {
    t.integer("count", &Copies::count_, "copies").range(0, 100);
    t.component("template", &Copies::template_, "the player to copy");
  }
  bool build_slot(const edl::Node& /*form*/, const edl::Slot& slot, Builder& builder) override {
    if (slot.name != "template") return false;
    for (int k = 0; k < count_; ++k) {
      auto c = builder.build(*slot.value, builder.factory().find("Player"));
      if (!c) return true;
      auto* p = static_cast<Player*>(adopt(std::move(c), "template"));
      // id() and count_ are set already, wherever they stand in the form.
      ids_.push_back(id() + static_cast<std::uint32_t>(k));
      members_.push_back(p);
    }
    return true;
  }
  std::vector<Player*> expand(Simulation& /*sim*/, std::uint64_t /*seed*/) override {
    std::vector<Player*> out;
    for (std::size_t k = 0; k < members_.size(); ++k) {
      // Members are players built from the template; give each its id the way a generator
      // does, through the slot table.
      Factory::instance()
          .find_slot(*members_[k]->type(), "id")
          ->set(*members_[k], SlotValue(static_cast<std::int64_t>(ids_[k])));
      out.push_back(members_[k]);
    }
    return out;
  }

 private:
  int count_ = 0;
  Player* template_ = nullptr;
  std::vector<Player*> members_;
  std::vector<std::uint32_t> ids_;
};
const Registration<Copies, Player> kCopiesType{"TestCopies", "test generator"};

TEST(Generator, TemplateBuiltAtLoadAndExpandedAtInitialize) {
  // `id` and `count` come after the template in the source on purpose.
  auto l = testing::load_text(
      "( Simulation players: {\n"
      "  lead: ( Player id: 1 )\n"
      "  swarm: ( TestCopies template: ( Player id: 999 initAlt: 100 ) id: 10 count: 4 )\n"
      "} )");
  ASSERT_TRUE(l->station) << l->messages();
  Simulation& sim = l->sim();
  EXPECT_EQ(sim.players().size(), 2U);  // as declared
  sim.initialize(5);
  ASSERT_EQ(sim.players().size(), 5U);  // the generator replaced by its members
  const Snapshot& s = sim.snapshot();
  ASSERT_EQ(s.size(), 5U);
  EXPECT_EQ(s[0].id, 1U);
  for (std::uint32_t k = 0; k < 4; ++k) {
    EXPECT_EQ(s[1 + k].id, 10U + k);
    EXPECT_NEAR(s[1 + k].alt_m, 100.0, 1e-6);
    EXPECT_EQ(sim.players()[1 + k]->index(), 1U + k);
  }
  ManualClock clock;
  sim.step(clock);
  EXPECT_EQ(sim.snapshot().index_of(12), 3U);
}

TEST(Generator, DuplicateIdsAfterExpansionAreRefused) {
  auto l = testing::load_text(
      "( Simulation players: {\n"
      "  a: ( Player id: 11 )\n"
      "  swarm: ( TestCopies id: 10 count: 3 template: ( Player id: 1 ) )\n"
      "} )");
  ASSERT_TRUE(l->station) << l->messages();
  // Refused at the place of the generated player, with a note at the first user of the id.
  EXPECT_FALSE(l->sim().initialize(1, l->diags));
  const std::string m = l->messages();
  EXPECT_NE(m.find("test.edl:3:49: error: duplicate player id 11"), std::string::npos) << m;
  EXPECT_NE(m.find("test.edl:2:6: note: first used by 'a'"), std::string::npos) << m;
  EXPECT_FALSE(l->sim().initialized());
}

}  // namespace
}  // namespace aerie::core
