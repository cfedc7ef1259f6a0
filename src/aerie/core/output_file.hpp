#pragma once
// OutputFile: a file an output handler writes, with errors that say why (errno text).
//
// open() creates or truncates the file and throws BadInput("cannot write PATH: reason") when it
// cannot. write() buffers; a failed write (a full disk, /dev/full) is remembered, later writes
// are dropped, and error() / close() return "cannot write PATH: reason". Not thread-safe: one
// thread writes (the handler's own).

#include <filesystem>
#include <string>
#include <string_view>

namespace aerie::core {

class OutputFile final {
 public:
  OutputFile() = default;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  void open(const std::filesystem::path& path);
  bool is_open() const { return fd_ >= 0; }
  const std::filesystem::path& path() const { return path_; }

  void write(std::string_view bytes);
  // Writes what is buffered; false (and error() set) when that failed.
  bool flush();
  // Flushes and closes; returns error() (empty when every byte reached the file).
  std::string close();
  const std::string& error() const { return error_; }

 private:
  void record_error(int err);

  std::filesystem::path path_;
  int fd_ = -1;
  std::string buffer_;
  std::string error_;
};

}  // namespace aerie::core
