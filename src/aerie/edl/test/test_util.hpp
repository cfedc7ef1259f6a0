#pragma once
// Helpers shared by the EDL reader tests: read text or files and get the formatted messages.

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

#include <unistd.h>

#include "aerie/edl/reader.hpp"

namespace aerie::edl::test {

struct ReadResult {
  std::optional<Document> doc;
  SourceManager sources;
  Diagnostics diags;
  std::string messages;  // diags.format(sources)
};

inline ReadResult read_text(std::string_view text, const ReadOptions& options = {},
                            std::string_view name = "test.edl") {
  ReadResult r;
  r.doc = read_string(text, name, options, r.sources, r.diags);
  r.messages = r.diags.format(r.sources);
  return r;
}

inline ReadResult read_path(const std::filesystem::path& path, const ReadOptions& options = {}) {
  ReadResult r;
  r.doc = read_file(path, options, r.sources, r.diags);
  r.messages = r.diags.format(r.sources);
  return r;
}

// A fresh empty folder under the system temp dir, removed with the object.
class TempDir final {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("aerie_edl_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& rel, std::string_view text) const {
    std::filesystem::path p = path_ / rel;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

// The first line of the messages that has `needle`, or "" (for asserting one diagnostic).
inline std::string line_with(const std::string& messages, std::string_view needle) {
  std::size_t start = 0;
  while (start < messages.size()) {
    std::size_t end = messages.find('\n', start);
    if (end == std::string::npos) end = messages.size();
    std::string line = messages.substr(start, end - start);
    if (line.find(needle) != std::string::npos) return line;
    start = end + 1;
  }
  return "";
}

}  // namespace aerie::edl::test
