// libFuzzer target for the EDL reader: any bytes must give a Document or diagnostics, never a
// crash, a hang or unbounded memory. Includes are forbidden (the input is untrusted and must
// not reach the file system); everything else (macros, #if, nesting) is exercised.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "aerie/edl/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  aerie::edl::ReadOptions options;
  options.allow_includes = false;
  options.defines = {{"FUZZ", "1"}};
  // Smaller limits than the defaults keep each run fast; the limits themselves are what the
  // fuzzer should probe, not the machine's memory.
  options.max_tokens = 200'000;
  options.max_file_size_bytes = 1u << 20;
  aerie::edl::SourceManager sources;
  aerie::edl::Diagnostics diags;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto doc = aerie::edl::read_string(text, "<fuzz>", options, sources, diags);
  // A document and errors never come together; formatting must work on whatever was found.
  if (doc && diags.has_errors()) __builtin_trap();
  (void)diags.format(sources);
  return 0;
}
