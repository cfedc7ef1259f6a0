// libFuzzer target for the transport URL parser: any bytes give an endpoint or a message,
// never both, never a crash; a message is one line of bounded length; an endpoint's
// canonical URL parses back to the same endpoint.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "aerie/io/url.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const aerie::io::ParsedUrl parsed = aerie::io::parse_url(text);
  if (parsed.endpoint.has_value() == !parsed.error.empty()) __builtin_trap();
  if (!parsed) {
    if (parsed.error.find('\n') != std::string::npos) __builtin_trap();
    if (parsed.error.size() > 400) __builtin_trap();
    return 0;
  }
  const std::string canonical = aerie::io::to_url(*parsed.endpoint);
  const aerie::io::ParsedUrl again = aerie::io::parse_url(canonical);
  if (!again || !(*again.endpoint == *parsed.endpoint)) __builtin_trap();
  return 0;
}
