#pragma once
// A MAVLink peer for PixhawkAP's tests, on real sockets (src/aerie/io) and our codec: it acts as
// a fixed-wing PX4 does on the wire, without flying anything (the stand-in aerie-autopilot
// does that). It answers every HIL_SENSOR with one HIL_ACTUATOR_CONTROLS stamped with the
// sensor's time (lockstep flag set, mode 129 once armed); its outputs are a fixed function of
// the sensor message, so a run is reproducible exactly when every answer lands where it
// belongs. It takes DO_SET_MODE and arming (refusing to arm outside a mode), acknowledges
// DO_REPOSITION and runs the receiving side of the mission protocol; it sends a heartbeat
// every 50 sensor messages.

#include <poll.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "aerie/io/io_service.hpp"
#include "aerie/mavlink/codec.hpp"

namespace aerie::hil::test {

class TestPeer {
 public:
  // `sensor_url` and `command_url` are the peer's side (e.g. tcpout://127.0.0.1:P); an empty
  // command_url means both on one link.
  TestPeer(const std::string& sensor_url, const std::string& command_url,
           std::uint8_t system_id = 1)
      : system_id_(system_id) {
    io_.start();
    sensor_ = open(sensor_url);
    command_ = command_url.empty() ? nullptr : open(command_url);
    const std::lock_guard lock(mutex_);
    heartbeat();  // a udpin peer learns our address from the first datagram
  }
  // Over the master side of a pseudo-terminal (a serial device's far end): one link for all.
  explicit TestPeer(int pty_master_fd, std::uint8_t system_id = 1)
      : pty_fd_(pty_master_fd), system_id_(system_id) {
    reader_ = std::thread([this] { read_pty(); });
  }
  ~TestPeer() {
    stop_ = true;
    if (reader_.joinable()) reader_.join();
    sensor_.reset();
    command_.reset();
    io_.stop();
  }

  std::uint64_t sensors() const { return sensors_.load(); }
  std::uint64_t repositions() const { return repositions_.load(); }
  std::uint64_t mission_items() const { return mission_items_.load(); }
  std::uint64_t setpoints() const { return setpoints_.load(); }
  std::uint64_t truths() const { return truths_.load(); }
  bool armed() const { return armed_.load(); }
  // Last sensor message's magnetometer and pressure, for checks.
  mavlink::HilSensor last_sensor() const {
    const std::lock_guard lock(mutex_);
    return last_sensor_;
  }
  double reposition_lat_deg() const { return reposition_lat_deg_.load(); }

  // Under mutex_ (the encoder is shared).
  void heartbeat() {
    mavlink::Heartbeat hb;
    hb.type = mavlink::mav_type::kFixedWing;
    hb.autopilot = mavlink::mav_autopilot::kPx4;
    hb.base_mode = static_cast<std::uint8_t>(mavlink::mav_mode_flag::kCustomModeEnabled |
                                             (armed_ ? mavlink::mav_mode_flag::kSafetyArmed : 0));
    hb.custom_mode = custom_mode_.load();
    hb.system_status = mavlink::mav_state::kActive;
    send_command(hb);
    if (command_ != nullptr) send(sensor_.get(), hb);
  }

 private:
  std::unique_ptr<io::Transport> open(const std::string& url) {
    io::TransportOptions o;
    o.on_receive = [this](std::span<const std::uint8_t> bytes, const io::PeerAddress&) {
      const std::lock_guard lock(mutex_);
      parser_.feed(bytes, [this](const mavlink::Frame& f) { on_frame(f); });
    };
    o.retry_initial_s = 0.02;
    o.retry_max_s = 0.1;
    return io_.open(url, std::move(o));
  }
  template <class M>
  void send(io::Transport* t, const M& m) {
    const auto frame = encoder_.encode(m);
    if (t != nullptr) {
      t->send(frame);
    } else if (pty_fd_ >= 0) {
      (void)!::write(pty_fd_, frame.data(), frame.size());
    }
  }
  template <class M>
  void send_command(const M& m) {
    send(command_ != nullptr ? command_.get() : sensor_.get(), m);
  }
  void read_pty() {
    std::array<std::uint8_t, 4096> buf{};
    while (!stop_) {
      pollfd p{pty_fd_, POLLIN, 0};
      if (::poll(&p, 1, 10) != 1) continue;
      const ssize_t n = ::read(pty_fd_, buf.data(), buf.size());
      if (n <= 0) continue;
      const std::lock_guard lock(mutex_);
      parser_.feed(std::span<const std::uint8_t>(buf.data(), static_cast<std::size_t>(n)),
                   [this](const mavlink::Frame& f) { on_frame(f); });
    }
  }
  void ack(std::uint16_t command, std::uint8_t result) {
    mavlink::CommandAck a;
    a.command = command;
    a.result = result;
    send_command(a);
  }

  // The I/O thread, under mutex_.
  void on_frame(const mavlink::Frame& f) {
    if (f.message_id == mavlink::HilSensor::kId) {
      mavlink::HilSensor s;
      mavlink::decode(f, s);
      last_sensor_ = s;
      if (sensors_ == 0) {
        // As PX4 SITL does: ground truth every 5,000 us.
        mavlink::CommandLong ask;
        ask.command = mavlink::mav_cmd::kSetMessageInterval;
        ask.param1 = static_cast<float>(mavlink::HilStateQuaternion::kId);
        ask.param2 = 5000.0F;
        send_command(ask);
        heartbeat();  // the simulator waits for one after the first answer
      }
      mavlink::HilActuatorControls c;
      c.time_usec = s.time_usec;
      c.flags = mavlink::kHilActuatorFlagLockstep;
      c.mode = static_cast<std::uint8_t>(armed_ ? 129 : 1);
      if (armed_) {
        // Outputs in PX4 airframe 1033's places: a roll damper on the gyro and fixed values.
        c.controls[5] = 0.05F * s.xgyro;  // left aileron (the map takes -out[5])
        c.controls[7] = -0.02F;           // elevator (-out[7]): a little up
        c.controls[2] = 0.0F;             // rudder
        c.controls[4] = 0.7F;             // motor
      }
      // The heartbeat goes before the answer, as PX4's loop sends its messages before the
      // next lockstep answer: on one link the simulator then sees it at a fixed step.
      if (++sensors_ % 50 == 0) heartbeat();
      send(sensor_.get(), c);
      return;
    }
    if (f.message_id == mavlink::CommandLong::kId) {
      mavlink::CommandLong m;
      mavlink::decode(f, m);
      if (m.command == mavlink::mav_cmd::kDoSetMode) {
        custom_mode_ = mavlink::px4::custom_mode(static_cast<std::uint8_t>(m.param2),
                                                 static_cast<std::uint8_t>(m.param3));
        ack(m.command, mavlink::mav_result::kAccepted);
      } else if (m.command == mavlink::mav_cmd::kComponentArmDisarm) {
        const bool in_mode = mavlink::px4::main_mode(custom_mode_) != 0;
        if (in_mode) armed_ = m.param1 > 0.5F;
        ack(m.command, in_mode ? mavlink::mav_result::kAccepted : mavlink::mav_result::kDenied);
      } else if (m.command == mavlink::mav_cmd::kDoReposition) {
        const bool ok = armed_ && m.param2 == 1.0F;
        if (ok) {
          ++repositions_;
          reposition_lat_deg_ = m.param5;
          custom_mode_ =
              mavlink::px4::custom_mode(mavlink::px4::kMainAuto, mavlink::px4::kSubAutoLoiter);
        }
        ack(m.command, ok ? mavlink::mav_result::kAccepted : mavlink::mav_result::kDenied);
      }
      heartbeat();
      return;
    }
    if (f.message_id == mavlink::MissionCount::kId) {
      mavlink::MissionRequestInt r;
      r.seq = 0;
      send_command(r);
      return;
    }
    if (f.message_id == mavlink::MissionItemInt::kId) {
      ++mission_items_;
      mavlink::MissionAck a;
      a.type = mavlink::mav_mission_result::kAccepted;
      send_command(a);
      return;
    }
    if (f.message_id == mavlink::SetPositionTargetGlobalInt::kId) ++setpoints_;
    if (f.message_id == mavlink::HilStateQuaternion::kId) ++truths_;
  }

  io::IoService io_;
  int pty_fd_ = -1;
  std::thread reader_;
  std::atomic<bool> stop_{false};
  std::unique_ptr<io::Transport> sensor_;
  std::unique_ptr<io::Transport> command_;
  std::uint8_t system_id_;
  mavlink::Encoder encoder_{system_id_, 1};
  mutable std::mutex mutex_;
  mavlink::Parser parser_;
  mavlink::HilSensor last_sensor_;
  std::atomic<std::uint32_t> custom_mode_{0};
  std::atomic<bool> armed_{false};
  std::atomic<std::uint64_t> sensors_{0};
  std::atomic<std::uint64_t> repositions_{0};
  std::atomic<std::uint64_t> mission_items_{0};
  std::atomic<std::uint64_t> setpoints_{0};
  std::atomic<std::uint64_t> truths_{0};
  std::atomic<double> reposition_lat_deg_{0.0};
};

}  // namespace aerie::hil::test
