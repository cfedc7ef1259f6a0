#pragma once
// HilService: what the hardware-in-the-loop autopilots of one simulation share: the I/O
// thread (io::IoService) that owns their sockets and serial ports, their MAVLink links, and a
// pump thread that hands the frames they queued to the transports. Nothing opens during set-up
// (so `aerie check` binds no port): the service adds an I/O handler to the Station whose
// open(), before the first frame of a run, starts the threads and opens the links, and whose
// console report gives each HIL UAV's counters at the end of the run. Tests without a Station
// call start() themselves. The pump is why a
// time-critical thread never makes a system call: a frame only appends encoded bytes to a
// link's outbox; the pump looks at every outbox each 200 us, or at once when kicked by a UAV
// about to wait for its autopilot in lockstep.

#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "aerie/core/service.hpp"
#include "aerie/hil/lockstep_stage.hpp"
#include "aerie/hil/mavlink_link.hpp"
#include "aerie/io/io_service.hpp"

namespace aerie::hil {

class PixhawkAP;

class HilService final : public core::Service {
 public:
  HilService();
  ~HilService() override;

  // Set-up (main thread): the link for `url`, opened on first use; throws io::UrlError on a
  // bad URL. `user` names the UAV: a second UAV asking for a URL another one holds is refused
  // (std::invalid_argument), while one UAV may use a link for both sensors and commands.
  MavlinkLink& link(const std::string& url, std::uint8_t own_system, std::uint8_t autopilot_system,
                    const std::string& user);

  // Set-up: `ap` reports its counters at the end of the run. The first call adds the handler
  // to the Station of `ap`, if it has one.
  void enroll(const PixhawkAP* ap);
  // Starts the I/O and pump threads and opens every link (idempotent).
  void start();
  // Each enrolled UAV's report line.
  std::string report() const;
  // The run summary's "hil" section: one object per HIL UAV.
  std::string summary_key() const override { return "hil"; }
  std::string summary_json() const override;
  // hil_uavs, hil_link_losses, hil_recoveries, hil_lockstep_timeouts and
  // hil_waypoint_latency_max_ms over every enrolled PixhawkAP; none without one.
  std::vector<Metric> run_metrics() const override;

  // Any thread, no system call: the pump thread prints `line` (time-critical threads must not
  // write to the console themselves).
  void log(std::string line);

  // Any thread: wakes the pump now (a lockstep UAV that is about to wait).
  void kick();

  // Steps the lockstep UAVs of each time-critical worker together (lockstep_stage.hpp).
  LockstepStage& lockstep_stage() { return lockstep_stage_; }

 private:
  void pump();
  void print_logs();

  io::IoService io_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool kicked_ = false;
  bool stop_ = false;
  bool started_ = false;
  bool handler_added_ = false;
  std::map<std::string, std::pair<std::string, std::unique_ptr<MavlinkLink>>> links_;
  std::vector<MavlinkLink*> pumped_;  // every link of links_, in a vector the pump runs through
  std::vector<const PixhawkAP*> enrolled_;
  std::mutex log_mutex_;
  std::vector<std::string> log_lines_;
  std::thread pump_;
  LockstepStage lockstep_stage_;
};

}  // namespace aerie::hil
