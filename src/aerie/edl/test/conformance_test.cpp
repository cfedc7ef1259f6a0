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

}  // namespace
}  // namespace aerie::edl
