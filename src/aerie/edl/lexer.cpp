#include "aerie/edl/lexer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <system_error>

namespace aerie::edl {

namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_hex(char c) {
  return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}
bool is_alpha(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
bool is_c_ident(char c) {
  return is_alpha(c) || is_digit(c) || c == '_';
}

// The MIXR identifier alphabet (edl_scanner.l, class L).
bool is_edl_ident(char c) {
  if (is_alpha(c) || is_digit(c)) return true;
  switch (c) {
    case '~':
    case '!':
    case '@':
    case '#':
    case '$':
    case '%':
    case '^':
    case '&':
    case '*':
    case '-':
    case '_':
    case '+':
    case '=':
    case '<':
    case '>':
    case '?':
    case '/':
      return true;
    default:
      return false;
  }
}

std::string show_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u < 0x7f) return std::string("'") + c + "'";
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", u);
  return std::string("byte ") + buf;
}

}  // namespace

std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::End:
      return "end of file";
    case TokenKind::LParen:
      return "'('";
    case TokenKind::RParen:
      return "')'";
    case TokenKind::LBrace:
      return "'{'";
    case TokenKind::RBrace:
      return "'}'";
    case TokenKind::LBracket:
      return "'['";
    case TokenKind::RBracket:
      return "']'";
    case TokenKind::Comma:
      return "','";
    case TokenKind::Colon:
      return "':'";
    case TokenKind::Label:
      return "label '" + clip(token.text) + ":'";
    case TokenKind::Identifier:
      return "identifier '" + clip(token.text) + "'";
    case TokenKind::Number:
      return "number " + clip(token.text);
    case TokenKind::String:
      return "string \"" + clip(token.text) + "\"";
    case TokenKind::Hash:
      return "'#'";
    case TokenKind::Punct:
      return "'" + clip(token.text) + "'";
    case TokenKind::Invalid:
      return "invalid input";
  }
  return "token";
}

Lexer::Lexer(std::string_view text, std::uint32_t file_id, Diagnostics& diags)
    : text_(text), file_id_(file_id), diags_(diags) {
  // A UTF-8 byte order mark (some Windows editors write one) is not part of the text.
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") {
    pos_ = 3;
    line_begin_ = 3;
  }
}

Location Lexer::here() const {
  return Location{file_id_, line_, static_cast<std::uint32_t>(pos_ - line_begin_ + 1)};
}

void Lexer::seek(std::size_t offset, std::uint32_t line, std::uint32_t column) {
  pos_ = offset;
  line_ = line;
  line_begin_ = offset >= column - 1 ? offset - (column - 1) : 0;
  line_start_ = false;
}

void Lexer::error(const Location& loc, std::string message) {
  if (!quiet_) diags_.error(loc, std::move(message));
}

void Lexer::advance_newline() {
  ++pos_;
  ++line_;
  line_begin_ = pos_;
}

bool Lexer::skip_space(bool stop_at_newline) {
  bool crossed = false;
  const std::size_t n = text_.size();
  while (pos_ < n) {
    const char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f') {
      ++pos_;
    } else if (c == '\n') {
      if (stop_at_newline) return crossed;
      advance_newline();
      crossed = true;
    } else if (c == '\\' && pos_ + 1 < n && text_[pos_ + 1] == '\n') {
      ++pos_;
      advance_newline();
    } else if (c == '\\' && pos_ + 2 < n && text_[pos_ + 1] == '\r' && text_[pos_ + 2] == '\n') {
      pos_ += 2;
      advance_newline();
    } else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '/') {
      // Line comment; a backslash-newline continues it, as in C.
      while (pos_ < n && text_[pos_] != '\n') {
        if (text_[pos_] == '\\' && pos_ + 1 < n && text_[pos_ + 1] == '\n') {
          ++pos_;
          advance_newline();
        } else {
          ++pos_;
        }
      }
    } else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '*') {
      const Location start = here();
      pos_ += 2;
      bool closed = false;
      while (pos_ < n) {
        if (text_[pos_] == '*' && pos_ + 1 < n && text_[pos_ + 1] == '/') {
          pos_ += 2;
          closed = true;
          break;
        }
        if (text_[pos_] == '\n') {
          advance_newline();
        } else {
          ++pos_;
        }
      }
      // Reported even in skipped #if blocks: the rest of the file would vanish silently.
      if (!closed) diags_.error(start, "unterminated /* comment");
    } else {
      break;
    }
  }
  if (crossed) line_start_ = true;
  return crossed;
}

bool Lexer::skip_rest_of_line() {
  return scan_rest_of_line(nullptr);
}

std::string Lexer::read_rest_of_line() {
  std::string text;
  scan_rest_of_line(&text);
  return text;
}

bool Lexer::scan_rest_of_line(std::string* text) {
  const std::size_t n = text_.size();
  auto take = [&](std::size_t count) {
    if (text != nullptr) text->append(text_.substr(pos_, count));
    pos_ += count;
  };
  bool junk = false;
  for (;;) {
    const std::size_t before = pos_;
    skip_space(true);
    if (pos_ >= n || text_[pos_] == '\n') return junk;
    if (text != nullptr && junk && pos_ != before) *text += ' ';
    junk = true;
    if (text_[pos_] != '"') {
      take(1);
      continue;
    }
    // A string is one unit, so a "//" inside it is not taken for a comment; a backslash-newline
    // inside it continues it on the next line.
    take(1);
    while (pos_ < n && text_[pos_] != '"' && text_[pos_] != '\n') {
      if (text_[pos_] == '\\' && pos_ + 1 < n && text_[pos_ + 1] == '\n') {
        ++pos_;
        advance_newline();
      } else if (text_[pos_] == '\\' && pos_ + 1 < n) {
        take(2);
      } else {
        take(1);
      }
    }
    if (pos_ < n && text_[pos_] == '"') take(1);
  }
}

bool Lexer::read_angle_path(std::string& path, Location& where) {
  skip_space(true);
  if (pos_ >= text_.size() || text_[pos_] != '<') return false;
  std::size_t end = pos_ + 1;
  while (end < text_.size() && text_[end] != '>' && text_[end] != '\n') ++end;
  if (end >= text_.size() || text_[end] != '>') return false;
  where = here();
  path.assign(text_.substr(pos_ + 1, end - pos_ - 1));
  pos_ = end + 1;
  return true;
}

Token Lexer::next(LexMode mode) {
  for (;;) {
    skip_space(false);
    Token tok;
    tok.at_line_start = line_start_;
    tok.location = here();
    if (pos_ >= text_.size()) {
      tok.kind = TokenKind::End;
      return tok;
    }
    line_start_ = false;
    const char c = text_[pos_];
    auto single = [&](TokenKind k) {
      tok.kind = k;
      ++pos_;
      return tok;
    };
    switch (c) {
      case '(':
        return single(TokenKind::LParen);
      case ')':
        return single(TokenKind::RParen);
      case '{':
        return single(TokenKind::LBrace);
      case '}':
        return single(TokenKind::RBrace);
      case '[':
        return single(TokenKind::LBracket);
      case ']':
        return single(TokenKind::RBracket);
      case ',':
        return single(TokenKind::Comma);
      case '"':
        return lex_string(std::move(tok));
      default:
        break;
    }
    if (c == '#' && tok.at_line_start) return single(TokenKind::Hash);
    if (mode == LexMode::C) return lex_c(std::move(tok));
    if (c == ':') return single(TokenKind::Colon);
    Token word = lex_edl_word(std::move(tok));
    if (word.kind != TokenKind::End) return word;
    error(word.location, "unexpected character " + show_char(c));
    ++pos_;
    word.kind = TokenKind::Invalid;
    return word;
  }
}

Token Lexer::lex_string(Token tok) {
  const std::size_t n = text_.size();
  ++pos_;  // opening quote
  tok.kind = TokenKind::String;
  for (;;) {
    if (pos_ >= n || text_[pos_] == '\n') {
      error(tok.location, "unterminated string (a string must end on the line it starts)");
      return tok;
    }
    const char c = text_[pos_];
    if (c == '"') {
      ++pos_;
      return tok;
    }
    if (c != '\\') {
      tok.text += c;
      ++pos_;
      continue;
    }
    if (pos_ + 1 >= n) {
      ++pos_;
      continue;
    }
    const char e = text_[pos_ + 1];
    if (e == '\n') {
      ++pos_;
      advance_newline();
      continue;
    }
    pos_ += 2;
    switch (e) {
      case 'n':
        tok.text += '\n';
        break;
      case 't':
        tok.text += '\t';
        break;
      case 'r':
        tok.text += '\r';
        break;
      case '0':
        tok.text += '\0';
        break;
      case 'a':
        tok.text += '\a';
        break;
      case 'b':
        tok.text += '\b';
        break;
      case 'f':
        tok.text += '\f';
        break;
      case 'v':
        tok.text += '\v';
        break;
      case '\\':
      case '"':
      case '\'':
      case '?':
        tok.text += e;
        break;
      default:
        // Unknown escapes stay as written (e.g. a Windows path "C:\data").
        tok.text += '\\';
        tok.text += e;
        break;
    }
  }
}

std::size_t Lexer::match_number(std::size_t at, bool& is_integer) const {
  const std::size_t n = text_.size();
  std::size_t i = at;
  if (i < n && (text_[i] == '+' || text_[i] == '-')) ++i;
  auto suffix = [&](std::string_view letters) {
    while (i < n && letters.find(text_[i]) != std::string_view::npos) ++i;
  };
  if (i + 2 < n && text_[i] == '0' && (text_[i + 1] == 'x' || text_[i + 1] == 'X') &&
      is_hex(text_[i + 2])) {
    i += 2;
    while (i < n && is_hex(text_[i])) ++i;
    suffix("uUlL");
    is_integer = true;
    return i - at;
  }
  std::size_t int_digits = 0;
  while (i < n && is_digit(text_[i])) {
    ++i;
    ++int_digits;
  }
  bool dot = false;
  std::size_t frac_digits = 0;
  if (i < n && text_[i] == '.') {
    const std::size_t save = i;
    ++i;
    while (i < n && is_digit(text_[i])) {
      ++i;
      ++frac_digits;
    }
    if (int_digits + frac_digits == 0) i = save;
    dot = int_digits + frac_digits > 0;
  }
  if (int_digits + frac_digits == 0) return 0;
  bool exponent = false;
  if (i < n && (text_[i] == 'e' || text_[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < n && (text_[j] == '+' || text_[j] == '-')) ++j;
    if (j < n && is_digit(text_[j])) {
      while (j < n && is_digit(text_[j])) ++j;
      i = j;
      exponent = true;
    }
  }
  if (!dot && !exponent) {
    suffix("uUlL");
    is_integer = true;
  } else {
    if (i < n && (text_[i] == 'f' || text_[i] == 'F' || text_[i] == 'l' || text_[i] == 'L')) ++i;
    is_integer = false;
  }
  return i - at;
}

std::size_t Lexer::match_word(std::size_t at) const {
  std::size_t i = at;
  const std::size_t n = text_.size();
  while (i < n && is_edl_ident(text_[i])) {
    // A comment may follow a word directly (the C preprocessor strips it there too).
    if (text_[i] == '/' && i + 1 < n && (text_[i + 1] == '/' || text_[i + 1] == '*')) break;
    ++i;
  }
  return i - at;
}

namespace {

// For a decimal literal (digits, point, exponent; no sign) that from_chars found out of range:
// true when it is too large for a double, false when it is too small (closer to 0 than any).
bool too_large(std::string_view s) {
  std::size_t i = 0;
  long long lead = 0;  // significant digits before the point
  while (i < s.size() && is_digit(s[i])) {
    if (lead > 0 || s[i] != '0') ++lead;
    ++i;
  }
  long long e10 = lead - 1;  // decimal exponent of the first significant digit
  if (lead == 0 && i < s.size() && s[i] == '.') {
    long long zeros = 0;
    for (++i; i < s.size() && s[i] == '0'; ++i) ++zeros;
    e10 = -zeros - 1;
  }
  while (i < s.size() && s[i] != 'e' && s[i] != 'E') ++i;
  long long exp = 0;
  bool negative = false;
  if (i < s.size()) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
    for (; i < s.size() && is_digit(s[i]); ++i) {
      if (exp < 1'000'000'000) exp = exp * 10 + (s[i] - '0');  // saturates: only the sign matters
    }
  }
  return e10 + (negative ? -exp : exp) > 0;
}

// An integer literal beyond 64 bits, as the nearest double (inf when beyond that too).
double wide_integer(std::string_view digits, int base) {
  if (base == 10) {
    double v = std::numeric_limits<double>::infinity();
    const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    return res.ec == std::errc() ? v : std::numeric_limits<double>::infinity();
  }
  double v = 0.0;
  for (char c : digits) {
    const int d = is_digit(c) ? c - '0' : (c | 0x20) - 'a' + 10;
    v = v * base + d;
  }
  return v;
}

}  // namespace

void Lexer::set_number(Token& tok) {
  std::string_view body = tok.text;
  bool negative = false;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  const bool hex = body.size() > 1 && body[0] == '0' && (body[1] == 'x' || body[1] == 'X');
  const std::string_view strip = tok.is_integer ? "uUlL" : "fFlL";
  while (!body.empty() && strip.find(body.back()) != std::string_view::npos) body.remove_suffix(1);
  if (tok.is_integer) {
    int base = 10;
    if (hex) {
      body.remove_prefix(2);
      base = 16;
    } else if (body.size() > 1 && body[0] == '0' &&
               body.find_first_of("89") == std::string_view::npos) {
      base = 8;  // C and MIXR read a leading zero as octal
    }
    unsigned long long v = 0;
    const auto res = std::from_chars(body.data(), body.data() + body.size(), v, base);
    // Too large for 64 bits: keep the magnitude as a double.
    tok.number = res.ec == std::errc() ? static_cast<double>(v) : wide_integer(body, base);
  } else {
    const auto res = std::from_chars(body.data(), body.data() + body.size(), tok.number);
    if (res.ec == std::errc::result_out_of_range) {
      if (too_large(body)) {
        tok.number = std::numeric_limits<double>::infinity();
      } else {
        // As C compilers do (with a warning): 0 is the nearest double.
        tok.number = 0.0;
        if (!quiet_) {
          diags_.warning(tok.location,
                         "number " + clip(tok.text) + " is closer to 0 than any double; read as 0");
        }
      }
    }
  }
  if (!std::isfinite(tok.number)) {
    // Reported here, where the literal is written, for every slot kind alike: the value would
    // otherwise arrive as 0 or infinity and pass a range check it should fail.
    error(tok.location, "number out of range: " + clip(tok.text) +
                            " (the largest magnitude a number may have is about 1.8e308)");
    tok.kind = TokenKind::Invalid;
    tok.number = 0.0;
    return;
  }
  if (negative) tok.number = -tok.number;
}

Token Lexer::lex_edl_word(Token tok) {
  bool is_integer = false;
  const std::size_t num_len = match_number(pos_, is_integer);
  const std::size_t word_len = match_word(pos_);
  const bool label =
      word_len > 0 && pos_ + word_len < text_.size() && text_[pos_ + word_len] == ':';
  const std::size_t word_total = label ? word_len + 1 : word_len;
  if (num_len > 0 && num_len >= word_total) {
    tok.kind = TokenKind::Number;
    tok.is_integer = is_integer;
    tok.text.assign(text_.substr(pos_, num_len));
    pos_ += num_len;
    set_number(tok);
    return tok;
  }
  if (word_len == 0) {
    tok.kind = TokenKind::End;
    return tok;
  }
  tok.kind = label ? TokenKind::Label : TokenKind::Identifier;
  tok.text.assign(text_.substr(pos_, word_len));
  pos_ += word_total;
  return tok;
}

Token Lexer::lex_c(Token tok) {
  const std::size_t n = text_.size();
  const char c = text_[pos_];
  std::size_t i = pos_;
  if (is_alpha(c) || c == '_') {
    while (i < n && is_c_ident(text_[i])) ++i;
    tok.kind = TokenKind::Identifier;
  } else if (is_digit(c)) {
    // A preprocessing number: digits, letters, '_' and '.'; validated by the evaluator.
    while (i < n && (is_c_ident(text_[i]) || text_[i] == '.')) ++i;
    tok.kind = TokenKind::Number;
  } else {
    static constexpr std::string_view kTwo[] = {"&&", "||", "==", "!=", "<=", ">=", "<<", ">>"};
    tok.kind = TokenKind::Punct;
    i = pos_ + 1;
    for (std::string_view two : kTwo) {
      if (text_.substr(pos_, 2) == two) i = pos_ + 2;
    }
  }
  tok.text.assign(text_.substr(pos_, i - pos_));
  pos_ = i;
  return tok;
}

}  // namespace aerie::edl
