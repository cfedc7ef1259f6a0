#pragma once
// The EDL preprocessor: our own implementation of the subset of the C preprocessor that
// scenario files use (#include, #define with and without parameters, #undef, #if, #ifdef,
// #ifndef, #elif, #else, #endif, #error, -D defines). It works on tokens, not text, so every
// token keeps the file, line and column it was written at:
//  - tokens from an included file point into that file;
//  - a token written in a macro argument keeps its own place;
//  - a token that comes from a macro body points at the macro's use site (the name of the
//    outermost macro invoked in the source), because that is the place a user can look at to
//    see which instance of the macro a message is about.
// Internal to the reader; exposed for tests.

#include <cstdint>
#include <deque>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "aerie/edl/lexer.hpp"
#include "aerie/edl/reader.hpp"
#include "aerie/edl/source.hpp"

namespace aerie::edl {

class Preprocessor final {
 public:
  Preprocessor(const ReadOptions& options, SourceManager& sources, Diagnostics& diags);

  // The tokens of a whole file after preprocessing, ending with one End token.
  std::vector<Token> run_file(const std::filesystem::path& path);
  std::vector<Token> run_string(std::string_view text, std::string_view name);

  // True when a missing include was skipped (ReadOptions::missing_includes_are_warnings):
  // words in the text may then be macros the missing file would have defined.
  bool skipped_includes() const { return skipped_includes_; }
  // True when the token limit cut the output short: parsing it would only report the cut.
  bool truncated() const { return token_limit_hit_; }
  // The macro names the text read: each macro expanded, and each name tested by #ifdef,
  // #ifndef, defined or an #if expression, defined or not. Lines skipped by #if do not count,
  // nor does #define or #undef. (For `aerie sweep`: a size macro the scenario never reads
  // would label runs with sizes they did not have.)
  const std::set<std::string>& macros_read() const { return macros_read_; }

  // A token source for macro arguments and rescanning (defined in the .cpp).
  class Source;

 private:
  struct Macro {
    std::string name;
    bool function_like = false;
    std::vector<std::string> params;
    std::vector<Token> body;  // lexed as EDL
    Location location;
    // Where the body is written, to re-read it as C tokens inside #if.
    std::string_view text;
    std::size_t body_offset = 0;
    std::size_t body_end = 0;
    std::uint32_t body_line = 1;
    std::uint32_t body_column = 1;
    std::vector<Token> c_body;
    bool c_body_ready = false;
  };
  struct Conditional {
    Location location;  // of the '#' of the opening #if
    bool parent_active = true;
    bool active = true;
    bool taken = false;  // some branch of this #if was already chosen
    bool seen_else = false;
  };
  struct FileContext {
    Lexer* lexer;
    std::string_view text;
    std::uint32_t file_id;
    std::filesystem::path dir;
    std::vector<Conditional> conditionals;
    bool skipping() const { return !conditionals.empty() && !conditionals.back().active; }
  };

  void define_command_line();
  void process(std::uint32_t file_id, const std::filesystem::path& dir);
  void directive(FileContext& ctx, const Token& hash);
  std::vector<Token> line_tokens(Lexer& lexer, LexMode mode);
  void do_include(FileContext& ctx, const Token& hash);
  void do_define(FileContext& ctx, const Token& directive_name);
  bool eval_condition(FileContext& ctx, const Token& directive_name);
  bool read_text(const std::filesystem::path& path, const Location& from, std::string& text);
  std::uint32_t add_file(std::string name, std::string text, const Location& included_from);

  void expand_all(Source& src, std::size_t depth, std::vector<Token>& out, LexMode mode);
  void expand(Macro& macro, const Token& name, Source& src, std::size_t depth,
              std::vector<Token>& out, LexMode mode);
  const std::vector<Token>& body_of(Macro& macro, LexMode mode);
  void emit(std::vector<Token>& out, Token tok);
  void emit_invalid(std::vector<Token>& out, const Token& at);
  bool over_error_limit() const;

  const ReadOptions& options_;
  SourceManager& sources_;
  Diagnostics& diags_;
  std::deque<std::string> texts_;  // stable storage the lexers point into
  std::unordered_map<std::string, Macro> macros_;
  std::vector<const Macro*> active_;        // macros being expanded (innermost last)
  std::vector<std::string> include_stack_;  // canonical paths of the files being read
  std::vector<Token> out_;
  std::set<std::string> macros_read_;
  Location end_location_;
  std::size_t token_count_ = 0;
  bool token_limit_hit_ = false;
  bool depth_limit_hit_ = false;
  bool skipped_includes_ = false;
};

}  // namespace aerie::edl
