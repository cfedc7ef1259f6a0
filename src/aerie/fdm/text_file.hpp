#pragma once
// Reading a whole input file (aircraft XML, INIT.json, CONTROLS.csv) with the checks every fdm
// reader needs, as the EDL reader makes them: only regular files (a device such as /dev/zero
// never ends, a FIFO blocks), and no more than a size limit.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace aerie::fdm {

// The limit for every fdm input file: the EDL reader's 64 MiB. Aircraft files are kilobytes;
// a CONTROLS.csv of this size holds about a million rows (two and a half hours at 120 Hz).
inline constexpr std::size_t kMaxInputFileBytes = 64u << 20;

// The file's bytes, or nullopt with `error` saying why: "cannot open file: no such file",
// "cannot read: not a regular file", "cannot read: larger than the limit of N bytes", or the
// system's reason. The message does not repeat the path; callers put it in front.
std::optional<std::string> read_text_file(const std::filesystem::path& path, std::string& error,
                                          std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace aerie::fdm
