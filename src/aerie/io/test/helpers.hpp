#pragma once
// What the transport tests share: bounded waits (every wait ends, at the latest after its
// timeout, so a broken transport fails a test instead of hanging it; the timeouts are
// generous, the machine may be busy, and no test depends on how fast anything is) and a plain
// BSD socket to talk to the transports with, on 127.0.0.1 only.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "aerie/io/io_service.hpp"
#include "aerie/io/transport.hpp"

namespace aerie::io::test {

inline constexpr std::chrono::milliseconds kTimeout{10'000};

// Polls `pred` until it holds or `timeout` has passed; whether it held.
template <class Pred>
bool wait_until(Pred pred, std::chrono::milliseconds timeout = kTimeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

// A test with a started IoService; it stops after the test's own transports are gone.
class IoTest : public ::testing::Test {
 protected:
  IoTest() { io.start(); }
  IoService io;
};

// "SCHEME://127.0.0.1:PORT".
inline std::string loopback_url(const char* scheme, std::uint16_t port) {
  return std::string(scheme) + "://127.0.0.1:" + std::to_string(port);
}

// Opens a udpin or tcpin on a free loopback port and waits until it is bound.
inline std::unique_ptr<Transport> open_bound(IoService& io, const char* scheme,
                                             TransportOptions options = {},
                                             std::uint16_t port = 0) {
  auto t = io.open(loopback_url(scheme, port), std::move(options));
  EXPECT_TRUE(wait_until([&] { return t->local_port() != 0; })) << t->last_error();
  return t;
}

inline bool wait_for_state(const Transport& t, LinkState s) {
  return wait_until([&] { return t.state() == s; });
}

// Drains `t` until at least `count` packets have come (or the timeout); all that came.
inline std::vector<Packet> receive_packets(Transport& t, std::size_t count) {
  std::vector<Packet> all;
  wait_until([&] {
    t.drain(all);
    return all.size() >= count;
  });
  return all;
}

// Drains the byte stream `t` until at least `count` bytes have come (or the timeout).
inline std::string receive_text(Transport& t, std::size_t count) {
  std::string text;
  std::vector<Packet> packets;
  wait_until([&] {
    packets.clear();
    t.drain(packets);
    for (const Packet& p : packets) text.append(p.bytes.begin(), p.bytes.end());
    return text.size() >= count;
  });
  return text;
}

inline std::string text_of(const Packet& p) {
  return {p.bytes.begin(), p.bytes.end()};
}

// A blocking IPv4 socket with bounded receives, independent of the transports.
class PlainSocket {
 public:
  // `type` SOCK_DGRAM or SOCK_STREAM, bound to `address`:`port` (0: any free port).
  PlainSocket(int type, const char* address, std::uint16_t port) : fd_(::socket(AF_INET, type, 0)) {
    sockaddr_in a = make_address(address, port);
    bound_ = fd_ >= 0 && ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  PlainSocket(const PlainSocket&) = delete;
  PlainSocket& operator=(const PlainSocket&) = delete;
  ~PlainSocket() {
    if (fd_ >= 0) ::close(fd_);
  }

  bool bound() const { return bound_; }
  std::uint16_t port() const {
    sockaddr_in a{};
    socklen_t n = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &n);
    return ntohs(a.sin_port);
  }
  bool send_to(const std::string& text, const char* address, std::uint16_t port) const {
    sockaddr_in a = make_address(address, port);
    return ::sendto(fd_, text.data(), text.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a) ==
           static_cast<ssize_t>(text.size());
  }
  struct Datagram {
    std::string text;
    std::uint16_t from_port = 0;
  };
  // The next datagram, or nullopt after the timeout.
  std::optional<Datagram> receive() const {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(kTimeout.count())) != 1) return std::nullopt;
    std::array<char, 65536> buf{};
    sockaddr_in from{};
    socklen_t n = sizeof from;
    const ssize_t got =
        ::recvfrom(fd_, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&from), &n);
    if (got < 0) return std::nullopt;
    return Datagram{std::string(buf.data(), static_cast<std::size_t>(got)), ntohs(from.sin_port)};
  }

 private:
  static sockaddr_in make_address(const char* address, std::uint16_t port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    ::inet_pton(AF_INET, address, &a.sin_addr);
    return a;
  }

  int fd_;
  bool bound_ = false;
};

// A TCP port on 127.0.0.1 that nothing listens on: bound and released (another program could
// take it in between; on a test machine that is rare enough).
inline std::uint16_t free_tcp_port() {
  const PlainSocket s(SOCK_STREAM, "127.0.0.1", 0);
  return s.port();
}

}  // namespace aerie::io::test
