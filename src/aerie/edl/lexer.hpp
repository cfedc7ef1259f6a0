#pragma once
// The EDL lexer: turns the text of one source file into tokens that keep their file, line and
// column. Internal to the reader (the preprocessor drives it); exposed for tests.
//
// Two modes share the whitespace and comment rules:
//  - Edl: the MIXR token set. Identifiers are runs of letters, digits and ~!@#$%^&*-_+=<>?/
//    (so `F-16A` and `3D` are identifiers), a run directly followed by ':' is a label
//    (`player1:`, `1:`), numbers win over identifiers of equal length (`14000`, `-3.5`, `1e-3`,
//    `0x1F`), commas are separators, `"..."` strings resolve C escapes. A number a double
//    cannot hold (`1e309`, 400 digits) is an error at the literal and lexes as Invalid; one
//    closer to 0 than any double (`1e-400`) reads as 0 with a warning. An integer beyond 64
//    bits keeps its magnitude as a double.
//  - C: the token set of C preprocessor expressions (`#if A && B+1 > 2`): identifiers are
//    [A-Za-z0-9_] runs and operators are punctuators.
// Backslash-newline is whitespace. A `#` that is the first token of a line is a directive
// marker; a newline inside a /* */ comment does not start a new line (as in C).

#include <cstdint>
#include <string>
#include <string_view>

#include "aerie/edl/source.hpp"
#include "aerie/edl/syntax.hpp"

namespace aerie::edl {

enum class TokenKind : std::uint8_t {
  End,
  LParen,
  RParen,
  LBrace,
  RBrace,
  LBracket,
  RBracket,
  Comma,
  Colon,       // a ':' not glued to an identifier
  Label,       // `name:` (text: the name)
  Identifier,  // text
  Number,      // text (as written), number, is_integer
  String,      // text: contents with escapes resolved
  Hash,        // '#' first on its line: a directive follows
  Punct,       // C mode operators: text
  Invalid,     // stands where something bad was already reported (a stray character, a
               // failed macro call), so the parser does not report its consequences again
};

struct Token {
  TokenKind kind = TokenKind::End;
  bool at_line_start = false;  // first token on its (logical) line
  bool is_integer = false;
  double number = 0.0;
  Location location;
  std::string text;
};

// Human-readable token description for messages: "')'", "identifier 'foo'", "end of file".
std::string describe(const Token& token);

enum class LexMode : std::uint8_t { Edl, C };

class Lexer final {
 public:
  // `text` must outlive the lexer.
  Lexer(std::string_view text, std::uint32_t file_id, Diagnostics& diags);

  // Next token; End at the end of the text (again on every later call).
  Token next(LexMode mode = LexMode::Edl);

  // For `#include <file>`: reads `<...>` on the current line raw (no escapes). Returns false
  // and leaves the position alone when the next character (after blanks) is not '<'.
  bool read_angle_path(std::string& path, Location& where);

  // Skips to the end of the current logical line (used after a directive's last operand).
  // Returns true when something other than blanks and comments was skipped.
  bool skip_rest_of_line();
  // The rest of the current logical line as written, for `#error` / `#warning`: comments and
  // runs of blanks become one space (as a C preprocessor's translation phase 3), a
  // backslash-newline joins the lines, strings stay as written; trimmed. Moves to the newline.
  std::string read_rest_of_line();

  // Quiet mode (inside #if 0): malformed strings and stray characters are not reported.
  void set_quiet(bool quiet) { quiet_ = quiet; }

  // Saved position, for looking one token ahead in a given mode.
  struct Mark {
    std::size_t pos;
    std::size_t line_begin;
    std::uint32_t line;
    bool line_start;
  };
  Mark mark() const { return {pos_, line_begin_, line_, line_start_}; }
  void reset(const Mark& m) {
    pos_ = m.pos;
    line_begin_ = m.line_begin;
    line_ = m.line;
    line_start_ = m.line_start;
  }

  // Moves to a position in the same text (for re-reading a macro body in C mode).
  void seek(std::size_t offset, std::uint32_t line, std::uint32_t column);
  std::size_t offset() const { return pos_; }
  Location here() const;

 private:
  // Skips blanks, newlines and comments; returns true if a newline was crossed.
  bool skip_space(bool stop_at_newline);
  // skip_rest_of_line and read_rest_of_line: `text`, when given, receives the line.
  bool scan_rest_of_line(std::string* text);
  void advance_newline();
  Token lex_string(Token tok);
  Token lex_edl_word(Token tok);
  Token lex_c(Token tok);
  std::size_t match_number(std::size_t at, bool& is_integer) const;
  std::size_t match_word(std::size_t at) const;
  void set_number(Token& tok);
  void error(const Location& loc, std::string message);

  std::string_view text_;
  std::uint32_t file_id_;
  Diagnostics& diags_;
  std::size_t pos_ = 0;
  std::size_t line_begin_ = 0;  // offset where the current line starts
  std::uint32_t line_ = 1;
  bool line_start_ = true;
  bool quiet_ = false;
};

}  // namespace aerie::edl
