#include "aerie/edl/lexer.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace aerie::edl {
namespace {

std::vector<Token> lex(std::string_view text, Diagnostics& diags, LexMode mode = LexMode::Edl) {
  Lexer lexer(text, 0, diags);
  std::vector<Token> out;
  for (;;) {
    Token t = lexer.next(mode);
    if (t.kind == TokenKind::End) break;
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<Token> lex_ok(std::string_view text) {
  Diagnostics diags;
  std::vector<Token> out = lex(text, diags);
  EXPECT_FALSE(diags.has_errors()) << text;
  return out;
}

TEST(Lexer, Punctuation) {
  const auto t = lex_ok("( ) { } [ ] , :");
  ASSERT_EQ(t.size(), 8u);
  EXPECT_EQ(t[0].kind, TokenKind::LParen);
  EXPECT_EQ(t[1].kind, TokenKind::RParen);
  EXPECT_EQ(t[2].kind, TokenKind::LBrace);
  EXPECT_EQ(t[3].kind, TokenKind::RBrace);
  EXPECT_EQ(t[4].kind, TokenKind::LBracket);
  EXPECT_EQ(t[5].kind, TokenKind::RBracket);
  EXPECT_EQ(t[6].kind, TokenKind::Comma);
  EXPECT_EQ(t[7].kind, TokenKind::Colon);
}

struct NumberCase {
  const char* text;
  double value;
  bool is_integer;
};

TEST(Lexer, Numbers) {
  const NumberCase cases[] = {
      {"14000", 14000, true}, {"-3.5", -3.5, false},
      {"+2", 2, true},        {"1e-3", 1e-3, false},
      {"2.5E+2", 250, false}, {".5", 0.5, false},
      {"-.25", -0.25, false}, {"7.", 7, false},
      {"0x1F", 31, true},     {"0x1001", 4097, true},
      {"010", 8, true},       {"0", 0, true},
      {"12L", 12, true},      {"1.5f", 1.5, false},
      {"-0.5", -0.5, false},  {"18446744073709551616", 18446744073709551616.0, true},
  };
  for (const NumberCase& c : cases) {
    const auto t = lex_ok(c.text);
    ASSERT_EQ(t.size(), 1u) << c.text;
    EXPECT_EQ(t[0].kind, TokenKind::Number) << c.text;
    EXPECT_DOUBLE_EQ(t[0].number, c.value) << c.text;
    EXPECT_EQ(t[0].is_integer, c.is_integer) << c.text;
    EXPECT_EQ(t[0].text, c.text);
  }
}

TEST(Lexer, IntegersBeyond64BitsKeepTheirMagnitudeInTheirBase) {
  const NumberCase cases[] = {
      {"99999999999999999999", 1e20, true},
      {"0x10000000000000000", 18446744073709551616.0, true},      // 2^64
      {"0x1000000000000000001", 4722366482869645213696.0, true},  // 16^18 + 1
      {"02000000000000000000000", 18446744073709551616.0, true},  // 2^64 in octal
  };
  for (const NumberCase& c : cases) {
    const auto t = lex_ok(c.text);
    ASSERT_EQ(t.size(), 1u) << c.text;
    EXPECT_EQ(t[0].kind, TokenKind::Number) << c.text;
    EXPECT_DOUBLE_EQ(t[0].number, c.value) << c.text;
  }
}

TEST(Lexer, NumberBeyondADoubleIsAnErrorAtTheLiteral) {
  Diagnostics diags;
  const std::string digits400 = "1" + std::string(400, '0');
  const std::string hex300 = "0x" + std::string(300, 'F');
  const auto t =
      lex("a 1e309 -1e999 " + digits400 + " " + hex300 + " 1.7976931348623157e308", diags);
  ASSERT_EQ(t.size(), 6u);
  for (std::size_t i = 1; i <= 4; ++i) EXPECT_EQ(t[i].kind, TokenKind::Invalid) << i;
  EXPECT_EQ(t[5].kind, TokenKind::Number);  // the largest double is fine
  EXPECT_DOUBLE_EQ(t[5].number, 1.7976931348623157e308);
  ASSERT_EQ(diags.all().size(), 4u);
  EXPECT_EQ(diags.error_count(), 4u);
  const char* tail = " (the largest magnitude a number may have is about 1.8e308)";
  EXPECT_EQ(diags.all()[0].message, std::string("number out of range: 1e309") + tail);
  EXPECT_EQ(diags.all()[0].location.column, 3u);
  EXPECT_EQ(diags.all()[1].message, std::string("number out of range: -1e999") + tail);
  EXPECT_EQ(diags.all()[1].location.column, 9u);
  // A long literal is quoted in part.
  EXPECT_EQ(diags.all()[2].message,
            "number out of range: " + digits400.substr(0, 77) + "..." + tail);
  EXPECT_EQ(diags.all()[3].message, "number out of range: " + hex300.substr(0, 77) + "..." + tail);
}

TEST(Lexer, NumberCloserToZeroThanAnyDoubleReadsAsZeroWithAWarning) {
  Diagnostics diags;
  const auto t = lex("1e-400 -0.0000001e-320 4.9e-324", diags);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].kind, TokenKind::Number);
  EXPECT_EQ(t[0].number, 0.0);
  EXPECT_EQ(t[1].number, 0.0);
  EXPECT_GT(t[2].number, 0.0);  // the smallest subnormal is a number like any other
  EXPECT_FALSE(diags.has_errors());
  ASSERT_EQ(diags.all().size(), 2u);
  EXPECT_EQ(diags.all()[0].severity, Severity::Warning);
  EXPECT_EQ(diags.all()[0].message, "number 1e-400 is closer to 0 than any double; read as 0");
}

TEST(Lexer, IdentifiersUseTheMixrAlphabet) {
  // A longer identifier wins over a number prefix, as in MIXR's flex scanner.
  const auto t = lex_ok("blue F-16A 3D f16 a/b <x> -- true");
  ASSERT_EQ(t.size(), 8u);
  const char* expected[] = {"blue", "F-16A", "3D", "f16", "a/b", "<x>", "--", "true"};
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i].kind, TokenKind::Identifier) << i;
    EXPECT_EQ(t[i].text, expected[i]);
  }
}

TEST(Lexer, Labels) {
  const auto t = lex_ok("player1: 1: initAlt:( a : b");
  ASSERT_EQ(t.size(), 7u);
  EXPECT_EQ(t[0].kind, TokenKind::Label);
  EXPECT_EQ(t[0].text, "player1");
  EXPECT_EQ(t[1].kind, TokenKind::Label);
  EXPECT_EQ(t[1].text, "1");
  EXPECT_EQ(t[2].kind, TokenKind::Label);
  EXPECT_EQ(t[2].text, "initAlt");
  EXPECT_EQ(t[3].kind, TokenKind::LParen);
  EXPECT_EQ(t[4].kind, TokenKind::Identifier);  // `a :` is an identifier and a loose colon
  EXPECT_EQ(t[5].kind, TokenKind::Colon);
}

TEST(Lexer, StringsResolveEscapes) {
  const auto t = lex_ok(R"("F-16A" "a\"b" "tab\there" "line\n" "C:\data" "")");
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].text, "F-16A");
  EXPECT_EQ(t[1].text, "a\"b");
  EXPECT_EQ(t[2].text, "tab\there");
  EXPECT_EQ(t[3].text, "line\n");
  EXPECT_EQ(t[4].text, "C:\\data");
  EXPECT_EQ(t[5].text, "");
  for (const Token& s : t) EXPECT_EQ(s.kind, TokenKind::String);
}

TEST(Lexer, CommentsAndContinuations) {
  const auto t = lex_ok("a // line comment ( \n b /* block\n comment ) */ c\\\n d");
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[0].text, "a");
  EXPECT_EQ(t[1].text, "b");
  EXPECT_EQ(t[2].text, "c");
  EXPECT_EQ(t[3].text, "d");
  EXPECT_EQ(t[3].location.line, 4u);
  EXPECT_FALSE(t[3].at_line_start);  // a continued line is the same logical line
  EXPECT_TRUE(t[1].at_line_start);
  EXPECT_FALSE(t[2].at_line_start);  // the newline is inside a comment
}

TEST(Lexer, CommentDirectlyAfterWord) {
  const auto t = lex_ok("abc//comment\ndef/*x*/ghi");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].text, "abc");
  EXPECT_EQ(t[1].text, "def");
  EXPECT_EQ(t[2].text, "ghi");
}

TEST(Lexer, LocationsAreOneBasedLineAndByteColumn) {
  const auto t = lex_ok("( Aircraft\n   id: 101 )");
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[0].location.line, 1u);
  EXPECT_EQ(t[0].location.column, 1u);
  EXPECT_EQ(t[1].location.column, 3u);
  EXPECT_EQ(t[2].location.line, 2u);
  EXPECT_EQ(t[2].location.column, 4u);
  EXPECT_EQ(t[3].location.column, 8u);
  EXPECT_EQ(t[4].location.column, 12u);
}

TEST(Lexer, HashStartsADirectiveOnlyFirstOnALine) {
  const auto t = lex_ok("  #include\nx#y");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].kind, TokenKind::Hash);
  EXPECT_EQ(t[1].text, "include");
  EXPECT_EQ(t[2].kind, TokenKind::Identifier);
  EXPECT_EQ(t[2].text, "x#y");
}

TEST(Lexer, CModeSplitsOperators) {
  Diagnostics diags;
  const auto t = lex("A&&B+1>=0x2 || !defined(C)", diags, LexMode::C);
  std::vector<std::string> texts;
  texts.reserve(t.size());
  for (const Token& x : t) texts.push_back(x.text);
  const std::vector<std::string> expected = {"A",  "&&", "B",       "+", "1", ">=", "0x2",
                                             "||", "!",  "defined", "",  "C", ""};
  ASSERT_EQ(texts.size(), expected.size());
  for (std::size_t i = 0; i < texts.size(); ++i) {
    if (!expected[i].empty()) {
      EXPECT_EQ(texts[i], expected[i]) << i;
    }
  }
  EXPECT_EQ(t[10].kind, TokenKind::LParen);
  EXPECT_EQ(t[12].kind, TokenKind::RParen);
}

TEST(Lexer, UnterminatedStringIsReportedAtItsStart) {
  Diagnostics diags;
  const auto t = lex("a \"open\nb", diags);
  ASSERT_EQ(diags.all().size(), 1u);
  EXPECT_EQ(diags.all()[0].location.line, 1u);
  EXPECT_EQ(diags.all()[0].location.column, 3u);
  EXPECT_NE(diags.all()[0].message.find("unterminated string"), std::string::npos);
  ASSERT_EQ(t.size(), 3u);  // lexing goes on with the next line
  EXPECT_EQ(t[2].text, "b");
}

TEST(Lexer, UnterminatedCommentIsReportedAtItsStart) {
  Diagnostics diags;
  lex("a\n  /* never closed\n", diags);
  ASSERT_EQ(diags.all().size(), 1u);
  EXPECT_EQ(diags.all()[0].location.line, 2u);
  EXPECT_EQ(diags.all()[0].location.column, 3u);
  EXPECT_EQ(diags.all()[0].message, "unterminated /* comment");
}

TEST(Lexer, UnexpectedCharacterIsReportedAndMarked) {
  Diagnostics diags;
  const auto t = lex("a ; b \x01 c", diags);
  ASSERT_EQ(diags.all().size(), 2u);
  EXPECT_EQ(diags.all()[0].message, "unexpected character ';'");
  EXPECT_EQ(diags.all()[0].location.column, 3u);
  EXPECT_EQ(diags.all()[1].message, "unexpected character byte 0x01");
  // Each bad character leaves an Invalid token, so the parser does not also complain about
  // what it would otherwise see as a missing value.
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[1].kind, TokenKind::Invalid);
  EXPECT_EQ(t[3].kind, TokenKind::Invalid);
  EXPECT_EQ(t[4].text, "c");
}

TEST(Lexer, ByteOrderMarkIsSkipped) {
  const auto t = lex_ok("\xEF\xBB\xBF( A )");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].location.column, 1u);
  EXPECT_TRUE(t[0].at_line_start);
}

TEST(Lexer, WindowsLineEndings) {
  const auto t = lex_ok("( A\r\n  x: \"s\"\r\n)\r\n");
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[3].text, "s");
  EXPECT_EQ(t[4].location.line, 3u);
  EXPECT_EQ(t[4].location.column, 1u);
}

TEST(Lexer, QuietModeSuppressesStringErrors) {
  Diagnostics diags;
  Lexer lexer("don't \"x", 0, diags);
  lexer.set_quiet(true);
  while (lexer.next().kind != TokenKind::End) {
  }
  EXPECT_FALSE(diags.has_errors());
}

}  // namespace
}  // namespace aerie::edl
