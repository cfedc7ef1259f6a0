#include "aerie/edl/reader.hpp"

#include "aerie/edl/parser.hpp"
#include "aerie/edl/preprocessor.hpp"

namespace aerie::edl {

namespace {

std::optional<Document> finish(const std::vector<Token>& tokens, const Preprocessor& pp,
                               const ReadOptions& options, Diagnostics& diags,
                               std::size_t errors_before) {
  const bool preprocess_failed = diags.error_count() != errors_before;
  // Parse even after preprocessor errors, so one run reports syntax problems as well.
  ParseOptions parse;
  parse.max_depth = options.max_nesting_depth;
  parse.max_errors = options.max_errors;
  parse.identifiers_in_vectors_are_warnings = pp.skipped_includes();
  if (pp.truncated()) return std::nullopt;
  std::optional<Document> doc = parse_tokens(tokens, diags, parse);
  if (preprocess_failed || diags.error_count() != errors_before) return std::nullopt;
  if (doc) doc->macros_read.assign(pp.macros_read().begin(), pp.macros_read().end());
  return doc;
}

}  // namespace

std::optional<Document> read_file(const std::filesystem::path& path, const ReadOptions& options,
                                  SourceManager& sources, Diagnostics& diags) {
  const std::size_t errors_before = diags.error_count();
  diags.set_error_limit(options.max_errors);
  Preprocessor pp(options, sources, diags);
  const std::vector<Token> tokens = pp.run_file(path);
  return finish(tokens, pp, options, diags, errors_before);
}

std::optional<Document> read_string(std::string_view text, std::string_view name,
                                    const ReadOptions& options, SourceManager& sources,
                                    Diagnostics& diags) {
  const std::size_t errors_before = diags.error_count();
  diags.set_error_limit(options.max_errors);
  Preprocessor pp(options, sources, diags);
  const std::vector<Token> tokens = pp.run_string(text, name);
  return finish(tokens, pp, options, diags, errors_before);
}

}  // namespace aerie::edl
