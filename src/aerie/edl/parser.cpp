#include "aerie/edl/parser.hpp"

#include <optional>
#include <string>

namespace aerie::edl {

namespace {

std::string at(const Location& loc) {
  return std::to_string(loc.line) + ':' + std::to_string(loc.column);
}

const char* closer_text(TokenKind k) {
  switch (k) {
    case TokenKind::RParen:
      return "')'";
    case TokenKind::RBrace:
      return "'}'";
    default:
      return "']'";
  }
}

bool is_closer(TokenKind k) {
  return k == TokenKind::RParen || k == TokenKind::RBrace || k == TokenKind::RBracket;
}

class Parser final {
 public:
  Parser(const std::vector<Token>& tokens, Diagnostics& diags, const ParseOptions& options)
      : tokens_(tokens),
        diags_(diags),
        max_depth_(options.max_depth),
        max_errors_(options.max_errors),
        lenient_vectors_(options.identifiers_in_vectors_are_warnings) {}

  Document document() {
    Document doc;
    while (!stop()) {
      const Token& t = cur();
      if (t.kind == TokenKind::End) break;
      if (is_closer(t.kind)) {
        error(t.location, "unexpected " + describe(t) + " with nothing open to close");
        ++pos_;
        continue;
      }
      item(doc.items);
    }
    return doc;
  }

 private:
  const Token& cur() {
    while (pos_ + 1 < tokens_.size() && tokens_[pos_].kind == TokenKind::Comma) ++pos_;
    return tokens_[pos_];
  }
  const Token& peek_after_current() {
    cur();
    std::size_t i = pos_ + 1;
    while (i + 1 < tokens_.size() && tokens_[i].kind == TokenKind::Comma) ++i;
    return tokens_[i < tokens_.size() ? i : tokens_.size() - 1];
  }
  void advance() {
    if (pos_ + 1 < tokens_.size()) ++pos_;
  }
  bool stop() {
    if (aborted_) return true;
    if (max_errors_ != 0 && diags_.error_count() >= max_errors_) {
      aborted_ = true;
      diags_.note(cur().location, "too many errors; stopping here");
      return true;
    }
    return false;
  }
  void error(const Location& loc, std::string message) { diags_.error(loc, std::move(message)); }

  // `name:` or `name :` at the current position: consumes it and returns true.
  bool take_label(std::string& name, Location& loc) {
    const Token& t = cur();
    if (t.kind == TokenKind::Label) {
      name = t.text;
      loc = t.location;
      advance();
      return true;
    }
    if (t.kind == TokenKind::Identifier && peek_after_current().kind == TokenKind::Colon) {
      name = t.text;
      loc = t.location;
      advance();
      cur();
      advance();
      return true;
    }
    return false;
  }

  // After a label: is there a value to read? Reports "label has no value" otherwise.
  bool value_follows(const std::string& label, const Location& loc, const char* what) {
    const Token& t = cur();
    if (t.kind == TokenKind::End || is_closer(t.kind)) {
      error(loc,
            std::string(what) + " '" + clip(label) + ":' has no value (found " + describe(t) + ")");
      return false;
    }
    if (t.kind == TokenKind::Label) {
      error(t.location, std::string("expected a value for ") + what + " '" + clip(label) +
                            ":', found " + describe(t));
      return false;
    }
    return true;
  }

  void item(std::vector<ListItem>& items) {
    ListItem it;
    if (take_label(it.label, it.label_location)) {
      if (!value_follows(it.label, it.label_location, "label")) return;
    }
    it.value = value();
    if (it.value) items.push_back(std::move(it));
  }

  NodePtr leaf(NodeKind kind) {
    const Token& t = cur();
    auto n = std::make_unique<Node>();
    n->kind = kind;
    n->location = t.location;
    n->text = t.text;
    n->number = t.number;
    n->is_integer = t.is_integer;
    advance();
    return n;
  }

  NodePtr value() {
    const Token& t = cur();
    switch (t.kind) {
      case TokenKind::Number:
        return leaf(NodeKind::Number);
      case TokenKind::String:
        return leaf(NodeKind::String);
      case TokenKind::Identifier:
        return leaf(NodeKind::Identifier);
      case TokenKind::Invalid:
        advance();  // already reported where it was made
        return nullptr;
      case TokenKind::LParen:
        return nested([this] { return form(); });
      case TokenKind::LBrace:
        return nested([this] { return list(); });
      case TokenKind::LBracket:
        return nested([this] { return vector(); });
      default:
        error(t.location, "unexpected " + describe(t));
        advance();
        return nullptr;
    }
  }

  template <typename F>
  NodePtr nested(F parse) {
    if (depth_ >= max_depth_) {
      error(cur().location,
            "nesting deeper than " + std::to_string(max_depth_) + " levels of ( { [");
      aborted_ = true;
      return nullptr;
    }
    ++depth_;
    NodePtr n = parse();
    --depth_;
    return n;
  }

  // A closer that no open construct is waiting for is an extra one: reported and skipped, so
  // the construct around it still closes where it should. Returns true when it was one.
  bool stray_closer(const Token& t) {
    if (!is_closer(t.kind)) return false;
    for (const Open& o : open_) {
      if (o.closer == t.kind) return false;
    }
    error(t.location, "unexpected " + describe(t) + ": nothing open here that it would close");
    advance();
    return true;
  }

  // At a token that cannot continue the construct opened by `open`: the matching closer is
  // consumed; anything else is reported (once per offending token) and left for the caller.
  void close(const Token& open, std::size_t open_index, TokenKind expected,
             const std::string& what) {
    const Token& t = cur();
    if (t.kind == expected) {
      if (open_.size() >= 2) {
        open_[open_.size() - 2].last_child =
            Closed{open.location, t.location, what, open_index, pos_};
      }
      advance();
      return;
    }
    if (t.kind == TokenKind::End) {
      error(open.location, describe(open) + " of " + what + " is never closed: the input ends at " +
                               at(t.location) + " while looking for " + closer_text(expected));
      diags_.note(t.location, "the parser gave up here");
      // When the last closer of the input closed a child of this construct, and that closer
      // is not indented like the line the child starts on, the child probably took in
      // everything after it: the missing closer is then most likely inside the child.
      const std::optional<Closed>& child = open_.back().last_child;
      if (child && last_closer_index() == child->close_index &&
          tokens_[child->close_index].at_line_start &&
          child->close.column != indentation(child->open_index)) {
        diags_.note(child->open, "perhaps a closer is missing inside " + child->what +
                                     " opened here: the last one, at " + at(child->close) +
                                     ", closes it");
      }
      aborted_ = true;
      return;
    }
    if (reported_closer_ != pos_) {
      reported_closer_ = pos_;
      error(t.location, "expected " + std::string(closer_text(expected)) + " to close " +
                            describe(open) + " of " + what + " opened at " + at(open.location) +
                            ", found " + describe(t));
      diags_.note(open.location, "the unclosed " + describe(open) + " is here");
    }
  }

  NodePtr form() {
    const Token open = cur();
    const std::size_t open_index = pos_;
    advance();
    auto n = std::make_unique<Node>();
    n->kind = NodeKind::Form;
    n->location = open.location;
    const Token& type = cur();
    if (type.kind == TokenKind::Identifier) {
      n->text = type.text;
      advance();
    } else {
      error(type.location, "expected a type name after '(', found " + describe(type));
      if (type.kind == TokenKind::Label) advance();
    }
    const std::string what =
        n->text.empty() ? std::string("a form") : "form '" + clip(n->text) + "'";
    open_.push_back(Open{TokenKind::RParen, {}});
    while (!stop()) {
      const Token& t = cur();
      if (t.kind != TokenKind::RParen && stray_closer(t)) continue;
      if (t.kind == TokenKind::End || is_closer(t.kind)) break;
      if (t.kind == TokenKind::Colon) {
        error(t.location, "unexpected ':' (a slot is written `name: value`)");
        advance();
        continue;
      }
      Slot slot;
      if (take_label(slot.name, slot.name_location)) {
        if (!value_follows(slot.name, slot.name_location, "slot")) continue;
        slot.value = value();
        if (slot.value) n->slots.push_back(std::move(slot));
        continue;
      }
      NodePtr arg = value();
      if (arg) n->args.push_back(std::move(arg));
    }
    if (!aborted_) close(open, open_index, TokenKind::RParen, what);
    open_.pop_back();
    return n;
  }

  NodePtr list() {
    const Token open = cur();
    const std::size_t open_index = pos_;
    advance();
    auto n = std::make_unique<Node>();
    n->kind = NodeKind::List;
    n->location = open.location;
    open_.push_back(Open{TokenKind::RBrace, {}});
    while (!stop()) {
      const Token& t = cur();
      if (t.kind != TokenKind::RBrace && stray_closer(t)) continue;
      if (t.kind == TokenKind::End || is_closer(t.kind)) break;
      if (t.kind == TokenKind::Colon) {
        error(t.location, "unexpected ':' (a label is written `name: value`)");
        advance();
        continue;
      }
      item(n->items);
    }
    if (!aborted_) close(open, open_index, TokenKind::RBrace, "a list");
    open_.pop_back();
    return n;
  }

  NodePtr vector() {
    const Token open = cur();
    const std::size_t open_index = pos_;
    advance();
    auto n = std::make_unique<Node>();
    n->kind = NodeKind::Vector;
    n->location = open.location;
    open_.push_back(Open{TokenKind::RBracket, {}});
    while (!stop()) {
      const Token& t = cur();
      if (t.kind != TokenKind::RBracket && stray_closer(t)) continue;
      if (t.kind == TokenKind::End || is_closer(t.kind)) break;
      if (t.kind == TokenKind::Number) {
        n->args.push_back(leaf(NodeKind::Number));
        continue;
      }
      if (t.kind == TokenKind::Invalid) {
        advance();
        continue;
      }
      if (t.kind == TokenKind::Identifier && lenient_vectors_) {
        diags_.warning(t.location, "a [ ] vector holds only numbers, found " + describe(t) +
                                       " (a macro of a skipped include?); dropped");
        advance();
        continue;
      }
      error(t.location, "a [ ] vector holds only numbers, found " + describe(t));
      if (t.kind == TokenKind::LParen || t.kind == TokenKind::LBrace ||
          t.kind == TokenKind::LBracket) {
        (void)value();  // skip the whole nested construct
      } else {
        advance();
      }
    }
    if (!aborted_) close(open, open_index, TokenKind::RBracket, "a vector");
    open_.pop_back();
    return n;
  }

  const std::vector<Token>& tokens_;
  Diagnostics& diags_;
  std::size_t max_depth_;
  std::size_t max_errors_;
  bool lenient_vectors_;
  std::size_t pos_ = 0;
  std::size_t depth_ = 0;
  struct Closed {
    Location open;
    Location close;
    std::string what;
    std::size_t open_index;
    std::size_t close_index;
  };
  struct Open {
    TokenKind closer;                  // what this construct waits for
    std::optional<Closed> last_child;  // the most recently closed construct inside it
  };
  // Column of the first token on the line of token `index` (same file): its indentation.
  std::size_t indentation(std::size_t index) const {
    const Location& at_loc = tokens_[index].location;
    std::size_t i = index;
    while (i > 0 && tokens_[i - 1].location.file_id == at_loc.file_id &&
           tokens_[i - 1].location.line == at_loc.line) {
      --i;
    }
    return tokens_[i].location.column;
  }
  std::size_t last_closer_index() const {
    for (std::size_t i = tokens_.size(); i-- > 0;) {
      if (is_closer(tokens_[i].kind)) return i;
    }
    return tokens_.size();
  }

  std::vector<Open> open_;  // the constructs being read, innermost last
  std::size_t reported_closer_ = static_cast<std::size_t>(-1);
  bool aborted_ = false;
};

}  // namespace

std::optional<Document> parse_tokens(const std::vector<Token>& tokens, Diagnostics& diags,
                                     const ParseOptions& options) {
  if (tokens.empty()) return Document{};
  const std::size_t errors_before = diags.error_count();
  Parser parser(tokens, diags, options);
  Document doc = parser.document();
  if (diags.error_count() != errors_before) return std::nullopt;
  return doc;
}

}  // namespace aerie::edl
