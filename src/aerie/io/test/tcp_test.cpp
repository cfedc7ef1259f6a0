// tcpin and tcpout over loopback: connecting, a peer that goes away and comes back, a client
// that starts before its server.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "aerie/io/io_service.hpp"
#include "aerie/io/test/helpers.hpp"

namespace aerie::io {
namespace {

class Tcp : public test::IoTest {};

using test::loopback_url;
using test::receive_text;
using test::wait_for_state;
using test::wait_until;

// Quick retries: the tests wait for reconnections, not for backoff.
TransportOptions quick() {
  TransportOptions o;
  o.retry_initial_s = 0.01;
  o.retry_max_s = 0.05;
  return o;
}

std::unique_ptr<Transport> open_server(IoService& io, std::uint16_t port = 0) {
  return test::open_bound(io, "tcpin", quick(), port);
}

// Both ways over a connected pair.
void expect_traffic(Transport& client, Transport& server, const std::string& tag) {
  ASSERT_TRUE(client.send("up " + tag));
  EXPECT_EQ(receive_text(server, 3 + tag.size()), "up " + tag);
  ASSERT_TRUE(server.send("down " + tag));
  EXPECT_EQ(receive_text(client, 5 + tag.size()), "down " + tag);
}

TEST_F(Tcp, TcpoutConnectsToTcpin) {
  auto server = open_server(io);
  EXPECT_EQ(server->state(), LinkState::Waiting);
  EXPECT_FALSE(server->send("nobody there"));
  auto client = io.open(loopback_url("tcpout", server->local_port()), quick());
  ASSERT_TRUE(wait_for_state(*client, LinkState::Connected)) << client->last_error();
  ASSERT_TRUE(wait_for_state(*server, LinkState::Connected)) << server->last_error();
  EXPECT_EQ(server->peer()->to_string(), "127.0.0.1:" + std::to_string(client->local_port()));
  EXPECT_EQ(client->peer()->to_string(), "127.0.0.1:" + std::to_string(server->local_port()));

  expect_traffic(*client, *server, "one");
  const std::string big(200'000, 'x');  // more than one read and one socket buffer
  ASSERT_TRUE(client->send(big));
  EXPECT_EQ(receive_text(*server, big.size()), big);

  ASSERT_TRUE(wait_until([&] { return client->counters().packets_sent == 2; }));
  const Counters c = client->counters();
  EXPECT_EQ(c.bytes_sent, 6 + big.size());
  EXPECT_EQ(c.bytes_received, 8u);
  EXPECT_EQ(c.reconnects, 0u);
  const Counters s = server->counters();
  EXPECT_EQ(s.bytes_received, 6 + big.size());
  EXPECT_EQ(s.bytes_sent, 8u);
  EXPECT_EQ(s.dropped_no_peer, 1u);
}

TEST_F(Tcp, TcpinPeerGoesAwayAndComesBack) {
  auto server = open_server(io);
  auto client = io.open(loopback_url("tcpout", server->local_port()), quick());
  ASSERT_TRUE(wait_for_state(*server, LinkState::Connected));
  ASSERT_TRUE(wait_for_state(*client, LinkState::Connected));
  expect_traffic(*client, *server, "before");

  client.reset();  // the peer goes away
  ASSERT_TRUE(wait_for_state(*server, LinkState::Reconnecting)) << link_state_name(server->state());
  EXPECT_EQ(server->last_error(), "the peer closed the connection");
  EXPECT_FALSE(server->peer());
  EXPECT_FALSE(server->send("lost"));

  client = io.open(loopback_url("tcpout", server->local_port()), quick());
  ASSERT_TRUE(wait_for_state(*server, LinkState::Connected));
  ASSERT_TRUE(wait_for_state(*client, LinkState::Connected));
  expect_traffic(*client, *server, "after");
  EXPECT_EQ(server->counters().reconnects, 1u);
}

TEST_F(Tcp, TcpoutReconnectsWhenTheServerComesBack) {
  auto server = open_server(io);
  const std::uint16_t port = server->local_port();
  auto client = io.open(loopback_url("tcpout", port), quick());
  ASSERT_TRUE(wait_for_state(*client, LinkState::Connected));
  ASSERT_TRUE(wait_for_state(*server, LinkState::Connected));
  expect_traffic(*client, *server, "before");

  server.reset();
  ASSERT_TRUE(wait_for_state(*client, LinkState::Reconnecting));
  // While the server is away every attempt is refused and counted.
  ASSERT_TRUE(wait_until([&] { return client->counters().errors >= 2; }));
  EXPECT_EQ(client->last_error(),
            "connect to 127.0.0.1:" + std::to_string(port) + ": Connection refused");

  server = open_server(io, port);
  ASSERT_TRUE(wait_for_state(*client, LinkState::Connected)) << client->last_error();
  ASSERT_TRUE(wait_for_state(*server, LinkState::Connected));
  expect_traffic(*client, *server, "after");
  EXPECT_EQ(client->counters().reconnects, 1u);
}

TEST_F(Tcp, TcpoutStartedBeforeItsServerConnectsOnceItListens) {
  const std::uint16_t port = test::free_tcp_port();
  ASSERT_NE(port, 0);
  auto client = io.open(loopback_url("tcpout", port), quick());
  ASSERT_TRUE(wait_until([&] { return client->counters().errors >= 1; }));
  EXPECT_EQ(client->state(), LinkState::Waiting);
  EXPECT_FALSE(client->send("early"));
  EXPECT_EQ(client->counters().dropped_no_peer, 1u);

  auto server = open_server(io, port);
  ASSERT_TRUE(wait_for_state(*client, LinkState::Connected)) << client->last_error();
  ASSERT_TRUE(wait_for_state(*server, LinkState::Connected));
  expect_traffic(*client, *server, "late");
  EXPECT_EQ(client->counters().reconnects, 0u);  // the first connection is no reconnection
}

TEST_F(Tcp, HostNameIsResolvedOnTheIoThread) {
  // Only where /etc/hosts names localhost, so that the lookup asks no name server.
  std::ifstream hosts("/etc/hosts");
  const std::string text((std::istreambuf_iterator<char>(hosts)), std::istreambuf_iterator<char>());
  if (text.find("127.0.0.1 localhost") == std::string::npos &&
      text.find("127.0.0.1\tlocalhost") == std::string::npos) {
    GTEST_SKIP() << "/etc/hosts has no '127.0.0.1 localhost' line";
  }
  auto server = open_server(io);
  auto client = io.open("tcpout://localhost:" + std::to_string(server->local_port()), quick());
  ASSERT_TRUE(wait_for_state(*client, LinkState::Connected)) << client->last_error();
  EXPECT_EQ(client->peer()->to_string(), "127.0.0.1:" + std::to_string(server->local_port()));
  expect_traffic(*client, *server, "by name");
}

TEST_F(Tcp, ANewConnectionReplacesTheCurrentPeer) {
  auto server = open_server(io);
  // The old connection's process is gone, so it must not connect again within the test: with a
  // quick retry it came back 10 ms after being replaced and, on a loaded machine, became the
  // peer again before the traffic check below.
  TransportOptions gone = quick();
  gone.retry_initial_s = gone.retry_max_s = 600.0;
  auto first = io.open(loopback_url("tcpout", server->local_port()), gone);
  ASSERT_TRUE(wait_for_state(*first, LinkState::Connected));
  ASSERT_TRUE(wait_until([&] { return server->peer().has_value(); }));
  // A peer that rebooted comes back on a new connection before the old one is seen to end.
  auto second = io.open(loopback_url("tcpout", server->local_port()), quick());
  ASSERT_TRUE(wait_for_state(*second, LinkState::Connected));
  ASSERT_TRUE(wait_until([&] { return server->counters().reconnects == 1; }));
  EXPECT_EQ(server->peer()->port, second->local_port());
  expect_traffic(*second, *server, "second");
}

TEST_F(Tcp, StopClosesEveryTransport) {
  std::atomic<int> closed_calls{0};
  TransportOptions options = quick();
  options.on_state = [&](LinkState s, std::string_view) {
    if (s == LinkState::Closed) ++closed_calls;
  };
  auto server = io.open("tcpin://127.0.0.1:0", options);
  ASSERT_TRUE(wait_until([&] { return server->local_port() != 0; }));
  io.stop();
  EXPECT_FALSE(io.running());
  EXPECT_EQ(server->state(), LinkState::Closed);
  EXPECT_EQ(closed_calls.load(), 1);
  EXPECT_FALSE(server->send("after stop"));
  // Started again, the service opens new transports; the closed one stays closed.
  io.start();
  auto again = open_server(io);
  EXPECT_NE(again->local_port(), 0);
  EXPECT_EQ(server->state(), LinkState::Closed);
}

}  // namespace
}  // namespace aerie::io
