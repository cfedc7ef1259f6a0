// PixhawkAP in a simulation, against a MAVLink peer on real sockets (test_peer.hpp): links from
// URLs, sensors out and controls in at every flight-model step through the channel map,
// arming and mode, the three waypoint methods, lockstep reproducibility, and the failsafe on
// a lost link with recovery.
#include "aerie/hil/pixhawk_ap.hpp"

#include <gtest/gtest.h>

#include <pty.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "aerie/base/units.hpp"
#include "aerie/core/clock.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/scheduler.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/uav.hpp"
#include "aerie/hil/hil_service.hpp"
#include "aerie/hil/magnetic_model.hpp"
#include "aerie/hil/test/test_peer.hpp"

namespace aerie::hil {
namespace {

struct Ports {
  int sensor;
  int command;
};

// `links`: the slots link (and commandLink) of the PixhawkAP.
std::string scenario_with_links(const std::string& links, const std::string& pilot_slots) {
  return "( Station simulation: ( Simulation latitude: ( Degrees 39.0 ) longitude: ( Degrees "
         "-104.9 ) frameRate: ( Hertz 50 ) numTcThreads: 1 numBgThreads: 0 players: {\n"
         "  p1: ( UAV id: 1 initAlt: ( Feet 14000 ) initHeading: ( Degrees 0 ) initVelocity: ( "
         "Knots 45 )\n"
         "    dynamicsModel: ( FlightModel aircraft: \"aircraft/rascal110\" rate: ( Hertz 250 ) )\n"
         "    pilot: ( PixhawkAP " +
         links + " systemId: 1 connectTimeout: ( Seconds 5 ) " + pilot_slots + " ) ) } ) )\n";
}

// p.command 0: one link for everything (a USB Pixhawk).
std::string scenario(const Ports& p, const std::string& pilot_slots) {
  const std::string command =
      p.command == 0 ? "" : " commandLink: \"udpin://127.0.0.1:" + std::to_string(p.command) + "\"";
  return scenario_with_links(
      "link: \"tcpin://127.0.0.1:" + std::to_string(p.sensor) + "\"" + command, pilot_slots);
}

struct Run {
  std::unique_ptr<core::LoadedScenario> loaded;
  core::ManualClock clock;
  core::Simulation& sim() { return loaded->sim(); }
  flight::UAV& uav() { return *dynamic_cast<flight::UAV*>(sim().players()[0]); }
  PixhawkAP& pilot() { return *dynamic_cast<PixhawkAP*>(uav().pilot()); }
  // Without lockstep nothing waits for the peer: a frame every `pace` of wall time lets it
  // keep up (faster than real time still).
  std::chrono::microseconds pace{0};
  void step() {
    sim().step(clock);
    if (pace.count() > 0) std::this_thread::sleep_for(pace);
  }
  void frames(int n) {
    for (int k = 0; k < n; ++k) step();
  }
  // Steps until `done` or `max` frames; true if done.
  template <class F>
  bool until(F done, int max) {
    for (int k = 0; k < max; ++k) {
      if (done()) return true;
      step();
    }
    return done();
  }
};

std::unique_ptr<Run> start_text(const std::string& text, const std::string& slots) {
  auto run = std::make_unique<Run>();
  run->loaded = core::load_scenario_text(text, "hil.edl");
  EXPECT_TRUE(run->loaded->station) << run->loaded->diags.format(run->loaded->sources);
  run->sim().initialize(1);
  run->loaded->station->start_io({});  // opens the links, as a run does
  if (slots.find("lockstep: true") == std::string::npos) run->pace = std::chrono::milliseconds(2);
  return run;
}

std::unique_ptr<Run> start(const Ports& p, const std::string& slots) {
  return start_text(scenario(p, slots), slots);
}

std::string peer_sensor(const Ports& p) {
  return "tcpout://127.0.0.1:" + std::to_string(p.sensor);
}
std::string peer_command(const Ports& p) {
  return p.command == 0 ? "" : "udpout://127.0.0.1:" + std::to_string(p.command);
}

TEST(PixhawkAP, ArmsTakesOverAndFliesThroughTheChannelMap) {
  const Ports ports{34561, 34661};
  test::TestPeer peer(peer_sensor(ports), peer_command(ports));
  auto run = start(ports, "lockstep: true");
  PixhawkAP& ap = run->pilot();
  EXPECT_EQ(ap.phase(), PixhawkAP::Phase::Holding);
  ASSERT_TRUE(run->until([&] { return ap.phase() == PixhawkAP::Phase::Flying; }, 1500))
      << ap.report_line();
  EXPECT_TRUE(peer.armed());
  run->frames(5);
  // The peer's outputs through the default (Rascal, airframe 1033) map.
  const flight::ActuatorCommands& c = run->uav().dynamics()->commands();
  EXPECT_NEAR(c.throttle, 0.7, 1e-6);
  EXPECT_NEAR(c.elevator, 0.02, 1e-6);
  EXPECT_NEAR(c.rudder, 0.0, 1e-12);
  const HilCounters& n = ap.counters();
  // One HIL_SENSOR a flight-model step (250 Hz at 50 Hz frames: 5 a frame), each answered.
  EXPECT_EQ(n.sensors_sent % 5, 0U);
  EXPECT_GE(n.answers + 10, n.sensors_sent);
  EXPECT_EQ(n.lockstep_timeouts, 0U);
  EXPECT_EQ(n.handovers, 1U);
  EXPECT_NEAR(static_cast<double>(n.gps_sent), static_cast<double>(n.sensors_sent) / 25.0, 2.0);
  // What the autopilot read: about 1 g up in near-level flight, the WMM field, 14,000 ft.
  const mavlink::HilSensor s = peer.last_sensor();
  EXPECT_NEAR(s.zacc, -9.8, 1.5);
  const double f = MagneticModel::wmm2025()
                       .field({units::deg_to_rad(39.0), units::deg_to_rad(-104.9), 4267.0}, 2026.0)
                       .total_nT *
                   1e-5;
  EXPECT_NEAR(std::sqrt(s.xmag * s.xmag + s.ymag * s.ymag + s.zmag * s.zmag), f, 0.005);
  EXPECT_NEAR(s.abs_pressure, 595.0, 5.0);
  EXPECT_EQ(s.fields_updated, 0x1FFFU);
  // Ground truth at the 5,000 us the peer asked for (over the command link, so from some
  // step on): at most one every 0.005 s of simulated time, 4 for each 5 sensor messages.
  EXPECT_GT(peer.truths(), 0U);
  EXPECT_LE(static_cast<double>(peer.truths()), static_cast<double>(n.sensors_sent) * 0.8 + 1.0);
}

TEST(PixhawkAP, RepositionCarriesTheWaypointAndIsAcknowledged) {
  const Ports ports{34562, 34662};
  test::TestPeer peer(peer_sensor(ports), peer_command(ports));
  auto run = start(ports, "waypointMethod: reposition");
  PixhawkAP& ap = run->pilot();
  ASSERT_TRUE(run->until([&] { return ap.phase() == PixhawkAP::Phase::Flying; }, 1500));
  ap.set_waypoint(units::deg_to_rad(39.01), units::deg_to_rad(-104.9), 4300.0);
  ASSERT_TRUE(run->until([&] { return ap.counters().waypoints_acknowledged >= 1; }, 100))
      << ap.report_line();
  EXPECT_GE(peer.repositions(), 1U);
  EXPECT_NEAR(peer.reposition_lat_deg(), 39.01, 1e-5);
  EXPECT_GT(ap.counters().waypoint_latency_max_ms, 0.0);
  // A newer waypoint goes out too.
  ap.set_waypoint(units::deg_to_rad(39.02), units::deg_to_rad(-104.9), 4300.0);
  ASSERT_TRUE(run->until([&] { return peer.repositions() >= 2; }, 100));
  EXPECT_NEAR(peer.reposition_lat_deg(), 39.02, 1e-5);
  // Far waypoints are not reached; one where the UAV is, is.
  EXPECT_EQ(ap.counters().waypoints_reached, 0U);
  EXPECT_GT(ap.counters().bearing_samples, 0U);
  const core::PlayerState& here = run->uav().state();
  ap.set_waypoint(here.lat_rad, here.lon_rad, here.alt_m);
  ASSERT_TRUE(run->until([&] { return ap.counters().waypoints_reached >= 1; }, 100))
      << ap.report_line();
}

TEST(PixhawkAP, MissionUploadsTheWaypoint) {
  const Ports ports{34563, 34663};
  test::TestPeer peer(peer_sensor(ports), peer_command(ports));
  auto run = start(ports, "waypointMethod: mission");
  PixhawkAP& ap = run->pilot();
  ASSERT_TRUE(run->until([&] { return ap.phase() == PixhawkAP::Phase::Flying; }, 1500));
  ap.set_waypoint(units::deg_to_rad(39.01), units::deg_to_rad(-104.9), 4300.0);
  ASSERT_TRUE(run->until([&] { return ap.counters().waypoints_acknowledged >= 1; }, 100))
      << ap.report_line();
  EXPECT_GE(peer.mission_items(), 1U);
}

TEST(PixhawkAP, OffboardStreamsSetpoints) {
  const Ports ports{34564, 34664};
  test::TestPeer peer(peer_sensor(ports), peer_command(ports));
  auto run = start(ports, "waypointMethod: offboard");
  PixhawkAP& ap = run->pilot();
  ap.set_waypoint(units::deg_to_rad(39.01), units::deg_to_rad(-104.9), 4300.0);
  ASSERT_TRUE(run->until([&] { return ap.phase() == PixhawkAP::Phase::Flying; }, 1500))
      << ap.report_line();
  run->frames(50);  // 1 s: about 10 setpoints
  EXPECT_GE(peer.setpoints(), 8U);
}

std::vector<double> lockstep_trajectory(const Ports& ports) {
  test::TestPeer peer(peer_sensor(ports), peer_command(ports));
  // A long timeout: a step that stops waiting breaks the lockstep (a loaded machine).
  auto run = start(ports, "lockstep: true lockstepTimeout: ( Seconds 5 )");
  std::vector<double> track;
  for (int k = 0; k < 400; ++k) {
    run->frames(1);
    const core::PlayerState& s = run->uav().state();
    track.push_back(s.pos_ned_m.x);
    track.push_back(s.pos_ned_m.y);
    track.push_back(s.alt_m);
    track.push_back(s.phi_rad);
  }
  EXPECT_EQ(run->pilot().phase(), PixhawkAP::Phase::Flying);
  EXPECT_EQ(run->pilot().counters().lockstep_timeouts, 0U);
  return track;
}

// With everything on one link (as over USB) the autopilot sees the commands, and the
// simulator its replies, at fixed steps: the whole run repeats. (With a separate command link
// the sensor-actuator loop still runs in lockstep, but when a command lands is up to the
// network.)
TEST(PixhawkAP, LockstepRunsRepeatExactly) {
  const auto a = lockstep_trajectory({34565, 0});
  const auto b = lockstep_trajectory({34566, 0});
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a, b);
}

// Several lockstep UAVs, each on its own link and peer, at `tc_threads`: with one thread the
// LockstepStage steps the three together (their waits overlap); with three each worker has
// one UAV, stepped alone as before. Returns the UAVs' tracks and the stage's figures.
struct GroupRun {
  std::vector<double> track;
  LockstepStage::Stats stats;
};
GroupRun lockstep_group_trajectory(int first_port, int tc_threads) {
  constexpr int kUavs = 3;
  std::vector<std::unique_ptr<test::TestPeer>> peers;
  std::string players;
  for (int i = 0; i < kUavs; ++i) {
    const std::string port = std::to_string(first_port + i);
    peers.push_back(std::make_unique<test::TestPeer>("tcpout://127.0.0.1:" + port, "",
                                                     static_cast<std::uint8_t>(i + 1)));
    players += "  p" + std::to_string(i + 1) + ": ( UAV id: " + std::to_string(i + 1) +
               " initAlt: ( Feet 14000 ) initHeading: ( Degrees " + std::to_string(40 * i) +
               " ) initXPos: ( Meters " + std::to_string(300 * i) +
               " ) initVelocity: ( Knots 45 )\n"
               "    dynamicsModel: ( FlightModel aircraft: \"aircraft/rascal110\" rate: ( Hertz "
               "250 ) )\n"
               "    pilot: ( PixhawkAP link: \"tcpin://127.0.0.1:" +
               port + "\" systemId: " + std::to_string(i + 1) +
               " lockstep: true lockstepTimeout: ( Seconds 5 ) connectTimeout: ( Seconds 5 ) "
               ") )\n";
  }
  const std::string text =
      "( Station simulation: ( Simulation latitude: ( Degrees 39.0 ) longitude: ( Degrees "
      "-104.9 ) frameRate: ( Hertz 50 ) numTcThreads: " +
      std::to_string(tc_threads) + " numBgThreads: 0 players: {\n" + players + "} ) )\n";
  auto run = start_text(text, "lockstep: true");
  GroupRun out;
  for (int k = 0; k < 300; ++k) {
    run->frames(1);
    for (core::Player* p : run->sim().players()) {
      out.track.push_back(p->state().pos_ned_m.x);
      out.track.push_back(p->state().pos_ned_m.y);
      out.track.push_back(p->state().alt_m);
      out.track.push_back(p->state().phi_rad);
    }
  }
  for (core::Player* p : run->sim().players()) {
    const auto& ap = *dynamic_cast<PixhawkAP*>(dynamic_cast<flight::UAV*>(p)->pilot());
    EXPECT_EQ(ap.phase(), PixhawkAP::Phase::Flying) << ap.report_line();
    EXPECT_EQ(ap.counters().lockstep_timeouts, 0U) << ap.report_line();
  }
  out.stats = run->sim().service<HilService>().lockstep_stage().stats();
  // The stage's UAVs stay on their workers: the scheduler keeps the fixed split for them.
  EXPECT_TRUE(run->sim().scheduler().fixed_split());
  EXPECT_EQ(run->sim().scheduler().fixed_worker_players(), static_cast<std::size_t>(kUavs));
  return out;
}

// Stepped together or one by one, each UAV flies the same trajectory; together twice, too.
TEST(PixhawkAP, LockstepUavsSteppedTogetherRepeatExactly) {
  const GroupRun together = lockstep_group_trajectory(34570, 1);
  const GroupRun again = lockstep_group_trajectory(34573, 1);
  const GroupRun alone = lockstep_group_trajectory(34576, 3);
  ASSERT_EQ(together.track.size(), 300U * 3U * 4U);
  EXPECT_EQ(together.track, again.track);
  EXPECT_EQ(together.track, alone.track);
  // Together, each round awaited the three UAVs' answers: 5 rounds a frame, not 15.
  EXPECT_GT(together.stats.rounds, 0U);
  EXPECT_GE(together.stats.held_steps, 3 * together.stats.rounds - together.stats.group_frames);
  // One UAV a worker: every round awaited one answer.
  EXPECT_EQ(alone.stats.held_steps, alone.stats.rounds);
}

TEST(PixhawkAP, LostPeerFailsOverAndRecovers) {
  const Ports ports{34567, 34667};
  auto peer = std::make_unique<test::TestPeer>(peer_sensor(ports), peer_command(ports));
  auto run = start(ports, "lockstep: true failsafe: loiter linkTimeout: ( Seconds 1 )");
  PixhawkAP& ap = run->pilot();
  ASSERT_TRUE(run->until([&] { return ap.phase() == PixhawkAP::Phase::Flying; }, 1500));
  peer.reset();                              // killed mid-flight
  run->pace = std::chrono::milliseconds(2);  // lockstep stops waiting: give the new peer time
  ASSERT_TRUE(run->until([&] { return ap.phase() == PixhawkAP::Phase::Failsafe; }, 100))
      << ap.report_line();
  EXPECT_EQ(ap.counters().link_losses, 1U);
  run->frames(100);  // 2 s circling on the internal SimAP
  EXPECT_NE(run->uav().state().flags & core::player_flags::kAlive, 0);
  peer = std::make_unique<test::TestPeer>(peer_sensor(ports), peer_command(ports));
  ASSERT_TRUE(run->until([&] { return ap.phase() == PixhawkAP::Phase::Flying; }, 1500))
      << ap.report_line();
  EXPECT_EQ(ap.counters().recoveries, 1U);
  EXPECT_EQ(ap.counters().handovers, 2U);
  // The run's metrics (an experiment's runs.csv) count the loss and the recovery.
  const std::vector<core::Service::Metric> metrics = run->sim().service<HilService>().run_metrics();
  const auto value = [&metrics](const std::string& name) {
    for (const auto& [n, v] : metrics) {
      if (n == name) return v;
    }
    return -1.0;
  };
  EXPECT_EQ(value("hil_uavs"), 1.0);
  EXPECT_EQ(value("hil_link_losses"), 1.0);
  EXPECT_EQ(value("hil_recoveries"), 1.0);
}

// A pseudo-terminal stands for a USB Pixhawk: the master side is the autopilot, the transport
// opens the slave through a symlink (as udev's /dev/serial/by-id links), so a "replugged"
// device is a new pty behind the same path.
class PtyDevice {
 public:
  PtyDevice() {
    std::string pattern = (std::filesystem::temp_directory_path() / "aerie-hil-XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) dir_ = pattern;
    plug();
  }
  ~PtyDevice() {
    unplug();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string path() const { return dir_ + "/ttyACM0"; }
  int master() const { return master_; }
  void plug() {
    int slave = -1;
    std::array<char, 128> name{};
    if (openpty(&master_, &slave, name.data(), nullptr, nullptr) != 0) return;
    ::close(slave);
    std::error_code ec;
    std::filesystem::remove(path(), ec);
    std::filesystem::create_symlink(name.data(), path(), ec);
  }
  void unplug() {
    if (master_ >= 0) ::close(master_);
    master_ = -1;
  }

 private:
  std::string dir_;
  int master_ = -1;
};

TEST(PixhawkAP, FliesOverASerialLinkAndSurvivesAnUnplug) {
  PtyDevice device;
  ASSERT_GE(device.master(), 0);
  auto peer = std::make_unique<test::TestPeer>(device.master());
  const std::string slots = "lockstep: true waypointMethod: mission";
  auto run = start_text(
      scenario_with_links("link: \"serial://" + device.path() + ":921600\"", slots), slots);
  PixhawkAP& ap = run->pilot();
  ASSERT_TRUE(run->until([&] { return ap.phase() == PixhawkAP::Phase::Flying; }, 1500))
      << ap.report_line();
  ap.set_waypoint(units::deg_to_rad(39.01), units::deg_to_rad(-104.9), 4300.0);
  ASSERT_TRUE(run->until([&] { return ap.counters().waypoints_acknowledged >= 1; }, 200))
      << ap.report_line();
  EXPECT_GE(peer->mission_items(), 1U);
  peer.reset();
  device.unplug();
  run->pace = std::chrono::milliseconds(2);
  ASSERT_TRUE(run->until([&] { return ap.phase() == PixhawkAP::Phase::Failsafe; }, 200))
      << ap.report_line();
  device.plug();
  peer = std::make_unique<test::TestPeer>(device.master());
  ASSERT_TRUE(run->until([&] { return ap.phase() == PixhawkAP::Phase::Flying; }, 1500))
      << ap.report_line();
  EXPECT_EQ(ap.counters().recoveries, 1U);
}

TEST(PixhawkAP, BadLinkUrlIsAScenarioError) {
  auto loaded = core::load_scenario_text(
      "( Station simulation: ( Simulation players: { p1: ( UAV id: 1\n"
      "    pilot: ( PixhawkAP link: \"tcpin://127.0.0.1\" ) ) } ) )\n",
      "bad.edl");
  EXPECT_TRUE(loaded->diags.has_errors());
  const std::string text = loaded->diags.format(loaded->sources);
  EXPECT_NE(text.find("bad.edl:2:12: error: PixhawkAP: link \"tcpin://127.0.0.1\""),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace aerie::hil
