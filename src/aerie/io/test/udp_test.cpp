// udpin and udpout over loopback, against each other and against a plain socket.

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include "aerie/io/io_service.hpp"
#include "aerie/io/test/helpers.hpp"

namespace aerie::io {
namespace {

class Udp : public test::IoTest {};

using test::loopback_url;
using test::PlainSocket;
using test::receive_packets;
using test::text_of;
using test::wait_for_state;
using test::wait_until;

// A udpin on a free loopback port, bound.
std::unique_ptr<Transport> open_server(IoService& io, TransportOptions options = {}) {
  return test::open_bound(io, "udpin", std::move(options));
}

TEST_F(Udp, UdpinRepliesToTheLastSender) {
  auto server = open_server(io);
  EXPECT_EQ(server->state(), LinkState::Waiting);
  // Nobody has spoken yet: nothing to reply to.
  EXPECT_FALSE(server->send("too early"));
  EXPECT_EQ(server->counters().dropped_no_peer, 1u);

  auto a = io.open(loopback_url("udpout", server->local_port()));
  auto b = io.open(loopback_url("udpout", server->local_port()));
  ASSERT_TRUE(wait_for_state(*a, LinkState::Connected)) << a->last_error();
  ASSERT_TRUE(wait_for_state(*b, LinkState::Connected)) << b->last_error();

  ASSERT_TRUE(a->send("from a"));
  auto got = receive_packets(*server, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(text_of(got[0]), "from a");
  EXPECT_EQ(got[0].from.to_string(), "127.0.0.1:" + std::to_string(a->local_port()));
  EXPECT_EQ(server->state(), LinkState::Connected);
  EXPECT_EQ(server->peer(), got[0].from);

  ASSERT_TRUE(server->send("reply 1"));
  auto at_a = receive_packets(*a, 1);
  ASSERT_EQ(at_a.size(), 1u);
  EXPECT_EQ(text_of(at_a[0]), "reply 1");
  EXPECT_EQ(at_a[0].from.port, server->local_port());

  ASSERT_TRUE(b->send("from b"));
  ASSERT_EQ(receive_packets(*server, 1).size(), 1u);
  ASSERT_TRUE(server->send("reply 2"));
  auto at_b = receive_packets(*b, 1);
  ASSERT_EQ(at_b.size(), 1u);
  EXPECT_EQ(text_of(at_b[0]), "reply 2");
  EXPECT_EQ(server->counters().packets_sent, 2u);
  // The second reply went to b alone.
  std::vector<Packet> more;
  EXPECT_EQ(a->drain(more), 0u);
  EXPECT_EQ(a->counters().packets_received, 1u);
}

TEST_F(Udp, DatagramBoundariesAndCountersAreKept) {
  auto server = open_server(io);
  auto client = io.open(loopback_url("udpout", server->local_port()));
  ASSERT_TRUE(wait_for_state(*client, LinkState::Connected)) << client->last_error();

  const std::vector<std::size_t> sizes = {1, 1000, 65000};
  std::size_t total = 0;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    ASSERT_TRUE(client->send(std::string(sizes[i], static_cast<char>('a' + i))));
    total += sizes[i];
  }
  const auto got = receive_packets(*server, sizes.size());
  ASSERT_EQ(got.size(), sizes.size());
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    EXPECT_EQ(text_of(got[i]), std::string(sizes[i], static_cast<char>('a' + i)));
  }
  ASSERT_TRUE(wait_until([&] { return client->counters().packets_sent == sizes.size(); }));
  const Counters sent = client->counters();
  EXPECT_EQ(sent.bytes_sent, total);
  EXPECT_EQ(sent.errors, 0u);
  EXPECT_EQ(sent.dropped_queue_full + sent.dropped_no_peer, 0u);
  const Counters received = server->counters();
  EXPECT_EQ(received.packets_received, sizes.size());
  EXPECT_EQ(received.bytes_received, total);
  EXPECT_EQ(received.errors, 0u);
}

TEST_F(Udp, ReceiveCallbackRunsOnTheIoThread) {
  std::atomic<int> calls{0};
  std::atomic<bool> on_io_thread{true};
  std::atomic<std::size_t> last_size{0};
  TransportOptions options;
  options.on_receive = [&](std::span<const std::uint8_t> bytes, const PeerAddress& from) {
    on_io_thread = on_io_thread && io.on_io_thread() && from.port != 0;
    last_size = bytes.size();
    ++calls;
  };
  auto server = open_server(io, options);
  auto client = io.open(loopback_url("udpout", server->local_port()));
  ASSERT_TRUE(wait_for_state(*client, LinkState::Connected));
  ASSERT_TRUE(client->send("12345"));
  ASSERT_TRUE(wait_until([&] { return calls.load() == 1; }));
  EXPECT_TRUE(on_io_thread.load());
  EXPECT_EQ(last_size.load(), 5u);
  std::vector<Packet> inbox;
  EXPECT_EQ(server->drain(inbox), 0u);  // the callback took it
}

TEST_F(Udp, TransportDestroyedInsideItsOwnCallback) {
  std::mutex mutex;
  std::unique_ptr<Transport> server;
  std::atomic<int> calls{0};
  TransportOptions options;
  options.on_receive = [&](std::span<const std::uint8_t>, const PeerAddress&) {
    ++calls;
    const std::lock_guard lock(mutex);
    server.reset();  // on the I/O thread, inside the transport's own callback
  };
  std::uint16_t port = 0;
  {
    const std::lock_guard lock(mutex);
    server = open_server(io, options);
    port = server->local_port();
  }
  auto client = io.open(loopback_url("udpout", port));
  ASSERT_TRUE(wait_for_state(*client, LinkState::Connected));
  ASSERT_TRUE(client->send("first"));
  ASSERT_TRUE(client->send("second"));
  ASSERT_TRUE(wait_until([&] {
    const std::lock_guard lock(mutex);
    return server == nullptr;
  }));
  io.stop();  // every handler that was due has run
  EXPECT_EQ(calls.load(), 1);
}

TEST_F(Udp, UdpoutSendsToAPlainSocketAndGetsItsReply) {
  const PlainSocket listener(SOCK_DGRAM, "127.0.0.1", 0);
  ASSERT_TRUE(listener.bound());
  auto client = io.open(loopback_url("udpout", listener.port()));
  ASSERT_TRUE(wait_for_state(*client, LinkState::Connected)) << client->last_error();
  EXPECT_EQ(client->peer()->to_string(), "127.0.0.1:" + std::to_string(listener.port()));

  ASSERT_TRUE(client->send("ping"));
  const auto ping = listener.receive();
  ASSERT_TRUE(ping);
  EXPECT_EQ(ping->text, "ping");
  EXPECT_EQ(ping->from_port, client->local_port());

  ASSERT_TRUE(listener.send_to("pong", "127.0.0.1", client->local_port()));
  const auto pong = receive_packets(*client, 1);
  ASSERT_EQ(pong.size(), 1u);
  EXPECT_EQ(text_of(pong[0]), "pong");
  EXPECT_EQ(pong[0].from.to_string(), "127.0.0.1:" + std::to_string(listener.port()));
}

TEST_F(Udp, BroadcastAddressIsAllowed) {
  // 127.255.255.255 is the loopback network's broadcast address: sending to it needs
  // SO_BROADCAST (without it the kernel refuses with EACCES), and it stays on this machine.
  const PlainSocket listener(SOCK_DGRAM, "127.255.255.255", 0);
  ASSERT_TRUE(listener.bound());
  auto client = io.open("udpout://127.255.255.255:" + std::to_string(listener.port()));
  ASSERT_TRUE(wait_for_state(*client, LinkState::Connected)) << client->last_error();
  ASSERT_TRUE(client->send("to all"));
  const auto got = listener.receive();
  ASSERT_TRUE(got);
  EXPECT_EQ(got->text, "to all");
  EXPECT_EQ(client->counters().errors, 0u) << client->last_error();
}

TEST_F(Udp, UdpinJoinsAMulticastGroup) {
  // Joined on the loopback interface only; nothing is sent to the group.
  TransportOptions options;
  options.multicast_interface = "127.0.0.1";
  auto group = io.open("udpin://239.255.77.1:0", options);
  ASSERT_TRUE(wait_until([&] { return group->local_port() != 0 || group->counters().errors > 0; }));
  EXPECT_EQ(group->counters().errors, 0u) << group->last_error();
  EXPECT_EQ(group->last_error(), "");
  EXPECT_EQ(group->state(), LinkState::Waiting);
}

TEST_F(Udp, BindFailureIsReportedAndRetried) {
  const PlainSocket taken(SOCK_DGRAM, "127.0.0.1", 0);
  ASSERT_TRUE(taken.bound());
  TransportOptions options;
  options.retry_initial_s = 0.01;
  auto server = io.open(loopback_url("udpin", taken.port()), options);
  ASSERT_TRUE(wait_until([&] { return server->counters().errors >= 2; }));
  EXPECT_EQ(server->state(), LinkState::Waiting);
  EXPECT_EQ(server->last_error(),
            "bind 127.0.0.1:" + std::to_string(taken.port()) + ": Address already in use");
}

TEST_F(Udp, Ipv6Loopback) {
  auto server = io.open("udpin://[::1]:0");
  if (!wait_until([&] { return server->local_port() != 0 || server->counters().errors > 0; }) ||
      server->local_port() == 0) {
    GTEST_SKIP() << "no IPv6 loopback here: " << server->last_error();
  }
  auto client = io.open("udpout://[::1]:" + std::to_string(server->local_port()));
  ASSERT_TRUE(wait_for_state(*client, LinkState::Connected)) << client->last_error();
  ASSERT_TRUE(client->send("six"));
  const auto got = receive_packets(*server, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].from.to_string(), "[::1]:" + std::to_string(client->local_port()));
}

}  // namespace
}  // namespace aerie::io
