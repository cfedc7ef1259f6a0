#include "aerie/edl/parser.hpp"

#include <gtest/gtest.h>

#include "aerie/edl/test/test_util.hpp"

namespace aerie::edl {
namespace {

using test::read_text;

TEST(Parser, EveryNodeKind) {
  const auto r = read_text(
      "( Player id: 101 speed: -3.5e1 type: \"F-16A\" side: blue\n"
      "  pos: [ 1 2.5 -3 ] alt: ( Feet 14000 ) list: { a: 1 b } 42 )");
  ASSERT_TRUE(r.doc) << r.messages;
  ASSERT_EQ(r.doc->items.size(), 1u);
  const Node& p = *r.doc->items[0].value;
  EXPECT_EQ(p.kind, NodeKind::Form);
  EXPECT_EQ(p.text, "Player");
  ASSERT_EQ(p.slots.size(), 7u);
  EXPECT_EQ(p.slots[0].value->kind, NodeKind::Number);
  EXPECT_TRUE(p.slots[0].value->is_integer);
  EXPECT_EQ(p.slots[1].value->number, -35.0);
  EXPECT_FALSE(p.slots[1].value->is_integer);
  EXPECT_EQ(p.slots[1].value->text, "-3.5e1");
  EXPECT_EQ(p.slots[2].value->kind, NodeKind::String);
  EXPECT_EQ(p.slots[2].value->text, "F-16A");
  EXPECT_EQ(p.slots[3].value->kind, NodeKind::Identifier);
  const Node& pos = *p.slots[4].value;
  EXPECT_EQ(pos.kind, NodeKind::Vector);
  ASSERT_EQ(pos.args.size(), 3u);
  EXPECT_EQ(pos.args[1]->number, 2.5);
  EXPECT_EQ(pos.args[2]->number, -3);
  const Node& alt = *p.slots[5].value;
  EXPECT_EQ(alt.kind, NodeKind::Form);
  EXPECT_EQ(alt.text, "Feet");
  ASSERT_EQ(alt.args.size(), 1u);
  EXPECT_EQ(alt.args[0]->number, 14000);
  const Node& list = *p.slots[6].value;
  EXPECT_EQ(list.kind, NodeKind::List);
  ASSERT_EQ(list.items.size(), 2u);
  EXPECT_EQ(list.items[0].label, "a");
  EXPECT_EQ(list.items[1].label, "");
  EXPECT_EQ(list.items[1].value->text, "b");
  ASSERT_EQ(p.args.size(), 1u);
  EXPECT_EQ(p.args[0]->number, 42);
}

TEST(Parser, SlotsKeepSourceOrderAndLocations) {
  const auto r = read_text("( A\n  z: 1\n  a: 2\n)");
  ASSERT_TRUE(r.doc) << r.messages;
  const Node& a = *r.doc->items[0].value;
  ASSERT_EQ(a.slots.size(), 2u);
  EXPECT_EQ(a.slots[0].name, "z");
  EXPECT_EQ(a.slots[0].name_location.line, 2u);
  EXPECT_EQ(a.slots[0].name_location.column, 3u);
  EXPECT_EQ(a.slots[0].value->location.column, 6u);
  EXPECT_EQ(a.slots[1].name, "a");
}

TEST(Parser, FragmentOfLabelledItems) {
  const auto r = read_text("p01: ( Aircraft id: 1 )\np02: ( Aircraft id: 2 )\n( Unlabelled )");
  ASSERT_TRUE(r.doc) << r.messages;
  ASSERT_EQ(r.doc->items.size(), 3u);
  EXPECT_EQ(r.doc->items[0].label, "p01");
  EXPECT_EQ(r.doc->items[1].label, "p02");
  EXPECT_EQ(r.doc->items[1].label_location.line, 2u);
  EXPECT_EQ(r.doc->items[2].label, "");
}

TEST(Parser, CommasAreSeparators) {
  const auto r = read_text("( A v: [ 1, 2, 3 ], w: { x, y } )");
  ASSERT_TRUE(r.doc) << r.messages;
  const Node& a = *r.doc->items[0].value;
  EXPECT_EQ(a.slots[0].value->args.size(), 3u);
  EXPECT_EQ(a.slots[1].value->items.size(), 2u);
}

TEST(Parser, DeepNesting) {
  std::string text;
  for (int i = 0; i < 100; ++i) text += "( A x: { ";
  for (int i = 0; i < 100; ++i) text += "} )";
  const auto r = read_text(text);
  ASSERT_TRUE(r.doc) << r.messages;
  const Node* n = r.doc->items[0].value.get();
  int depth = 0;
  while (n->kind == NodeKind::Form && !n->slots.empty()) {
    ++depth;
    const Node& list = *n->slots[0].value;
    if (list.items.empty()) break;
    n = list.items[0].value.get();
  }
  EXPECT_EQ(depth, 100);
}

TEST(Parser, LooseColonAfterIdentifierIsALabel) {
  const auto r = read_text("( A slot : 1 )");
  ASSERT_TRUE(r.doc) << r.messages;
  ASSERT_EQ(r.doc->items[0].value->slots.size(), 1u);
  EXPECT_EQ(r.doc->items[0].value->slots[0].name, "slot");
}

TEST(Parser, EmptyInputIsAnEmptyDocument) {
  const auto r = read_text("// nothing here\n/* at all */\n");
  ASSERT_TRUE(r.doc) << r.messages;
  EXPECT_TRUE(r.doc->items.empty());
}

TEST(Parser, EmptyFormsListsAndVectors) {
  const auto r = read_text("( A l: { } v: [ ] )");
  ASSERT_TRUE(r.doc) << r.messages;
  EXPECT_TRUE(r.doc->items[0].value->slots[0].value->items.empty());
  EXPECT_TRUE(r.doc->items[0].value->slots[1].value->args.empty());
}

}  // namespace
}  // namespace aerie::edl
