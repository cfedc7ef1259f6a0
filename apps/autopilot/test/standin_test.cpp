#include "standin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sensors.hpp"

namespace aerie::autopilot {
namespace {

namespace mav = aerie::mavlink;

// The stand-in between a simulator and a ground station made of encoders and parsers: what it
// sends on each link is parsed back and kept, by message.
class StandInTest : public ::testing::Test {
 protected:
  struct Received {
    std::vector<mav::HilActuatorControls> controls;
    std::vector<mav::CommandLong> command_longs;
    std::vector<mav::CommandAck> acks;
    std::vector<mav::Heartbeat> heartbeats;
    std::vector<mav::Statustext> texts;
    std::vector<mav::MissionRequestInt> requests;
    std::vector<mav::MissionAck> mission_acks;
    std::vector<mav::MissionItemReached> reached;
    std::vector<mav::ParamValue> params;
    std::vector<mav::Attitude> attitudes;
  };

  StandInTest()
      : standin_(
            StandInOptions{}, [this](auto bytes) { keep(sim_in_, sim_, bytes); },
            [this](auto bytes) { keep(command_in_, command_, bytes); }) {}

  static void keep(mav::Parser& parser, Received& into, std::span<const std::uint8_t> bytes) {
    parser.feed(bytes, [&into](const mav::Frame& frame) {
      mav::dispatch(frame, [&into](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, mav::HilActuatorControls>) into.controls.push_back(m);
        if constexpr (std::is_same_v<M, mav::CommandLong>) into.command_longs.push_back(m);
        if constexpr (std::is_same_v<M, mav::CommandAck>) into.acks.push_back(m);
        if constexpr (std::is_same_v<M, mav::Heartbeat>) into.heartbeats.push_back(m);
        if constexpr (std::is_same_v<M, mav::Statustext>) into.texts.push_back(m);
        if constexpr (std::is_same_v<M, mav::MissionRequestInt>) into.requests.push_back(m);
        if constexpr (std::is_same_v<M, mav::MissionAck>) into.mission_acks.push_back(m);
        if constexpr (std::is_same_v<M, mav::MissionItemReached>) into.reached.push_back(m);
        if constexpr (std::is_same_v<M, mav::ParamValue>) into.params.push_back(m);
        if constexpr (std::is_same_v<M, mav::Attitude>) into.attitudes.push_back(m);
      });
    });
  }

  template <class M>
  void to_sim(const M& m) {
    standin_.on_bytes(Link::Sim, simulator_.encode(m), wall_s_);
  }
  template <class M>
  void to_command(const M& m) {
    standin_.on_bytes(Link::Command, gcs_.encode(m), wall_s_);
  }
  void gcs_heartbeat() {
    mav::Heartbeat hb;
    hb.type = mav::mav_type::kGcs;
    hb.autopilot = mav::mav_autopilot::kInvalid;
    to_command(hb);
  }
  // Sensor steps at 250 Hz with a GPS fix every 25th, flying north at 20 m/s, 500 m AMSL.
  void fly_steps(int steps) {
    for (int i = 0; i < steps; ++i) {
      ++step_;
      const std::uint64_t t = step_ * 4000;
      to_sim(test::sensor(t));
      if (step_ % 25 == 1) to_sim(test::gps(t, 20.0 * t * 1e-6));
    }
  }
  mav::CommandLong command(std::uint16_t id, float p1 = 0, float p2 = 0, float p3 = 0) {
    mav::CommandLong c;
    c.command = id;
    c.target_system = 1;
    c.target_component = 1;
    c.param1 = p1;
    c.param2 = p2;
    c.param3 = p3;
    return c;
  }
  void arm() {
    gcs_heartbeat();
    fly_steps(30);
    to_command(command(mav::mav_cmd::kComponentArmDisarm, 1));
    ASSERT_TRUE(standin_.armed());
  }

  Received sim_;
  Received command_;
  mav::Parser sim_in_;
  mav::Parser command_in_;
  mav::Encoder simulator_{255, 0};
  mav::Encoder gcs_{255, 190};
  StandIn standin_;
  double wall_s_ = 100.0;
  std::uint64_t step_ = 0;
};

TEST_F(StandInTest, AnswersEachSensorMessageOnceInLockstep) {
  fly_steps(100);
  ASSERT_EQ(sim_.controls.size(), 100U);
  for (std::size_t i = 0; i < sim_.controls.size(); ++i) {
    EXPECT_EQ(sim_.controls[i].time_usec, (i + 1) * 4000);
    EXPECT_EQ(sim_.controls[i].flags, mav::kHilActuatorFlagLockstep);
    EXPECT_EQ(sim_.controls[i].mode, mav::mav_mode_flag::kCustomModeEnabled);
    for (const float out : sim_.controls[i].controls) EXPECT_EQ(out, 0.0F);  // disarmed
  }
  // A second sensor instance (id 1) is not answered.
  mav::HilSensor other = test::sensor(500000);
  other.id = 1;
  to_sim(other);
  EXPECT_EQ(sim_.controls.size(), 100U);
  // Like PX4 SITL, it asked the simulator for HIL_STATE_QUATERNION every 5 ms.
  ASSERT_EQ(sim_.command_longs.size(), 1U);
  EXPECT_EQ(sim_.command_longs[0].command, mav::mav_cmd::kSetMessageInterval);
  EXPECT_EQ(sim_.command_longs[0].param1, 115.0F);
  EXPECT_EQ(sim_.command_longs[0].param2, 5000.0F);
}

TEST_F(StandInTest, HeartbeatsOncePerSecondAsFixedWingPx4) {
  for (int i = 0; i < 100; ++i) standin_.tick(wall_s_ + i * 0.025);  // 2.5 s
  ASSERT_EQ(command_.heartbeats.size(), 3U);
  const mav::Heartbeat& hb = command_.heartbeats[0];
  EXPECT_EQ(hb.type, mav::mav_type::kFixedWing);
  EXPECT_EQ(hb.autopilot, mav::mav_autopilot::kPx4);
  EXPECT_EQ(hb.custom_mode, mav::px4::custom_mode(mav::px4::kMainAuto, mav::px4::kSubAutoLoiter));
  EXPECT_EQ(hb.base_mode & mav::mav_mode_flag::kSafetyArmed, 0);
  EXPECT_EQ(hb.system_status, mav::mav_state::kStandby);
}

TEST_F(StandInTest, HeartbeatsFollowSensorTimeWhileSensorsFlow) {
  // 3 s of sensor time in no wall time at all (as under --fast): 3 heartbeats, and tick()
  // adds none while sensors flow.
  fly_steps(750);
  standin_.tick(wall_s_ + 0.5);
  EXPECT_EQ(command_.heartbeats.size(), 3U);
  // Sensors stop: the wall clock takes over after a second.
  standin_.tick(wall_s_ + 1.5);
  EXPECT_EQ(command_.heartbeats.size(), 4U);
}

TEST_F(StandInTest, RefusesToArmWithoutGpsOrGroundStationAndSaysWhy) {
  to_command(command(mav::mav_cmd::kComponentArmDisarm, 1));
  ASSERT_EQ(command_.acks.size(), 1U);
  EXPECT_EQ(command_.acks[0].command, mav::mav_cmd::kComponentArmDisarm);
  EXPECT_EQ(command_.acks[0].result, mav::mav_result::kTemporarilyRejected);
  EXPECT_EQ(command_.acks[0].target_system, 255);
  EXPECT_EQ(command_.acks[0].target_component, 190);
  ASSERT_EQ(command_.texts.size(), 1U);
  EXPECT_NE(mav::text_of(command_.texts[0].text).find("Arming denied"), std::string_view::npos);
  fly_steps(30);  // sensors and GPS, but no ground station heartbeat yet
  to_command(command(mav::mav_cmd::kComponentArmDisarm, 1));
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kTemporarilyRejected);
  EXPECT_NE(mav::text_of(command_.texts.back().text).find("ground station"),
            std::string_view::npos);
  EXPECT_FALSE(standin_.armed());
}

TEST_F(StandInTest, ArmedItFliesOnAirframe1033Outputs) {
  arm();
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kAccepted);
  fly_steps(10);
  const mav::HilActuatorControls& last = sim_.controls.back();
  EXPECT_EQ(last.mode, 129);
  EXPECT_GT(last.controls[4], 0.0F);                     // throttle
  EXPECT_FLOAT_EQ(last.controls[6], -last.controls[5]);  // ailerons mirrored
  fly_steps(250);  // a second of sensor time: the next heartbeat
  EXPECT_NE(command_.heartbeats.back().base_mode & mav::mav_mode_flag::kSafetyArmed, 0);
  // In the air, a plain disarm is refused; forced, it is done.
  to_command(command(mav::mav_cmd::kComponentArmDisarm, 0));
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kDenied);
  to_command(command(mav::mav_cmd::kComponentArmDisarm, 0, 21196));
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kAccepted);
  EXPECT_FALSE(standin_.armed());
}

TEST_F(StandInTest, RepositionOnlyWhenArmedThenHoldsAtThePoint) {
  fly_steps(30);
  mav::CommandInt reposition;
  reposition.command = mav::mav_cmd::kDoReposition;
  reposition.target_system = 1;
  reposition.frame = mav::mav_frame::kGlobalRelativeAltInt;
  reposition.param1 = -1;
  reposition.param2 = 1;  // change mode
  reposition.x = static_cast<std::int32_t>(std::lround((test::kLat0 + 0.01) * 1e7));
  reposition.y = static_cast<std::int32_t>(std::lround(test::kLon0 * 1e7));
  reposition.z = 80.0F;
  to_command(reposition);
  EXPECT_EQ(command_.acks.back().command, mav::mav_cmd::kDoReposition);
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kDenied);
  arm();
  to_command(reposition);
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kAccepted);
  EXPECT_EQ(standin_.mode(), FlightMode::Hold);
  EXPECT_NEAR(standin_.target().position_ned_m.x, 1112.0, 5.0);  // 0.01 degree north
  EXPECT_NEAR(standin_.target().altitude_amsl_m, 580.0, 0.01);   // home 500 m + 80 m
  EXPECT_EQ(standin_.target().loiter_radius_m, 80.0);
}

TEST_F(StandInTest, MissionUploadItemByItemWithRetries) {
  mav::MissionCount count;
  count.count = 2;
  count.target_system = 1;
  to_command(count);
  ASSERT_EQ(command_.requests.size(), 1U);
  EXPECT_EQ(command_.requests[0].seq, 0);
  // No answer for 1 s (wall clock): asked again.
  standin_.tick(wall_s_ + 1.1);
  ASSERT_EQ(command_.requests.size(), 2U);
  EXPECT_EQ(command_.requests[1].seq, 0);
  for (std::uint16_t seq = 0; seq < 2; ++seq) {
    mav::MissionItemInt item;
    item.seq = seq;
    item.target_system = 1;
    item.command = mav::mav_cmd::kNavWaypoint;
    item.frame = mav::mav_frame::kGlobalRelativeAltInt;
    item.x = static_cast<std::int32_t>(std::lround((test::kLat0 + 0.005 * (seq + 1)) * 1e7));
    item.y = static_cast<std::int32_t>(std::lround(test::kLon0 * 1e7));
    item.z = 100.0F;
    to_command(item);
  }
  ASSERT_EQ(command_.requests.size(), 3U);
  EXPECT_EQ(command_.requests[2].seq, 1);
  ASSERT_EQ(command_.mission_acks.size(), 1U);
  EXPECT_EQ(command_.mission_acks[0].type, mav::mav_mission_result::kAccepted);
  ASSERT_EQ(standin_.mission().size(), 2U);
  EXPECT_NEAR(standin_.mission()[1].lat_deg, test::kLat0 + 0.01, 1e-7);
}

TEST_F(StandInTest, ModesByCommandAndSetMode) {
  arm();
  // Mission mode with no mission: refused with a reason.
  to_command(command(mav::mav_cmd::kDoSetMode, 1, mav::px4::kMainAuto, mav::px4::kSubAutoMission));
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kTemporarilyRejected);
  EXPECT_NE(mav::text_of(command_.texts.back().text).find("no mission"), std::string_view::npos);
  // Manual modes are not the stand-in's.
  to_command(command(mav::mav_cmd::kDoSetMode, 1, mav::px4::kMainManual));
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kUnsupported);
  // SET_MODE is answered as DO_SET_MODE, as PX4 does.
  mav::SetMode set_mode;
  set_mode.target_system = 1;
  set_mode.base_mode = mav::mav_mode_flag::kCustomModeEnabled;
  set_mode.custom_mode = mav::px4::custom_mode(mav::px4::kMainAuto, mav::px4::kSubAutoRtl);
  to_command(set_mode);
  EXPECT_EQ(command_.acks.back().command, mav::mav_cmd::kDoSetMode);
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kAccepted);
  EXPECT_EQ(standin_.mode(), FlightMode::Return);
  EXPECT_EQ(standin_.custom_mode(), set_mode.custom_mode);
  // Unknown commands are unsupported; commands for another system are ignored.
  to_command(command(12345));
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kUnsupported);
  const std::size_t acks = command_.acks.size();
  mav::CommandLong other = command(mav::mav_cmd::kComponentArmDisarm, 0, 21196);
  other.target_system = 7;
  to_command(other);
  EXPECT_EQ(command_.acks.size(), acks);
  EXPECT_TRUE(standin_.armed());
}

TEST_F(StandInTest, OffboardNeedsItsStreamAndFallsBackToHold) {
  arm();
  to_command(command(mav::mav_cmd::kDoSetMode, 1, mav::px4::kMainOffboard));
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kTemporarilyRejected);
  mav::SetPositionTargetGlobalInt setpoint;
  setpoint.target_system = 1;
  setpoint.coordinate_frame = mav::mav_frame::kGlobalRelativeAltInt;
  setpoint.lat_int = static_cast<std::int32_t>(std::lround((test::kLat0 - 0.01) * 1e7));
  setpoint.lon_int = static_cast<std::int32_t>(std::lround(test::kLon0 * 1e7));
  setpoint.alt = 120.0F;
  setpoint.type_mask = 0x0FF8;  // position only
  to_command(setpoint);
  to_command(command(mav::mav_cmd::kDoSetMode, 1, mav::px4::kMainOffboard));
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kAccepted);
  fly_steps(1);
  EXPECT_EQ(standin_.mode(), FlightMode::Offboard);
  EXPECT_NEAR(standin_.target().position_ned_m.x, -1112.0, 5.0);
  EXPECT_NEAR(standin_.target().altitude_amsl_m, 620.0, 0.01);
  fly_steps(300);  // 1.2 s of sensor time without a setpoint
  EXPECT_EQ(standin_.mode(), FlightMode::Hold);
  EXPECT_NE(mav::text_of(command_.texts.back().text).find("Offboard lost"), std::string_view::npos);
}

TEST_F(StandInTest, MessageIntervalStreamsOnSensorTime) {
  to_command(command(mav::mav_cmd::kSetMessageInterval, mav::Attitude::kId, 100000));  // 10 Hz
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kAccepted);
  fly_steps(250);  // 1 s
  EXPECT_NEAR(static_cast<double>(command_.attitudes.size()), 10.0, 1.0);
  to_command(command(mav::mav_cmd::kSetMessageInterval, 9999, 100000));
  EXPECT_EQ(command_.acks.back().result, mav::mav_result::kUnsupported);
}

TEST_F(StandInTest, ParametersSetAndRead) {
  mav::ParamSet set;
  set.target_system = 1;
  mav::set_text(set.param_id, "NAV_LOITER_RAD");
  set.param_value = 120.0F;
  set.param_type = mav::mav_param_type::kReal32;
  to_command(set);
  ASSERT_EQ(command_.params.size(), 1U);
  EXPECT_EQ(command_.params[0].param_value, 120.0F);
  mav::ParamRequestRead read;
  read.target_system = 1;
  mav::set_text(read.param_id, "SYS_HITL");
  to_command(read);
  ASSERT_EQ(command_.params.size(), 2U);
  EXPECT_EQ(mav::text_of(command_.params[1].param_id), "SYS_HITL");
  EXPECT_EQ(command_.params[1].param_value, 1.0F);
}

TEST_F(StandInTest, GarbageOnBothLinksChangesNothingOfTheLockstep) {
  std::mt19937 random(99);
  std::vector<std::uint8_t> noise(64);
  for (int i = 0; i < 500; ++i) {
    for (auto& b : noise) b = static_cast<std::uint8_t>(random());
    standin_.on_bytes(Link::Sim, noise, wall_s_);
    standin_.on_bytes(Link::Command, noise, wall_s_);
    // A non-finite sensor reading is answered too, and changes no estimate.
    mav::HilSensor bad = test::sensor(static_cast<std::uint64_t>(i + 1) * 4000);
    if (i % 50 == 0) bad.zacc = std::nanf("");
    to_sim(bad);
  }
  // Every good frame behind the garbage was found, or held behind a false start for at most
  // a frame's worth of bytes: all but a handful of sensors answered, never two for one.
  EXPECT_GE(sim_.controls.size(), 490U);
  EXPECT_LE(sim_.controls.size(), 500U);
  EXPECT_GT(standin_.parser(Link::Sim).counters().dropped_bytes, 0U);
  EXPECT_TRUE(std::isfinite(standin_.estimator().estimate().roll_rad));
  EXPECT_FALSE(standin_.armed());
}

}  // namespace
}  // namespace aerie::autopilot
