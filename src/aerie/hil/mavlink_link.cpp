#include "aerie/hil/mavlink_link.hpp"

#include <chrono>
#include <iostream>
#include <sstream>

namespace aerie::hil {

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

namespace {

void log_line(const std::string& line) {
  std::ostringstream out;  // one write, so lines of several links do not interleave
  out << line << '\n';
  std::cerr << out.str() << std::flush;
}

}  // namespace

std::string command_name(std::uint32_t command) {
  switch (command) {
    case mavlink::mav_cmd::kDoSetMode:
      return "DO_SET_MODE";
    case mavlink::mav_cmd::kDoReposition:
      return "DO_REPOSITION";
    case mavlink::mav_cmd::kComponentArmDisarm:
      return "COMPONENT_ARM_DISARM";
    case mavlink::mav_cmd::kSetMessageInterval:
      return "SET_MESSAGE_INTERVAL";
    case mavlink::mav_cmd::kNavWaypoint:
      return "NAV_WAYPOINT";
    default:
      return "command " + std::to_string(command);
  }
}

std::string result_name(std::uint32_t result) {
  switch (result) {
    case mavlink::mav_result::kAccepted:
      return "accepted";
    case mavlink::mav_result::kTemporarilyRejected:
      return "temporarily rejected";
    case mavlink::mav_result::kDenied:
      return "denied";
    case mavlink::mav_result::kUnsupported:
      return "unsupported";
    case mavlink::mav_result::kFailed:
      return "failed";
    case mavlink::mav_result::kInProgress:
      return "in progress";
    default:
      return "result " + std::to_string(result);
  }
}

MavlinkLink::MavlinkLink(const std::string& url, std::uint8_t own_system,
                         std::uint8_t autopilot_system, std::string name)
    : url_(url),
      name_(std::move(name)),
      autopilot_system_(autopilot_system),
      encoder_(own_system, 190 /* MAV_COMP_ID_MISSIONPLANNER: a ground station */) {
  const io::ParsedUrl parsed = io::parse_url(url);
  if (!parsed) throw io::UrlError(parsed.error);
}

void MavlinkLink::open(io::IoService& io) {
  if (opened_.load()) return;
  io::TransportOptions options;
  options.on_receive = [this](std::span<const std::uint8_t> bytes, const io::PeerAddress&) {
    on_receive(bytes);
  };
  options.on_state = [this](io::LinkState state, std::string_view error) {
    std::string line = name_ + ": link " + url_ + " " + io::link_state_name(state);
    if (!error.empty() && state != io::LinkState::Connected)
      line += " (" + std::string(error) + ")";
    log_line(line);
  };
  transport_ = io.open(url_, std::move(options));
  opened_.store(true, std::memory_order_release);
}

MavlinkLink::~MavlinkLink() {
  transport_.reset();  // no callback runs after this
}

void MavlinkLink::flush() {
  if (!opened_.load(std::memory_order_acquire)) return;
  if (!pending_.exchange(false, std::memory_order_acq_rel)) return;
  // The transport copies the bytes into its queue: hand them over under the lock, so that
  // the pump and a lockstep UAV may both flush.
  const std::lock_guard lock(out_mutex_);
  if (outbox_.empty()) return;
  transport_->send(outbox_);
  outbox_.clear();
}

bool MavlinkLink::latest_controls(ReceivedControls& out, bool wait) const {
  std::unique_lock lock(in_mutex_, std::defer_lock);
  if (wait) {
    lock.lock();
  } else {
    (void)lock.try_lock();
  }
  if (!lock.owns_lock() || !have_controls_) return false;
  out = controls_;
  return true;
}

AutopilotHeartbeat MavlinkLink::heartbeat() const {
  const std::lock_guard lock(in_mutex_);
  return heartbeat_;
}

bool MavlinkLink::wait_for_answer(std::uint64_t time_us, double timeout_s) const {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (int i = 0; i < 2000; ++i) {
    if (answered(time_us)) return true;
  }
  std::unique_lock lock(in_mutex_);
  return answered_.wait_until(lock, deadline, [&] { return answered(time_us); });
}

void MavlinkLink::drain_events(std::vector<LinkEvent>& out, bool wait) {
  std::unique_lock lock(in_mutex_, std::defer_lock);
  if (wait) {
    lock.lock();
  } else {
    (void)lock.try_lock();
  }
  if (!lock.owns_lock() || events_.empty()) return;
  out.insert(out.end(), events_.begin(), events_.end());
  events_.clear();
}

mavlink::ParserCounters MavlinkLink::parser_counters() const {
  const std::lock_guard lock(parser_mutex_);
  return parser_.counters();
}

void MavlinkLink::on_receive(std::span<const std::uint8_t> bytes) {
  const std::lock_guard lock(parser_mutex_);
  parser_.feed(bytes, [this](const mavlink::Frame& frame) { on_frame(frame); });
}

void MavlinkLink::push_event(const LinkEvent& e) {
  const std::lock_guard lock(in_mutex_);
  if (events_.size() < 4096) events_.push_back(e);
}

void MavlinkLink::on_frame(const mavlink::Frame& frame) {
  if (frame.system_id != autopilot_system_) return;
  const std::int64_t now = steady_ns();
  switch (frame.message_id) {
    case mavlink::HilActuatorControls::kId: {
      mavlink::HilActuatorControls m;
      mavlink::decode(frame, m);
      {
        const std::lock_guard lock(in_mutex_);
        controls_.outputs = m.controls;
        controls_.time_usec = m.time_usec;
        controls_.mode = m.mode;
        controls_.lockstep = (m.flags & mavlink::kHilActuatorFlagLockstep) != 0;
        controls_.from_hil_controls = false;
        have_controls_ = true;
        answer_time_us_.store(m.time_usec, std::memory_order_release);
        answer_wall_ns_.store(now, std::memory_order_release);
        answers_.fetch_add(1, std::memory_order_release);
      }
      answered_.notify_all();
      break;
    }
    case mavlink::HilControls::kId: {
      mavlink::HilControls m;
      mavlink::decode(frame, m);
      {
        const std::lock_guard lock(in_mutex_);
        controls_.outputs = {m.roll_ailerons, m.pitch_elevator, m.yaw_rudder, m.throttle};
        controls_.time_usec = m.time_usec;
        controls_.mode = m.mode;
        controls_.lockstep = false;
        controls_.from_hil_controls = true;
        have_controls_ = true;
        answer_wall_ns_.store(now, std::memory_order_release);
        answer_time_us_.store(m.time_usec, std::memory_order_release);
        answer_wall_ns_.store(now, std::memory_order_release);
        answers_.fetch_add(1, std::memory_order_release);
      }
      answered_.notify_all();
      break;
    }
    case mavlink::Heartbeat::kId: {
      mavlink::Heartbeat m;
      mavlink::decode(frame, m);
      if (m.type == mavlink::mav_type::kGcs) break;  // another ground station
      const std::lock_guard lock(in_mutex_);
      heartbeat_.custom_mode = m.custom_mode;
      heartbeat_.base_mode = m.base_mode;
      heartbeat_.system_status = m.system_status;
      ++heartbeat_.count;
      break;
    }
    case mavlink::Statustext::kId: {
      mavlink::Statustext m;
      mavlink::decode(frame, m);
      log_line(name_ + ": autopilot says: " + std::string(mavlink::text_of(m.text)));
      break;
    }
    case mavlink::CommandAck::kId: {
      mavlink::CommandAck m;
      mavlink::decode(frame, m);
      // Refusals always; of the accepted, all but the stream of repositions.
      if (m.result != mavlink::mav_result::kAccepted ||
          m.command != mavlink::mav_cmd::kDoReposition || !reposition_logged_) {
        log_line(name_ + ": COMMAND_ACK " + command_name(m.command) + " " + result_name(m.result));
        reposition_logged_ = reposition_logged_ || m.command == mavlink::mav_cmd::kDoReposition;
      }
      push_event({LinkEvent::Kind::CommandAck, m.command, m.result, now});
      break;
    }
    case mavlink::CommandLong::kId: {
      mavlink::CommandLong m;
      mavlink::decode(frame, m);
      if (m.command == mavlink::mav_cmd::kSetMessageInterval)
        push_event({LinkEvent::Kind::MessageInterval, static_cast<std::uint32_t>(m.param1),
                    static_cast<std::uint32_t>(m.param2 > 0 ? m.param2 : 0), now});
      break;
    }
    case mavlink::MissionRequestInt::kId: {
      mavlink::MissionRequestInt m;
      mavlink::decode(frame, m);
      push_event({LinkEvent::Kind::MissionRequest, m.seq, 0, now});
      break;
    }
    case mavlink::MissionRequest::kId: {
      mavlink::MissionRequest m;
      mavlink::decode(frame, m);
      push_event({LinkEvent::Kind::MissionRequest, m.seq, 0, now});
      break;
    }
    case mavlink::MissionAck::kId: {
      mavlink::MissionAck m;
      mavlink::decode(frame, m);
      push_event({LinkEvent::Kind::MissionAck, m.type, 0, now});
      break;
    }
    case mavlink::MissionCurrent::kId: {
      mavlink::MissionCurrent m;
      mavlink::decode(frame, m);
      push_event({LinkEvent::Kind::MissionCurrent, m.seq, 0, now});
      break;
    }
    case mavlink::MissionItemReached::kId: {
      mavlink::MissionItemReached m;
      mavlink::decode(frame, m);
      push_event({LinkEvent::Kind::MissionItemReached, m.seq, 0, now});
      break;
    }
    default:
      break;
  }
}

}  // namespace aerie::hil
