#include "aerie/fdm/text_file.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace aerie::fdm {

std::optional<std::string> read_text_file(const std::filesystem::path& path, std::string& error,
                                          std::size_t max_bytes) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) {
    error = "cannot open file: no such file";
    return std::nullopt;
  }
  if (!std::filesystem::is_regular_file(st)) {
    error = "cannot read: not a regular file";
    return std::nullopt;
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > max_bytes) {
    error = "cannot read: larger than the limit of " + std::to_string(max_bytes) + " bytes";
    return std::nullopt;
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error =
        std::string("cannot open file: ") + (errno != 0 ? std::strerror(errno) : "unknown error");
    return std::nullopt;
  }
  // At most the size seen above, even if the file grows meanwhile.
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

}  // namespace aerie::fdm
