// DisNetIO on a real swarm (thesis demo 2 with a few UAVs on the Rascal flight model): turning,
// flocking UAVs send threshold updates, far fewer PDUs than a send every frame, and the same
// PDUs, byte for byte, with one or two time-critical threads.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <future>
#include <vector>

#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/station.hpp"
#include "aerie/dis/pdu.hpp"
#include "aerie/disnet/dis_net_io.hpp"

namespace aerie::disnet {
namespace {

using Datagrams = std::vector<std::vector<std::uint8_t>>;

// A plain UDP socket on 127.0.0.1, read on its own thread while the run goes.
class Listener {
 public:
  Listener() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    received_ = std::async(std::launch::async, [this] { return collect(); });
  }
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;
  ~Listener() {
    if (received_.valid()) received_.wait();
    ::close(fd_);
  }
  std::uint16_t port() const { return port_; }
  Datagrams take() { return received_.get(); }

 private:
  // Every datagram until none has come for a second.
  Datagrams collect() const {
    Datagrams out;
    for (;;) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 1000) <= 0) break;
      std::vector<std::uint8_t> buf(2048);
      const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
      if (n < 0) break;
      buf.resize(static_cast<std::size_t>(n));
      out.push_back(std::move(buf));
    }
    return out;
  }
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::future<Datagrams> received_;
};

struct SwarmRun {
  Datagrams datagrams;
  DisNetCounters counters;
  std::uint64_t frames = 0;
  std::size_t players = 0;
};

SwarmRun run_swarm(unsigned tc_threads) {
  edl::ReadOptions options;
  options.defines = {{"SWARM_SIZE", "6"}};
  const auto l = core::load_scenario(AERIE_SOURCE_DIR "/scenarios/thesis/demo2.epp", options);
  EXPECT_TRUE(l->ok()) << l->messages();
  SwarmRun r;
  if (!l->ok()) return r;
  l->sim().set_threads(tc_threads, 0);
  l->sim().initialize(3);
  Listener rx;
  auto dis = std::make_unique<DisNetIO>();
  dis->set_output("127.0.0.1:" + std::to_string(rx.port()));
  const DisNetIO& handler = *dis;
  l->station->add_io_handler(std::move(dis), "--dis");
  l->station->start_io(l->files());
  core::RunOptions opt;
  opt.duration_s = 30;
  opt.realtime = false;
  core::ManualClock clock;
  core::FrameStats stats(l->sim().frame_period_s());
  r.frames = l->sim().run(opt, clock, stats).frames;
  EXPECT_TRUE(l->station->finish_io({}).empty());
  r.counters = handler.counters();
  r.players = l->sim().players().size();
  r.datagrams = rx.take();
  return r;
}

TEST(Swarm, FlockingUavsSendOnThresholdsFarBelowEveryFrameAndTheSameForAnyThreadCount) {
  const SwarmRun one = run_swarm(1);
  const SwarmRun two = run_swarm(2);
  ASSERT_EQ(one.players, 9U);  // 6 UAVs and 3 navigators
  EXPECT_EQ(one.datagrams.size(), one.counters.pdus);
  EXPECT_EQ(one.counters.drops, 0U);
  EXPECT_EQ(one.counters.first, 9U);
  EXPECT_EQ(one.counters.remove, 9U);
  EXPECT_GT(one.counters.threshold, 9U * 6);  // they turn: more than a heartbeat's worth
  const std::uint64_t every_frame = (one.frames + 1) * one.players;
  EXPECT_LT(one.counters.pdus * 10, every_frame);
  for (const auto& d : one.datagrams) EXPECT_TRUE(dis::decode(d));
  EXPECT_TRUE(one.datagrams == two.datagrams) << one.datagrams.size() << " PDUs with one "
                                              << "thread, " << two.datagrams.size() << " with two";
}

}  // namespace
}  // namespace aerie::disnet
