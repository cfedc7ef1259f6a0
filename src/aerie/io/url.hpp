#pragma once
// Transport URLs in the forms MAVSDK uses, parsed without touching the system.
//
//   serial:///dev/ttyACM0:921600   a serial device (absolute path) and its baud rate; the baud
//                                   rate is what follows the last ':', so a path may hold ':'
//   udpin://0.0.0.0:14540          bind and listen; replies go to the last sender
//   udpout://HOST:PORT             send to HOST:PORT; replies arrive on the same socket
//   tcpin://HOST:PORT              listen on HOST:PORT, one peer at a time
//   tcpout://HOST:PORT             connect to HOST:PORT, retrying while it is absent
//
// HOST is an IPv4 address, a host name (resolved on the I/O thread when the transport opens)
// or an IPv6 address in brackets ([::1]). PORT is 1 to 65535; udpin and tcpin also take 0, any
// free port (Transport::local_port() tells which). A broadcast or multicast address is a HOST
// like any other (see transport.hpp for what the transports do with it).
//
// parse_url() is a pure function: it gives the Endpoint, or a one-line message that names the
// part that is wrong and says what was expected. The message holds no file or position, so a
// caller (the scenario loader) can put its own location in front of it.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace aerie::io {

enum class Scheme : std::uint8_t { Serial, UdpIn, UdpOut, TcpIn, TcpOut };

// "serial", "udpin", "udpout", "tcpin", "tcpout".
const char* scheme_name(Scheme scheme);

struct Endpoint {
  Scheme scheme = Scheme::UdpIn;
  std::string host;            // network schemes: address or name, IPv6 without brackets
  std::uint16_t port = 0;      // network schemes
  std::string device;          // serial: absolute path of the device
  std::uint32_t baud_bps = 0;  // serial: bit/s

  bool is_serial() const { return scheme == Scheme::Serial; }
  bool is_udp() const { return scheme == Scheme::UdpIn || scheme == Scheme::UdpOut; }
  bool is_tcp() const { return scheme == Scheme::TcpIn || scheme == Scheme::TcpOut; }
  // udpin and tcpin wait for a peer; the others go to one.
  bool listens() const { return scheme == Scheme::UdpIn || scheme == Scheme::TcpIn; }
  bool operator==(const Endpoint&) const = default;
};

// Exactly one of `endpoint` and `error` is set.
struct ParsedUrl {
  std::optional<Endpoint> endpoint;
  std::string error;
  explicit operator bool() const { return endpoint.has_value(); }
};

ParsedUrl parse_url(std::string_view url);

// The canonical URL of an endpoint; parse_url(to_url(e)) gives e back.
std::string to_url(const Endpoint& endpoint);

}  // namespace aerie::io
