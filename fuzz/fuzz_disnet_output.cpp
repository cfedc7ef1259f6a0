// libFuzzer target for DisNetIO's output text (udp://HOST:PORT, udpout://, HOST:PORT): any
// bytes give a udpout endpoint or a message, never both, never a crash; a message is one
// line of bounded length; an endpoint is never the wildcard address and its canonical URL
// parses back to itself.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "aerie/disnet/dis_net_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const aerie::disnet::DisOutput out = aerie::disnet::parse_dis_output(text);
  if (!out) {
    if (out.error.find('\n') != std::string::npos) __builtin_trap();
    if (out.error.size() > 1024) __builtin_trap();  // the quoted parts are cut short
    return 0;
  }
  if (out.endpoint.scheme != aerie::io::Scheme::UdpOut) __builtin_trap();
  if (out.endpoint.host == "0.0.0.0" || out.endpoint.port == 0) __builtin_trap();
  const aerie::disnet::DisOutput again = aerie::disnet::parse_dis_output(to_url(out.endpoint));
  if (!again || !(again.endpoint == out.endpoint)) __builtin_trap();
  (void)aerie::disnet::address_kind(out.endpoint);
  return 0;
}
