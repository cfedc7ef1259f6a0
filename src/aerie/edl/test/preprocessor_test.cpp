// Preprocessor behaviour seen through read_string/read_file: every directive, macros with
// arguments, nesting, and the locations tokens keep through includes and macros.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "aerie/edl/preprocessor.hpp"
#include "aerie/edl/test/test_util.hpp"

namespace aerie::edl {
namespace {

using test::read_path;
using test::read_text;
using test::TempDir;

// The single top-level form of a successful read.
const Node& root(const test::ReadResult& r) {
  EXPECT_TRUE(r.doc) << r.messages;
  static const Node empty;
  if (!r.doc || r.doc->items.empty()) return empty;
  return *r.doc->items[0].value;
}

const Node* slot(const Node& form, std::string_view name) {
  for (const Slot& s : form.slots) {
    if (s.name == name) return s.value.get();
  }
  return nullptr;
}

TEST(Preprocessor, ObjectLikeMacro) {
  const auto r = read_text("#define ALT 5000\n#define NAME \"F-16A\"\n( A alt: ALT type: NAME )");
  const Node& a = root(r);
  ASSERT_NE(slot(a, "alt"), nullptr);
  EXPECT_EQ(slot(a, "alt")->number, 5000);
  EXPECT_EQ(slot(a, "type")->text, "F-16A");
}

TEST(Preprocessor, MacroBodyCanHoldFormsAndContinuationLines) {
  const auto r =
      read_text("#define PILOT  \\\n  ( Autopilot  \\\n    hold: true )\n( P pilot: PILOT )");
  const Node* pilot = slot(root(r), "pilot");
  ASSERT_NE(pilot, nullptr);
  EXPECT_EQ(pilot->kind, NodeKind::Form);
  EXPECT_EQ(pilot->text, "Autopilot");
  EXPECT_EQ(slot(*pilot, "hold")->text, "true");
}

TEST(Preprocessor, FunctionLikeMacroWithArguments) {
  const auto r = read_text(
      "#define MISSILE(ID, TYPE) ( Missile id: ID type: TYPE )\n"
      "( S stores: { 1: MISSILE(201, \"AIM-120C\") 2: MISSILE( 202 , \"AIM-9\" ) } )");
  const Node* stores = slot(root(r), "stores");
  ASSERT_NE(stores, nullptr);
  ASSERT_EQ(stores->items.size(), 2u);
  EXPECT_EQ(stores->items[0].label, "1");
  EXPECT_EQ(slot(*stores->items[0].value, "id")->number, 201);
  EXPECT_EQ(slot(*stores->items[1].value, "id")->number, 202);
  EXPECT_EQ(slot(*stores->items[1].value, "type")->text, "AIM-9");
}

TEST(Preprocessor, ArgumentsMayHoldParenthesesAndSpanLines) {
  const auto r =
      read_text("#define WRAP(X) ( W v: X )\n( R a: WRAP(( Feet\n 10 )) b: WRAP([ 1 2 ]) )");
  const Node* a = slot(root(r), "a");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(slot(*a, "v")->text, "Feet");
  EXPECT_EQ(slot(*a, "v")->args[0]->number, 10);
  EXPECT_EQ(slot(*slot(root(r), "b"), "v")->kind, NodeKind::Vector);
}

TEST(Preprocessor, EmptyParameterListAndNameWithoutCall) {
  const auto r = read_text("#define LAERO() ( LaeroDynamics )\n( P a: LAERO() b: LAERO )");
  EXPECT_EQ(slot(root(r), "a")->text, "LaeroDynamics");
  // A function-like macro name without '(' stays an ordinary identifier, as in C.
  EXPECT_EQ(slot(root(r), "b")->kind, NodeKind::Identifier);
  EXPECT_EQ(slot(root(r), "b")->text, "LAERO");
}

TEST(Preprocessor, NestedMacrosExpandInBodiesAndArguments) {
  const auto r = read_text(
      "#define BASE 100\n#define PLUS(X) X BASE\n#define TWICE(X) [ PLUS(X) PLUS(X) ]\n"
      "( V v: TWICE(1) w: PLUS(BASE) )");
  const Node* v = slot(root(r), "v");
  ASSERT_NE(v, nullptr);
  ASSERT_EQ(v->args.size(), 4u);
  EXPECT_EQ(v->args[0]->number, 1);
  EXPECT_EQ(v->args[1]->number, 100);
  const Node& w = root(r);
  ASSERT_EQ(w.slots.size(), 2u);
  EXPECT_EQ(w.slots[1].value->number, 100);
  ASSERT_EQ(w.args.size(), 1u);  // the second 100 of PLUS(BASE) is a positional argument
}

TEST(Preprocessor, MacroNameAtEndOfBodyTakesArgumentsFromTheText) {
  const auto r = read_text("#define F(X) ( F x: X )\n#define CALL F\n( R a: CALL(7) )");
  EXPECT_EQ(slot(*slot(root(r), "a"), "x")->number, 7);
}

TEST(Preprocessor, Undef) {
  const auto r = read_text("#define X 1\n#undef X\n( R a: X )");
  EXPECT_EQ(slot(root(r), "a")->kind, NodeKind::Identifier);
}

TEST(Preprocessor, RedefinitionWithAnotherBodyWarns) {
  const auto r = read_text("#define X 1\n#define X 1\n#define X 2\n( R a: X )");
  EXPECT_EQ(slot(root(r), "a")->number, 2);
  EXPECT_EQ(test::line_with(r.messages, "redefined"), "test.edl:3:9: warning: macro 'X' redefined");
  EXPECT_EQ(test::line_with(r.messages, "previous"),
            "test.edl:2:9: note: the previous definition is here");
}

TEST(Preprocessor, IfdefIfndefElseEndif) {
  const auto r = read_text(
      "#define JAMMER\n( R\n#ifdef JAMMER\n a: 1\n#else\n a: 2\n#endif\n"
      "#ifndef JAMMER\n b: 1\n#else\n b: 2\n#endif\n#ifndef NOPE\n c: 3\n#endif\n)");
  EXPECT_EQ(slot(root(r), "a")->number, 1);
  EXPECT_EQ(slot(root(r), "b")->number, 2);
  EXPECT_EQ(slot(root(r), "c")->number, 3);
}

TEST(Preprocessor, IfElifChoosesTheFirstTrueBranch) {
  const auto r = read_text(
      "#define LEVEL 2\n( R\n#if LEVEL == 1\n a: 1\n#elif LEVEL == 2\n a: 2\n"
      "#elif LEVEL >= 2\n a: 3\n#else\n a: 4\n#endif\n)");
  const Node& n = root(r);
  ASSERT_EQ(n.slots.size(), 1u);
  EXPECT_EQ(n.slots[0].value->number, 2);
}

TEST(Preprocessor, DefinedInBothSpellings) {
  const auto r = read_text(
      "#define A\n( R\n#if defined(A) && !defined B\n a: 1\n#endif\n"
      "#if defined (SHOW_MATERIALS)\n b: 1\n#endif\n)");
  EXPECT_EQ(slot(root(r), "a")->number, 1);
  EXPECT_EQ(slot(root(r), "b"), nullptr);
}

struct ExprCase {
  const char* expr;
  bool value;
};

TEST(Preprocessor, IntegerExpressions) {
  const ExprCase cases[] = {
      {"1 + 2 * 3 == 7", true}, {"(1 + 2) * 3 == 9", true}, {"10 / 3 == 3", true},
      {"10 % 3 == 1", true},    {"-2 < 1", true},           {"!0 && !!5", true},
      {"0 || 0", false},        {"3 > 2 && 2 >= 2", true},  {"1 != 1", false},
      {"0x10 == 16", true},     {"010 == 8", true},         {"UNDEFINED == 0", true},
      {"1 ? 0 : 1", false},     {"(1 << 4) == 16", true},   {"~0 == -1", true},
      {"TWO * TWO == 4", true}, {"SUM(2, 3) == 5", true},   {"5 - 3 - 1 == 1", true},
  };
  for (const ExprCase& c : cases) {
    const std::string text = std::string("#define TWO 2\n#define SUM(a,b) ((a)+(b))\n#if ") +
                             c.expr + "\n( Yes )\n#else\n( No )\n#endif\n";
    const auto r = read_text(text);
    EXPECT_EQ(root(r).text, c.value ? "Yes" : "No") << c.expr << "\n" << r.messages;
  }
}

TEST(Preprocessor, SkippedBlocksMayHoldAnything) {
  const auto r = read_text(
      "( R\n#if 0\n don't \"unterminated ( { [\n#unknown directive\n#if 1\n x\n#endif\n#endif\n)");
  EXPECT_TRUE(r.doc) << r.messages;
  EXPECT_TRUE(root(r).slots.empty());
  EXPECT_TRUE(root(r).args.empty());
}

TEST(Preprocessor, CommandLineDefines) {
  ReadOptions options;
  options.defines = {{"ALT", "1200"}, {"ON", "1"}};
  const auto r = read_text("( R a: ALT\n#ifdef ON\n b: ON\n#endif\n)", options);
  EXPECT_EQ(slot(root(r), "a")->number, 1200);
  EXPECT_EQ(slot(root(r), "b")->number, 1);
}

TEST(Preprocessor, CommandLineDefineWithAnEmptyValueIsEmpty) {
  // `-D FAST=`, as for cpp: FAST is defined, and stands for nothing.
  ReadOptions options;
  options.defines = {{"FAST", ""}};
  const auto r = read_text(
      "( R FAST a: 1 FAST\n#ifdef FAST\n b: 2\n#endif\n#if FAST + 3 == 3\n c: 3\n#endif\n)",
      options);
  const Node& form = root(r);
  EXPECT_TRUE(form.args.empty());
  ASSERT_EQ(form.slots.size(), 3u) << r.messages;
  EXPECT_EQ(slot(form, "b")->number, 2);
  EXPECT_EQ(slot(form, "c")->number, 3);
}

TEST(Preprocessor, ReportsTheMacrosTheTextReads) {
  ReadOptions options;
  options.defines = {{"SWARM_SIZE", "8"}, {"UNUSED", "1"}};
  SourceManager sources;
  Diagnostics diags;
  Preprocessor pp(options, sources, diags);
  pp.run_string(
      "#define COUNT SWARM_SIZE\n"  // a definition reads nothing...
      "#define NEVER 1\n"
      "#ifndef RATE\n"  // ...a test reads the name, defined or not
      "#define RATE 50\n"
      "#endif\n"
      "#if defined(FAST) || LEVEL > 2\n"
      "#endif\n"
      "#if 0\n"
      " SKIPPED\n"  // skipped lines read nothing
      "#endif\n"
      "#undef NEVER\n"
      "( R count: COUNT rate: RATE side: blue )\n",  // COUNT reads SWARM_SIZE in turn
      "test.edl");
  EXPECT_FALSE(diags.has_errors()) << diags.format(sources);
  EXPECT_EQ(pp.macros_read(),
            (std::set<std::string>{"COUNT", "FAST", "LEVEL", "RATE", "SWARM_SIZE"}));
  // The reader passes them on, sorted, with the document.
  ReadOptions a_is_1;
  a_is_1.defines = {{"A", "1"}};
  const auto r = read_text("#ifdef B\n#endif\n( R x: A )", a_is_1);
  ASSERT_TRUE(r.doc);
  EXPECT_EQ(r.doc->macros_read, (std::vector<std::string>{"A", "B"}));
}

TEST(Preprocessor, IncludeRelativeToTheIncludingFile) {
  TempDir dir;
  dir.write("main.epp", "( Station\n  players: {\n    #include \"players/p01.epp\"\n  }\n)\n");
  dir.write("players/p01.epp", "#include \"parts/alt.epp\"\np01: ( Aircraft initAlt: ALT )\n");
  dir.write("players/parts/alt.epp", "#define ALT ( Feet 5000 )\n");
  const auto r = read_path(dir.path() / "main.epp");
  const Node* players = slot(root(r), "players");
  ASSERT_NE(players, nullptr);
  ASSERT_EQ(players->items.size(), 1u);
  EXPECT_EQ(players->items[0].label, "p01");
  const Node& p01 = *players->items[0].value;
  // Locations point into the included file...
  EXPECT_EQ(r.sources.file(p01.location.file_id).name,
            (dir.path() / "players/p01.epp").lexically_normal().string());
  EXPECT_EQ(p01.location.line, 2u);
  EXPECT_EQ(p01.location.column, 6u);
  EXPECT_EQ(players->items[0].label_location.column, 1u);
  // ... and the file knows where it was included from.
  const Location from = r.sources.file(p01.location.file_id).included_from;
  EXPECT_EQ(from.line, 3u);
  EXPECT_EQ(from.column, 14u);
}

TEST(Preprocessor, IncludeDirsAreSearchedAfterTheIncluder) {
  TempDir dir;
  dir.write("a/main.epp", "( R x: \n#include \"common.epp\"\n)");
  dir.write("a/common.epp", "1");
  dir.write("lib/common.epp", "2");
  dir.write("lib/only.epp", "3");
  ReadOptions options;
  options.include_dirs = {dir.path() / "lib"};
  EXPECT_EQ(slot(root(read_path(dir.path() / "a/main.epp", options)), "x")->number, 1);
  dir.write("a/main2.epp", "( R x: \n#include <only.epp>\n)");
  EXPECT_EQ(slot(root(read_path(dir.path() / "a/main2.epp", options)), "x")->number, 3);
}

TEST(Preprocessor, SameFileIncludedTwiceIsNotACycle) {
  TempDir dir;
  dir.write("main.epp", "( R a: \n#include \"v.epp\"\n b: \n#include \"v.epp\"\n)");
  dir.write("v.epp", "7");
  const auto r = read_path(dir.path() / "main.epp");
  EXPECT_EQ(slot(root(r), "b")->number, 7);
}

TEST(Preprocessor, MacroBodyTokensPointAtTheUseSite) {
  const auto r = read_text("#define PILOT ( Autopilot hold: true )\n( P\n   pilot: PILOT )");
  const Node* pilot = slot(root(r), "pilot");
  ASSERT_NE(pilot, nullptr);
  EXPECT_EQ(pilot->location.line, 3u);
  EXPECT_EQ(pilot->location.column, 11u);
  EXPECT_EQ(pilot->slots[0].name_location.line, 3u);
  EXPECT_EQ(pilot->slots[0].name_location.column, 11u);
}

TEST(Preprocessor, MacroArgumentTokensKeepTheirOwnPlace) {
  const auto r = read_text("#define M(X) ( M v: X )\n( P\n  a: M(  42 ) )");
  const Node* v = slot(*slot(root(r), "a"), "v");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->location.line, 3u);
  EXPECT_EQ(v->location.column, 10u);  // where 42 is written
}

TEST(Preprocessor, NestedMacroTokensPointAtTheOutermostUse) {
  const auto r = read_text("#define IN ( Feet 1 )\n#define OUT ( W v: IN )\n\n( P a:  OUT )");
  const Node* v = slot(*slot(root(r), "a"), "v");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->location.line, 4u);
  EXPECT_EQ(v->location.column, 9u);
}

TEST(Preprocessor, MacroDefinedInIncludedFileUsedInIncluder) {
  TempDir dir;
  dir.write("main.epp", "#include \"defs.epp\"\n( R a: ALT )");
  dir.write("defs.epp", "#define ALT 42\n");
  const auto r = read_path(dir.path() / "main.epp");
  EXPECT_EQ(slot(root(r), "a")->number, 42);
  EXPECT_EQ(slot(root(r), "a")->location.line, 2u);
  EXPECT_EQ(r.sources.file(slot(root(r), "a")->location.file_id).name,
            (dir.path() / "main.epp").string());
}

TEST(Preprocessor, MissingIncludeCanBeAWarning) {
  ReadOptions options;
  options.missing_includes_are_warnings = true;
  const auto r = read_text("#include \"mixr/simulation/tokens.hpp\"\n( R )", options);
  EXPECT_TRUE(r.doc) << r.messages;
  EXPECT_FALSE(r.diags.has_errors());
  EXPECT_EQ(test::line_with(r.messages, "warning"),
            "test.edl:1:10: warning: cannot find include file 'mixr/simulation/tokens.hpp' "
            "(searched .); skipped");
}

TEST(Preprocessor, PragmaAndNullDirectiveAreIgnored) {
  const auto r = read_text("#\n#pragma once\n( R )");
  EXPECT_TRUE(r.doc) << r.messages;
  EXPECT_TRUE(r.messages.empty()) << r.messages;
}

TEST(Preprocessor, ErrorDirective) {
  const auto r = read_text("#ifndef NEEDED\n#error NEEDED must be set\n#endif\n( R )");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(test::line_with(r.messages, "#error"),
            "test.edl:2:1: error: #error NEEDED must be set");
}

TEST(Preprocessor, ErrorTextIsTheLineAsWritten) {
  // Commas and punctuation stay, macros are not expanded (as in C), a string keeps its quotes
  // and escapes and may hold "//"; comments and runs of blanks become one space.
  const auto r = read_text(
      "#define N 5\n"
      "#error 0, 1\n"
      "#error N must be in [1, 9]; got \"a, \\\"b\\\" // c\" // why\n"
      "#warning  tabs\tand   /* a\n comment */ spaces, \\\n  continued\n"
      "#error don't use 1e999 or ;\n"
      "( R )");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(test::line_with(r.messages, "test.edl:2:"), "test.edl:2:1: error: #error 0, 1");
  EXPECT_EQ(test::line_with(r.messages, "test.edl:3:"),
            "test.edl:3:1: error: #error N must be in [1, 9]; got \"a, \\\"b\\\" // c\"");
  EXPECT_EQ(test::line_with(r.messages, "test.edl:4:"),
            "test.edl:4:1: warning: #warning tabs and spaces, continued");
  // Not lexed as EDL: no "number out of range" nor "unexpected character" on that line.
  EXPECT_EQ(test::line_with(r.messages, "test.edl:7:"),
            "test.edl:7:1: error: #error don't use 1e999 or ;");
  EXPECT_EQ(r.diags.error_count(), 3U) << r.messages;
}

}  // namespace
}  // namespace aerie::edl
