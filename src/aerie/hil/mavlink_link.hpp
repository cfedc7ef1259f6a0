#pragma once
// MavlinkLink: one MAVLink link to an autopilot (a transport from src/aerie/io, opened from its
// URL) as the frame loop sees it, without ever making a system call on a time-critical thread:
//
//   * queue(message), any thread: encodes the frame into the link's outbox (a byte buffer
//     behind a mutex held only to append or swap). The HilService's pump thread hands the
//     outbox to the transport, whose I/O thread writes it.
//   * Everything received is parsed on the I/O thread. The autopilot's latest actuator
//     answer (HIL_ACTUATOR_CONTROLS or HIL_CONTROLS) and heartbeat are kept for the frame to
//     read without waiting (latest_controls(), heartbeat()); answers are counted, so lockstep
//     can wait for the answer to a sensor message (wait_for_answers). Command and mission
//     replies are queued as events the frame drains once per frame (drain_events, try-lock).
//     STATUSTEXT and COMMAND_ACK lines are logged with the UAV's name from the I/O thread.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "aerie/io/io_service.hpp"
#include "aerie/mavlink/codec.hpp"

namespace aerie::hil {

// The latest actuator answer, normalised: PX4's 16 outputs (HIL_ACTUATOR_CONTROLS), or
// HIL_CONTROLS's roll, pitch, yaw, throttle in outputs 0-3 (`from_hil_controls`).
struct ReceivedControls {
  std::array<float, 16> outputs{};
  std::uint64_t time_usec = 0;
  std::uint8_t mode = 0;  // MAV_MODE flags (128: armed)
  bool lockstep = false;
  bool from_hil_controls = false;
};

struct AutopilotHeartbeat {
  std::uint32_t custom_mode = 0;
  std::uint8_t base_mode = 0;
  std::uint8_t system_status = 0;
  std::uint64_t count = 0;
  bool armed() const { return (base_mode & mavlink::mav_mode_flag::kSafetyArmed) != 0; }
};

// Replies for the frame's protocol state machines.
struct LinkEvent {
  enum class Kind : std::uint8_t {
    CommandAck,
    MissionRequest,
    MissionAck,
    MissionCurrent,
    MissionItemReached,
    MessageInterval
  };
  Kind kind = Kind::CommandAck;
  std::uint32_t a = 0;       // command / sequence / mission result / message id
  std::uint32_t b = 0;       // command result / interval (us)
  std::int64_t wall_ns = 0;  // steady clock when it arrived
};

class MavlinkLink final {
 public:
  // A link to `url` (checked: throws io::UrlError), opened later by open(). `autopilot_system`
  // is the peer's system id; frames from other systems are counted by the parser and
  // otherwise ignored. Until it opens, queued frames are dropped.
  MavlinkLink(const std::string& url, std::uint8_t own_system, std::uint8_t autopilot_system,
              std::string name);
  // Main thread, before the first frame of a run: opens the transport on `io`.
  void open(io::IoService& io);
  MavlinkLink(const MavlinkLink&) = delete;
  MavlinkLink& operator=(const MavlinkLink&) = delete;
  ~MavlinkLink();

  template <class M>
  void queue(const M& message) {
    if (!opened_.load(std::memory_order_acquire)) return;
    const std::lock_guard lock(out_mutex_);
    const std::span<const std::uint8_t> frame = encoder_.encode(message);
    outbox_.insert(outbox_.end(), frame.begin(), frame.end());
    ++frames_queued_;
    pending_.store(true, std::memory_order_release);
  }
  // The pump thread, or a lockstep UAV about to wait: hands what was queued to the transport
  // (whose I/O thread writes it); returns at once, without a lock, when nothing was.
  void flush();

  // Any thread: false when no answer came yet. Without `wait`, never waits: false also when
  // the I/O thread holds it at this instant; lockstep waits for it.
  bool latest_controls(ReceivedControls& out, bool wait = false) const;
  std::uint64_t answers() const { return answers_.load(std::memory_order_acquire); }
  // steady_ns() when the last answer arrived (0: none yet).
  std::int64_t last_answer_wall_ns() const {
    return answer_wall_ns_.load(std::memory_order_acquire);
  }
  AutopilotHeartbeat heartbeat() const;
  // True once an answer stamped time_us or later has arrived (PX4 in lockstep stamps its answer
  // with the time of the sensor message it answers).
  bool answered(std::uint64_t time_us) const {
    return answers() > 0 && answer_time_us_.load(std::memory_order_acquire) >= time_us;
  }
  // Waits until answered(time_us) or `timeout_s` of wall time passes; true if answered. Spins
  // briefly, then sleeps on a condition the I/O thread signals (lockstep only).
  bool wait_for_answer(std::uint64_t time_us, double timeout_s) const;
  // Appends the events received since the last call. Without `wait`, does nothing if the I/O
  // thread holds the queue at this instant (they come next time); lockstep waits for it, so
  // that what arrived before the last answer is always seen.
  void drain_events(std::vector<LinkEvent>& out, bool wait = false);

  io::LinkState state() const {
    return opened_.load(std::memory_order_acquire) ? transport_->state() : io::LinkState::Waiting;
  }
  const std::string& url() const { return url_; }
  std::uint64_t frames_queued() const { return frames_queued_; }
  mavlink::ParserCounters parser_counters() const;

 private:
  void on_receive(std::span<const std::uint8_t> bytes);
  void on_frame(const mavlink::Frame& frame);
  void push_event(const LinkEvent& e);

  std::string url_;
  std::string name_;
  std::uint8_t autopilot_system_;
  std::unique_ptr<io::Transport> transport_;
  std::atomic<bool> opened_{false};

  std::mutex out_mutex_;
  mavlink::Encoder encoder_;
  std::vector<std::uint8_t> outbox_;
  std::atomic<bool> pending_{false};  // outbox_ has bytes
  std::uint64_t frames_queued_ = 0;

  mavlink::Parser parser_;           // I/O thread only
  bool reposition_logged_ = false;   // I/O thread only
  mutable std::mutex parser_mutex_;  // guards parser_ for parser_counters()
  mutable std::mutex in_mutex_;
  mutable std::condition_variable answered_;
  ReceivedControls controls_;
  bool have_controls_ = false;
  AutopilotHeartbeat heartbeat_;
  std::vector<LinkEvent> events_;
  std::atomic<std::uint64_t> answers_{0};
  std::atomic<std::uint64_t> answer_time_us_{0};
  std::atomic<std::int64_t> answer_wall_ns_{0};
};

// The steady clock in nanoseconds (a vDSO read, no system call): when events arrived.
std::int64_t steady_ns();

// Names for logs: "DO_REPOSITION", "accepted".
std::string command_name(std::uint32_t command);
std::string result_name(std::uint32_t result);

}  // namespace aerie::hil
