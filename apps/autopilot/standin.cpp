#include "standin.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>

namespace aerie::autopilot {
namespace {

namespace mav = aerie::mavlink;

constexpr double kDegE7 = 1e-7;
constexpr float kForceDisarm = 21196.0F;            // param2 of COMPONENT_ARM_DISARM: force
constexpr std::uint32_t kRepositionChangeMode = 1;  // MAV_DO_REPOSITION_FLAGS_CHANGE_MODE

std::uint8_t main_mode_of(FlightMode mode) {
  return mode == FlightMode::Offboard ? mav::px4::kMainOffboard : mav::px4::kMainAuto;
}
std::uint8_t sub_mode_of(FlightMode mode) {
  switch (mode) {
    case FlightMode::Hold:
      return mav::px4::kSubAutoLoiter;
    case FlightMode::Mission:
      return mav::px4::kSubAutoMission;
    case FlightMode::Takeoff:
      return mav::px4::kSubAutoTakeoff;
    case FlightMode::Return:
      return mav::px4::kSubAutoRtl;
    case FlightMode::Offboard:
      return 0;
  }
  return 0;
}

std::optional<FlightMode> mode_of(std::uint8_t main_mode, std::uint8_t sub_mode) {
  if (main_mode == mav::px4::kMainOffboard) return FlightMode::Offboard;
  if (main_mode != mav::px4::kMainAuto) return std::nullopt;
  switch (sub_mode) {
    case 0:
    case mav::px4::kSubAutoLoiter:
      return FlightMode::Hold;
    case mav::px4::kSubAutoMission:
      return FlightMode::Mission;
    case mav::px4::kSubAutoTakeoff:
      return FlightMode::Takeoff;
    case mav::px4::kSubAutoRtl:
      return FlightMode::Return;
    default:
      return std::nullopt;
  }
}

bool is_global(std::uint8_t frame) {
  return frame == mav::mav_frame::kGlobal || frame == mav::mav_frame::kGlobalInt ||
         frame == mav::mav_frame::kGlobalRelativeAlt ||
         frame == mav::mav_frame::kGlobalRelativeAltInt;
}

}  // namespace

const char* flight_mode_name(FlightMode mode) {
  switch (mode) {
    case FlightMode::Hold:
      return "Hold";
    case FlightMode::Mission:
      return "Mission";
    case FlightMode::Takeoff:
      return "Takeoff";
    case FlightMode::Return:
      return "Return";
    case FlightMode::Offboard:
      return "Offboard";
  }
  return "?";
}

StandIn::StandIn(StandInOptions options, Send send_sim, Send send_command, Log log)
    : options_(options),
      send_sim_(std::move(send_sim)),
      send_command_(std::move(send_command)),
      log_(std::move(log)),
      sim_encoder_(options.system_id, options.component_id),
      command_encoder_(options.system_id, options.component_id),
      estimator_(options.estimator),
      controller_(options.controller) {
  hold_.loiter_radius_m = options_.loiter_radius_m;
  target_ = hold_;
  params_ = {{"NAV_LOITER_RAD", static_cast<float>(options_.loiter_radius_m)},
             {"NAV_DLL_ACT", 2.0F},
             {"SYS_HITL", 1.0F},
             {"SYS_AUTOSTART", 1033.0F},
             {"COM_OF_LOSS_T", static_cast<float>(options_.offboard_timeout_s)},
             {"MAV_SYS_ID", static_cast<float>(options_.system_id)}};
}

std::uint32_t StandIn::custom_mode() const {
  return mav::px4::custom_mode(main_mode_of(mode_), sub_mode_of(mode_));
}

template <class M>
void StandIn::send(Link link, const M& message) {
  if (link == Link::Sim) {
    send_sim_(sim_encoder_.encode(message));
  } else {
    send_command_(command_encoder_.encode(message));
  }
}

void StandIn::statustext(std::uint8_t severity, std::string_view text) {
  mav::Statustext status;
  status.severity = severity;
  mav::set_text(status.text, text);
  send(Link::Command, status);
  if (log_) log_(text);
}

void StandIn::ack(const Command& command, std::uint8_t result, std::string_view why) {
  mav::CommandAck ack;
  ack.command = command.id;
  ack.result = result;
  ack.target_system = command.from_system;
  ack.target_component = command.from_component;
  if (result != mav::mav_result::kAccepted) {
    ++counters_.refused;
    if (!why.empty()) statustext(mav::mav_severity::kCritical, why);
  }
  send(command.link, ack);
}

void StandIn::on_bytes(Link link, std::span<const std::uint8_t> bytes, double wall_s) {
  wall_s_ = wall_s;
  mav::Parser& parser = link == Link::Sim ? sim_parser_ : command_parser_;
  parser.feed(bytes, [this, link](const mav::Frame& frame) { on_frame(link, frame); });
}

void StandIn::send_heartbeat() {
  mav::Heartbeat heartbeat;
  heartbeat.type = mav::mav_type::kFixedWing;
  heartbeat.autopilot = mav::mav_autopilot::kPx4;
  heartbeat.custom_mode = custom_mode();
  heartbeat.base_mode = mav::mav_mode_flag::kCustomModeEnabled | mav::mav_mode_flag::kAutoEnabled |
                        mav::mav_mode_flag::kGuidedEnabled | mav::mav_mode_flag::kStabilizeEnabled |
                        (armed_ ? mav::mav_mode_flag::kSafetyArmed : 0);
  heartbeat.system_status = armed_ ? mav::mav_state::kActive : mav::mav_state::kStandby;
  send(Link::Command, heartbeat);
  ++counters_.heartbeats;
}

void StandIn::tick(double wall_s) {
  wall_s_ = wall_s;
  // While sensors flow, heartbeats follow their time (on_sensor), as PX4's clock does in
  // lockstep; without them (before the simulator starts, or paused), the wall clock.
  const bool sensors_flowing = wall_s - last_sensor_wall_s_ < 1.0;
  if (!sensors_flowing && wall_s >= next_heartbeat_s_) {
    next_heartbeat_s_ = wall_s + 1.0;
    send_heartbeat();
  }
  if (upload_.has_value() && wall_s - upload_->requested_wall_s >= options_.mission_retry_s) {
    if (upload_->retries >= options_.mission_retries) {
      if (log_) log_("mission upload timed out");
      mav::MissionAck ack;
      ack.target_system = upload_->peer_system;
      ack.target_component = upload_->peer_component;
      ack.type = mav::mav_mission_result::kOperationCancelled;
      send(upload_->link, ack);
      upload_.reset();
    } else {
      ++upload_->retries;
      request_item(*upload_, wall_s);
    }
  }
}

void StandIn::on_frame(Link link, const mav::Frame& frame) {
  const auto for_us = [this](std::uint8_t target_system) {
    return target_system == 0 || target_system == options_.system_id;
  };
  mav::dispatch(frame, [&](const auto& message) {
    using M = std::decay_t<decltype(message)>;
    if constexpr (std::is_same_v<M, mav::HilSensor>) {
      if (!asked_for_state_) {
        // As PX4 SITL does once the simulator talks: HIL_STATE_QUATERNION every 5 ms (which
        // the stand-in then ignores: it reads sensors only).
        asked_for_state_ = true;
        mav::CommandLong interval;
        interval.command = mav::mav_cmd::kSetMessageInterval;
        interval.param1 = static_cast<float>(mav::HilStateQuaternion::kId);
        interval.param2 = 5000.0F;
        interval.target_system = frame.system_id;
        interval.target_component = frame.component_id;
        send(link, interval);
      }
      on_sensor(message);
    } else if constexpr (std::is_same_v<M, mav::HilGps>) {
      if (message.id == 0) {
        ++counters_.gps;
        estimator_.on_gps(message);
      }
    } else if constexpr (std::is_same_v<M, mav::Heartbeat>) {
      if (message.type == mav::mav_type::kGcs) gcs_wall_s_ = wall_s_;
    } else if constexpr (std::is_same_v<M, mav::CommandLong>) {
      if (!for_us(message.target_system)) return;
      Command c{message.command,
                {message.param1, message.param2, message.param3, message.param4, message.param5,
                 message.param6, message.param7},
                false,
                mav::mav_frame::kGlobal,
                frame.system_id,
                frame.component_id,
                link};
      on_command(c);
    } else if constexpr (std::is_same_v<M, mav::CommandInt>) {
      if (!for_us(message.target_system)) return;
      Command c{message.command,
                {message.param1, message.param2, message.param3, message.param4,
                 static_cast<double>(message.x), static_cast<double>(message.y), message.z},
                true,
                message.frame,
                frame.system_id,
                frame.component_id,
                link};
      on_command(c);
    } else if constexpr (std::is_same_v<M, mav::SetMode>) {
      if (!for_us(message.target_system)) return;
      Command c;
      c.id = mav::mav_cmd::kDoSetMode;
      c.param[0] = message.base_mode;
      c.param[1] = mav::px4::main_mode(message.custom_mode);
      c.param[2] = mav::px4::sub_mode(message.custom_mode);
      c.from_system = frame.system_id;
      c.from_component = frame.component_id;
      c.link = link;
      on_command(c);
    } else if constexpr (std::is_same_v<M, mav::MissionCount>) {
      if (!for_us(message.target_system)) return;
      if (message.mission_type != mav::mav_mission_type::kMission) {
        mav::MissionAck ack;
        ack.target_system = frame.system_id;
        ack.target_component = frame.component_id;
        ack.type = mav::mav_mission_result::kUnsupported;
        ack.mission_type = message.mission_type;
        send(link, ack);
        return;
      }
      Upload upload;
      upload.count = message.count;
      upload.peer_system = frame.system_id;
      upload.peer_component = frame.component_id;
      upload.link = link;
      upload_ = upload;
      if (message.count == 0) {
        on_mission_item(link, frame, MissionItem{}, 0, 0);  // finishes an empty upload
      } else {
        request_item(*upload_, wall_s_);
      }
    } else if constexpr (std::is_same_v<M, mav::MissionItemInt>) {
      if (!for_us(message.target_system)) return;
      MissionItem item{message.command,    message.frame,  message.x * kDegE7,
                       message.y * kDegE7, message.z,      message.param1,
                       message.param2,     message.param3, message.param4};
      if (!is_global(message.frame)) item.lat_deg = item.lon_deg = 0.0;
      on_mission_item(link, frame, item, message.seq, message.mission_type);
    } else if constexpr (std::is_same_v<M, mav::MissionItem>) {
      if (!for_us(message.target_system)) return;
      MissionItem item{message.command, message.frame,  message.x,      message.y,     message.z,
                       message.param1,  message.param2, message.param3, message.param4};
      on_mission_item(link, frame, item, message.seq, message.mission_type);
    } else if constexpr (std::is_same_v<M, mav::MissionClearAll>) {
      if (!for_us(message.target_system)) return;
      mission_.clear();
      mission_current_ = 0;
      if (mode_ == FlightMode::Mission) enter_hold_here();
      mav::MissionAck ack;
      ack.target_system = frame.system_id;
      ack.target_component = frame.component_id;
      ack.type = mav::mav_mission_result::kAccepted;
      send(link, ack);
    } else if constexpr (std::is_same_v<M, mav::SetPositionTargetGlobalInt>) {
      if (!for_us(message.target_system)) return;
      namespace mask = mav::position_target_typemask;
      if ((message.type_mask & (mask::kXIgnore | mask::kYIgnore)) != 0 || !estimator_.home()) {
        return;
      }
      Target t;
      t.position_ned_m = estimator_.to_ned(message.lat_int * kDegE7, message.lon_int * kDegE7, 0.0);
      t.altitude_amsl_m = (message.type_mask & mask::kZIgnore) != 0
                              ? estimator_.estimate().altitude_amsl_m
                              : altitude_amsl(message.coordinate_frame, message.alt);
      t.loiter_radius_m = options_.loiter_radius_m;
      offboard_ = t;
      offboard_time_s_ = estimator_.estimate().time_s;
    } else if constexpr (std::is_same_v<M, mav::ParamSet>) {
      if (!for_us(message.target_system)) return;
      const std::string name(mav::text_of(message.param_id));
      params_[name] = message.param_value;
      mav::ParamValue value;
      value.param_id = message.param_id;
      value.param_value = message.param_value;
      value.param_type = message.param_type;
      value.param_count = static_cast<std::uint16_t>(params_.size());
      value.param_index =
          static_cast<std::uint16_t>(std::distance(params_.begin(), params_.find(name)));
      send(link, value);
    } else if constexpr (std::is_same_v<M, mav::ParamRequestRead>) {
      if (!for_us(message.target_system)) return;
      auto it = params_.begin();
      if (message.param_index >= 0) {
        if (static_cast<std::size_t>(message.param_index) >= params_.size()) return;
        std::advance(it, message.param_index);
      } else {
        it = params_.find(std::string(mav::text_of(message.param_id)));
        if (it == params_.end()) return;
      }
      mav::ParamValue value;
      mav::set_text(value.param_id, it->first);
      value.param_value = it->second;
      value.param_type = mav::mav_param_type::kReal32;
      value.param_count = static_cast<std::uint16_t>(params_.size());
      value.param_index = static_cast<std::uint16_t>(std::distance(params_.begin(), it));
      send(link, value);
    } else if constexpr (std::is_same_v<M, mav::Timesync>) {
      if (message.tc1 != 0) return;  // an answer to someone else's request
      mav::Timesync reply;
      reply.tc1 = static_cast<std::int64_t>(estimator_.estimate().time_s * 1e9);
      reply.ts1 = message.ts1;
      reply.target_system = frame.system_id;
      reply.target_component = frame.component_id;
      send(link, reply);
    }
  });
}

void StandIn::request_item(Upload& upload, double wall_s) {
  upload.requested_wall_s = wall_s;
  mav::MissionRequestInt request;
  request.seq = upload.next;
  request.target_system = upload.peer_system;
  request.target_component = upload.peer_component;
  request.mission_type = mav::mav_mission_type::kMission;
  send(upload.link, request);
}

void StandIn::on_mission_item(Link link, const mav::Frame& frame, const MissionItem& item,
                              std::uint16_t seq, std::uint8_t mission_type) {
  if (!upload_.has_value() || mission_type != mav::mav_mission_type::kMission) return;
  Upload& upload = *upload_;
  if (upload.count > 0) {
    if (seq != upload.next) {
      request_item(upload, wall_s_);  // a stale or repeated item: ask again for the one due
      return;
    }
    upload.items.push_back(item);
    ++upload.next;
    upload.retries = 0;
    if (upload.next < upload.count) {
      request_item(upload, wall_s_);
      return;
    }
  }
  mission_ = std::move(upload.items);
  mission_current_ = 0;
  mav::MissionAck ack;
  ack.target_system = frame.system_id;
  ack.target_component = frame.component_id;
  ack.type = mav::mav_mission_result::kAccepted;
  send(link, ack);
  upload_.reset();
  ++counters_.missions;
  if (log_) log_("mission of " + std::to_string(mission_.size()) + " items accepted");
  mav::MissionCurrent current;
  current.seq = mission_current_;
  current.total = static_cast<std::uint16_t>(mission_.size());
  send(Link::Command, current);
  if (mode_ == FlightMode::Mission) {
    if (mission_.empty()) {
      enter_hold_here();
    } else {
      update_target();
    }
  }
}

double StandIn::altitude_amsl(std::uint8_t frame, double alt_m) const {
  const bool relative =
      frame == mav::mav_frame::kGlobalRelativeAlt || frame == mav::mav_frame::kGlobalRelativeAltInt;
  return relative && estimator_.home() ? estimator_.home()->alt_m + alt_m : alt_m;
}

bool StandIn::landed() const {
  const Estimate& e = estimator_.estimate();
  const double above_home = estimator_.home() ? e.altitude_amsl_m - estimator_.home()->alt_m : 0.0;
  return e.ground_speed_m_s < 5.0 && above_home < 3.0;
}

void StandIn::enter_hold_here() {
  mode_ = FlightMode::Hold;
  hold_.position_ned_m = estimator_.estimate().position_ned_m;
  hold_.altitude_amsl_m = estimator_.estimate().altitude_amsl_m;
  hold_.loiter_radius_m = options_.loiter_radius_m;
  update_target();
}

bool StandIn::set_mode(FlightMode mode, std::string& why) {
  if (mode == FlightMode::Mission && mission_.empty()) {
    why = "Mission rejected: no mission uploaded";
    return false;
  }
  if (mode == FlightMode::Offboard &&
      (!offboard_ ||
       estimator_.estimate().time_s - offboard_time_s_ > options_.offboard_timeout_s)) {
    why = "Offboard rejected: no position setpoints";
    return false;
  }
  if (mode == FlightMode::Takeoff && !armed_) {
    why = "Takeoff rejected: not armed";
    return false;
  }
  if (mode == FlightMode::Takeoff) {
    takeoff_altitude_amsl_m_ =
        altitude_amsl(mav::mav_frame::kGlobalRelativeAlt, options_.takeoff_altitude_m);
  }
  const FlightMode before = mode_;
  if (mode == FlightMode::Hold) {
    enter_hold_here();
  } else {
    mode_ = mode;
    update_target();
  }
  if (log_ && before != mode_) log_(std::string("mode ") + flight_mode_name(mode_));
  return true;
}

void StandIn::update_target() {
  switch (mode_) {
    case FlightMode::Hold:
      target_ = hold_;
      break;
    case FlightMode::Mission: {
      if (mission_current_ >= mission_.size()) break;
      const MissionItem& item = mission_[mission_current_];
      if (!is_global(item.frame) || !estimator_.home()) break;
      target_.position_ned_m = estimator_.to_ned(item.lat_deg, item.lon_deg, 0.0);
      target_.altitude_amsl_m = altitude_amsl(item.frame, item.alt_m);
      target_.loiter_radius_m =
          item.command == mav::mav_cmd::kNavLoiterUnlim ? options_.loiter_radius_m : 0.0;
      break;
    }
    case FlightMode::Return:
      target_.position_ned_m = {};
      target_.altitude_amsl_m =
          altitude_amsl(mav::mav_frame::kGlobalRelativeAlt, options_.return_altitude_m);
      target_.loiter_radius_m = options_.loiter_radius_m;
      break;
    case FlightMode::Offboard:
      if (offboard_) target_ = *offboard_;
      break;
    case FlightMode::Takeoff:
      break;
  }
}

void StandIn::on_command(const Command& c) {
  ++counters_.commands;
  namespace cmd = mav::mav_cmd;
  namespace result = mav::mav_result;
  switch (c.id) {
    case cmd::kComponentArmDisarm: {
      if (c.param[0] >= 0.5) {
        std::string why;
        if (!estimator_.attitude_valid()) {
          why = "Arming denied: attitude not initialised (no HIL_SENSOR)";
        } else if (!estimator_.position_valid()) {
          why = "Arming denied: no 3D GPS fix";
        } else if (!airspeed_seen_) {
          why = "Arming denied: no airspeed sensor (HIL_SENSOR bit 10)";
        } else if (options_.require_gcs && wall_s_ - gcs_wall_s_ > 3.0) {
          why = "Arming denied: no ground station heartbeat";
        }
        if (!why.empty()) return ack(c, result::kTemporarilyRejected, why);
        if (!armed_ && log_) log_("armed");
        armed_ = true;
        if (!landed() && mode_ == FlightMode::Hold) enter_hold_here();
        controller_.reset();
        return ack(c, result::kAccepted);
      }
      if (armed_ && !landed() && static_cast<float>(c.param[1]) != kForceDisarm) {
        return ack(c, result::kDenied, "Disarming denied: not landed");
      }
      if (armed_ && log_) log_("disarmed");
      armed_ = false;
      return ack(c, result::kAccepted);
    }
    case cmd::kDoSetMode: {
      const auto base = static_cast<std::uint32_t>(c.param[0]);
      const auto mode =
          mode_of(static_cast<std::uint8_t>(c.param[1]), static_cast<std::uint8_t>(c.param[2]));
      if ((base & mav::mav_mode_flag::kCustomModeEnabled) == 0 || !mode) {
        return ack(c, result::kUnsupported, "Mode not supported by the stand-in autopilot");
      }
      std::string why;
      if (!set_mode(*mode, why)) return ack(c, result::kTemporarilyRejected, why);
      return ack(c, result::kAccepted);
    }
    case cmd::kDoReposition: {
      if (!armed_) return ack(c, result::kDenied, "Reposition denied: not armed");
      if (!estimator_.home())
        return ack(c, result::kTemporarilyRejected, "Reposition denied: no position");
      const Estimate& e = estimator_.estimate();
      const bool has_lat = std::isfinite(c.param[4]) && std::isfinite(c.param[5]);
      const double lat = c.is_int ? c.param[4] * kDegE7 : c.param[4];
      const double lon = c.is_int ? c.param[5] * kDegE7 : c.param[5];
      hold_.position_ned_m = has_lat ? estimator_.to_ned(lat, lon, 0.0) : e.position_ned_m;
      hold_.altitude_amsl_m = std::isfinite(c.param[6])
                                  ? (c.is_int ? altitude_amsl(c.frame, c.param[6]) : c.param[6])
                                  : e.altitude_amsl_m;
      hold_.loiter_radius_m =
          std::isfinite(c.param[2]) && c.param[2] > 0.0 ? c.param[2] : options_.loiter_radius_m;
      hold_.airspeed_m_s = std::isfinite(c.param[0]) && c.param[0] > 0.0 ? c.param[0] : 0.0;
      const auto flags = static_cast<std::uint32_t>(std::isfinite(c.param[1]) ? c.param[1] : 0.0);
      if ((flags & kRepositionChangeMode) != 0 && mode_ != FlightMode::Hold) {
        mode_ = FlightMode::Hold;
        if (log_) log_("mode Hold");
      }
      if (mode_ == FlightMode::Hold) target_ = hold_;
      return ack(c, result::kAccepted);
    }
    case cmd::kNavTakeoff: {
      if (!armed_) return ack(c, result::kDenied, "Takeoff denied: not armed");
      std::string why;
      if (!set_mode(FlightMode::Takeoff, why)) return ack(c, result::kTemporarilyRejected, why);
      if (std::isfinite(c.param[6]) && c.param[6] != 0.0) takeoff_altitude_amsl_m_ = c.param[6];
      return ack(c, result::kAccepted);
    }
    case cmd::kSetMessageInterval: {
      const auto id = static_cast<std::uint32_t>(c.param[0]);
      if (mav::find_message(id) == nullptr) return ack(c, result::kUnsupported);
      if (c.param[1] < 0.0) {
        stream_interval_s_.erase(id);
      } else {
        stream_interval_s_[id] = c.param[1] == 0.0 ? 1.0 : c.param[1] * 1e-6;
      }
      return ack(c, result::kAccepted);
    }
    default:
      return ack(c, result::kUnsupported);
  }
}

void StandIn::send_streams() {
  const Estimate& e = estimator_.estimate();
  for (const auto& [id, interval] : stream_interval_s_) {
    double& next = stream_next_s_[id];
    if (e.time_s < next) continue;
    next = e.time_s + interval;
    const auto boot_ms = static_cast<std::uint32_t>(e.time_s * 1e3);
    if (id == mav::Attitude::kId) {
      mav::Attitude a;
      a.time_boot_ms = boot_ms;
      a.roll = static_cast<float>(e.roll_rad);
      a.pitch = static_cast<float>(e.pitch_rad);
      a.yaw = static_cast<float>(e.yaw_rad);
      a.rollspeed = static_cast<float>(e.rates_rad_s.x);
      a.pitchspeed = static_cast<float>(e.rates_rad_s.y);
      a.yawspeed = static_cast<float>(e.rates_rad_s.z);
      send(Link::Command, a);
    } else if (id == mav::GlobalPositionInt::kId && estimator_.home()) {
      const GeoPoint p = estimator_.to_geo(e.position_ned_m);
      mav::GlobalPositionInt g;
      g.time_boot_ms = boot_ms;
      g.lat = static_cast<std::int32_t>(std::lround(p.lat_deg * 1e7));
      g.lon = static_cast<std::int32_t>(std::lround(p.lon_deg * 1e7));
      g.alt = static_cast<std::int32_t>(std::lround(e.altitude_amsl_m * 1e3));
      g.relative_alt = static_cast<std::int32_t>(
          std::lround((e.altitude_amsl_m - estimator_.home()->alt_m) * 1e3));
      g.vx = static_cast<std::int16_t>(std::lround(e.velocity_ned_m_s.x * 100.0));
      g.vy = static_cast<std::int16_t>(std::lround(e.velocity_ned_m_s.y * 100.0));
      g.vz = static_cast<std::int16_t>(std::lround(e.velocity_ned_m_s.z * 100.0));
      const double heading_deg = std::fmod(e.yaw_rad * 180.0 / std::numbers::pi + 360.0, 360.0);
      g.hdg = static_cast<std::uint16_t>(std::lround(heading_deg * 100.0) % 36000);
      send(Link::Command, g);
    } else if (id == mav::MissionCurrent::kId) {
      mav::MissionCurrent current;
      current.seq = mission_current_;
      current.total = static_cast<std::uint16_t>(mission_.size());
      send(Link::Command, current);
    } else if (id == mav::SystemTime::kId) {
      mav::SystemTime t;
      t.time_boot_ms = boot_ms;
      send(Link::Command, t);
    }
  }
}

void StandIn::on_sensor(const mav::HilSensor& sensor) {
  if (sensor.id != 0) return;
  ++counters_.sensors;
  if ((sensor.fields_updated & mav::hil_sensor_updated::kDiffPressure) != 0) airspeed_seen_ = true;
  estimator_.on_sensor(sensor);
  const Estimate& e = estimator_.estimate();
  last_sensor_wall_s_ = wall_s_;
  next_heartbeat_s_ = wall_s_ + 1.0;  // the wall clock's next one, should sensors stop
  if (e.time_s >= next_heartbeat_sensor_s_) {
    next_heartbeat_sensor_s_ = e.time_s + 1.0;
    send_heartbeat();
  }
  const double dt = last_sensor_s_ < 0.0 ? 0.0 : std::clamp(e.time_s - last_sensor_s_, 0.0, 0.1);
  last_sensor_s_ = e.time_s;

  if (mode_ == FlightMode::Offboard && e.time_s - offboard_time_s_ > options_.offboard_timeout_s) {
    enter_hold_here();
    statustext(mav::mav_severity::kWarning, "Offboard lost: switching to Hold");
  }
  if (mode_ == FlightMode::Offboard && offboard_) target_ = *offboard_;
  if (mode_ == FlightMode::Mission && mission_current_ < mission_.size()) {
    update_target();
    const MissionItem& item = mission_[mission_current_];
    const Vec3 d = e.position_ned_m - target_.position_ned_m;
    const bool reached =
        item.command != mav::mav_cmd::kNavLoiterUnlim &&
        std::hypot(d.x, d.y) < std::max<double>(item.param2, options_.acceptance_radius_m);
    if (reached) {
      mav::MissionItemReached r;
      r.seq = mission_current_;
      send(Link::Command, r);
      if (mission_current_ + 1U < mission_.size()) {
        ++mission_current_;
        mav::MissionCurrent current;
        current.seq = mission_current_;
        current.total = static_cast<std::uint16_t>(mission_.size());
        send(Link::Command, current);
        update_target();
      } else {
        // After the last item: orbit it, as PX4 loiters at the end of a mission.
        target_.loiter_radius_m = options_.loiter_radius_m;
        mission_current_ = static_cast<std::uint16_t>(mission_.size());
        hold_ = target_;
        mode_ = FlightMode::Hold;
        if (log_) log_("mission complete: mode Hold");
      }
    }
  }

  SurfaceCommands commands;
  const bool can_fly = armed_ && estimator_.attitude_valid() && estimator_.position_valid();
  if (can_fly && mode_ == FlightMode::Takeoff) {
    commands = controller_.take_off(e, dt);
    if (e.altitude_amsl_m >= takeoff_altitude_amsl_m_ - 5.0) {
      enter_hold_here();
      hold_.altitude_amsl_m = takeoff_altitude_amsl_m_;
      target_ = hold_;
      if (log_) log_("takeoff complete: mode Hold");
    }
  } else if (can_fly && !(landed() && mode_ == FlightMode::Hold)) {
    commands = controller_.fly(e, target_, dt);
  }
  mav::HilActuatorControls controls;
  controls.time_usec = sensor.time_usec;
  controls.flags = mav::kHilActuatorFlagLockstep;
  controls.mode =
      mav::mav_mode_flag::kCustomModeEnabled | (armed_ ? mav::mav_mode_flag::kSafetyArmed : 0);
  if (armed_) controls.controls = to_px4_outputs(commands);
  send(Link::Sim, controls);
  ++counters_.controls;
  send_streams();
}

}  // namespace aerie::autopilot
