#pragma once
// StandIn: one stand-in autopilot, with no I/O of its own. It behaves on the wire like
// fixed-wing PX4 in HIL/SITL lockstep, enough for aerie's tests and scale benchmarks; it is not
// PX4 and flies with its own simple estimator and controller (estimator.hpp, controller.hpp).
//
// Feed it what each link received (on_bytes); it answers through the two send functions:
// - sim link: reads HIL_SENSOR and HIL_GPS only (no ground truth; HIL_STATE_QUATERNION is
//   asked for at 200 Hz like PX4 SITL asks, and ignored); answers each HIL_SENSOR of sensor id
//   0 with exactly one HIL_ACTUATOR_CONTROLS stamped with its time_usec, flags bit 0
//   (lockstep) and mode 1, 129 armed; outputs on PX4 airframe 1033's indices (all zero while
//   disarmed). Its clock is the sensors' time_usec.
// - command link: HEARTBEAT at 1 Hz of sensor time while HIL_SENSOR flows (PX4's clock in
//   lockstep), else of wall time (tick()); fixed wing, autopilot PX4, PX4 custom modes;
//   COMMAND_LONG / COMMAND_INT: COMPONENT_ARM_DISARM, DO_SET_MODE, DO_REPOSITION (Hold at the
//   point; only when armed), NAV_TAKEOFF, SET_MESSAGE_INTERVAL, each answered by COMMAND_ACK,
//   with a STATUSTEXT when refused; SET_MODE; the mission upload protocol (MISSION_COUNT ->
//   MISSION_REQUEST_INT per item, retried -> MISSION_ITEM_INT or MISSION_ITEM -> MISSION_ACK),
//   MISSION_CLEAR_ALL, MISSION_CURRENT and MISSION_ITEM_REACHED; SET_POSITION_TARGET_GLOBAL_INT
//   in Offboard (lost after offboard_timeout_s of sensor time without one: Hold); PARAM_SET /
//   PARAM_REQUEST_READ on a small parameter table; TIMESYNC.
// When the two links are one (a USB Pixhawk), give the same send function twice and feed
// everything as Link::Sim.
//
// Arming needs what PX4 fixed-wing needs of HIL: attitude and a 3D GPS fix, the airspeed
// sensor (HIL_SENSOR bit 10) and, with require_gcs, a ground-station heartbeat in the last
// 3 s (airframe 1033 sets NAV_DLL_ACT 2).
//
// Not thread-safe: call everything from one thread (the I/O thread in aerie-autopilot).

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/mavlink/codec.hpp"
#include "controller.hpp"
#include "estimator.hpp"

namespace aerie::autopilot {

struct StandInOptions {
  std::uint8_t system_id = 1;
  std::uint8_t component_id = 1;
  double loiter_radius_m = 80.0;      // PX4 NAV_LOITER_RAD
  double acceptance_radius_m = 30.0;  // a mission waypoint counts as reached inside this
  double takeoff_altitude_m = 50.0;   // above home, when NAV_TAKEOFF gives none
  double return_altitude_m = 60.0;    // above home, for Return
  double offboard_timeout_s = 1.0;    // PX4 COM_OF_LOSS_T
  double mission_retry_s = 1.0;       // re-request a mission item after this (wall clock)
  int mission_retries = 5;
  bool require_gcs = true;
  EstimatorOptions estimator;
  ControllerOptions controller;
};

enum class Link : std::uint8_t { Sim, Command };
enum class FlightMode : std::uint8_t { Hold, Mission, Takeoff, Return, Offboard };
const char* flight_mode_name(FlightMode mode);

struct MissionItem {
  std::uint16_t command = 0;
  std::uint8_t frame = 0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;  // in `frame`
  float param1 = 0;
  float param2 = 0;
  float param3 = 0;
  float param4 = 0;
};

struct StandInCounters {
  std::uint64_t sensors = 0;   // HIL_SENSOR received
  std::uint64_t gps = 0;       // HIL_GPS received
  std::uint64_t controls = 0;  // HIL_ACTUATOR_CONTROLS sent
  std::uint64_t commands = 0;  // COMMAND_LONG / COMMAND_INT for us
  std::uint64_t refused = 0;   // commands answered with anything but ACCEPTED
  std::uint64_t heartbeats = 0;
  std::uint64_t missions = 0;  // uploads completed
};

class StandIn {
 public:
  using Send = std::function<void(std::span<const std::uint8_t>)>;
  using Log = std::function<void(std::string_view)>;

  StandIn(StandInOptions options, Send send_sim, Send send_command, Log log = {});

  // Bytes received on `link`; wall_s is a monotonic wall clock (for heartbeat and retry
  // timing only: flight follows the sensors' time).
  void on_bytes(Link link, std::span<const std::uint8_t> bytes, double wall_s);
  // Heartbeats and mission retries; call often (every 10-100 ms).
  void tick(double wall_s);

  bool armed() const { return armed_; }
  FlightMode mode() const { return mode_; }
  std::uint32_t custom_mode() const;
  const Estimator& estimator() const { return estimator_; }
  const Target& target() const { return target_; }
  const std::vector<MissionItem>& mission() const { return mission_; }
  std::uint16_t mission_current() const { return mission_current_; }
  const StandInCounters& counters() const { return counters_; }
  const mavlink::Parser& parser(Link link) const {
    return link == Link::Sim ? sim_parser_ : command_parser_;
  }

 private:
  struct Command {
    std::uint16_t id = 0;
    std::array<double, 7> param{};
    bool is_int = false;  // COMMAND_INT: param 5/6 are degE7, altitude in `frame`
    std::uint8_t frame = 0;
    std::uint8_t from_system = 0;
    std::uint8_t from_component = 0;
    Link link = Link::Command;
  };
  struct Upload {
    std::uint16_t count = 0;
    std::uint16_t next = 0;
    std::vector<MissionItem> items;
    std::uint8_t peer_system = 0;
    std::uint8_t peer_component = 0;
    Link link = Link::Command;
    double requested_wall_s = 0.0;
    int retries = 0;
  };

  void on_frame(Link link, const mavlink::Frame& frame);
  void on_sensor(const mavlink::HilSensor& sensor);
  void on_command(const Command& command);
  void on_mission_item(Link link, const mavlink::Frame& frame, const MissionItem& item,
                       std::uint16_t seq, std::uint8_t mission_type);
  void ack(const Command& command, std::uint8_t result, std::string_view why = {});
  void statustext(std::uint8_t severity, std::string_view text);
  void send_heartbeat();
  void request_item(Upload& upload, double wall_s);
  template <class M>
  void send(Link link, const M& message);

  bool set_mode(FlightMode mode, std::string& why);
  void enter_hold_here();
  void update_target();
  double altitude_amsl(std::uint8_t frame, double alt_m) const;
  bool landed() const;
  void send_streams();

  StandInOptions options_;
  Send send_sim_;
  Send send_command_;
  Log log_;
  mavlink::Parser sim_parser_;
  mavlink::Parser command_parser_;
  mavlink::Encoder sim_encoder_;
  mavlink::Encoder command_encoder_;
  Estimator estimator_;
  Controller controller_;
  StandInCounters counters_;

  bool armed_ = false;
  FlightMode mode_ = FlightMode::Hold;
  Target target_;
  Target hold_;
  std::optional<Target> offboard_;
  double offboard_time_s_ = -1e9;
  std::vector<MissionItem> mission_;
  std::uint16_t mission_current_ = 0;
  std::optional<Upload> upload_;
  bool airspeed_seen_ = false;
  bool asked_for_state_ = false;
  double wall_s_ = 0.0;
  double gcs_wall_s_ = -1e9;
  double next_heartbeat_s_ = 0.0;         // wall clock
  double next_heartbeat_sensor_s_ = 0.0;  // sensor time
  double last_sensor_wall_s_ = -1e9;
  double last_sensor_s_ = -1.0;
  double takeoff_altitude_amsl_m_ = 0.0;
  std::map<std::uint32_t, double> stream_interval_s_;  // message id -> interval (sensor time)
  std::map<std::uint32_t, double> stream_next_s_;
  std::map<std::string, float> params_;
};

}  // namespace aerie::autopilot
