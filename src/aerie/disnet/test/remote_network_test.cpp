// DisNetIO's input on real sockets: remote entities sent to a multicast group on loopback
// arrive as networked players in a running simulation, leave on Remove Entity or silence,
// and garbage from another sender changes nothing but its counters.

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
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
#include "nlohmann/json.hpp"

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
  // `handlers`: the Station's ioHandlers list (e.g. a SummaryWriter).
  explicit Node(std::uint16_t port, const std::string& extra = "",
                const std::string& handlers = "") {
    const std::string group = std::string("udp://") + kGroup + ":" + std::to_string(port);
    loaded = core::load_scenario_text(
        "( Station simulation: ( Simulation latitude: 39 longitude: -105 players: {\n"
        "  a: ( Player id: 1 initVelocity: 20 initAlt: 3000 )\n"
        "  remotes: ( RemotePlayers id: 101 count: 2 ) } )\n"
        "  ioHandlers: { " +
            handlers +
            " }\n"
            "  networks: { ( DisNetIO output: \"" +
            group + "\" input: \"" + group + "\" multicastInterface: \"127.0.0.1\" " + extra +
            " ) } )\n",
        "node.edl");
    if (!loaded->ok()) throw std::runtime_error(loaded->messages());
    loaded->sim().initialize(1);
    dis_io().enroll_summary(loaded->sim());
    loaded->station->start_io({});
  }
  DisNetIO& dis_io() { return *dynamic_cast<DisNetIO*>(loaded->station->networks().at(0)); }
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

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

const RemotePlayer& slot(const Node& node, std::size_t index) {
  return *dynamic_cast<const RemotePlayer*>(node.loaded->sim().players().at(index));
}

TEST(RemoteNetwork, TheReceiptTimeIsTakenWhenTheDatagramArrivesNotWhenItIsProcessed) {
  const std::uint16_t port = free_port();
  Node node(port);
  const Peer peer(port);
  // Ten frames at once, then 0.3 s of wall time without a frame; the PDU arrives 0.1 s into
  // the pause. Simulation time stands still meanwhile, so the frame after the pause is only
  // 0.02 s on: the datagram's own arrival time says 0.1 s.
  for (int i = 0; i < 10; ++i) node.loaded->sim().step(node.clock);
  const double before = node.loaded->sim().time_s();
  const auto paused = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  peer.send(bandit(0));
  const double sent_after = seconds_since(paused);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_TRUE(node.step_until([](const core::Snapshot& s) { return present(s, 101); }));
  ASSERT_TRUE(slot(node, 1).remote());
  const double receipt = slot(node, 1).remote()->sent.time_s;
  EXPECT_NEAR(receipt - before, sent_after, 0.03)
      << "state taken at " << receipt << " s; the frames stood at " << before
      << " s, and the PDU was sent " << sent_after << " s into the pause";
  EXPECT_TRUE(node.loaded->station->finish_io({}).empty());
}

TEST(RemoteNetwork, AbsoluteTimestampsDateAStateByItsTimestamp) {
  const std::uint16_t port = free_port();
  Node node(port, "timestamps: absolute");
  const Peer peer(port);
  for (int i = 0; i < 5; ++i) node.loaded->sim().step(node.clock);
  const double before = node.loaded->sim().time_s();
  const auto paused = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  // Stamped half a second before it is sent (a state half a second old, clocks in step).
  dis::EntityStatePdu p = bandit(0);
  const double utc =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  p.header.timestamp = dis_absolute_timestamp(utc - 0.5);
  peer.send(p);
  const double sent_after = seconds_since(paused);
  ASSERT_TRUE(node.step_until([](const core::Snapshot& s) { return present(s, 101); }));
  const double valid = slot(node, 1).remote()->sent.time_s;
  EXPECT_NEAR(valid - before, sent_after - 0.5, 0.03);
  EXPECT_TRUE(node.loaded->station->finish_io({}).empty());
  const StalenessFigures f = node.dis().remote_entities()->staleness();
  EXPECT_EQ(f.aged, 1U);
  EXPECT_NEAR(f.mean_age_at_receipt_s, 0.5, 0.04);
  // The report says what the absolute timestamps showed.
  EXPECT_NE(node.dis().console_report().find("absolute timestamps: age at receipt"),
            std::string::npos)
      << node.dis().console_report();
}

TEST(RemoteNetwork, TheSummarySaysWhichPlayersWereRemoteAndHowStale) {
  const std::uint16_t port = free_port();
  const auto dir =
      std::filesystem::temp_directory_path() / ("aerie-dis-summary-" + std::to_string(port));
  std::filesystem::create_directories(dir);
  const auto file = dir / "summary.json";
  Node node(port, "", "( SummaryWriter file: \"" + file.string() + "\" print: false )");
  const Peer peer(port);
  peer.send(bandit(0));
  ASSERT_TRUE(node.step_until([](const core::Snapshot& s) { return present(s, 101); }));
  peer.send(bandit(10));  // 10 m off its static estimate
  ASSERT_TRUE(node.step_until([&](const core::Snapshot& /*s*/) {
    return node.dis().remote_entities()->counters().entity_states >= 2;
  }));
  EXPECT_TRUE(node.loaded->station->finish_io({}).empty());
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(j.contains("dis")) << j.dump();
  ASSERT_EQ(j["dis"].size(), 1U);
  const nlohmann::json& d = j["dis"][0];
  EXPECT_EQ(d["timestamps"], "relative");
  EXPECT_EQ(d["received"]["arrivals"], 1);
  EXPECT_EQ(d["received"]["entity_states"], 2);
  EXPECT_EQ(d["dead_reckoning_error_m"]["samples"], 1);
  EXPECT_NEAR(d["dead_reckoning_error_m"]["max"].get<double>(), 10.0, 0.1);
  ASSERT_EQ(d["remote_players"].size(), 1U);
  const nlohmann::json& p = d["remote_players"][0];
  EXPECT_EQ(p["id"], 101);
  EXPECT_EQ(p["entity"], "7:7:5");
  EXPECT_EQ(p["marking"], "bandit");
  EXPECT_EQ(p["present_at_end"], true);
  EXPECT_EQ(p["arrivals"], 1);
  EXPECT_NEAR(p["dead_reckoning_error_m"]["mean"].get<double>(), 10.0, 0.1);
  EXPECT_GE(p["last_pdu_age_s"].get<double>(), 0.0);
  EXPECT_EQ(d["last_pdu_age_at_end_s"]["players"], 1);
}

}  // namespace
}  // namespace aerie::disnet
