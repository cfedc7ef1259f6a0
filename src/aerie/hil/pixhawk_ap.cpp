#include "aerie/hil/pixhawk_ap.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "aerie/base/units.hpp"
#include "aerie/core/errors.hpp"
#include "aerie/core/factory.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/edl/source.hpp"
#include "aerie/flight/uav.hpp"
#include "aerie/hil/hil_service.hpp"
#include "aerie/io/url.hpp"

namespace aerie::hil {

namespace {
const core::Registration<PixhawkAP, flight::SwarmAutopilot> kPixhawkAPType{
    "PixhawkAP",
    "A real autopilot in the loop over MAVLink (PX4 on a Pixhawk, PX4 SITL, aerie-autopilot): "
    "sensors out and actuators in at each flight-model step, dynamic waypoints by reposition, "
    "mission or offboard; held by an internal SimAP until armed, and on a lost link."};

constexpr std::uint8_t kAutopilotComponent = 1;  // MAV_COMP_ID_AUTOPILOT1
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

std::int32_t deg_e7(double rad) {
  return static_cast<std::int32_t>(std::lround(units::rad_to_deg(rad) * 1e7));
}

// The URL of PX4 instance `instance`: the port moved up by it; a serial device's name ends in
// a number, moved up by it (ttyACM0, ttyACM1, ...: as aerie-autopilot --instances counts).
std::string shifted_url(const std::string& url, long instance) {
  io::ParsedUrl parsed = io::parse_url(url);
  if (!parsed) throw std::invalid_argument(url + ": " + parsed.error);
  io::Endpoint e = *parsed.endpoint;
  if (e.is_serial()) {
    const std::size_t stem = e.device.find_last_not_of("0123456789") + 1;
    if (stem == e.device.size())
      throw std::invalid_argument(url + ": with firstId the device name ends in a number");
    e.device =
        e.device.substr(0, stem) + std::to_string(std::stol(e.device.substr(stem)) + instance);
    return io::to_url(e);
  }
  if (e.port + instance > 65535) throw std::invalid_argument(url + ": port out of range");
  e.port = static_cast<std::uint16_t>(e.port + instance);
  return io::to_url(e);
}

const char* phase_name(PixhawkAP::Phase p) {
  switch (p) {
    case PixhawkAP::Phase::Holding:
      return "holding";
    case PixhawkAP::Phase::Flying:
      return "flying";
    case PixhawkAP::Phase::Failsafe:
      return "failsafe";
  }
  return "?";
}
}  // namespace

void PixhawkAP::declare_slots(core::SlotTable<PixhawkAP>& t) {
  t.string("link", &PixhawkAP::link_url_,
           "Sensors and actuators: serial:///dev/ttyACM0:921600, udpin://, udpout://, tcpin://, "
           "tcpout://HOST:PORT");
  t.string("commandLink", &PixhawkAP::command_url_,
           "Heartbeats, commands, mode and missions (empty: the same as link)");
  t.integer("systemId", &PixhawkAP::system_id_, "The autopilot's MAVLink system id").range(1, 255);
  t.integer("ownSystemId", &PixhawkAP::own_system_id_, "aerie's MAVLink system id").range(1, 255);
  t.boolean("lockstep", &PixhawkAP::lockstep_,
            "Each step waits for the autopilot's answer to its sensor message (PX4 SITL)");
  t.identifier("waypointMethod", &PixhawkAP::waypoint_method_,
               {{"reposition", WaypointMethod::Reposition},
                {"mission", WaypointMethod::Mission},
                {"offboard", WaypointMethod::Offboard}},
               "How dynamic waypoints go out: DO_REPOSITION, a one-item mission, or an offboard "
               "SET_POSITION_TARGET_GLOBAL_INT stream");
  t.identifier("failsafe", &PixhawkAP::failsafe_,
               {{"loiter", FailsafeAction::Loiter}, {"cutThrottle", FailsafeAction::CutThrottle}},
               "On a lost link: circle where the UAV was (internal SimAP), or cut the motor");
  t.time("linkTimeout", &PixhawkAP::link_timeout_s_,
         "No answer for this long is a lost link (simulated time; in lockstep wall time)")
      .range(0.01, 3600);
  t.time("lockstepTimeout", &PixhawkAP::lockstep_timeout_s_,
         "Longest wait (wall time) for one answer in lockstep")
      .range(0.001, 60);
  t.time("connectTimeout", &PixhawkAP::connect_timeout_s_,
         "Lockstep: how long the first step waits for the autopilot to connect and answer")
      .range(0, 3600);
  t.frequency("gpsRate", &PixhawkAP::gps_rate_hz_, "HIL_GPS rate").range(0.1, 1000);
  t.time("waypointInterval", &PixhawkAP::waypoint_interval_s_,
         "Least time between two waypoints sent (a newer one replaces one still in flight)")
      .range(0, 60);
  t.distance("reachRadius", &PixhawkAP::reach_radius_m_,
             "A waypoint counts as reached within this horizontal distance (reported)")
      .range(1, 1e5);
  t.number("date", &PixhawkAP::date_year_,
           "Decimal year of the magnetic field (WMM-2025: 2025.0 to 2030.0)")
      .range(2025.0, 2030.0);
  t.integer("firstId", &PixhawkAP::first_id_,
            "0, or the player id of PX4 instance 0: the UAV with id firstId + i talks to "
            "instance i, whose ports (both links) and systemId are i more (for generated swarms)")
      .range(0, 65535);
  const char* kError =
      " errors: [ noise bias drift ] (standard deviation, constant, random-walk "
      "growth per sqrt(s)); off by default";
  t.vector("accelError", &PixhawkAP::accel_error_, std::string("Accelerometer (m/s^2)") + kError)
      .vector_size = 3;
  t.vector("gyroError", &PixhawkAP::gyro_error_, std::string("Gyroscope (rad/s)") + kError)
      .vector_size = 3;
  t.vector("magError", &PixhawkAP::mag_error_, std::string("Magnetometer (gauss)") + kError)
      .vector_size = 3;
  t.vector("baroError", &PixhawkAP::baro_error_, std::string("Barometer (hPa)") + kError)
      .vector_size = 3;
  t.vector("airspeedError", &PixhawkAP::diff_error_,
           std::string("Differential pressure (hPa)") + kError)
      .vector_size = 3;
  t.vector("gpsPositionError", &PixhawkAP::gps_position_error_,
           std::string("GPS position (m)") + kError)
      .vector_size = 3;
  t.vector("gpsVelocityError", &PixhawkAP::gps_velocity_error_,
           std::string("GPS velocity (m/s)") + kError)
      .vector_size = 3;
  t.boolean("arm", &PixhawkAP::arm_, "Arm the autopilot and set its mode (else wait for it)");
  t.integer("aileronOutput", &PixhawkAP::aileron_output_, "Actuator output of the ailerons")
      .range(0, 15);
  t.integer("elevatorOutput", &PixhawkAP::elevator_output_, "Actuator output of the elevator")
      .range(0, 15);
  t.integer("rudderOutput", &PixhawkAP::rudder_output_, "Actuator output of the rudder")
      .range(0, 15);
  t.integer("throttleOutput", &PixhawkAP::throttle_output_, "Actuator output of the motor")
      .range(0, 15);
  t.number("aileronScale", &PixhawkAP::aileron_scale_, "Aileron command per output").range(-10, 10);
  t.number("elevatorScale", &PixhawkAP::elevator_scale_, "Elevator command per output")
      .range(-10, 10);
  t.number("rudderScale", &PixhawkAP::rudder_scale_, "Rudder command per output").range(-10, 10);
  t.number("throttleScale", &PixhawkAP::throttle_scale_, "Throttle command per output")
      .range(-10, 10);
}

PixhawkAP::PixhawkAP() {
  hold_ = static_cast<flight::SimAP*>(adopt(std::make_unique<flight::SimAP>(), "holdPilot"));
}

// The HilService (destroyed before the players) printed the report and closed the links.
PixhawkAP::~PixhawkAP() = default;

void PixhawkAP::validate(edl::Diagnostics& diags) const {
  if (link_url_.empty()) {
    diags.error(location(),
                "PixhawkAP: give the autopilot's `link` (e.g. \"tcpin://127.0.0.1:4560\")");
  }
  for (const std::string* url : {&link_url_, &command_url_}) {
    if (url->empty()) continue;
    const io::ParsedUrl parsed = io::parse_url(*url);
    if (!parsed) {
      diags.error(location(),
                  "PixhawkAP: " + std::string(url == &link_url_ ? "link" : "commandLink") + " \"" +
                      *url + "\": " + parsed.error);
    }
  }
}

void PixhawkAP::reset(core::Simulation& sim) {
  name_ = owner() != nullptr && !owner()->label().empty() ? owner()->label()
                                                          : "uav " + std::to_string(owner()->id());
  service_ = &sim.service<HilService>();
  service_->enroll(this);
  try {
    target_system_ = system_id_;
    std::string link_url = link_url_;
    std::string command_url = command_url_;
    if (first_id_ > 0) {
      const long instance = static_cast<long>(owner()->id()) - first_id_;
      if (instance < 0)
        throw std::invalid_argument("player id " + std::to_string(owner()->id()) +
                                    " is below firstId " + std::to_string(first_id_));
      if (system_id_ + instance > 255)
        throw std::invalid_argument("player id " + std::to_string(owner()->id()) +
                                    " is PX4 instance " + std::to_string(instance) +
                                    ", whose system id " + std::to_string(system_id_ + instance) +
                                    " is past MAVLink's 255");
      target_system_ += static_cast<int>(instance);
      link_url = shifted_url(link_url_, instance);
      if (!command_url.empty()) command_url = shifted_url(command_url_, instance);
    }
    link_ = &service_->link(link_url, static_cast<std::uint8_t>(own_system_id_),
                            static_cast<std::uint8_t>(target_system_), name_);
    command_link_ = command_url.empty()
                        ? link_
                        : &service_->link(command_url, static_cast<std::uint8_t>(own_system_id_),
                                          static_cast<std::uint8_t>(target_system_), name_);
  } catch (const std::exception& e) {
    throw core::ScenarioError(*this, std::string("PixhawkAP: ") + e.what());
  }
  synth_ =
      std::make_unique<SensorSynth>(date_year_, SensorErrors{}, GpsSettings{}, 0, owner()->id());
  phase_ = Phase::Holding;
  counters_ = {};
  next_heartbeat_s_ = next_command_s_ = next_gps_s_ = next_setpoint_s_ = 0.0;
  last_answers_ = link_->answers();
  last_answer_s_ = -1e9;
  stale_heartbeats_ = command_link_->heartbeat().count;
  synced_ = false;
  waiting_ = true;
  silent_ = false;
  mode_accepted_ = false;
  connect_tried_ = false;
  sent_ = item_ = {};
  in_flight_ = false;
  upload_ = Upload::Idle;
  mission_mode_sent_ = false;
  // Lockstep UAVs step together, their autopilots' round trips overlapping (lockstep_stage.hpp).
  auto* uav = dynamic_cast<flight::UAV*>(owner());
  if (lockstep_ && uav != nullptr && uav->pilot() == this)
    service_->lockstep_stage().enroll(*uav, *this, sim.tc_threads());
}

void PixhawkAP::engage(flight::VehicleDynamics& vehicle) {
  SwarmAutopilot::engage(vehicle);
  hold_->engage(vehicle);
  held_commands_ = vehicle.trim_commands();
  vehicle.set_step_observer(this);
}

void PixhawkAP::log(const std::string& line) const {
  // The pump thread prints it: this runs on a time-critical thread.
  if (service_ != nullptr) service_->log(name_ + ": " + line);
}

std::string PixhawkAP::report_line() const {
  const HilCounters& c = counters_;
  std::ostringstream out;
  out << "PixhawkAP " << (link_ != nullptr ? link_->url() : link_url_) << ": " << phase_name(phase_)
      << ", link " << (link_ != nullptr ? io::link_state_name(link_->state()) : "none") << ", "
      << c.sensors_sent << " sensor messages, " << c.gps_sent << " GPS, " << c.answers
      << " answers, " << c.lockstep_waits << " lockstep waits (" << c.lockstep_timeouts
      << " timed out), " << c.link_losses << " link losses, " << c.recoveries << " recoveries, "
      << c.waypoints_sent << " waypoints sent, " << c.waypoints_acknowledged << " acknowledged, "
      << c.waypoints_reached << " reached";
  if (c.waypoints_acknowledged > 0) {
    out.precision(3);
    out << " (latency mean " << c.waypoint_latency_sum_ms / c.waypoints_acknowledged << " ms, max "
        << c.waypoint_latency_max_ms << " ms)";
  }
  if (c.bearing_samples > 0) {
    out.precision(3);
    out << ", mean bearing error " << c.mean_bearing_error_deg() << " deg";
  }
  return out.str();
}

nlohmann::json PixhawkAP::summary() const {
  const HilCounters& c = counters_;
  return {
      {"uav", name_},
      {"id", owner() != nullptr ? owner()->id() : 0},
      {"link", link_ != nullptr ? link_->url() : link_url_},
      {"commandLink", command_link_ != nullptr ? command_link_->url() : command_url_},
      {"systemId", target_system_},
      {"phase", phase_name(phase_)},
      {"linkState", link_ != nullptr ? io::link_state_name(link_->state()) : "none"},
      {"sensorMessages", c.sensors_sent},
      {"gpsMessages", c.gps_sent},
      {"answers", c.answers},
      {"lockstepWaits", c.lockstep_waits},
      {"lockstepTimeouts", c.lockstep_timeouts},
      {"linkLosses", c.link_losses},
      {"recoveries", c.recoveries},
      {"handovers", c.handovers},
      {"waypointsSent", c.waypoints_sent},
      {"waypointsAcknowledged", c.waypoints_acknowledged},
      {"waypointLatencyMeanMs",
       c.waypoints_acknowledged > 0 ? c.waypoint_latency_sum_ms / c.waypoints_acknowledged : 0.0},
      {"waypointLatencyMaxMs", c.waypoint_latency_max_ms},
      {"waypointsReached", c.waypoints_reached},
      {"meanBearingErrorDeg", c.mean_bearing_error_deg()}};
}

flight::ActuatorCommands PixhawkAP::map_controls(const ReceivedControls& c) const {
  flight::ActuatorCommands out;
  if (c.from_hil_controls) {
    out.aileron = c.outputs[0];
    out.elevator = c.outputs[1];
    out.rudder = c.outputs[2];
    out.throttle = c.outputs[3];
  } else {
    out.aileron = aileron_scale_ * c.outputs[static_cast<std::size_t>(aileron_output_)];
    out.elevator = elevator_scale_ * c.outputs[static_cast<std::size_t>(elevator_output_)];
    out.rudder = rudder_scale_ * c.outputs[static_cast<std::size_t>(rudder_output_)];
    out.throttle = throttle_scale_ * c.outputs[static_cast<std::size_t>(throttle_output_)];
  }
  // A hostile or broken peer may send anything: keep the engine's inputs in range.
  const auto clamp = [](double v, double lo, double hi) {
    return std::isfinite(v) ? std::fmin(hi, std::fmax(lo, v)) : 0.0;
  };
  out.aileron = clamp(out.aileron, -1.0, 1.0);
  out.elevator = clamp(out.elevator, -1.0, 1.0);
  out.rudder = clamp(out.rudder, -1.0, 1.0);
  out.throttle = clamp(out.throttle, 0.0, 1.0);
  return out;
}

bool PixhawkAP::before_step(flight::VehicleDynamics& vehicle, const flight::VehicleState& state) {
  const auto time_us = static_cast<std::uint64_t>(std::llround(state.time_s * 1e6));
  std::int64_t deadline = 0;
  const bool first = lockstep_ && !synced_ && !connect_tried_ && connect_timeout_s_ > 0.0;
  if (first) {
    // PX4 SITL connects when it is ready and blocks on its first sensor message. Wait for the
    // link first, so that the first messages reach it exactly once (a run repeats only if the
    // autopilot sees the same stream).
    connect_tried_ = true;
    deadline = steady_ns() + static_cast<std::int64_t>(connect_timeout_s_ * 1e9);
    while (link_->state() != io::LinkState::Connected && steady_ns() < deadline)
      (void)link_->wait_for_answer(std::numeric_limits<std::uint64_t>::max(), 0.005);
    send_heartbeat();  // the one of the first frame went nowhere if nobody was connected
  }
  link_->queue(synth_->sensor(state, time_us));
  ++counters_.sensors_sent;
  if (state.time_s + 1e-9 >= next_gps_s_) {
    link_->queue(synth_->gps(state, time_us));
    ++counters_.gps_sent;
    next_gps_s_ = state.time_s + 1.0 / gps_rate_hz_;
  }
  if (truth_interval_s_ > 0.0 && state.time_s + 1e-9 >= next_truth_s_) {
    link_->queue(SensorSynth::truth(state, time_us));
    next_truth_s_ = state.time_s + truth_interval_s_;
  }
  if (lockstep_) {
    if (first) {
      // Then for its answer, repeating the sensor message (over UDP the first may be lost).
      while (steady_ns() < deadline) {
        service_->kick();
        if (link_->wait_for_answer(time_us, 0.5)) break;
        link_->queue(synth_->sensor(state, time_us));
      }
      if (!link_->answered(time_us)) {
        log("no answer within connectTimeout: not waiting for the autopilot until it answers");
      } else {
        // And its first heartbeat on the command link (a stand-in or a Pixhawk sends them on
        // the wall clock, 1 Hz): without it the arming would wait for simulated seconds that
        // --fast makes short. At most 3 s more: PX4 SITL may count its 1 Hz in lockstep time.
        const std::int64_t heard_by =
            std::min(deadline, steady_ns() + static_cast<std::int64_t>(3e9));
        while (command_link_->heartbeat().count == 0 && steady_ns() < heard_by) {
          service_->kick();
          (void)command_link_->wait_for_answer(std::numeric_limits<std::uint64_t>::max(), 0.01);
        }
      }
    }
    if (link_->answers() > 0) synced_ = true;
    if (synced_ && waiting_ && !link_->answered(time_us)) {
      ++counters_.lockstep_waits;
      held_time_us_ = time_us;
      if (driven_) return false;  // the LockstepStage waits, with the other UAVs' answers
      wait_for_answer_to(time_us, true);
    }
  }
  apply_answer(vehicle);
  return true;
}

void PixhawkAP::flush_links() {
  link_->flush();
  if (command_link_ != link_) command_link_->flush();
}

void PixhawkAP::finish_held_step() {
  wait_for_answer_to(held_time_us_, false);
  apply_answer(*vehicle());
}

void PixhawkAP::wait_for_answer_to(std::uint64_t time_us, bool kick) {
  if (link_->answered(time_us)) return;  // it came meanwhile (a held step): no system call
  if (kick) service_->kick();
  if (!link_->wait_for_answer(time_us, lockstep_timeout_s_)) {
    ++counters_.lockstep_timeouts;
    // Late, not gone, until linkTimeout of wall time has passed without an answer: then
    // the link is lost and steps stop waiting until it answers again (update_tc).
    const double silent_s = static_cast<double>(steady_ns() - link_->last_answer_wall_ns()) * 1e-9;
    if (silent_s > link_timeout_s_) {
      waiting_ = false;
      silent_ = true;
    }
  }
}

void PixhawkAP::apply_answer(flight::VehicleDynamics& vehicle) {
  if (phase_ != Phase::Flying) return;
  // In lockstep wait for the I/O thread if it holds the answer at this instant (it is busy
  // for microseconds): a step that skipped the answer would not repeat.
  ReceivedControls c;
  if (link_->latest_controls(c, lockstep_)) vehicle.command(map_controls(c));
}

void PixhawkAP::command(std::uint16_t cmd, std::array<float, 7> p) {
  mavlink::CommandLong m;
  m.command = cmd;
  m.target_system = static_cast<std::uint8_t>(target_system_);
  m.target_component = kAutopilotComponent;
  m.param1 = p[0];
  m.param2 = p[1];
  m.param3 = p[2];
  m.param4 = p[3];
  m.param5 = p[4];
  m.param6 = p[5];
  m.param7 = p[6];
  command_link_->queue(m);
}

void PixhawkAP::send_heartbeat() {
  mavlink::Heartbeat hb;
  hb.type = mavlink::mav_type::kGcs;
  hb.autopilot = mavlink::mav_autopilot::kInvalid;
  hb.system_status = mavlink::mav_state::kActive;
  command_link_->queue(hb);
  if (link_ != command_link_) link_->queue(hb);
}

bool PixhawkAP::in_mode(std::uint32_t custom_mode) const {
  const std::uint8_t main = mavlink::px4::main_mode(custom_mode);
  const std::uint8_t sub = mavlink::px4::sub_mode(custom_mode);
  if (waypoint_method_ == WaypointMethod::Offboard) return main == mavlink::px4::kMainOffboard;
  return main == mavlink::px4::kMainAuto &&
         (sub == mavlink::px4::kSubAutoLoiter || sub == mavlink::px4::kSubAutoMission);
}

void PixhawkAP::drive_mode(double now_s, bool in_mode_now, bool armed_now) {
  if (!arm_ || now_s < next_command_s_) return;
  next_command_s_ = now_s + 1.0;
  if (!in_mode_now) {
    const bool offboard = waypoint_method_ == WaypointMethod::Offboard;
    command(mavlink::mav_cmd::kDoSetMode,
            {float(mavlink::mav_mode_flag::kCustomModeEnabled),
             float(offboard ? mavlink::px4::kMainOffboard : mavlink::px4::kMainAuto),
             float(offboard ? 0 : mavlink::px4::kSubAutoLoiter), 0, 0, 0, 0});
  } else if (!armed_now) {
    command(mavlink::mav_cmd::kComponentArmDisarm, {1, 0, 0, 0, 0, 0, 0});
  }
}

void PixhawkAP::count_acknowledged(std::int64_t ack_wall_ns) {
  const double ms = static_cast<double>(ack_wall_ns - in_flight_wall_ns_) * 1e-6;
  ++counters_.waypoints_acknowledged;
  counters_.waypoint_latency_sum_ms += ms;
  counters_.waypoint_latency_max_ms = std::fmax(counters_.waypoint_latency_max_ms, ms);
}

void PixhawkAP::handle_events(double now_s) {
  events_.clear();
  command_link_->drain_events(events_, lockstep_);
  if (link_ != command_link_) link_->drain_events(events_, lockstep_);
  for (const LinkEvent& e : events_) {
    switch (e.kind) {
      case LinkEvent::Kind::CommandAck:
        if (e.a == mavlink::mav_cmd::kDoSetMode && phase_ == Phase::Holding)
          mode_accepted_ = e.b == mavlink::mav_result::kAccepted;
        if (e.a == mavlink::mav_cmd::kDoReposition && in_flight_ &&
            waypoint_method_ == WaypointMethod::Reposition) {
          in_flight_ = false;
          if (e.b == mavlink::mav_result::kAccepted) {
            count_acknowledged(e.wall_ns);
          } else {
            sent_.valid = false;  // send it again
          }
        }
        break;
      case LinkEvent::Kind::MessageInterval: {
        // PX4 SITL asks for HIL_STATE_QUATERNION (every 5,000 us); nothing else is streamed.
        mavlink::CommandAck ack;
        ack.command = mavlink::mav_cmd::kSetMessageInterval;
        ack.target_system = static_cast<std::uint8_t>(target_system_);
        if (e.a == mavlink::HilStateQuaternion::kId) {
          truth_interval_s_ = static_cast<double>(e.b) * 1e-6;
          ack.result = mavlink::mav_result::kAccepted;
        } else {
          ack.result = mavlink::mav_result::kUnsupported;
        }
        command_link_->queue(ack);
        break;
      }
      case LinkEvent::Kind::MissionRequest:
        if (upload_ != Upload::Idle && e.a == 0) send_mission_item();
        break;
      case LinkEvent::Kind::MissionAck:
        if (upload_ == Upload::Idle) break;
        upload_ = Upload::Idle;
        in_flight_ = false;
        if (e.a == mavlink::mav_mission_result::kAccepted) {
          count_acknowledged(e.wall_ns);
          sent_ = item_;
          sent_reached_ = false;
          if (!mission_mode_sent_) {
            command(
                mavlink::mav_cmd::kDoSetMode,
                {float(mavlink::mav_mode_flag::kCustomModeEnabled), float(mavlink::px4::kMainAuto),
                 float(mavlink::px4::kSubAutoMission), 0, 0, 0, 0});
            mission_mode_sent_ = true;
          }
        } else {
          log("MISSION_ACK refused the waypoint (result " + std::to_string(e.a) + ")");
          sent_.valid = false;
        }
        break;
      case LinkEvent::Kind::MissionCurrent:
      case LinkEvent::Kind::MissionItemReached:
        break;
    }
  }
  (void)now_s;
}

void PixhawkAP::send_mission_item() {
  item_ = waypoint();  // the newest waypoint replaces one still being uploaded
  mavlink::MissionItemInt m;
  m.seq = 0;
  m.command = mavlink::mav_cmd::kNavWaypoint;
  m.target_system = static_cast<std::uint8_t>(target_system_);
  m.target_component = kAutopilotComponent;
  m.frame = mavlink::mav_frame::kGlobal;  // altitude above mean sea level
  m.current = 1;
  m.autocontinue = 1;
  m.x = deg_e7(item_.geodetic.lat_rad);
  m.y = deg_e7(item_.geodetic.lon_rad);
  m.z = static_cast<float>(item_.geodetic.alt_m);
  command_link_->queue(m);
  upload_ = Upload::Sending;
}

void PixhawkAP::send_waypoint(double now_s) {
  const flight::DynamicWaypoint& wp = waypoint();
  if (!wp.valid) return;
  if (waypoint_method_ == WaypointMethod::Offboard) {
    if (now_s + 1e-9 < next_setpoint_s_) return;
    next_setpoint_s_ = now_s + 0.1;  // PX4 leaves offboard when the stream stops for 0.5 s
    mavlink::SetPositionTargetGlobalInt m;
    m.time_boot_ms = static_cast<std::uint32_t>(now_s * 1000.0);
    m.target_system = static_cast<std::uint8_t>(target_system_);
    m.target_component = kAutopilotComponent;
    m.coordinate_frame = mavlink::mav_frame::kGlobalInt;
    m.lat_int = deg_e7(wp.geodetic.lat_rad);
    m.lon_int = deg_e7(wp.geodetic.lon_rad);
    m.alt = static_cast<float>(wp.geodetic.alt_m);
    namespace tm = mavlink::position_target_typemask;
    m.type_mask = tm::kVxIgnore | tm::kVyIgnore | tm::kVzIgnore | tm::kAxIgnore | tm::kAyIgnore |
                  tm::kAzIgnore | tm::kYawIgnore | tm::kYawRateIgnore;
    command_link_->queue(m);
    ++counters_.waypoints_sent;
    return;
  }
  const bool changed = !sent_.valid || norm(wp.ned_m - sent_.ned_m) > 0.5 ||
                       std::fabs(wp.geodetic.alt_m - sent_.geodetic.alt_m) > 0.5;
  const bool stale = in_flight_ && now_s - in_flight_since_s_ > 1.0;  // no answer: again
  if (stale) {
    ++retries_;
    in_flight_ = false;
    upload_ = Upload::Idle;
  }
  if (!changed && !stale) return;
  // At most one every waypointInterval: an agent moves its waypoint every frame.
  if (sent_.valid && !stale && now_s - in_flight_since_s_ < waypoint_interval_s_) return;
  in_flight_ = true;
  in_flight_since_s_ = now_s;
  in_flight_wall_ns_ = steady_ns();
  ++counters_.waypoints_sent;
  if (waypoint_method_ == WaypointMethod::Reposition) {
    // param2 = 1: MAV_DO_REPOSITION_FLAGS_CHANGE_MODE (PX4 switches to Hold and goes there).
    command(mavlink::mav_cmd::kDoReposition,
            {-1.0F, 1.0F, 0.0F, kNaN, static_cast<float>(units::rad_to_deg(wp.geodetic.lat_rad)),
             static_cast<float>(units::rad_to_deg(wp.geodetic.lon_rad)),
             static_cast<float>(wp.geodetic.alt_m)});
    sent_ = wp;
    sent_reached_ = false;
  } else {
    mavlink::MissionCount m;
    m.count = 1;
    m.target_system = static_cast<std::uint8_t>(target_system_);
    m.target_component = kAutopilotComponent;
    m.mission_type = mavlink::mav_mission_type::kMission;
    command_link_->queue(m);
    upload_ = Upload::Counting;
  }
}

void PixhawkAP::score_following(const flight::VehicleState& own) {
  const flight::DynamicWaypoint& wp = sent_.valid ? sent_ : waypoint();
  if (!wp.valid) return;
  const double dn = wp.ned_m.x - own.position_ned_m.x;
  const double de = wp.ned_m.y - own.position_ned_m.y;
  if (std::hypot(dn, de) <= reach_radius_m_) {
    if (sent_.valid && !sent_reached_) ++counters_.waypoints_reached;
    sent_reached_ = sent_.valid;
    return;
  }
  const double ground_speed = std::hypot(own.velocity_ned_mps.x, own.velocity_ned_mps.y);
  if (ground_speed < 1.0) return;
  double error = std::atan2(de, dn) - std::atan2(own.velocity_ned_mps.y, own.velocity_ned_mps.x);
  error = std::remainder(error, 2.0 * units::kPi);
  counters_.bearing_error_sum_deg += std::fabs(units::rad_to_deg(error));
  ++counters_.bearing_samples;
}

void PixhawkAP::enter_failsafe() {
  phase_ = Phase::Failsafe;
  mode_accepted_ = false;
  stale_heartbeats_ = command_link_->heartbeat().count;
  ++counters_.link_losses;
  const flight::VehicleState& s = vehicle()->vehicle_state();
  std::ostringstream why;
  why << "link lost (no answer for linkTimeout, " << link_timeout_s_ << " s): failsafe "
      << (failsafe_ == FailsafeAction::Loiter ? "loiter" : "cutThrottle");
  log(why.str());
  held_commands_ = vehicle()->commands();
  hold_->engage(*vehicle());
  hold_->set_mode(flight::AutopilotMode::Loiter);
  hold_->set_waypoint(s.position.lat_rad, s.position.lon_rad, s.altitude_msl_m);
}

void PixhawkAP::update_tc(const core::FrameContext& ctx) {
  flight::VehicleDynamics* v = vehicle();
  if (v == nullptr || v->failed()) return;
  const double now = ctx.time_s - ctx.dt_s;  // the frame starts here
  handle_events(now);
  if (now + 1e-9 >= next_heartbeat_s_) {
    send_heartbeat();
    next_heartbeat_s_ = now + 1.0;
  }
  const std::uint64_t answers = link_->answers();
  if (answers != last_answers_) {
    counters_.answers += answers - last_answers_;
    last_answers_ = answers;
    last_answer_s_ = now;
    waiting_ = true;
    silent_ = false;
  }
  // In lockstep the simulated time of a silent peer stands still (each step waits), so the
  // wall clock decides (silent_); otherwise simulated time does.
  const bool alive = now - last_answer_s_ <= link_timeout_s_ && !silent_;
  const AutopilotHeartbeat hb = command_link_->heartbeat();
  // After a lost link only a heartbeat sent since counts (a restarted autopilot is disarmed).
  // In lockstep the heartbeats (sent on the autopilot's wall clock by a Pixhawk or the
  // stand-in) land at steps that vary from run to run: decisions then use only what comes in
  // step with the sensor stream (answers and acknowledgements), so a run repeats.
  const bool heard = lockstep_ ? synced_ && alive : hb.count > stale_heartbeats_;
  const bool use_heartbeat = heard && !lockstep_;
  // Armed: the latest HIL_ACTUATOR_CONTROLS says so (its mode has bit 128), which comes with
  // every step, while heartbeats come once a second of the autopilot's clock; with HIL_CONTROLS
  // (no such bit in lockstep) the heartbeat decides. In its mode: the heartbeat, or a
  // DO_SET_MODE accepted since.
  ReceivedControls answer;
  const bool have_answer =
      alive && link_->latest_controls(answer, lockstep_) && !answer.from_hil_controls;
  const bool armed_now = have_answer ? (answer.mode & mavlink::mav_mode_flag::kSafetyArmed) != 0
                                     : use_heartbeat && hb.armed();
  switch (phase_) {
    case Phase::Holding: {
      hold_->update_tc(ctx);
      const bool in_mode_now = (use_heartbeat && in_mode(hb.custom_mode)) || mode_accepted_;
      if (heard) drive_mode(now, in_mode_now, armed_now);
      if (waypoint_method_ == WaypointMethod::Offboard && heard) send_waypoint(now);
      if (alive && heard && armed_now && in_mode_now) {
        phase_ = Phase::Flying;
        ++counters_.handovers;
        sent_.valid = false;
        in_flight_ = false;
        upload_ = Upload::Idle;
        log("autopilot armed and in its mode: it flies the UAV now");
      }
      break;
    }
    case Phase::Flying:
      if (!alive) {
        enter_failsafe();
        break;
      }
      if (!armed_now && (have_answer || heard)) {
        log("autopilot disarmed: SimAP holds the UAV");
        hold_->engage(*v);
        hold_->set_mode(flight::AutopilotMode::Waypoint);
        phase_ = Phase::Holding;
        break;
      }
      send_waypoint(now);
      score_following(v->vehicle_state());
      break;
    case Phase::Failsafe:
      if (failsafe_ == FailsafeAction::Loiter) {
        hold_->update_tc(ctx);
      } else {
        flight::ActuatorCommands c = held_commands_;
        c.throttle = 0.0;
        v->command(c);
      }
      if (alive) {
        ++counters_.recoveries;
        log("link back: the autopilot takes over again once armed and in its mode");
        hold_->set_mode(flight::AutopilotMode::Loiter);
        phase_ = Phase::Holding;
      }
      break;
  }
}

}  // namespace aerie::hil
