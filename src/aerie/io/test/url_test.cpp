#include "aerie/io/url.hpp"

#include <gtest/gtest.h>

#include "aerie/io/io_service.hpp"

#include <string>

namespace aerie::io {
namespace {

Endpoint parsed(std::string_view url) {
  const ParsedUrl r = parse_url(url);
  EXPECT_TRUE(r) << url << ": " << r.error;
  EXPECT_TRUE(r.error.empty() == r.endpoint.has_value());
  return r.endpoint.value_or(Endpoint{});
}

std::string error_of(std::string_view url) {
  const ParsedUrl r = parse_url(url);
  EXPECT_FALSE(r) << url << " was accepted";
  EXPECT_FALSE(r.error.empty());
  return r.error;
}

TEST(ParseUrl, SerialDeviceAndBaud) {
  const Endpoint e = parsed("serial:///dev/ttyACM0:921600");
  EXPECT_EQ(e.scheme, Scheme::Serial);
  EXPECT_EQ(e.device, "/dev/ttyACM0");
  EXPECT_EQ(e.baud_bps, 921600u);
  EXPECT_TRUE(e.is_serial());
  EXPECT_EQ(parsed("serial:///dev/ttyUSB1:250000").baud_bps, 250000u);  // not a B constant
}

TEST(ParseUrl, SerialBaudFollowsTheLastColon) {
  const Endpoint e = parsed("serial:///dev/serial/by-path/pci-0000:00:14.0-usb-0:1:57600");
  EXPECT_EQ(e.device, "/dev/serial/by-path/pci-0000:00:14.0-usb-0:1");
  EXPECT_EQ(e.baud_bps, 57600u);
}

TEST(ParseUrl, EveryNetworkScheme) {
  const Endpoint in = parsed("udpin://0.0.0.0:14540");
  EXPECT_EQ(in.scheme, Scheme::UdpIn);
  EXPECT_EQ(in.host, "0.0.0.0");
  EXPECT_EQ(in.port, 14540);
  EXPECT_TRUE(in.is_udp());
  EXPECT_TRUE(in.listens());

  const Endpoint out = parsed("udpout://127.0.0.1:14550");
  EXPECT_EQ(out.scheme, Scheme::UdpOut);
  EXPECT_FALSE(out.listens());

  const Endpoint tin = parsed("tcpin://127.0.0.1:5760");
  EXPECT_EQ(tin.scheme, Scheme::TcpIn);
  EXPECT_TRUE(tin.is_tcp());
  EXPECT_TRUE(tin.listens());

  const Endpoint tout = parsed("tcpout://localhost:5760");
  EXPECT_EQ(tout.scheme, Scheme::TcpOut);
  EXPECT_EQ(tout.host, "localhost");
  EXPECT_EQ(tout.port, 5760);
}

TEST(ParseUrl, BroadcastMulticastAndIpv6Hosts) {
  EXPECT_EQ(parsed("udpout://255.255.255.255:3000").host, "255.255.255.255");
  EXPECT_EQ(parsed("udpin://239.1.2.3:3000").host, "239.1.2.3");
  const Endpoint v6 = parsed("udpin://[::1]:14540");
  EXPECT_EQ(v6.host, "::1");
  EXPECT_EQ(v6.port, 14540);
}

TEST(ParseUrl, PortZeroOnlyForListeners) {
  EXPECT_EQ(parsed("udpin://127.0.0.1:0").port, 0);
  EXPECT_EQ(parsed("tcpin://127.0.0.1:0").port, 0);
  EXPECT_EQ(error_of("udpout://127.0.0.1:0"),
            "port 0 out of range for udpout (1 to 65535; 0, any free port, is only for udpin and "
            "tcpin)");
  EXPECT_EQ(parsed("tcpout://127.0.0.1:65535").port, 65535);
}

TEST(ParseUrl, ToUrlGivesTheEndpointBack) {
  for (const char* url :
       {"serial:///dev/ttyACM0:921600", "udpin://0.0.0.0:14540", "udpout://255.255.255.255:3000",
        "tcpin://[::]:5760", "tcpout://example.org:1"}) {
    const Endpoint e = parsed(url);
    EXPECT_EQ(to_url(e), url);
    EXPECT_EQ(parsed(to_url(e)), e);
  }
}

TEST(ParseUrl, UnknownSchemeSuggestsTheNearest) {
  EXPECT_EQ(error_of("udp://0.0.0.0:14540"),
            "unknown scheme 'udp' (expected serial, udpin, udpout, tcpin or tcpout); did you "
            "mean 'udpin' or 'udpout'?");
  EXPECT_EQ(error_of("tcpot://127.0.0.1:5760"),
            "unknown scheme 'tcpot' (expected serial, udpin, udpout, tcpin or tcpout); did you "
            "mean 'tcpout'?");
  EXPECT_EQ(error_of("seriall:///dev/ttyACM0:57600"),
            "unknown scheme 'seriall' (expected serial, udpin, udpout, tcpin or tcpout); did you "
            "mean 'serial'?");
  EXPECT_EQ(error_of("UDPIN://0.0.0.0:14540"),
            "unknown scheme 'UDPIN' (expected serial, udpin, udpout, tcpin or tcpout); did you "
            "mean 'udpin'?");
  EXPECT_EQ(error_of("http://example.org:80"),
            "unknown scheme 'http' (expected serial, udpin, udpout, tcpin or tcpout)");
  EXPECT_EQ(error_of("://0.0.0.0:1"),
            "missing scheme before '://' (expected serial, udpin, udpout, tcpin or tcpout)");
}

TEST(ParseUrl, MissingSeparator) {
  EXPECT_EQ(error_of(""),
            "empty transport URL (expected SCHEME://..., SCHEME one of serial, udpin, udpout, "
            "tcpin or tcpout)");
  EXPECT_EQ(error_of("udpin:0.0.0.0:14540"),
            "missing '//' after 'udpin:' in 'udpin:0.0.0.0:14540' (expected udpin://...)");
  EXPECT_EQ(error_of("/dev/ttyACM0"),
            "missing '://' in '/dev/ttyACM0' (expected SCHEME://..., SCHEME one of serial, udpin, "
            "udpout, tcpin or tcpout)");
}

TEST(ParseUrl, MissingPort) {
  EXPECT_EQ(
      error_of("udpin://0.0.0.0"),
      "missing port after '0.0.0.0' (expected udpin://HOST:PORT, e.g. udpin://0.0.0.0:14540)");
  EXPECT_EQ(error_of("tcpout://localhost:"),
            "missing port after 'localhost:' (expected tcpout://HOST:PORT, e.g. "
            "tcpout://127.0.0.1:14540)");
  EXPECT_EQ(error_of("udpout://[::1]"),
            "missing port after '[::1]' (expected udpout://HOST:PORT, e.g. "
            "udpout://127.0.0.1:14540)");
  EXPECT_EQ(error_of("tcpin://"),
            "missing HOST:PORT after 'tcpin://' (expected tcpin://HOST:PORT, e.g. "
            "tcpin://0.0.0.0:14540)");
}

TEST(ParseUrl, PortOutOfRangeOrNotANumber) {
  EXPECT_EQ(error_of("udpin://0.0.0.0:65536"), "port 65536 out of range (1 to 65535)");
  EXPECT_EQ(error_of("tcpout://127.0.0.1:99999999999999999999999"),
            "port 99999999999999999999999 out of range (1 to 65535)");
  EXPECT_EQ(error_of("udpout://127.0.0.1:http"),
            "port 'http' is not a number (expected 1 to 65535)");
  EXPECT_EQ(error_of("udpout://127.0.0.1:-1"), "port '-1' is not a number (expected 1 to 65535)");
}

TEST(ParseUrl, BadBaud) {
  EXPECT_EQ(error_of("serial:///dev/ttyACM0:fast"),
            "bad baud rate 'fast' (expected a whole number of bit/s, e.g. 57600 or 921600)");
  EXPECT_EQ(error_of("serial:///dev/ttyACM0:0"), "baud rate 0 out of range (50 to 20000000 bit/s)");
  EXPECT_EQ(error_of("serial:///dev/ttyACM0:99999999999"),
            "baud rate 99999999999 out of range (50 to 20000000 bit/s)");
  EXPECT_EQ(error_of("serial:///dev/ttyACM0"),
            "missing baud rate after '/dev/ttyACM0' (expected serial:///dev/DEVICE:BAUD, e.g. "
            "serial:///dev/ttyACM0:921600)");
  EXPECT_EQ(error_of("serial:///dev/ttyACM0:"),
            "missing baud rate after ':' (expected serial:///dev/DEVICE:BAUD, e.g. "
            "serial:///dev/ttyACM0:921600)");
}

TEST(ParseUrl, BadDevicePath) {
  EXPECT_EQ(error_of("serial://dev/ttyACM0:57600"),
            "device path 'dev/ttyACM0' is not absolute (expected serial:///dev/DEVICE:BAUD, e.g. "
            "serial:///dev/ttyACM0:921600)");
  EXPECT_EQ(error_of("serial://:57600"),
            "missing device path before ':57600' (expected serial:///dev/DEVICE:BAUD, e.g. "
            "serial:///dev/ttyACM0:921600)");
  EXPECT_EQ(error_of("serial://"),
            "missing device path and baud rate (expected serial:///dev/DEVICE:BAUD, e.g. "
            "serial:///dev/ttyACM0:921600)");
  EXPECT_EQ(error_of(std::string("serial:///dev/tty\nS0:57600")),
            "device path '/dev/tty\\x0aS0' holds a control character");
}

TEST(ParseUrl, EmptyHost) {
  EXPECT_EQ(error_of("udpin://:14540"),
            "empty host before ':14540' (use 0.0.0.0 to listen on every interface, 127.0.0.1 for "
            "this machine only)");
  EXPECT_EQ(
      error_of("tcpout://:5760"),
      "empty host before ':5760' (expected tcpout://HOST:PORT, e.g. tcpout://127.0.0.1:14540)");
  EXPECT_EQ(error_of("udpout://[]:3000"),
            "empty IPv6 address '[]' (expected udpout://HOST:PORT, e.g. udpout://127.0.0.1:14540)");
}

TEST(ParseUrl, BadHost) {
  EXPECT_EQ(error_of("udpout://300.1.2.3:3000"), "bad IPv4 address '300.1.2.3'");
  EXPECT_EQ(error_of("udpout://1.2.3:3000"), "bad IPv4 address '1.2.3'");
  EXPECT_EQ(error_of("tcpout://a b:1"),
            "bad host 'a b' (expected an IPv4 address, a host name or an IPv6 address in "
            "brackets)");
  EXPECT_EQ(error_of("tcpout://a..b:1"),
            "bad host 'a..b' (expected an IPv4 address, a host name or an IPv6 address in "
            "brackets)");
  EXPECT_EQ(error_of("udpin://::1:14540"),
            "IPv6 address '::1' needs brackets (expected udpin://[::1]:PORT)");
  EXPECT_EQ(error_of("udpin://[::1:14540"), "missing ']' after IPv6 address '[::1:14540'");
  EXPECT_EQ(error_of("udpin://[zz]:14540"), "bad IPv6 address 'zz'");
  EXPECT_EQ(error_of("tcpout://" + std::string(300, 'a') + ":1"),
            "host name too long (300 characters, at most 253)");
}

// inet_pton stops at a NUL: "::" followed by NULs was taken for the address "::" (fuzz_io_url,
// CI), which quoted the NULs twice into a message over the fuzzer's 400-character bound.
TEST(ParseUrl, ANulInsideAnAddressIsNoAddress) {
  const std::string nuls(43, '\0');
  const std::string bare = "tcpin://::" + nuls + ":23";
  const io::ParsedUrl p = io::parse_url(bare);
  ASSERT_FALSE(p);
  EXPECT_LE(p.error.size(), 400U) << p.error;
  EXPECT_EQ(p.error.find("needs brackets"), std::string::npos) << p.error;
  EXPECT_FALSE(io::parse_url("udpin://[::" + nuls + "]:14540"));
  EXPECT_FALSE(io::parse_url(std::string("udpout://127.0.0.1\0:3000", 24)));
}

TEST(ParseUrl, TrailingGarbage) {
  EXPECT_EQ(error_of("udpin://0.0.0.0:14540/extra"),
            "trailing characters '/extra' after port 14540");
  EXPECT_EQ(error_of("udpin://0.0.0.0:14540:5"), "trailing characters ':5' after port 14540");
  EXPECT_EQ(error_of("tcpout://127.0.0.1:5760 "), "trailing characters ' ' after port 5760");
  EXPECT_EQ(error_of("udpin://[::1]x:1"),
            "trailing characters 'x:1' after host '[::1]' (expected ':PORT')");
  EXPECT_EQ(error_of("serial:///dev/ttyACM0:57600?ids=1,1"),
            "trailing characters '?ids=1,1' after baud rate 57600 (the baud rate follows the last "
            "':')");
}

TEST(ParseUrl, MessagesQuoteLittleAndNoLocation) {
  // A hostile or broken file must not make a message huge or split it over lines.
  const std::string huge = "udp" + std::string(100'000, 'x') + "://h:1";
  const std::string message = error_of(huge);
  EXPECT_LT(message.size(), 200u);
  EXPECT_NE(message.find("...'"), std::string::npos);
  EXPECT_EQ(error_of("udpin://0.0.0.0:1\n2"), "trailing characters '\\x0a2' after port 1");
  for (const char* url : {"udp://0.0.0.0:1", "udpin://0.0.0.0", "serial:///dev/x:0"}) {
    const std::string m = error_of(url);
    EXPECT_EQ(m.find('\n'), std::string::npos);
    EXPECT_NE(m.rfind("error", 0), 0u) << "the caller adds 'file:line:col: error: '";
  }
}

TEST(IoServiceOpen, RefusesBadUrlsAndOptionsBeforeAnyIo) {
  IoService io;  // never started: nothing is opened
  try {
    (void)io.open("udp://0.0.0.0:14540");
    FAIL() << "accepted";
  } catch (const UrlError& e) {
    EXPECT_EQ(std::string(e.what()), parse_url("udp://0.0.0.0:14540").error);
  }
  TransportOptions spin;
  spin.retry_initial_s = 0;
  EXPECT_THROW((void)io.open("tcpout://127.0.0.1:5760", spin), std::invalid_argument);
  TransportOptions bad_interface;
  bad_interface.multicast_interface = "eth0";
  EXPECT_THROW((void)io.open("udpin://239.1.2.3:3000", bad_interface), std::invalid_argument);
}

}  // namespace
}  // namespace aerie::io
