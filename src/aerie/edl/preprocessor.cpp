#include "aerie/edl/preprocessor.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <limits>
#include <optional>
#include <system_error>

namespace aerie::edl {

namespace fs = std::filesystem;

// Where macro arguments and rescanned replacement text come from: either the lexer of the
// file being read, or a list of tokens (which may fall back to an enclosing source so that a
// function-like macro name at the end of a replacement can take its arguments from the text
// after the macro use, as in C).
class Preprocessor::Source {
 public:
  virtual ~Source() = default;
  // The next token of this source itself, or nullopt at its end.
  virtual std::optional<Token> take_own() = 0;
  // Like take_own, but continues into the enclosing source.
  virtual std::optional<Token> take() = 0;
  virtual bool next_is_lparen() = 0;
};

namespace {

class LexerSource final : public Preprocessor::Source {
 public:
  explicit LexerSource(Lexer& lexer) : lexer_(lexer) {}
  std::optional<Token> take_own() override {
    const Lexer::Mark m = lexer_.mark();
    Token t = lexer_.next(LexMode::Edl);
    // A directive line ends any macro call: the directive is processed by the caller.
    if (t.kind == TokenKind::End || (t.kind == TokenKind::Hash && t.at_line_start)) {
      lexer_.reset(m);
      return std::nullopt;
    }
    return t;
  }
  std::optional<Token> take() override { return take_own(); }
  bool next_is_lparen() override {
    const Lexer::Mark m = lexer_.mark();
    const Token t = lexer_.next(LexMode::Edl);
    lexer_.reset(m);
    return t.kind == TokenKind::LParen;
  }

 private:
  Lexer& lexer_;
};

class ListSource final : public Preprocessor::Source {
 public:
  ListSource(std::vector<Token>& tokens, Preprocessor::Source* parent)
      : tokens_(tokens), parent_(parent) {}
  std::optional<Token> take_own() override {
    if (index_ >= tokens_.size()) return std::nullopt;
    return std::move(tokens_[index_++]);
  }
  std::optional<Token> take() override {
    if (index_ < tokens_.size()) return std::move(tokens_[index_++]);
    if (parent_ != nullptr) return parent_->take();
    return std::nullopt;
  }
  bool next_is_lparen() override {
    if (index_ < tokens_.size()) return tokens_[index_].kind == TokenKind::LParen;
    return parent_ != nullptr && parent_->next_is_lparen();
  }

 private:
  std::vector<Token>& tokens_;
  Preprocessor::Source* parent_;
  std::size_t index_ = 0;
};

bool same_body(const std::vector<Token>& a, const std::vector<Token>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].kind != b[i].kind || a[i].text != b[i].text) return false;
  }
  return true;
}

// Integer expressions of #if / #elif, over C-mode tokens after macro expansion.
class ExpressionEvaluator final {
 public:
  ExpressionEvaluator(const std::vector<Token>& tokens, Diagnostics& diags, Location at)
      : tokens_(tokens), diags_(diags), at_(at) {}

  std::optional<std::int64_t> evaluate() {
    if (tokens_.empty()) {
      fail(at_, "#if with no expression");
      return std::nullopt;
    }
    const std::int64_t v = conditional();
    if (!failed_ && pos_ < tokens_.size()) {
      fail(tokens_[pos_].location, "bad #if expression: unexpected " + describe(tokens_[pos_]));
    }
    if (failed_) return std::nullopt;
    return v;
  }

 private:
  static constexpr std::size_t kMaxDepth = 200;

  void fail(const Location& loc, std::string message) {
    if (!failed_) diags_.error(loc, std::move(message));
    failed_ = true;
  }
  bool is(std::string_view punct) const {
    return pos_ < tokens_.size() && tokens_[pos_].kind == TokenKind::Punct &&
           tokens_[pos_].text == punct;
  }
  Location where() const { return pos_ < tokens_.size() ? tokens_[pos_].location : at_; }

  // Arithmetic wraps like unsigned C arithmetic instead of overflowing (undefined behaviour).
  static std::int64_t wrap(std::uint64_t v) { return static_cast<std::int64_t>(v); }
  static std::uint64_t u(std::int64_t v) { return static_cast<std::uint64_t>(v); }

  std::int64_t conditional() {
    if (++depth_ > kMaxDepth) {
      fail(where(), "bad #if expression: nested too deeply");
      return 0;
    }
    std::int64_t c = binary(0);
    if (is("?")) {
      ++pos_;
      const std::int64_t a = conditional();
      if (!is(":")) {
        fail(where(), "bad #if expression: expected ':' of '?:'");
        --depth_;
        return 0;
      }
      ++pos_;
      const std::int64_t b = conditional();
      c = c != 0 ? a : b;
    }
    --depth_;
    return c;
  }

  static int precedence(std::string_view op) {
    static constexpr std::pair<std::string_view, int> kOps[] = {
        {"||", 1}, {"&&", 2}, {"|", 3}, {"^", 4},  {"&", 5},  {"==", 6},
        {"!=", 6}, {"<", 7},  {">", 7}, {"<=", 7}, {">=", 7}, {"<<", 8},
        {">>", 8}, {"+", 9},  {"-", 9}, {"*", 10}, {"/", 10}, {"%", 10}};
    for (const auto& [name, prec] : kOps) {
      if (name == op) return prec;
    }
    return 0;
  }

  std::int64_t binary(int min_prec) {
    std::int64_t lhs = unary();
    while (!failed_ && pos_ < tokens_.size() && tokens_[pos_].kind == TokenKind::Punct) {
      const Token& op = tokens_[pos_];
      const int prec = precedence(op.text);
      if (prec == 0 || prec <= min_prec) break;
      ++pos_;
      const std::int64_t rhs = binary(prec);
      lhs = apply(op, lhs, rhs);
    }
    return lhs;
  }

  std::int64_t apply(const Token& op, std::int64_t a, std::int64_t b) {
    const std::string& o = op.text;
    if (o == "||") return (a != 0 || b != 0) ? 1 : 0;
    if (o == "&&") return (a != 0 && b != 0) ? 1 : 0;
    if (o == "|") return a | b;
    if (o == "^") return a ^ b;
    if (o == "&") return a & b;
    if (o == "==") return a == b ? 1 : 0;
    if (o == "!=") return a != b ? 1 : 0;
    if (o == "<") return a < b ? 1 : 0;
    if (o == ">") return a > b ? 1 : 0;
    if (o == "<=") return a <= b ? 1 : 0;
    if (o == ">=") return a >= b ? 1 : 0;
    if (o == "<<") return wrap(u(a) << (u(b) & 63U));
    if (o == ">>") return a >> (u(b) & 63U);
    if (o == "+") return wrap(u(a) + u(b));
    if (o == "-") return wrap(u(a) - u(b));
    if (o == "*") return wrap(u(a) * u(b));
    if (b == 0) {
      fail(op.location, "bad #if expression: division by zero");
      return 0;
    }
    if (a == std::numeric_limits<std::int64_t>::min() && b == -1) return o == "/" ? a : 0;
    return o == "/" ? a / b : a % b;
  }

  std::int64_t unary() {
    if (++depth_ > kMaxDepth) {
      fail(where(), "bad #if expression: nested too deeply");
      return 0;
    }
    std::int64_t v = 0;
    if (is("!") || is("~") || is("-") || is("+")) {
      const std::string op = tokens_[pos_++].text;
      const std::int64_t x = unary();
      v = op == "!" ? (x == 0 ? 1 : 0) : op == "~" ? ~x : op == "-" ? wrap(0 - u(x)) : x;
    } else {
      v = primary();
    }
    --depth_;
    return v;
  }

  std::int64_t primary() {
    if (pos_ >= tokens_.size()) {
      fail(where(), "bad #if expression: expected a value at the end of the line");
      return 0;
    }
    const Token& t = tokens_[pos_];
    if (t.kind == TokenKind::LParen) {
      ++pos_;
      const std::int64_t v = conditional();
      if (pos_ >= tokens_.size() || tokens_[pos_].kind != TokenKind::RParen) {
        fail(where(), "bad #if expression: expected ')'");
        return 0;
      }
      ++pos_;
      return v;
    }
    if (t.kind == TokenKind::Identifier) {
      ++pos_;
      return 0;  // an identifier that is not a macro counts as 0, as in C
    }
    if (t.kind == TokenKind::Number) {
      ++pos_;
      return number(t);
    }
    if (t.kind == TokenKind::Invalid) {
      failed_ = true;  // already reported
      return 0;
    }
    fail(t.location, "bad #if expression: unexpected " + describe(t));
    return 0;
  }

  std::int64_t number(const Token& t) {
    std::string_view s = t.text;
    while (!s.empty() &&
           (s.back() == 'u' || s.back() == 'U' || s.back() == 'l' || s.back() == 'L')) {
      s.remove_suffix(1);
    }
    int base = 10;
    if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
      s.remove_prefix(2);
      base = 16;
    } else if (s.size() > 1 && s[0] == '0') {
      base = 8;
    }
    std::uint64_t v = 0;
    const auto res = std::from_chars(s.data(), s.data() + s.size(), v, base);
    if (res.ec == std::errc::result_out_of_range) {
      fail(t.location, "bad #if expression: '" + clip(t.text) + "' does not fit in 64 bits");
      return 0;
    }
    if (res.ec != std::errc() || res.ptr != s.data() + s.size()) {
      fail(t.location, "bad #if expression: '" + clip(t.text) + "' is not an integer");
      return 0;
    }
    return wrap(v);
  }

  const std::vector<Token>& tokens_;
  Diagnostics& diags_;
  Location at_;
  std::size_t pos_ = 0;
  std::size_t depth_ = 0;
  bool failed_ = false;
};

}  // namespace

Preprocessor::Preprocessor(const ReadOptions& options, SourceManager& sources, Diagnostics& diags)
    : options_(options), sources_(sources), diags_(diags) {}

std::uint32_t Preprocessor::add_file(std::string name, std::string text,
                                     const Location& included_from) {
  texts_.push_back(text);
  return sources_.add(SourceFile{std::move(name), std::move(text), included_from});
}

bool Preprocessor::over_error_limit() const {
  return options_.max_errors != 0 && diags_.error_count() >= options_.max_errors;
}

void Preprocessor::define_command_line() {
  if (options_.defines.empty()) return;
  // -D NAME=VALUE is read as the line `#define NAME VALUE` of a file named <command line>.
  std::string text;
  for (const auto& [name, value] : options_.defines) {
    // An empty VALUE defines NAME as empty.
    text.append("#define ").append(name).append(" ").append(value).append("\n");
  }
  const std::uint32_t id = add_file("<command line>", std::move(text), Location{});
  process(id, fs::path());
  out_.clear();  // a -D value cannot produce scenario tokens
}

std::vector<Token> Preprocessor::run_file(const fs::path& path) {
  define_command_line();
  std::string text;
  if (read_text(path, Location{}, text)) {
    const std::uint32_t id = add_file(path.string(), std::move(text), Location{});
    std::error_code ec;
    include_stack_.push_back(fs::weakly_canonical(path, ec).string());
    process(id, path.parent_path());
    include_stack_.pop_back();
  }
  Token end;
  end.location = end_location_;
  out_.push_back(end);
  return std::move(out_);
}

std::vector<Token> Preprocessor::run_string(std::string_view text, std::string_view name) {
  define_command_line();
  const std::uint32_t id = add_file(std::string(name), std::string(text), Location{});
  if (text.size() > options_.max_file_size_bytes) {
    diags_.error(Location{id, 1, 1}, "input is larger than the limit of " +
                                         std::to_string(options_.max_file_size_bytes) + " bytes");
  } else {
    process(id, fs::path());
  }
  Token end;
  end.location = end_location_.line == 0 ? Location{id, 1, 1} : end_location_;
  out_.push_back(end);
  return std::move(out_);
}

bool Preprocessor::read_text(const fs::path& path, const Location& from, std::string& text) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    diags_.error(from, "cannot open '" + clip(path.string()) + "': no such file");
    return false;
  }
  // Only regular files: a device (/dev/zero) or a FIFO would never end or block forever.
  if (!fs::is_regular_file(st)) {
    diags_.error(from, "cannot read '" + clip(path.string()) + "': not a regular file");
    return false;
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size > options_.max_file_size_bytes) {
    diags_.error(from, "cannot read '" + clip(path.string()) + "': larger than the limit of " +
                           std::to_string(options_.max_file_size_bytes) + " bytes");
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diags_.error(from, "cannot open '" + clip(path.string()) + "'");
    return false;
  }
  text.resize(static_cast<std::size_t>(size));
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return true;
}

void Preprocessor::emit_invalid(std::vector<Token>& out, const Token& at) {
  Token bad;
  bad.kind = TokenKind::Invalid;
  bad.location = at.location;
  bad.text = at.text;
  emit(out, std::move(bad));
}

void Preprocessor::emit(std::vector<Token>& out, Token tok) {
  if (token_limit_hit_) return;
  if (++token_count_ > options_.max_tokens) {
    token_limit_hit_ = true;
    diags_.error(tok.location, "input too large: more than " + std::to_string(options_.max_tokens) +
                                   " tokens after preprocessing");
    return;
  }
  out.push_back(std::move(tok));
}

void Preprocessor::process(std::uint32_t file_id, const fs::path& dir) {
  Lexer lexer(texts_.back(), file_id, diags_);  // the text this file was just added with
  FileContext ctx{&lexer, texts_.back(), file_id, dir, {}};
  LexerSource src(lexer);
  while (!token_limit_hit_ && !over_error_limit()) {
    Token t = lexer.next(LexMode::Edl);
    if (t.kind == TokenKind::End) break;
    if (t.kind == TokenKind::Hash && t.at_line_start) {
      directive(ctx, t);
      lexer.set_quiet(ctx.skipping());
      continue;
    }
    if (ctx.skipping()) continue;
    if (t.kind == TokenKind::Identifier) {
      auto it = macros_.find(t.text);
      if (it != macros_.end()) {
        macros_read_.insert(t.text);
        expand(it->second, t, src, 1, out_, LexMode::Edl);
        continue;
      }
    }
    emit(out_, std::move(t));
  }
  end_location_ = lexer.here();  // the root file finishes last: where its input ends
  for (const Conditional& c : ctx.conditionals) {
    diags_.error(c.location, "unterminated #if: no #endif before the end of the file");
  }
}

std::vector<Token> Preprocessor::line_tokens(Lexer& lexer, LexMode mode) {
  std::vector<Token> tokens;
  for (;;) {
    const Lexer::Mark m = lexer.mark();
    Token t = lexer.next(mode);
    if (t.kind == TokenKind::End || t.at_line_start) {
      lexer.reset(m);
      return tokens;
    }
    tokens.push_back(std::move(t));
  }
}

void Preprocessor::directive(FileContext& ctx, const Token& hash) {
  Lexer& lx = *ctx.lexer;
  const Lexer::Mark m = lx.mark();
  const Token name = lx.next(LexMode::C);
  if (name.kind == TokenKind::End || name.at_line_start) {
    lx.reset(m);  // a lone '#' is the null directive
    return;
  }
  const std::string& d = name.text;
  const bool conditional =
      d == "if" || d == "ifdef" || d == "ifndef" || d == "elif" || d == "else" || d == "endif";
  if (name.kind != TokenKind::Identifier || (!conditional && ctx.skipping())) {
    if (name.kind != TokenKind::Identifier && !ctx.skipping()) {
      diags_.error(name.location, "invalid preprocessor directive: " + describe(name));
    }
    lx.skip_rest_of_line();
    return;
  }
  auto extra = [&](const char* what) {
    if (lx.skip_rest_of_line() && !ctx.skipping()) {
      diags_.warning(name.location, std::string("extra tokens after #") + what + " ignored");
    }
  };
  auto macro_name = [&](const char* what) -> std::optional<Token> {
    const Lexer::Mark mm = lx.mark();
    Token t = lx.next(LexMode::C);
    if (t.kind != TokenKind::Identifier || t.at_line_start) {
      if (t.at_line_start || t.kind == TokenKind::End) lx.reset(mm);
      diags_.error(t.at_line_start || t.kind == TokenKind::End ? name.location : t.location,
                   std::string("#") + what + " needs a macro name");
      lx.skip_rest_of_line();
      return std::nullopt;
    }
    return t;
  };

  if (d == "ifdef" || d == "ifndef") {
    Conditional c;
    c.location = hash.location;
    c.parent_active = !ctx.skipping();
    bool value = false;
    if (c.parent_active) {
      if (auto t = macro_name(d.c_str())) {
        macros_read_.insert(t->text);
        value = macros_.count(t->text) != 0;
        if (d == "ifndef") value = !value;
        extra(d.c_str());
      }
    } else {
      lx.skip_rest_of_line();
    }
    c.active = c.parent_active && value;
    c.taken = c.active;
    ctx.conditionals.push_back(c);
  } else if (d == "if") {
    Conditional c;
    c.location = hash.location;
    c.parent_active = !ctx.skipping();
    bool value = false;
    if (c.parent_active) {
      value = eval_condition(ctx, name);
    } else {
      lx.skip_rest_of_line();
    }
    c.active = c.parent_active && value;
    c.taken = c.active;
    ctx.conditionals.push_back(c);
  } else if (d == "elif") {
    if (ctx.conditionals.empty()) {
      diags_.error(hash.location, "#elif without #if");
      lx.skip_rest_of_line();
      return;
    }
    Conditional& c = ctx.conditionals.back();
    if (c.seen_else) diags_.error(hash.location, "#elif after #else");
    if (!c.parent_active || c.taken) {
      c.active = false;
      lx.skip_rest_of_line();
    } else {
      c.active = eval_condition(ctx, name);
      c.taken = c.active;
    }
  } else if (d == "else") {
    if (ctx.conditionals.empty()) {
      diags_.error(hash.location, "#else without #if");
      lx.skip_rest_of_line();
      return;
    }
    Conditional& c = ctx.conditionals.back();
    if (c.seen_else) {
      diags_.error(hash.location, "second #else for the same #if");
      diags_.note(c.location, "the #if is here");
    }
    c.seen_else = true;
    c.active = c.parent_active && !c.taken;
    c.taken = true;
    extra("else");
  } else if (d == "endif") {
    if (ctx.conditionals.empty()) {
      diags_.error(hash.location, "#endif without #if");
      lx.skip_rest_of_line();
      return;
    }
    ctx.conditionals.pop_back();
    extra("endif");
  } else if (d == "include") {
    do_include(ctx, hash);
  } else if (d == "define") {
    do_define(ctx, name);
  } else if (d == "undef") {
    if (auto t = macro_name("undef")) {
      macros_.erase(t->text);
      extra("undef");
    }
  } else if (d == "error" || d == "warning") {
    // The message as written (not macro-expanded, as in C): `#error 0, 1` says "0, 1".
    const std::string text = lx.read_rest_of_line();
    if (d == "error") {
      diags_.error(hash.location, "#error " + clip(text));
    } else {
      diags_.warning(hash.location, "#warning " + clip(text));
    }
  } else if (d == "pragma" || d == "line" || d == "ident") {
    lx.skip_rest_of_line();  // accepted and ignored, as cpp output and MIXR tolerate them
  } else {
    diags_.error(name.location, "unknown preprocessor directive '#" + clip(d) + "'");
    lx.skip_rest_of_line();
  }
}

bool Preprocessor::eval_condition(FileContext& ctx, const Token& directive_name) {
  std::vector<Token> line = line_tokens(*ctx.lexer, LexMode::C);
  ListSource src(line, nullptr);
  std::vector<Token> expanded;
  expand_all(src, 1, expanded, LexMode::C);
  ExpressionEvaluator eval(expanded, diags_, directive_name.location);
  const std::optional<std::int64_t> v = eval.evaluate();
  return v.has_value() && *v != 0;
}

void Preprocessor::do_include(FileContext& ctx, const Token& hash) {
  Lexer& lx = *ctx.lexer;
  std::string name;
  Location where;
  if (!lx.read_angle_path(name, where)) {
    const Lexer::Mark m = lx.mark();
    const Token t = lx.next(LexMode::Edl);
    if (t.kind != TokenKind::String || t.at_line_start) {
      if (t.at_line_start || t.kind == TokenKind::End) lx.reset(m);
      diags_.error(t.at_line_start || t.kind == TokenKind::End ? hash.location : t.location,
                   "#include expects \"file\" or <file>");
      lx.skip_rest_of_line();
      return;
    }
    name = t.text;
    where = t.location;
  }
  if (lx.skip_rest_of_line()) diags_.warning(where, "extra tokens after #include ignored");
  if (!options_.allow_includes) {
    diags_.error(where, "#include \"" + clip(name) + "\": includes are not allowed here");
    return;
  }
  if (name.empty()) {
    diags_.error(where, "#include with an empty file name");
    return;
  }
  // Search: the including file's folder, then the -I folders in order.
  std::vector<fs::path> searched;
  const fs::path rel(name);
  std::optional<fs::path> found;
  auto try_dir = [&](const fs::path& dir) {
    searched.push_back(dir);
    const fs::path p = dir.empty() ? rel : dir / rel;
    std::error_code ec;
    if (fs::exists(fs::status(p, ec))) found = p;
  };
  if (rel.is_absolute()) {
    try_dir(fs::path());
  } else {
    try_dir(ctx.dir);
    for (const fs::path& dir : options_.include_dirs) {
      if (found) break;
      try_dir(dir);
    }
  }
  if (!found) {
    std::string msg = "cannot find include file '" + clip(name) + "'";
    if (!rel.is_absolute()) {
      msg += " (searched";
      for (std::size_t i = 0; i < searched.size(); ++i) {
        msg +=
            (i == 0 ? " " : ", ") + (searched[i].empty() ? std::string(".") : searched[i].string());
      }
      msg += ")";
    }
    if (options_.missing_includes_are_warnings) {
      skipped_includes_ = true;
      diags_.warning(where, msg + "; skipped");
    } else {
      diags_.error(where, msg);
    }
    return;
  }
  std::error_code ec;
  const std::string canonical = fs::weakly_canonical(*found, ec).string();
  const auto cycle = std::find(include_stack_.begin(), include_stack_.end(), canonical);
  if (cycle != include_stack_.end()) {
    std::string chain;
    for (auto it = cycle; it != include_stack_.end(); ++it) {
      chain += fs::path(*it).filename().string() + " -> ";
    }
    chain += fs::path(canonical).filename().string();
    diags_.error(where, "include cycle: " + chain);
    return;
  }
  if (include_stack_.size() >= options_.max_include_depth) {
    diags_.error(where, "#include nested deeper than " +
                            std::to_string(options_.max_include_depth) + " files");
    return;
  }
  std::string text;
  if (!read_text(*found, where, text)) return;
  const std::uint32_t id = add_file(found->lexically_normal().string(), std::move(text), where);
  include_stack_.push_back(canonical);
  process(id, found->parent_path());
  include_stack_.pop_back();
}

void Preprocessor::do_define(FileContext& ctx, const Token& directive_name) {
  Lexer& lx = *ctx.lexer;
  const Lexer::Mark m = lx.mark();
  const Token name = lx.next(LexMode::C);
  if (name.kind != TokenKind::Identifier || name.at_line_start) {
    const bool nothing = name.at_line_start || name.kind == TokenKind::End;
    if (nothing) lx.reset(m);
    diags_.error(nothing ? directive_name.location : name.location, "#define needs a macro name");
    lx.skip_rest_of_line();
    return;
  }
  if (name.text == "defined") {
    diags_.error(name.location, "'defined' cannot be a macro name");
    lx.skip_rest_of_line();
    return;
  }
  Macro macro;
  macro.name = name.text;
  macro.location = name.location;
  macro.text = ctx.text;
  // Function-like only when '(' follows the name directly, as in C.
  const Lexer::Mark after_name = lx.mark();
  const Token paren = lx.next(LexMode::C);
  const bool glued = paren.kind == TokenKind::LParen && !paren.at_line_start &&
                     paren.location.column == name.location.column + name.text.size() &&
                     paren.location.line == name.location.line;
  if (glued) {
    macro.function_like = true;
    bool ok = false;
    bool expect_name = true;
    for (;;) {
      const Lexer::Mark pm = lx.mark();
      const Token p = lx.next(LexMode::C);
      if (p.kind == TokenKind::End || p.at_line_start) {
        lx.reset(pm);
        break;
      }
      if (p.kind == TokenKind::RParen && (!expect_name || macro.params.empty())) {
        ok = true;
        break;
      }
      if (expect_name && p.kind == TokenKind::Identifier) {
        if (std::find(macro.params.begin(), macro.params.end(), p.text) != macro.params.end()) {
          diags_.error(p.location, "duplicate macro parameter '" + clip(p.text) + "'");
        }
        macro.params.push_back(p.text);
        expect_name = false;
        continue;
      }
      if (!expect_name && p.kind == TokenKind::Comma) {
        expect_name = true;
        continue;
      }
      diags_.error(p.location, "bad parameter list of macro '" + clip(macro.name) +
                                   "': unexpected " + describe(p));
      break;
    }
    if (!ok) {
      if (diags_.all().empty() || diags_.all().back().location.line != name.location.line) {
        diags_.error(name.location,
                     "unterminated parameter list of macro '" + clip(macro.name) + "'");
      }
      lx.skip_rest_of_line();
      return;
    }
  } else {
    lx.reset(after_name);
  }
  const Location body_start = lx.here();
  macro.body_offset = lx.offset();
  macro.body_line = body_start.line;
  macro.body_column = body_start.column;
  macro.body = line_tokens(lx, LexMode::Edl);
  macro.body_end = lx.offset();
  for (Token& t : macro.body) t.at_line_start = false;
  auto it = macros_.find(macro.name);
  if (it != macros_.end()) {
    if (it->second.function_like != macro.function_like || it->second.params != macro.params ||
        !same_body(it->second.body, macro.body)) {
      diags_.warning(name.location, "macro '" + clip(macro.name) + "' redefined");
      diags_.note(it->second.location, "the previous definition is here");
    }
    it->second = std::move(macro);
  } else {
    std::string key = macro.name;
    macros_.emplace(std::move(key), std::move(macro));
  }
}

const std::vector<Token>& Preprocessor::body_of(Macro& macro, LexMode mode) {
  if (mode == LexMode::Edl) return macro.body;
  if (!macro.c_body_ready) {
    // Inside #if the body is read again as C tokens: `A&&B` is one EDL word but three C tokens.
    Lexer lx(macro.text, macro.location.file_id, diags_);
    lx.set_quiet(true);
    lx.seek(macro.body_offset, macro.body_line, macro.body_column);
    while (lx.offset() < macro.body_end) {
      Token t = lx.next(LexMode::C);
      if (t.kind == TokenKind::End || lx.offset() > macro.body_end) break;
      t.at_line_start = false;
      macro.c_body.push_back(std::move(t));
    }
    macro.c_body_ready = true;
  }
  return macro.c_body;
}

void Preprocessor::expand_all(Source& src, std::size_t depth, std::vector<Token>& out,
                              LexMode mode) {
  while (std::optional<Token> t = src.take_own()) {
    if (token_limit_hit_ || depth_limit_hit_) return;
    if (t->kind == TokenKind::Identifier && mode == LexMode::C && t->text == "defined") {
      // defined X / defined(X), evaluated before the macro X could be expanded.
      std::optional<Token> n = src.take_own();
      bool parens = false;
      if (n && n->kind == TokenKind::LParen) {
        parens = true;
        n = src.take_own();
      }
      bool ok = n && n->kind == TokenKind::Identifier;
      if (ok && parens) {
        const std::optional<Token> close = src.take_own();
        ok = close && close->kind == TokenKind::RParen;
      }
      if (!ok) {
        diags_.error(t->location, "bad #if expression: 'defined' needs a macro name");
        out.clear();
        Token bad;
        bad.kind = TokenKind::Invalid;
        bad.location = t->location;
        out.push_back(bad);  // makes the whole expression fail, without a second message
        return;
      }
      macros_read_.insert(n->text);
      Token v;
      v.kind = TokenKind::Number;
      v.text = macros_.count(n->text) != 0 ? "1" : "0";
      v.location = t->location;
      out.push_back(std::move(v));
      continue;
    }
    if (t->kind == TokenKind::Identifier) {
      auto it = macros_.find(t->text);
      // In #if every identifier asks for a macro (one that is not defined counts as 0).
      if (it != macros_.end() || mode == LexMode::C) macros_read_.insert(t->text);
      if (it != macros_.end()) {
        expand(it->second, *t, src, depth, out, mode);
        continue;
      }
    }
    emit(out, std::move(*t));
  }
}

void Preprocessor::expand(Macro& macro, const Token& name, Source& src, std::size_t depth,
                          std::vector<Token>& out, LexMode mode) {
  const auto active = std::find(active_.begin(), active_.end(), &macro);
  if (active != active_.end()) {
    // As in C, a macro's name inside its own expansion is left alone: `#define Autopilot
    // ( Autopilot ... )` is fine. Reaching it again through other macros (A -> B -> A), or a
    // function-like macro calling itself, is almost surely a mistake, so that is an error
    // instead of a silently kept word.
    const bool call = !macro.function_like || src.next_is_lparen();
    if (call && (active + 1 != active_.end() || macro.function_like)) {
      std::string chain;
      for (auto it = active; it != active_.end(); ++it) chain += clip((*it)->name) + " -> ";
      chain += clip(macro.name);
      diags_.error(name.location, "recursive macro: " + chain + " (a macro cannot use itself)");
      if (macro.function_like) {
        // Drop the call's arguments too, so they are not parsed as stray text.
        int level = 0;
        while (std::optional<Token> t = src.take()) {
          if (t->kind == TokenKind::LParen) ++level;
          if (t->kind == TokenKind::RParen && --level == 0) break;
        }
      }
      emit_invalid(out, name);
    } else {
      emit(out, name);
    }
    return;
  }
  if (depth > options_.max_macro_expansion_depth) {
    depth_limit_hit_ = true;
    diags_.error(name.location, "macro expansion nested deeper than " +
                                    std::to_string(options_.max_macro_expansion_depth) +
                                    " levels (runaway macro recursion?)");
    emit_invalid(out, name);
    return;
  }
  std::vector<std::vector<Token>> args;
  if (macro.function_like) {
    if (!src.next_is_lparen()) {
      emit(out, name);  // a function-like macro name without '(' is an ordinary word
      return;
    }
    (void)src.take();
    args.emplace_back();
    int level = 0;
    for (;;) {
      std::optional<Token> t = src.take();
      if (!t) {
        diags_.error(name.location, "unterminated call of macro '" + clip(macro.name) +
                                        "': no ')' before the end of the file or directive");
        emit_invalid(out, name);
        return;
      }
      if (t->kind == TokenKind::LParen) ++level;
      if (t->kind == TokenKind::RParen) {
        if (level == 0) break;
        --level;
      }
      if (t->kind == TokenKind::Comma && level == 0) {
        args.emplace_back();
        continue;
      }
      args.back().push_back(std::move(*t));
    }
    if (macro.params.empty() && args.size() == 1 && args[0].empty()) args.clear();
    if (args.size() != macro.params.size()) {
      diags_.error(name.location, "macro '" + clip(macro.name) + "' takes " +
                                      std::to_string(macro.params.size()) + " argument(s), " +
                                      std::to_string(args.size()) + " given");
      diags_.note(macro.location, "macro '" + clip(macro.name) + "' is defined here");
      emit_invalid(out, name);
      return;
    }
    // Arguments are expanded fully before they are substituted, as in C.
    for (std::vector<Token>& arg : args) {
      ListSource arg_src(arg, nullptr);
      std::vector<Token> expanded;
      expand_all(arg_src, depth + 1, expanded, mode);
      arg = std::move(expanded);
    }
  }
  std::vector<Token> replaced;
  for (const Token& b : body_of(macro, mode)) {
    if (macro.function_like && b.kind == TokenKind::Identifier) {
      const auto p = std::find(macro.params.begin(), macro.params.end(), b.text);
      if (p != macro.params.end()) {
        const auto& arg = args[static_cast<std::size_t>(p - macro.params.begin())];
        replaced.insert(replaced.end(), arg.begin(), arg.end());
        continue;
      }
    }
    Token copy = b;
    copy.location = name.location;
    replaced.push_back(std::move(copy));
  }
  active_.push_back(&macro);
  ListSource rescan(replaced, &src);
  expand_all(rescan, depth + 1, out, mode);
  active_.pop_back();
}

}  // namespace aerie::edl
