#pragma once
// PixhawkAP: a SwarmAutopilot whose control laws run in a real autopilot (PX4 on a Pixhawk,
// PX4 SITL) or the stand-in `aerie-autopilot`, reached over MAVLink. A drop-in for SimAP:
//
//   pilot: ( PixhawkAP link: "tcpin://127.0.0.1:4560" commandLink: "udpin://127.0.0.1:14540"
//            systemId: 1 lockstep: true waypointMethod: reposition failsafe: loiter
//            linkTimeout: ( Seconds 1 ) )
//
// `link` carries sensors and actuators, `commandLink` heartbeats, commands, mode and missions;
// without commandLink both use `link` (a USB Pixhawk). Each step of the flight model
// (StepObserver) sends HIL_SENSOR, HIL_GPS every 1/gpsRate s, and applies the autopilot's
// latest HIL_ACTUATOR_CONTROLS (or HIL_CONTROLS) through the channel map. Once a frame it
// sends a GCS heartbeat (1 Hz), sets the mode and arms the autopilot, and sends the agent's
// dynamic waypoints (waypointMethod: reposition, mission or offboard).
//
// The UAV starts in the air: until the autopilot is armed, in its mode and answering, an
// internal SimAP holds it on its trimmed path; then the autopilot flies it. No answer for
// linkTimeout of simulated time is a lost link: `failsafe: loiter` hands the UAV to the SimAP
// circling where it was, `cutThrottle` keeps the last surfaces and cuts the motor; when
// answers come back the autopilot takes over again.
//
// lockstep: true makes each step wait for the autopilot's answer to its HIL_SENSOR (an
// answer whose time_usec reaches the sensor's), at most lockstepTimeout of wall time; a late
// answer is counted and the UAV stops waiting until the autopilot answers again. At the
// first step it waits up to connectTimeout for the autopilot to connect and answer.
//
// Threads: every message is encoded on the time-critical thread into a link's outbox and
// handed to the I/O thread by the HilService's pump, which also prints this class's log
// lines; nothing here makes a system call on a time-critical thread except the lockstep wait
// itself (a futex, when the autopilot is late).

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerie/core/slot.hpp"
#include "aerie/flight/simap.hpp"
#include "aerie/flight/swarm_autopilot.hpp"
#include "aerie/flight/vehicle.hpp"
#include "aerie/hil/mavlink_link.hpp"
#include "aerie/hil/sensors.hpp"

namespace aerie::hil {

class HilService;

enum class WaypointMethod : std::uint8_t { Reposition, Mission, Offboard };
enum class FailsafeAction : std::uint8_t { Loiter, CutThrottle };

// What a run learns about one HIL UAV (printed at the end of the run).
struct HilCounters {
  std::uint64_t sensors_sent = 0;
  std::uint64_t gps_sent = 0;
  std::uint64_t answers = 0;
  std::uint64_t lockstep_waits = 0;     // steps that had to wait for the answer
  std::uint64_t lockstep_timeouts = 0;  // waits that ran out
  std::uint64_t link_losses = 0;
  std::uint64_t recoveries = 0;
  std::uint64_t handovers = 0;
  std::uint64_t waypoints_sent = 0;
  std::uint64_t waypoints_acknowledged = 0;
  double waypoint_latency_sum_ms = 0.0;
  double waypoint_latency_max_ms = 0.0;
  // How well the autopilot follows: waypoints (as sent) it came within reachRadius of, and the
  // mean angle between its course and the bearing to the waypoint while farther away.
  std::uint64_t waypoints_reached = 0;
  double bearing_error_sum_deg = 0.0;
  std::uint64_t bearing_samples = 0;
  double mean_bearing_error_deg() const {
    return bearing_samples > 0 ? bearing_error_sum_deg / static_cast<double>(bearing_samples) : 0.0;
  }
};

class PixhawkAP final : public flight::SwarmAutopilot, private flight::StepObserver {
 public:
  static void declare_slots(core::SlotTable<PixhawkAP>& t);

  PixhawkAP();
  ~PixhawkAP() override;

  void validate(edl::Diagnostics& diags) const override;
  void reset(core::Simulation& sim) override;
  void engage(flight::VehicleDynamics& vehicle) override;
  void update_tc(const core::FrameContext& ctx) override;

  enum class Phase : std::uint8_t { Holding, Flying, Failsafe };
  Phase phase() const { return phase_; }
  const HilCounters& counters() const { return counters_; }
  // "s1 (PixhawkAP tcpin://...): flying, 2500 sensor messages, ..." for the end of a run.
  std::string report_line() const;
  const std::string& name() const { return name_; }
  // The same as JSON, for the run summary.
  nlohmann::json summary() const;

  // Lockstep, for the HilService's LockstepStage (lockstep_stage.hpp): from now on a step
  // whose answer has not come is held (StepObserver) instead of waited for here, and
  // finish_held_step() waits for that answer and applies it; the stage then continues the
  // vehicle's steps. Set-up / the UAV's time-critical thread.
  void drive_steps() { driven_ = true; }
  // The answer a held step waits for has come.
  bool held_step_answered() const { return link_->answered(held_time_us_); }
  // Hands the messages queued on this UAV's links to their transports now (the stage does it
  // before it waits, instead of kicking the pump).
  void flush_links();
  void finish_held_step();

 private:
  bool before_step(flight::VehicleDynamics& vehicle, const flight::VehicleState& state) override;
  // Waits for the answer to the sensor message of time_us; `kick`: wake the pump first (else
  // the caller has flushed the links).
  void wait_for_answer_to(std::uint64_t time_us, bool kick);
  void apply_answer(flight::VehicleDynamics& vehicle);
  void handle_events(double now_s);
  void count_acknowledged(std::int64_t ack_wall_ns);
  void send_heartbeat();
  void command(std::uint16_t command, std::array<float, 7> params);
  void drive_mode(double now_s, bool in_mode_now, bool armed_now);
  void send_waypoint(double now_s);
  void send_mission_item();
  bool in_mode(std::uint32_t custom_mode) const;
  flight::ActuatorCommands map_controls(const ReceivedControls& c) const;
  void enter_failsafe();
  void score_following(const flight::VehicleState& own);
  void log(const std::string& line) const;

  // Slots.
  std::string link_url_;
  std::string command_url_;
  int system_id_ = 1;
  int own_system_id_ = 255;
  bool lockstep_ = false;
  WaypointMethod waypoint_method_ = WaypointMethod::Reposition;
  FailsafeAction failsafe_ = FailsafeAction::Loiter;
  double link_timeout_s_ = 1.0;
  double lockstep_timeout_s_ = 0.1;
  double connect_timeout_s_ = 10.0;
  double gps_rate_hz_ = 10.0;
  double waypoint_interval_s_ = 0.2;
  double reach_radius_m_ = 200.0;
  double date_year_ = 2026.0;
  int first_id_ = 0;
  std::vector<double> accel_error_, gyro_error_, mag_error_, baro_error_, diff_error_,
      gps_position_error_, gps_velocity_error_;
  bool arm_ = true;
  // Channel map: output index and scale per control (PX4 airframe 1033, the JSBSim Rascal).
  int aileron_output_ = 5, elevator_output_ = 7, rudder_output_ = 2, throttle_output_ = 4;
  double aileron_scale_ = -1.0, elevator_scale_ = -1.0, rudder_scale_ = -1.0, throttle_scale_ = 1.0;

  // Run state.
  HilService* service_ = nullptr;
  int target_system_ = 1;  // systemId, plus the instance with firstId
  MavlinkLink* link_ = nullptr;
  MavlinkLink* command_link_ = nullptr;
  flight::SimAP* hold_ = nullptr;  // a child: the internal SimAP
  std::unique_ptr<SensorSynth> synth_;
  std::string name_;
  Phase phase_ = Phase::Holding;
  HilCounters counters_;
  std::vector<LinkEvent> events_;
  double next_heartbeat_s_ = 0.0;
  double next_command_s_ = 0.0;
  double next_gps_s_ = 0.0;
  double next_setpoint_s_ = 0.0;
  double truth_interval_s_ = 0.0;  // HIL_STATE_QUATERNION, when the autopilot asks for it
  double next_truth_s_ = 0.0;
  std::uint64_t last_answers_ = 0;
  std::uint64_t stale_heartbeats_ = 0;  // heartbeats heard before the last lost link
  double last_answer_s_ = -1e9;
  bool synced_ = false;  // lockstep: the autopilot has answered a sensor message
  bool waiting_ = true;  // lockstep: wait for answers (false after a timeout)
  bool connect_tried_ = false;
  bool silent_ = false;
  bool mode_accepted_ = false;  // DO_SET_MODE accepted while holding  // lockstep: no answer for
                                // linkTimeout of wall time
  bool mission_mode_sent_ = false;
  bool driven_ = false;             // lockstep: steps held for the LockstepStage
  std::uint64_t held_time_us_ = 0;  // the sensor time whose answer a held step waits for
  flight::ActuatorCommands held_commands_;
  // Waypoint on the wire.
  flight::DynamicWaypoint sent_;
  bool sent_reached_ = false;     // sent_ counted in waypoints_reached
  flight::DynamicWaypoint item_;  // mission: the waypoint of the item sent
  bool in_flight_ = false;
  double in_flight_since_s_ = 0.0;
  std::int64_t in_flight_wall_ns_ = 0;
  int retries_ = 0;
  enum class Upload : std::uint8_t { Idle, Counting, Sending } upload_ = Upload::Idle;
};

}  // namespace aerie::hil
