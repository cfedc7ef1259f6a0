// DisNetIO's input on real sockets: remote entities sent to a multicast group on loopback
// arrive as networked players in a running simulation, leave on Remove Entity or silence,
// and garbage from another sender changes nothing but its counters.

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "aerie/base/geodesy.hpp"
#include "aerie/base/units.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/station.hpp"
#include "aerie/dis/orientation.hpp"
#include "aerie/dis/pdu.hpp"
#include "aerie/disnet/dis_net_io.hpp"
#include "aerie/disnet/remote_player.hpp"
#include "aerie/flight/tags.hpp"

namespace aerie::disnet {
namespace {

using units::kDegToRad;
constexpr const char* kGroup = "239.255.77.9";

// A UDP port free at the time of asking (the kernel's choice for port 0).
std::uint16_t free_port() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

// Another simulator on the same machine: sends to the group from its own socket.
class Peer {
 public:
  explicit Peer(std::uint16_t port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    in_addr iface{};
    ::inet_pton(AF_INET, "127.0.0.1", &iface);
    ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &iface, sizeof iface);
    to_.sin_family = AF_INET;
    to_.sin_port = htons(port);
    ::inet_pton(AF_INET, kGroup, &to_.sin_addr);
  }
  Peer(const Peer&) = delete;
  Peer& operator=(const Peer&) = delete;
  ~Peer() { ::close(fd_); }
  void send(const std::vector<std::uint8_t>& bytes) const {
    ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to_),
             sizeof to_);
  }
  void send(const dis::Pdu& pdu) const {
    std::vector<std::uint8_t> b(dis::kEntityStateSize);
    b.resize(dis::encode(pdu, b));
    send(b);
  }

 private:
  int fd_;
  sockaddr_in to_{};
};

dis::EntityStatePdu bandit(double north_m) {
  const geo::LocalFrame ref({39 * kDegToRad, -105 * kDegToRad, 0});
  geo::Geodetic g = ref.to_geodetic({north_m, 0, 0});
  g.alt_m = 3000;
  dis::EntityStatePdu p;
  p.entity_id = {7, 7, 5};
  p.force_id = 2;
  p.entity_type = {1, 2, 222, 1, 0, 0, 0};
  p.location_ecef_m = geo::geodetic_to_ecef(g);
  p.orientation = dis::dis_orientation_from_ned({0, 0, 0}, g.lat_rad, g.lon_rad);
  p.dead_reckoning.algorithm = static_cast<std::uint8_t>(DrAlgorithm::Static);
  p.marking = dis::make_marking("bandit");
  return p;
}

struct Node {
  explicit Node(std::uint16_t port, const std::string& extra = "") {
    const std::string group = std::string("udp://") + kGroup + ":" + std::to_string(port);
    loaded = core::load_scenario_text(
        "( Station simulation: ( Simulation latitude: 39 longitude: -105 players: {\n"
        "  a: ( Player id: 1 initVelocity: 20 initAlt: 3000 )\n"
        "  remotes: ( RemotePlayers id: 101 count: 2 ) } )\n"
        "  networks: { ( DisNetIO output: \"" +
            group + "\" input: \"" + group + "\" multicastInterface: \"127.0.0.1\" " + extra +
            " ) } )\n",
        "node.edl");
    EXPECT_TRUE(loaded->ok()) << loaded->messages();
    loaded->sim().initialize(1);
    loaded->station->start_io({});
  }
  // Steps frames until `done` holds for the last snapshot; false after 5 s of wall time.
  bool step_until(const std::function<bool(const core::Snapshot&)>& done) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (std::chrono::steady_clock::now() < deadline) {
      loaded->sim().step(clock);
      if (done(loaded->sim().snapshot())) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
  }
  const DisNetIO& dis() const {
    return *dynamic_cast<const DisNetIO*>(loaded->station->networks().at(0));
  }
  std::unique_ptr<core::LoadedScenario> loaded;
  core::ManualClock clock;
};

bool present(const core::Snapshot& s, std::uint32_t id) {
  const core::PlayerState* p = s.find(id);
  return p != nullptr && p->alive();
}

TEST(RemoteNetwork, AnEntityArrivesAsANetworkedPlayerAndLeavesOnRemoveEntity) {
  const std::uint16_t port = free_port();
  Node node(port);
  const Peer peer(port);
  EXPECT_FALSE(present(node.loaded->sim().snapshot(), 101));  // empty until someone comes
  peer.send(bandit(500));
  ASSERT_TRUE(node.step_until([](const core::Snapshot& s) { return present(s, 101); }));
  const core::Snapshot& s = node.loaded->sim().snapshot();
  const core::PlayerState& r = *s.find(101);
  EXPECT_TRUE(is_remote(r));
  EXPECT_TRUE(flight::is_uav(r));  // agents see it as a UAV
  EXPECT_EQ(r.side, core::Side::Red);
  const geo::LocalFrame ref({39 * kDegToRad, -105 * kDegToRad, 0});
  const Vec3 sent = ref.to_ned(geo::ecef_to_geodetic(bandit(500).location_ecef_m));
  EXPECT_NEAR(norm(r.pos_ned_m - sent), 0, 1e-3);
  EXPECT_NEAR(r.pos_ned_m.x, 500, 0.3);  // 500 m north on the ground, 3000 m up: 500.24
  EXPECT_NEAR(r.alt_m, 3000, 1e-3);
  EXPECT_FALSE(present(s, 102));
  EXPECT_FALSE(is_remote(*s.find(1)));
  const auto* slot = dynamic_cast<const RemotePlayer*>(node.loaded->sim().players().at(1));
  ASSERT_NE(slot, nullptr);
  ASSERT_TRUE(slot->remote());
  EXPECT_EQ(slot->remote()->marking, "bandit");
  EXPECT_EQ(slot->remote()->entity_id, (dis::EntityId{7, 7, 5}));

  dis::RemoveEntityPdu rm;
  rm.originating_id = {7, 7, 0};
  rm.receiving_id = {7, 7, 5};
  peer.send(rm);
  ASSERT_TRUE(node.step_until([](const core::Snapshot& x) { return !present(x, 101); }));
  EXPECT_TRUE(node.loaded->station->finish_io({}).empty());

  const ReceiveCounters& c = node.dis().remote_entities()->counters();
  EXPECT_EQ(c.arrivals, 1U);
  EXPECT_EQ(c.departures, 1U);
  EXPECT_GE(c.own, 1U);  // player 1's first Entity State came back through the group
  EXPECT_EQ(c.bad, 0U);
  EXPECT_NE(node.dis().console_report().find("1 arrivals, 1 removed, 0 timed out"),
            std::string::npos)
      << node.dis().console_report();
}

TEST(RemoteNetwork, ASilentEntityTimesOutAndGarbageIsCountedWhileTheFramesGoOn) {
  const std::uint16_t port = free_port();
  Node node(port, "remoteTimeout: 0.5 maxSenderRate: 500");
  const Peer peer(port);
  const Peer vandal(port);
  peer.send(bandit(0));  // before the flood too: the kernel may drop what comes during it
  for (int i = 0; i < 2000; ++i) {
    std::vector<std::uint8_t> junk(static_cast<std::size_t>(1 + (i * 37) % 300),
                                   static_cast<std::uint8_t>(i));
    if (i % 3 == 0 && junk.size() >= 12) junk[0] = 7;  // looks like a v7 header, then lies
    vandal.send(junk);
  }
  peer.send(bandit(0));
  ASSERT_TRUE(node.step_until([](const core::Snapshot& s) { return present(s, 101); }));
  // No further PDU: after 0.5 s of simulated time it leaves.
  ASSERT_TRUE(node.step_until([](const core::Snapshot& s) { return !present(s, 101); }));
  EXPECT_TRUE(node.loaded->station->finish_io({}).empty());
  const RemoteEntities& r = *node.dis().remote_entities();
  EXPECT_EQ(r.counters().timeouts, 1U);
  EXPECT_EQ(r.counters().arrivals, 1U);
  EXPECT_GT(r.counters().bad, 0U);  // as many as the kernel did not drop
  std::uint64_t dropped = 0;
  for (const auto& [from, st] : r.senders()) dropped += st.dropped;
  EXPECT_EQ(dropped, r.counters().bad);
}

}  // namespace
}  // namespace aerie::disnet
