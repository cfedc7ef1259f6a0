#include "aerie/io/url.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <vector>

#include "aerie/base/spelling.hpp"

namespace aerie::io {

namespace {

constexpr std::array<const char*, 5> kSchemeNames = {"serial", "udpin", "udpout", "tcpin",
                                                     "tcpout"};
constexpr std::uint32_t kMinBaud = 50;
constexpr std::uint32_t kMaxBaud = 20'000'000;
constexpr std::size_t kMaxHostLength = 253;  // DNS limit
// A message quotes at most this much of what it refuses: a URL may come from a file.
constexpr std::size_t kMaxQuoted = 48;

// The text as a message may show it: printable ASCII as is, other bytes as \xNN, cut short.
std::string shown(std::string_view s) {
  std::string out;
  const std::size_t n = std::min(s.size(), kMaxQuoted);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      std::array<char, 5> hex{};
      std::snprintf(hex.data(), hex.size(), "\\x%02x", c);
      out += hex.data();
    }
  }
  if (s.size() > n) out += "...";
  return out;
}

std::string quoted(std::string_view s) {
  return "'" + shown(s) + "'";
}

ParsedUrl fail(std::string message) {
  ParsedUrl r;
  r.error = std::move(message);
  return r;
}

ParsedUrl ok(Endpoint e) {
  ParsedUrl r;
  r.endpoint = std::move(e);
  return r;
}

std::optional<Scheme> find_scheme(std::string_view text) {
  for (std::size_t i = 0; i < kSchemeNames.size(); ++i) {
    if (text == kSchemeNames[i]) return static_cast<Scheme>(i);
  }
  return std::nullopt;
}

std::string did_you_mean_scheme(std::string_view text) {
  const std::vector<std::string> known(kSchemeNames.begin(), kSchemeNames.end());
  // The nearest name only: among five short names a second is rarely what was meant.
  std::vector<std::string> hints = closest_names(text, known, 1);
  // MAVSDK 1's udp:// and tcp://, mavros's serial-hwfc: one name is the start of the other.
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const std::string& k : known) {
    const bool prefix = lower.size() >= 3 && (k.starts_with(lower) || lower.starts_with(k));
    if (prefix && std::find(hints.begin(), hints.end(), k) == hints.end()) hints.push_back(k);
  }
  return format_did_you_mean(hints);
}

// The leading decimal digits of `s` and their value, saturated at `cap` + 1.
struct Digits {
  std::string_view text;
  std::uint64_t value = 0;
};
Digits leading_digits(std::string_view s, std::uint64_t cap) {
  Digits d;
  std::size_t n = 0;
  while (n < s.size() && s[n] >= '0' && s[n] <= '9') {
    d.value = std::min(cap + 1, d.value * 10 + static_cast<std::uint64_t>(s[n] - '0'));
    ++n;
  }
  d.text = s.substr(0, n);
  return d;
}

// inet_pton reads a C string: a NUL inside would end the address early ("::\0..." is "::").
bool is_ipv6(std::string_view s) {
  if (s.size() >= INET6_ADDRSTRLEN || s.find('\0') != std::string_view::npos) return false;
  const std::string z(s);
  std::array<unsigned char, 16> buf{};
  return inet_pton(AF_INET6, z.c_str(), buf.data()) == 1;
}

bool is_ipv4(std::string_view s) {
  if (s.size() >= INET_ADDRSTRLEN || s.find('\0') != std::string_view::npos) return false;
  const std::string z(s);
  std::array<unsigned char, 4> buf{};
  return inet_pton(AF_INET, z.c_str(), buf.data()) == 1;
}

// Empty when `host` may be an IPv4 address or a host name, else what is wrong with it.
std::string check_host(std::string_view host) {
  if (host.size() > kMaxHostLength) {
    return "host name too long (" + std::to_string(host.size()) + " characters, at most " +
           std::to_string(kMaxHostLength) + ")";
  }
  const bool numeric = std::all_of(host.begin(), host.end(),
                                   [](char c) { return (c >= '0' && c <= '9') || c == '.'; });
  if (numeric) {
    return is_ipv4(host) ? std::string() : "bad IPv4 address " + quoted(host);
  }
  const bool chars_ok = std::all_of(host.begin(), host.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-' || c == '_';
  });
  const bool labels_ok =
      host.front() != '.' && host.back() != '.' && host.find("..") == std::string_view::npos;
  if (!chars_ok || !labels_ok) {
    return "bad host " + quoted(host) +
           " (expected an IPv4 address, a host name or an IPv6 address in brackets)";
  }
  return {};
}

ParsedUrl parse_serial(std::string_view rest) {
  const std::string form =
      "(expected serial:///dev/DEVICE:BAUD, e.g. serial:///dev/ttyACM0:921600)";
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string_view::npos) {
    if (rest.empty()) return fail("missing device path and baud rate " + form);
    return fail("missing baud rate after " + quoted(rest) + " " + form);
  }
  const std::string_view path = rest.substr(0, colon);
  const std::string_view baud = rest.substr(colon + 1);
  if (path.empty()) return fail("missing device path before " + quoted(rest) + " " + form);
  if (path.front() != '/') {
    return fail("device path " + quoted(path) + " is not absolute " + form);
  }
  const bool control = std::any_of(path.begin(), path.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  });
  if (control) return fail("device path " + quoted(path) + " holds a control character");
  if (baud.empty()) return fail("missing baud rate after ':' " + form);
  const Digits d = leading_digits(baud, kMaxBaud);
  if (d.text.empty()) {
    return fail("bad baud rate " + quoted(baud) +
                " (expected a whole number of bit/s, e.g. 57600 or 921600)");
  }
  if (d.value < kMinBaud || d.value > kMaxBaud) {
    return fail("baud rate " + shown(d.text) + " out of range (" + std::to_string(kMinBaud) +
                " to " + std::to_string(kMaxBaud) + " bit/s)");
  }
  if (d.text.size() < baud.size()) {
    return fail("trailing characters " + quoted(baud.substr(d.text.size())) + " after baud rate " +
                shown(d.text) + " (the baud rate follows the last ':')");
  }
  Endpoint e;
  e.scheme = Scheme::Serial;
  e.device = std::string(path);
  e.baud_bps = static_cast<std::uint32_t>(d.value);
  return ok(std::move(e));
}

ParsedUrl parse_network(Scheme scheme, std::string_view rest) {
  const std::string name = scheme_name(scheme);
  const std::string form =
      "(expected " + name + "://HOST:PORT, e.g. " + name +
      (scheme == Scheme::UdpIn || scheme == Scheme::TcpIn ? "://0.0.0.0:14540)"
                                                          : "://127.0.0.1:14540)");
  if (rest.empty()) return fail("missing HOST:PORT after '" + name + "://' " + form);
  std::string_view host;
  std::string_view after;  // what follows the host: ":PORT" if all is well
  std::string shown_host;
  if (rest.front() == '[') {
    const std::size_t close = rest.find(']');
    if (close == std::string_view::npos) {
      return fail("missing ']' after IPv6 address " + quoted(rest));
    }
    host = rest.substr(1, close - 1);
    after = rest.substr(close + 1);
    if (host.empty()) return fail("empty IPv6 address '[]' " + form);
    if (!is_ipv6(host)) return fail("bad IPv6 address " + quoted(host));
    shown_host = "[" + shown(host) + "]";
  } else {
    // An IPv6 address without brackets: its colons would be taken for the port's.
    if (std::count(rest.begin(), rest.end(), ':') >= 2) {
      const std::size_t last = rest.rfind(':');
      for (std::string_view candidate : {rest, rest.substr(0, last)}) {
        if (is_ipv6(candidate)) {
          return fail("IPv6 address " + quoted(candidate) + " needs brackets (expected " + name +
                      "://[" + shown(candidate) + "]:PORT)");
        }
      }
    }
    const std::size_t colon = rest.find(':');
    host = rest.substr(0, colon);
    after = colon == std::string_view::npos ? std::string_view() : rest.substr(colon);
    if (host.empty()) {
      const bool listens = scheme == Scheme::UdpIn || scheme == Scheme::TcpIn;
      return fail("empty host before " + quoted(after) +
                  (listens ? " (use 0.0.0.0 to listen on every interface, 127.0.0.1 for this "
                             "machine only)"
                           : " " + form));
    }
    if (std::string why = check_host(host); !why.empty()) return fail(why);
    shown_host = shown(host);
  }
  if (after.empty()) return fail("missing port after '" + shown_host + "' " + form);
  if (after.front() != ':') {
    return fail("trailing characters " + quoted(after) + " after host '" + shown_host +
                "' (expected ':PORT')");
  }
  const std::string_view port = after.substr(1);
  if (port.empty()) return fail("missing port after '" + shown_host + ":' " + form);
  const Digits d = leading_digits(port, 65535);
  if (d.text.empty()) {
    return fail("port " + quoted(port) + " is not a number (expected 1 to 65535)");
  }
  if (d.value > 65535) return fail("port " + shown(d.text) + " out of range (1 to 65535)");
  if (d.value == 0 && scheme != Scheme::UdpIn && scheme != Scheme::TcpIn) {
    return fail("port 0 out of range for " + name +
                " (1 to 65535; 0, any free port, is only for udpin and tcpin)");
  }
  if (d.text.size() < port.size()) {
    return fail("trailing characters " + quoted(port.substr(d.text.size())) + " after port " +
                shown(d.text));
  }
  Endpoint e;
  e.scheme = scheme;
  e.host = std::string(host);
  e.port = static_cast<std::uint16_t>(d.value);
  return ok(std::move(e));
}

}  // namespace

const char* scheme_name(Scheme scheme) {
  return kSchemeNames.at(static_cast<std::size_t>(scheme));
}

ParsedUrl parse_url(std::string_view url) {
  const std::string schemes = "serial, udpin, udpout, tcpin or tcpout";
  if (url.empty())
    return fail("empty transport URL (expected SCHEME://..., SCHEME one of " + schemes + ")");
  const std::size_t sep = url.find("://");
  if (sep == std::string_view::npos) {
    const std::size_t colon = url.find(':');
    if (colon != std::string_view::npos && find_scheme(url.substr(0, colon))) {
      const std::string name(url.substr(0, colon));
      return fail("missing '//' after '" + name + ":' in " + quoted(url) + " (expected " + name +
                  "://...)");
    }
    return fail("missing '://' in " + quoted(url) + " (expected SCHEME://..., SCHEME one of " +
                schemes + ")");
  }
  const std::string_view text = url.substr(0, sep);
  if (text.empty()) return fail("missing scheme before '://' (expected " + schemes + ")");
  const std::optional<Scheme> scheme = find_scheme(text);
  if (!scheme) {
    return fail("unknown scheme " + quoted(text) + " (expected " + schemes + ")" +
                did_you_mean_scheme(text));
  }
  const std::string_view rest = url.substr(sep + 3);
  return *scheme == Scheme::Serial ? parse_serial(rest) : parse_network(*scheme, rest);
}

std::string to_url(const Endpoint& e) {
  std::string out = std::string(scheme_name(e.scheme)) + "://";
  if (e.is_serial()) return out + e.device + ":" + std::to_string(e.baud_bps);
  const bool v6 = e.host.find(':') != std::string::npos;
  out += v6 ? "[" + e.host + "]" : e.host;
  return out + ":" + std::to_string(e.port);
}

}  // namespace aerie::io
