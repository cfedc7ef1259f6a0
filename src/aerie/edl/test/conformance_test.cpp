// Conformance: the reader accepts every configuration file of the public MIXR examples, and
// rejects copies of some of them that were broken on purpose at a sensible place.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "aerie/edl/reader.hpp"
#include "aerie/edl/test/test_util.hpp"

namespace aerie::edl {
namespace {

namespace fs = std::filesystem;

fs::path corpus_dir() {
  return fs::path(AERIE_SHARED_DIR) / "reference" / "mixr-edl";
}

// The folders MIXR's makeEdl step passes to cpp: the example's configs folder (includes like
// "players/player01.epp" are written relative to it) and the corpus 'shared' folder (for
// "xpanel/xpanel.epp"). The including file's own folder is always searched first.
ReadOptions corpus_options(const fs::path& file) {
  ReadOptions options;
  options.missing_includes_are_warnings = true;
  const fs::path rel = fs::relative(file, corpus_dir());
  const fs::path example = corpus_dir() / *rel.begin();
  if (fs::is_directory(example / "configs")) options.include_dirs.push_back(example / "configs");
  options.include_dirs.push_back(example);
  options.include_dirs.push_back(corpus_dir() / "shared");
  return options;
}

std::vector<fs::path> corpus_files() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(corpus_dir())) {
    const fs::path& p = entry.path();
    if (entry.is_regular_file() && (p.extension() == ".epp" || p.extension() == ".edl")) {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

#define REQUIRE_CORPUS()                                                             \
  do {                                                                               \
    if (!fs::is_directory(corpus_dir())) {                                           \
      std::cout << "*** MIXR corpus not found at " << corpus_dir()                   \
                << ": conformance test SKIPPED (CI always has it) ***" << std::endl; \
      GTEST_SKIP() << "MIXR corpus not found at " << corpus_dir();                   \
    }                                                                                \
  } while (false)

// Two corpus files are broken in MIXR itself (no example includes them, so MIXR never
// noticed): the reader must reject them, at the place of the real mistake.
struct KnownBroken {
  const char* path;      // relative to the corpus
  const char* location;  // "line:col" of the first error
  const char* message;   // part of its message
};
constexpr KnownBroken kKnownBroken[] = {
    // An extra '}' closes nothing (the components list was already closed on line 12).
    {"demoEfis/configs/electronic/hsimode/hsimode.epp", ":14:5: error: ", "unexpected '}'"},
    // The form CigiHost opened on line 8 is never closed.
    {"mainUbf1/configs/ighosts/cigi2.epp", ":8:1: error: ", "'CigiHost' is never closed"},
};

const KnownBroken* known_broken(const fs::path& file) {
  for (const KnownBroken& k : kKnownBroken) {
    if (fs::relative(file, corpus_dir()) == fs::path(k.path)) return &k;
  }
  return nullptr;
}

TEST(Conformance, EveryMixrFileParses) {
  REQUIRE_CORPUS();
  const std::vector<fs::path> files = corpus_files();
  ASSERT_GT(files.size(), 250u) << "the corpus looks incomplete";
  std::size_t failures = 0;
  std::size_t missing_includes = 0;
  std::size_t broken = 0;
  std::ostringstream report;
  for (const fs::path& file : files) {
    SourceManager sources;
    Diagnostics diags;
    const auto doc = read_file(file, corpus_options(file), sources, diags);
    for (const Diagnostic& d : diags.all()) {
      if (d.severity == Severity::Warning &&
          d.message.find("cannot find include file") != std::string::npos) {
        ++missing_includes;
      }
    }
    const std::string text = diags.format(sources);
    if (const KnownBroken* k = known_broken(file)) {
      ++broken;
      EXPECT_FALSE(doc) << file;
      const std::string first = diags.all().empty() ? "" : text.substr(0, text.find('\n'));
      EXPECT_NE(first.find(k->location), std::string::npos) << first;
      EXPECT_NE(first.find(k->message), std::string::npos) << first;
      continue;
    }
    if (!doc) {
      ++failures;
      report << "FAIL " << file.string() << "\n" << text;
    }
  }
  std::cout << "MIXR conformance: " << files.size() << " files, " << failures
            << " unexpected failures, " << broken << " known-broken files rejected as expected, "
            << missing_includes << " missing MIXR-internal includes reported as warnings\n";
  EXPECT_EQ(failures, 0u) << report.str();
  EXPECT_EQ(broken, std::size(kKnownBroken));
}

// ---- Copies of corpus files broken on purpose -------------------------------------------

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string code_part(const std::string& line) {
  return line.substr(0, line.find("//"));
}

struct Broken {
  test::ReadResult result;
  std::size_t line = 0;  // 1-based line that was damaged
  std::size_t column = 0;
};

// Copies `rel` (a corpus file) to a temp folder with line `index` replaced by `damaged`, and
// reads it with the original file's folder on the include path, so its includes still work.
Broken read_damaged(const std::string& rel, std::vector<std::string> lines, std::size_t index,
                    std::string damaged, std::size_t column, const test::TempDir& dir) {
  const fs::path original = corpus_dir() / rel;
  lines[index] = std::move(damaged);
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  const fs::path copy = dir.write(original.filename().string(), text);
  ReadOptions options = corpus_options(original);
  options.include_dirs.insert(options.include_dirs.begin(), original.parent_path());
  Broken b;
  b.result = test::read_path(copy, options);
  b.line = index + 1;
  b.column = column;
  return b;
}

// The first error of a result as (line, column), or (0, 0).
std::pair<std::size_t, std::size_t> first_error(const test::ReadResult& r) {
  for (const Diagnostic& d : r.diags.all()) {
    if (d.severity == Severity::Error) return {d.location.line, d.location.column};
  }
  return {0, 0};
}

TEST(Conformance, MissingMixrHeadersAreReportedAsSuch) {
  REQUIRE_CORPUS();
  const fs::path file = corpus_dir() / "testRecorderRead/configs/test.epp";
  const auto r = test::read_path(file, corpus_options(file));
  EXPECT_TRUE(r.doc) << r.messages;
  EXPECT_NE(test::line_with(r.messages,
                            "warning: cannot find include file "
                            "'mixr/simulation/dataRecorderTokens.hpp'"),
            "")
      << r.messages;
  // Without the syntax-only option the same file fails on the missing header.
  ReadOptions strict = corpus_options(file);
  strict.missing_includes_are_warnings = false;
  const auto s = test::read_path(file, strict);
  EXPECT_FALSE(s.doc);
  EXPECT_NE(test::line_with(s.messages, "error: cannot find include file"), "") << s.messages;
}

TEST(ConformanceBroken, CutStringFailsAtTheOpeningQuote) {
  REQUIRE_CORPUS();
  const std::string rel = "tutorial07/file0.edl";
  const auto lines = lines_of(corpus_dir() / rel);
  ASSERT_TRUE(test::read_path(corpus_dir() / rel, corpus_options(corpus_dir() / rel)).doc);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string code = code_part(lines[i]);
    const std::size_t open = code.find('"');
    const std::size_t close = open == std::string::npos ? open : code.find('"', open + 1);
    if (close == std::string::npos || close - open < 3) continue;
    test::TempDir dir;
    const std::size_t cut = open + 1 + (close - open - 1) / 2;  // half of the string stays
    const Broken b = read_damaged(rel, lines, i, lines[i].substr(0, cut), open + 1, dir);
    EXPECT_FALSE(b.result.doc);
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on ":" + to_string(..).
    std::string where = ":";
    where += std::to_string(b.line);
    where += ':';
    where += std::to_string(b.column);
    where += ": error: unterminated string";
    EXPECT_NE(b.result.messages.find(where), std::string::npos) << "expected " << where << "\n"
                                                                << b.result.messages;
    return;
  }
  FAIL() << "no string found to cut in " << rel;
}

TEST(ConformanceBroken, DroppedParenthesisFails) {
  REQUIRE_CORPUS();
  const std::string rel = "mainUbf1/configs/players/player01.epp";
  const auto lines = lines_of(corpus_dir() / rel);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string code = code_part(lines[i]);
    if (code.find("( Feet") == std::string::npos) continue;
    const std::size_t close = code.rfind(')');
    ASSERT_NE(close, std::string::npos);
    std::string damaged = lines[i];
    damaged.erase(close, 1);
    test::TempDir dir;
    const Broken b = read_damaged(rel, lines, i, damaged, close + 1, dir);
    EXPECT_FALSE(b.result.doc);
    // ( Feet 5000 takes in the rest of the aircraft, so the aircraft is left open: the error
    // names it, a note says where the parser gave up, and a note points at the form that
    // swallowed the rest: the damaged line.
    const auto [line, column] = first_error(b.result);
    EXPECT_LT(line, b.line) << b.result.messages;
    EXPECT_NE(b.result.messages.find("is never closed"), std::string::npos) << b.result.messages;
    bool hint = false;
    for (const Diagnostic& d : b.result.diags.all()) {
      if (d.severity == Severity::Note && d.message.find("perhaps a closer is missing inside "
                                                         "form 'Feet'") != std::string::npos) {
        hint = true;
        EXPECT_EQ(d.location.line, b.line) << b.result.messages;
      }
    }
    EXPECT_TRUE(hint) << b.result.messages;
    return;
  }
  FAIL() << "no ( Feet ... ) found in " << rel;
}

TEST(ConformanceBroken, DroppedBraceFailsBetweenOpenerAndEnd) {
  REQUIRE_CORPUS();
  const std::string rel = "mainUbf1/configs/test00.epp";
  const auto lines = lines_of(corpus_dir() / rel);
  ASSERT_TRUE(test::read_path(corpus_dir() / rel, corpus_options(corpus_dir() / rel)).doc);
  std::size_t last_brace = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string code = code_part(lines[i]);
    if (code.find_first_not_of(" \t\r") != std::string::npos &&
        code.substr(code.find_first_not_of(" \t\r"), 1) == "}") {
      last_brace = i;
    }
  }
  ASSERT_LT(last_brace, lines.size());
  test::TempDir dir;
  const Broken b = read_damaged(rel, lines, last_brace, "", 1, dir);
  EXPECT_FALSE(b.result.doc);
  const auto [line, column] = first_error(b.result);
  EXPECT_GE(line, b.line) << b.result.messages;
  // The note names the '{' left open: it is before the damaged line.
  bool opener_found = false;
  for (const Diagnostic& d : b.result.diags.all()) {
    if (d.severity == Severity::Note && d.message == "the unclosed '{' is here") {
      opener_found = true;
      EXPECT_LT(d.location.line, b.line);
    }
  }
  EXPECT_TRUE(opener_found) << b.result.messages;
}

}  // namespace
}  // namespace aerie::edl
