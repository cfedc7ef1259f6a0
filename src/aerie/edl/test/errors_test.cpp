// Every error case of the reader, each with the exact `file:line:col: error: ...` it prints.

#include <gtest/gtest.h>

#include <sys/stat.h>

#include "aerie/edl/test/test_util.hpp"

namespace aerie::edl {
namespace {

using test::line_with;
using test::read_path;
using test::read_text;
using test::TempDir;

std::size_t count_of(const std::string& text, std::string_view needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size())) {
    ++n;
  }
  return n;
}

TEST(Errors, UnclosedParenthesisPointsAtOpenerAndEnd) {
  const auto r = read_text("( Station\n  sim: ( Simulation\n    rate: 50\n)\n");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "error"),
            "test.edl:1:1: error: '(' of form 'Station' is never closed: the input ends at 5:1 "
            "while looking for ')'");
  EXPECT_EQ(line_with(r.messages, "note"), "test.edl:5:1: note: the parser gave up here");
  EXPECT_EQ(r.diags.error_count(), 1u) << r.messages;
}

TEST(Errors, HintAtTheFormThatTookInTheRest) {
  const auto r = read_text("( Aircraft\n  initAlt: ( Feet 5000\n  initHeading: ( Degrees 0 )\n)\n");
  EXPECT_EQ(line_with(r.messages, "perhaps"),
            "test.edl:2:12: note: perhaps a closer is missing inside form 'Feet' opened here: the "
            "last one, at 4:1, closes it");
  // No hint when the last closer is indented like the line its construct starts on: then
  // the construct is complete and only the outer closer is missing.
  const auto s = read_text("( Host\n  map: {\n    ( A )\n  }\n");
  EXPECT_NE(line_with(s.messages, "never closed"), "") << s.messages;
  EXPECT_EQ(line_with(s.messages, "perhaps"), "") << s.messages;
}

TEST(Errors, UnclosedBraceAndBracket) {
  const auto a = read_text("( A list: { 1 2 )");
  EXPECT_EQ(line_with(a.messages, "error"),
            "test.edl:1:17: error: expected '}' to close '{' of a list opened at 1:11, found ')'");
  EXPECT_EQ(line_with(a.messages, "note"), "test.edl:1:11: note: the unclosed '{' is here");
  EXPECT_EQ(a.diags.error_count(), 1u) << a.messages;
  const auto b = read_text("( A v: [ 1 2\n");
  EXPECT_EQ(line_with(b.messages, "error"),
            "test.edl:1:8: error: '[' of a vector is never closed: the input ends at 2:1 while "
            "looking for ']'");
}

TEST(Errors, ExtraClosers) {
  const auto r = read_text("( A x: 1 ) )\n( B } )");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "1:12"),
            "test.edl:1:12: error: unexpected ')' with nothing open to close");
  EXPECT_EQ(line_with(r.messages, "2:5"),
            "test.edl:2:5: error: unexpected '}': nothing open here that it would close");
  EXPECT_EQ(r.diags.error_count(), 2u) << r.messages;
}

TEST(Errors, UnexpectedTokens) {
  const auto r = read_text("( 12 x: 1 )\n( A x: )\n( B v: [ 1 foo ] y: z: 3 )");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "1:3"),
            "test.edl:1:3: error: expected a type name after '(', found number 12");
  EXPECT_EQ(line_with(r.messages, "2:5"),
            "test.edl:2:5: error: slot 'x:' has no value (found ')')");
  EXPECT_EQ(line_with(r.messages, "3:12"),
            "test.edl:3:12: error: a [ ] vector holds only numbers, found identifier 'foo'");
  EXPECT_EQ(line_with(r.messages, "3:21"),
            "test.edl:3:21: error: expected a value for slot 'y:', found label 'z:'");
}

TEST(Errors, UnterminatedString) {
  const auto r = read_text("( A name: \"F-16\n  id: 1 )");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "error"),
            "test.edl:1:11: error: unterminated string (a string must end on the line it "
            "starts)");
}

TEST(Errors, UnterminatedComment) {
  const auto r = read_text("( A\n  /* a comment\n  id: 1 )");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "comment"), "test.edl:2:3: error: unterminated /* comment");
}

TEST(Errors, MissingIncludeNamesTheFoldersSearched) {
  TempDir dir;
  dir.write("main.epp", "( A\n  #include \"nope.epp\"\n)");
  ReadOptions options;
  options.include_dirs = {dir.path() / "lib"};
  const auto r = read_path(dir.path() / "main.epp", options);
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "error"),
            (dir.path() / "main.epp").string() +
                ":2:12: error: cannot find include file 'nope.epp' (searched " +
                dir.path().string() + ", " + (dir.path() / "lib").string() + ")");
}

TEST(Errors, MissingRootFile) {
  const auto r = read_path("/nonexistent/aerie/file.edl");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(r.messages, "error: cannot open '/nonexistent/aerie/file.edl': no such file\n");
}

TEST(Errors, IncludeCycleShowsTheChain) {
  TempDir dir;
  dir.write("a.epp", "( A\n#include \"b.epp\"\n)");
  dir.write("b.epp", "#include \"c.epp\"\n");
  dir.write("c.epp", "  #include \"a.epp\"\n");
  const auto r = read_path(dir.path() / "a.epp");
  EXPECT_FALSE(r.doc);
  const std::string c = (dir.path() / "c.epp").string();
  EXPECT_EQ(line_with(r.messages, "error"),
            c + ":1:12: error: include cycle: a.epp -> b.epp -> c.epp -> a.epp");
  // The include chain of the message, innermost first.
  EXPECT_NE(
      r.messages.find("  included from " + (dir.path() / "b.epp").string() +
                      ":1:10\n  included from " + (dir.path() / "a.epp").string() + ":2:10\n"),
      std::string::npos)
      << r.messages;
  EXPECT_EQ(r.diags.error_count(), 1u);
}

TEST(Errors, SelfInclude) {
  TempDir dir;
  dir.write("a.epp", "#include \"a.epp\"\n( A )");
  const auto r = read_path(dir.path() / "a.epp");
  EXPECT_EQ(line_with(r.messages, "error"),
            (dir.path() / "a.epp").string() + ":1:10: error: include cycle: a.epp -> a.epp");
}

TEST(Errors, IncludeDepthLimit) {
  TempDir dir;
  for (int i = 0; i < 10; ++i) {
    // Built up piece by piece: GCC 12 warns falsely (-Wrestrict) on "f" + to_string(i).
    std::string name = "f";
    name += std::to_string(i);
    name += ".epp";
    std::string next = "#include \"f";
    next += std::to_string(i + 1);
    next += ".epp\"\n";
    dir.write(name, next);
  }
  dir.write("f10.epp", "( A )");
  ReadOptions options;
  options.max_include_depth = 5;
  const auto r = read_path(dir.path() / "f0.epp", options);
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "error"),
            (dir.path() / "f4.epp").string() + ":1:10: error: #include nested deeper than 5 files");
  options.max_include_depth = 64;
  EXPECT_TRUE(read_path(dir.path() / "f0.epp", options).doc);
}

TEST(Errors, OnlyRegularFilesAreIncluded) {
  TempDir dir;
  dir.write("main.epp", "#include \"/dev/zero\"\n#include \"sub\"\n( A )");
  std::filesystem::create_directories(dir.path() / "sub");
  const auto r = read_path(dir.path() / "main.epp");
  EXPECT_FALSE(r.doc);
  const std::string m = (dir.path() / "main.epp").string();
  EXPECT_EQ(line_with(r.messages, "zero"),
            m + ":1:10: error: cannot read '/dev/zero': not a regular file");
  EXPECT_EQ(
      line_with(r.messages, "sub'"),
      m + ":2:10: error: cannot read '" + (dir.path() / "sub").string() + "': not a regular file");
}

TEST(Errors, FifoIsNotOpened) {
  TempDir dir;
  const std::filesystem::path fifo = dir.path() / "pipe.epp";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  dir.write("main.epp", "#include \"pipe.epp\"\n( A )");
  const auto r = read_path(dir.path() / "main.epp");  // would block forever if opened
  EXPECT_FALSE(r.doc);
  EXPECT_NE(line_with(r.messages, "not a regular file"), "") << r.messages;
}

TEST(Errors, FileSizeLimit) {
  TempDir dir;
  dir.write("big.epp", std::string(2000, ' ') + "( A )");
  ReadOptions options;
  options.max_file_size_bytes = 1000;
  const auto r = read_path(dir.path() / "big.epp", options);
  EXPECT_FALSE(r.doc);
  EXPECT_NE(r.messages.find("larger than the limit of 1000 bytes"), std::string::npos);
  const auto s = read_text(std::string(2000, ' '), options);
  EXPECT_FALSE(s.doc);
}

TEST(Errors, IncludesCanBeForbidden) {
  ReadOptions options;
  options.allow_includes = false;
  const auto r = read_text("#include \"/etc/passwd\"\n( A )", options);
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "error"),
            "test.edl:1:10: error: #include \"/etc/passwd\": includes are not allowed here");
}

TEST(Errors, IndirectMacroRecursion) {
  const auto r = read_text("#define A ( X b: B )\n#define B A\n( R\n  v: A )");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "error"),
            "test.edl:4:6: error: recursive macro: A -> B -> A (a macro cannot use itself)");
  EXPECT_EQ(r.diags.error_count(), 1u) << r.messages;
}

TEST(Errors, FunctionLikeMacroCallingItself) {
  const auto r = read_text("#define M(x) ( W v: M(x) )\n( R a: M(1) )");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "error"),
            "test.edl:2:8: error: recursive macro: M -> M (a macro cannot use itself)");
  EXPECT_EQ(r.diags.error_count(), 1u) << r.messages;
}

TEST(Errors, MacroExpansionDepthLimit) {
  std::string text;
  for (int i = 0; i < 40; ++i) {
    text += "#define M" + std::to_string(i) + " M" + std::to_string(i + 1) + "\n";
  }
  text += "#define M40 1\n( R v: M0 )";
  ReadOptions options;
  options.max_macro_expansion_depth = 20;
  const auto r = read_text(text, options);
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "error"),
            "test.edl:42:8: error: macro expansion nested deeper than 20 levels (runaway macro "
            "recursion?)");
  EXPECT_EQ(r.diags.error_count(), 1u) << r.messages;
  options.max_macro_expansion_depth = 256;
  EXPECT_TRUE(read_text(text, options).doc);
}

TEST(Errors, ExponentialMacroGrowthHitsTheTokenLimit) {
  std::string text;
  for (int i = 0; i < 40; ++i) {
    text += "#define M" + std::to_string(i) + " M" + std::to_string(i + 1) + " M" +
            std::to_string(i + 1) + "\n";
  }
  text += "( R v: [ M0 ] )";  // 2^40 tokens if nothing stopped it
  ReadOptions options;
  options.max_tokens = 100000;
  const auto r = read_text(text, options);
  EXPECT_FALSE(r.doc);
  EXPECT_NE(line_with(r.messages, "error: input too large: more than 100000 tokens"), "")
      << r.messages;
  EXPECT_EQ(r.diags.error_count(), 1u) << r.messages;
}

TEST(Errors, MacroArgumentCountAndUnterminatedCall) {
  const auto a = read_text("#define M(A, B) A B\n( R v: M(1) )");
  EXPECT_EQ(line_with(a.messages, "error"),
            "test.edl:2:8: error: macro 'M' takes 2 argument(s), 1 given");
  EXPECT_EQ(line_with(a.messages, "note"), "test.edl:1:9: note: macro 'M' is defined here");
  const auto b = read_text("#define M(A) A\n( R v: M(1 ( x )\n");
  EXPECT_EQ(line_with(b.messages, "unterminated call"),
            "test.edl:2:8: error: unterminated call of macro 'M': no ')' before the end of the "
            "file or directive");
}

TEST(Errors, BadDefines) {
  const auto r = read_text("#define\n#define 3x\n#define F(a,) a\n#define G(a a\n( R )");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "1:2"), "test.edl:1:2: error: #define needs a macro name");
  EXPECT_EQ(line_with(r.messages, "2:9"), "test.edl:2:9: error: #define needs a macro name");
  EXPECT_EQ(line_with(r.messages, "3:13"),
            "test.edl:3:13: error: bad parameter list of macro 'F': unexpected ')'");
  EXPECT_EQ(line_with(r.messages, "4:13"),
            "test.edl:4:13: error: bad parameter list of macro 'G': unexpected identifier 'a'");
}

TEST(Errors, BadIfExpressions) {
  const auto r = read_text(
      "#if 1 +\n#endif\n#if (1\n#endif\n#if 1 / 0\n#endif\n#if\n#endif\n#if 1.5\n#endif\n"
      "#if defined\n#endif\n#if 2 3\n#endif\n#if 99999999999999999999\n#endif\n( R )");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "test.edl:1:"),
            "test.edl:1:2: error: bad #if expression: expected a value at the end of the line");
  EXPECT_EQ(line_with(r.messages, "test.edl:3:"),
            "test.edl:3:2: error: bad #if expression: expected ')'");
  EXPECT_EQ(line_with(r.messages, "test.edl:5:"),
            "test.edl:5:7: error: bad #if expression: division by zero");
  EXPECT_EQ(line_with(r.messages, "test.edl:7:"), "test.edl:7:2: error: #if with no expression");
  EXPECT_EQ(line_with(r.messages, "test.edl:9:"),
            "test.edl:9:5: error: bad #if expression: '1.5' is not an integer");
  EXPECT_EQ(line_with(r.messages, "test.edl:11:"),
            "test.edl:11:5: error: bad #if expression: 'defined' needs a macro name");
  EXPECT_EQ(line_with(r.messages, "test.edl:13:"),
            "test.edl:13:7: error: bad #if expression: unexpected number 3");
  EXPECT_EQ(line_with(r.messages, "test.edl:15:"),
            "test.edl:15:5: error: bad #if expression: '99999999999999999999' does not fit in 64 "
            "bits");
  EXPECT_EQ(r.diags.error_count(), 8u) << r.messages;
}

TEST(Errors, DeeplyNestedIfExpressionIsAnErrorNotACrash) {
  const std::string text = "#if " + std::string(100000, '(') + "1\n#endif\n( R )";
  const auto r = read_text(text);
  EXPECT_FALSE(r.doc);
  EXPECT_NE(line_with(r.messages, "nested too deeply"), "") << r.messages.substr(0, 500);
}

TEST(Errors, UnterminatedIf) {
  const auto r = read_text("( R\n#ifdef X\n  a: 1\n#if 1\n)\n");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "2:1"),
            "test.edl:2:1: error: unterminated #if: no #endif before the end of the file");
  EXPECT_EQ(line_with(r.messages, "4:1"),
            "test.edl:4:1: error: unterminated #if: no #endif before the end of the file");
}

TEST(Errors, IfMustEndInTheFileItStarts) {
  TempDir dir;
  dir.write("main.epp", "#include \"open.epp\"\n#endif\n( R )");
  dir.write("open.epp", "#if 1\n");
  const auto r = read_path(dir.path() / "main.epp");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "unterminated"),
            (dir.path() / "open.epp").string() +
                ":1:1: error: unterminated #if: no #endif before the end of the file");
  EXPECT_EQ(line_with(r.messages, "#endif without"),
            (dir.path() / "main.epp").string() + ":2:1: error: #endif without #if");
}

TEST(Errors, StrayElseElifEndif) {
  const auto r = read_text("#else\n#endif\n#elif 1\n#if 1\n#else\n#else\n#elif 1\n#endif\n( R )");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "1:1"), "test.edl:1:1: error: #else without #if");
  EXPECT_EQ(line_with(r.messages, "2:1"), "test.edl:2:1: error: #endif without #if");
  EXPECT_EQ(line_with(r.messages, "3:1"), "test.edl:3:1: error: #elif without #if");
  EXPECT_EQ(line_with(r.messages, "6:1"), "test.edl:6:1: error: second #else for the same #if");
  EXPECT_EQ(line_with(r.messages, "7:1"), "test.edl:7:1: error: #elif after #else");
}

TEST(Errors, UnknownDirective) {
  const auto r = read_text("#inclde \"a.epp\"\n( R )");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(r.messages, "test.edl:1:2: error: unknown preprocessor directive '#inclde'\n");
}

TEST(Errors, BadIncludeSyntax) {
  const auto r = read_text("#include nope\n#include\n( R )");
  EXPECT_EQ(line_with(r.messages, "test.edl:1:"),
            "test.edl:1:10: error: #include expects \"file\" or <file>");
  EXPECT_EQ(line_with(r.messages, "2:"),
            "test.edl:2:1: error: #include expects \"file\" or <file>");
}

TEST(Errors, ErrorsInIncludedFilesShowTheChain) {
  TempDir dir;
  dir.write("main.epp", "( Station\n  players: {\n    #include \"p.epp\"\n  }\n)");
  dir.write("p.epp", "p01: ( Aircraft\n  type: \"F-16\n)\n");
  const auto r = read_path(dir.path() / "main.epp");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(r.messages.substr(0, r.messages.find('\n', r.messages.find('\n') + 1) + 1),
            (dir.path() / "p.epp").string() +
                ":2:9: error: unterminated string (a string must end on the line it starts)\n"
                "  included from " +
                (dir.path() / "main.epp").string() + ":3:14\n");
}

TEST(Errors, SeveralProblemsInOneRunEachOnce) {
  const auto r = read_text("( A\n  x: \"open\n  y: ; \n#bogus\n  z: ( B )\n)\n( C [ 1 2 )\n");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(count_of(r.messages, "unterminated string"), 1u);
  EXPECT_EQ(count_of(r.messages, "unexpected character ';'"), 1u);
  EXPECT_EQ(count_of(r.messages, "#bogus"), 1u);
  EXPECT_EQ(count_of(r.messages, "expected ']'"), 1u);
  EXPECT_EQ(r.diags.error_count(), 4u) << r.messages;
}

TEST(Errors, ErrorFloodStopsAtTheLimit) {
  std::string text = "( A ";
  for (int i = 0; i < 1000; ++i) text += ": ";
  text += ")";
  ReadOptions options;
  options.max_errors = 10;
  const auto r = read_text(text, options);
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(r.diags.error_count(), 10u);
  EXPECT_NE(line_with(r.messages, "too many errors"), "");
  EXPECT_EQ(r.diags.error_limit(), 10u);  // passed on to whoever reports next (the factory)
}

TEST(Errors, NumberOutOfRangeAtItsPlaceInEveryPosition) {
  const auto r = read_text(
      "#define HIGH 1e309\n"
      "( Player initAlt: 1e309\n"
      "  initVelocity: ( Knots -1e999 )\n"
      "  pos: [ 1 1e400 2 ]\n"
      "  id: 99999999999999999999999999999999999999999999999999999999999999999999999999999999"
      "9999999999999999999999999999999999999999999999999999999999999999999999999999999999999"
      "9999999999999999999999999999999999999999999999999999999999999999999999999999999999999"
      "9999999999999999999999999999999999999999999999999999999999999999999999999999999999999"
      "99999999999999\n"
      "  alt: HIGH )\n");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "test.edl:1:"),
            "test.edl:1:14: error: number out of range: 1e309 (the largest magnitude a number may "
            "have is about 1.8e308)");
  EXPECT_NE(line_with(r.messages, "test.edl:2:19: error: number out of range: 1e309 "), "");
  EXPECT_NE(line_with(r.messages, "test.edl:3:25: error: number out of range: -1e999 "), "");
  EXPECT_NE(line_with(r.messages, "test.edl:4:12: error: number out of range: 1e400 "), "");
  EXPECT_NE(line_with(r.messages, "test.edl:5:7: error: number out of range: 999999999"), "");
  // Reported once, at the literal: no "has no value" or "vector holds only numbers" after it.
  EXPECT_EQ(r.diags.error_count(), 5u) << r.messages;
}

TEST(Errors, MessagesQuoteAtMostEightyBytesOfTheText) {
  const std::string big(1 << 20, 'Q');
  const std::string clipped = std::string(77, 'Q') + "...";
  const auto r = read_text("#" + big + "\n#error " + big + "\n#include \"" + big + "\"\n#define " +
                           big + " 1\n#define " + big + " 2\n( " + big + "\n  " + big + ": )\n");
  EXPECT_FALSE(r.doc);
  EXPECT_EQ(line_with(r.messages, "test.edl:1:"),
            "test.edl:1:2: error: unknown preprocessor directive '#" + clipped + "'");
  EXPECT_EQ(line_with(r.messages, "test.edl:2:"), "test.edl:2:1: error: #error " + clipped);
  EXPECT_EQ(line_with(r.messages, "test.edl:3:"),
            "test.edl:3:10: error: cannot find include file '" + clipped + "' (searched .)");
  EXPECT_EQ(line_with(r.messages, "test.edl:5:"),
            "test.edl:5:9: warning: macro '" + clipped + "' redefined");
  EXPECT_EQ(line_with(r.messages, "test.edl:7:"),
            "test.edl:7:3: error: slot '" + clipped + ":' has no value (found ')')");
  EXPECT_LT(r.messages.size(), 2000u) << r.messages.substr(0, 2000);
}

TEST(Errors, NestingDepthLimit) {
  std::string text;
  for (int i = 0; i < 100000; ++i) text += "( A x: ";
  const auto r = read_text(text);
  EXPECT_FALSE(r.doc);
  EXPECT_NE(line_with(r.messages, "nesting deeper than 256 levels"), "")
      << r.messages.substr(0, 400);
}

TEST(Errors, DiagnosticsOfTheSameProblemAreNotRepeated) {
  Diagnostics diags;
  diags.error(Location{0, 1, 1}, "x");
  diags.error(Location{0, 1, 1}, "x");
  diags.warning(Location{0, 1, 1}, "x");
  EXPECT_EQ(diags.error_count(), 1u);
  EXPECT_EQ(diags.all().size(), 2u);
}

}  // namespace
}  // namespace aerie::edl

namespace aerie::edl {
namespace {

// Inputs of the kind the fuzzer produces: each must end in diagnostics (or a document),
// quickly, without a crash.
TEST(Errors, HostileInputsEndInDiagnostics) {
  const std::string inputs[] = {
      "#define M(x) M(x)\nM(1)",
      "#define M(x) x x x x\n( R v: [ M(M(M(M(M(M(M(M(M(M(1)))))))))) ] )",
      "#define A(",
      "#define A(x",
      "#define A(x,",
      "#if defined(",
      "#if (((((",
      "#if 1 ? 2",
      "#ifdef\n#endif",
      "#undef\n",
      "#include \"",
      "#include <",
      "#include <>",
      std::string("( A \0 b: \"\0\" )", 14),  // two NUL bytes inside the text
      "\"\\",
      "/*",
      "( A b: [ ( ( ( ] ) )",
      "{ : : : }",
      "a: b: c: d:",
      "#elif\n#else\n#endif\n#endif",
      "#define defined 1",
      "#define F() x\nF(1)",
      "#define F(a) a\nF((1)",
      "#if 0x\n#endif",
      "#if 99999999999999999999999\n#endif",
      "#if -9223372036854775807 - 1 / -1\n#endif",
      "#if 1 << 99\n#endif",
      "\\\n\\\n#\\\ndefine X 1\nX",
      "(((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((",
  };
  ReadOptions options;
  options.allow_includes = false;
  for (const std::string& in : inputs) {
    const auto r = test::read_text(in, options);
    if (!r.doc) {
      EXPECT_TRUE(r.diags.has_errors()) << "failed without an error: " << in;
    }
    EXPECT_FALSE(r.doc && r.diags.has_errors()) << in;
  }
}

}  // namespace
}  // namespace aerie::edl
