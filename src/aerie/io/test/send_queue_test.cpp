// send() never waits: with the I/O thread held up, a sender on its own thread fills the
// bounded queue and then has its sends dropped and counted, and returns every time.

#include <gtest/gtest.h>

#include <future>
#include <string>
#include <thread>
#include <vector>

#include "aerie/io/io_service.hpp"
#include "aerie/io/test/helpers.hpp"

namespace aerie::io {
namespace {

class SendQueue : public test::IoTest {};

using test::kTimeout;
using test::receive_packets;
using test::wait_for_state;
using test::wait_until;

struct Pair {
  std::unique_ptr<Transport> server;
  std::unique_ptr<Transport> client;
};

Pair open_pair(IoService& io, TransportOptions client_options) {
  Pair p;
  p.server = test::open_bound(io, "udpin");
  p.client =
      io.open(test::loopback_url("udpout", p.server->local_port()), std::move(client_options));
  EXPECT_TRUE(wait_for_state(*p.client, LinkState::Connected));
  return p;
}

// Holds the I/O thread inside a posted function until release() (or the timeout). The
// function shares the promises, so it may still be returning when the hold is gone.
class IoThreadHold {
 public:
  explicit IoThreadHold(IoService& io) {
    std::future<void> held = state_->held.get_future();
    io.post([state = state_] {
      state->held.set_value();
      (void)state->release_future.wait_for(kTimeout);
    });
    (void)held.wait_for(kTimeout);
  }
  IoThreadHold(const IoThreadHold&) = delete;
  IoThreadHold& operator=(const IoThreadHold&) = delete;
  ~IoThreadHold() { release(); }
  void release() {
    if (!released_) state_->release.set_value();
    released_ = true;
  }

 private:
  struct State {
    std::promise<void> held;
    std::promise<void> release;
    std::shared_future<void> release_future = release.get_future().share();
  };
  std::shared_ptr<State> state_ = std::make_shared<State>();
  bool released_ = false;
};

TEST_F(SendQueue, FullQueueDropsAndCountsWithoutBlocking) {
  TransportOptions options;
  options.send_queue_packets = 4;
  Pair p = open_pair(io, options);

  IoThreadHold hold(io);
  // The sender is a thread of its own, as a simulation frame thread would be; it must come
  // back although the I/O thread cannot take anything from the queue.
  std::vector<bool> accepted;
  auto sender = std::async(std::launch::async, [&] {
    for (int i = 0; i < 6; ++i) accepted.push_back(p.client->send("packet " + std::to_string(i)));
  });
  ASSERT_EQ(sender.wait_for(kTimeout), std::future_status::ready) << "send() blocked";
  EXPECT_EQ(accepted, (std::vector<bool>{true, true, true, true, false, false}));
  EXPECT_EQ(p.client->counters().dropped_queue_full, 2u);
  EXPECT_EQ(p.client->counters().packets_sent, 0u);

  hold.release();
  const auto got = receive_packets(*p.server, 4);
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(test::text_of(got[3]), "packet 3");
  ASSERT_TRUE(wait_until([&] { return p.client->counters().packets_sent == 4; }));
  EXPECT_EQ(p.client->counters().dropped_queue_full, 2u);
  // With the queue drained, sends are taken again.
  EXPECT_TRUE(p.client->send("packet 6"));
}

TEST_F(SendQueue, ByteLimitCountsToo) {
  TransportOptions options;
  options.send_queue_bytes = 1000;
  Pair p = open_pair(io, options);
  const IoThreadHold hold(io);
  EXPECT_TRUE(p.client->send(std::string(600, 'a')));
  EXPECT_FALSE(p.client->send(std::string(600, 'b')));  // 1200 > 1000
  EXPECT_TRUE(p.client->send(std::string(400, 'c')));   // exactly 1000
  EXPECT_EQ(p.client->counters().dropped_queue_full, 1u);
}

TEST_F(SendQueue, ManySendersAtOnce) {
  // Four threads send at once; every send is either delivered or counted as dropped.
  TransportOptions options;
  options.send_queue_packets = 16;
  Pair p = open_pair(io, options);
  constexpr int kThreads = 4;
  constexpr int kEach = 200;
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  std::atomic<int> accepted{0};
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < kEach; ++i) accepted += p.client->send("x") ? 1 : 0;
    });
  }
  for (auto& t : threads) t.join();
  const int sent = accepted.load();
  EXPECT_EQ(sent + static_cast<int>(p.client->counters().dropped_queue_full), kThreads * kEach);
  EXPECT_GT(sent, 0);
  // Every accepted send goes out (whether the receiver keeps up is the kernel's business).
  EXPECT_TRUE(wait_until(
      [&] { return p.client->counters().packets_sent == static_cast<std::uint64_t>(sent); }));
  EXPECT_EQ(p.client->counters().errors, 0u);
}

}  // namespace
}  // namespace aerie::io
