#pragma once
// The EDL parser: preprocessed tokens to a Document. Internal to the reader; exposed for tests.
//
//   document := item*                       (a scenario is normally one form; fragments are
//   item     := [label] value                 sequences of labelled items like `p01: ( ... )`)
//   value    := form | list | vector | number | string | identifier
//   form     := '(' identifier ( label value | value )* ')'
//   list     := '{' item* '}'
//   vector   := '[' number* ']'
// Commas are separators and are skipped everywhere.

#include <optional>
#include <vector>

#include "aerie/edl/lexer.hpp"
#include "aerie/edl/source.hpp"
#include "aerie/edl/syntax.hpp"

namespace aerie::edl {

// Parses `tokens` (ending with End). Reports problems to `diags`; returns nullopt when any
// error was reported. Nesting deeper than `max_depth` is an error, never a stack overflow.
struct ParseOptions {
  std::size_t max_depth = 256;
  std::size_t max_errors = 50;
  // Syntax-only reading with skipped includes: an identifier inside [ ] is probably a macro of
  // the missing file, so it is a warning (and dropped) instead of an error.
  bool identifiers_in_vectors_are_warnings = false;
};
std::optional<Document> parse_tokens(const std::vector<Token>& tokens, Diagnostics& diags,
                                     const ParseOptions& options);

}  // namespace aerie::edl
