#include "aerie/core/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "aerie/core/io_handler.hpp"

namespace aerie::core {

namespace {
constexpr std::size_t kFlushBytes = 1U << 16U;
}  // namespace

OutputFile::~OutputFile() {
  close();
}

void OutputFile::open(const std::filesystem::path& path) {
  close();
  path_ = path;
  error_.clear();
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-vararg): open(2) is variadic
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int err = errno;
    throw BadInput("cannot write " + path.string() + ": " + std::strerror(err));
  }
}

void OutputFile::record_error(int err) {
  if (error_.empty()) error_ = "cannot write " + path_.string() + ": " + std::strerror(err);
}

void OutputFile::write(std::string_view bytes) {
  if (fd_ < 0 || !error_.empty()) return;
  buffer_.append(bytes);
  if (buffer_.size() >= kFlushBytes) flush();
}

bool OutputFile::flush() {
  if (fd_ < 0) return error_.empty();
  std::size_t done = 0;
  while (done < buffer_.size() && error_.empty()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      record_error(errno);
    } else {
      done += static_cast<std::size_t>(n);
    }
  }
  buffer_.clear();
  return error_.empty();
}

std::string OutputFile::close() {
  if (fd_ >= 0) {
    flush();
    if (::close(fd_) != 0 && error_.empty()) record_error(errno);
    fd_ = -1;
  }
  return error_;
}

}  // namespace aerie::core
