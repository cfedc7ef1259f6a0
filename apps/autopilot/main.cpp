// aerie-autopilot: stand-in autopilots that behave on the wire like fixed-wing PX4 in
// HIL/SITL lockstep (standin.hpp), for tests and scale benchmarks without hardware. Not PX4.
//
//   aerie-autopilot --link tcpout://127.0.0.1:4560 --command-link udpout://127.0.0.1:14540
//                   --sysid 1 [--instances N]
//
// Instance i adds i to both ports and to the system id, as PX4 SITL instances do; the defaults
// are PX4 SITL instance 0's (what scenarios/thesis/demo3.epp listens for). With
// --command-link link, commands share the sensor link (as on a USB Pixhawk). Every link is an io
// transport, so serial:///dev/ttyACM0:921600 works too: instance i opens the device whose name
// ends in the number plus i (ttyACM1, ...), e.g. one of a socat pty pair each. Prints one line per
// link state change; SIGINT/SIGTERM stop it cleanly with a summary per instance.
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "aerie/io/io_service.hpp"
#include "standin.hpp"

namespace {

using aerie::autopilot::Link;
using aerie::autopilot::StandIn;
using aerie::autopilot::StandInOptions;

std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int /*sig*/) {
  g_stop.store(true);
}

double wall_s() {
  using clock = std::chrono::steady_clock;
  static const clock::time_point start = clock::now();
  return std::chrono::duration<double>(clock::now() - start).count();
}

std::mutex g_print;
void say(const std::string& line) {
  const std::lock_guard lock(g_print);
  std::cout << "aerie-autopilot: " << line << std::endl;
}

struct Instance {
  int index = 0;
  std::string link_url;
  std::string command_url;  // empty: commands on the link
  std::unique_ptr<StandIn> standin;
  std::unique_ptr<aerie::io::Transport> link;
  std::unique_ptr<aerie::io::Transport> command;
};

// The URL for instance i: port + i for network schemes.
std::string shifted(const std::string& url, int i, const char* option) {
  const aerie::io::ParsedUrl parsed = aerie::io::parse_url(url);
  if (!parsed) throw std::invalid_argument(std::string(option) + ": " + parsed.error);
  aerie::io::Endpoint e = *parsed.endpoint;
  if (e.is_serial()) {
    if (i == 0) return url;
    // One device an instance: the number its name ends in, plus i (ttyACM0, ttyACM1, ...).
    const std::size_t digits = e.device.find_last_not_of("0123456789") + 1;
    if (digits == e.device.size())
      throw std::invalid_argument(std::string(option) + ": " + e.device +
                                  " does not end in a number that instances could count up");
    e.device = e.device.substr(0, digits) +
               std::to_string(std::stoul(e.device.substr(digits)) + static_cast<unsigned long>(i));
    return aerie::io::to_url(e);
  }
  if (e.port + i > 65535) throw std::invalid_argument(std::string(option) + ": port past 65535");
  e.port = static_cast<std::uint16_t>(e.port + i);
  return aerie::io::to_url(e);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "aerie-autopilot: stand-in autopilots that behave on the wire like fixed-wing "
      "PX4 (HIL/SITL lockstep); not PX4",
      "aerie-autopilot"};
  std::string link_url = "tcpout://127.0.0.1:4560";
  std::string command_url = "udpout://127.0.0.1:14540";
  int sysid = 1;
  int instances = 1;
  bool no_gcs = false;
  StandInOptions options;
  app.add_option("--link", link_url, "sensor/actuator link URL (instance i: port + i)")
      ->capture_default_str();
  app.add_option("--command-link", command_url,
                 "heartbeats, commands, missions; \"link\": on the sensor link (a USB Pixhawk)")
      ->capture_default_str();
  app.add_option("--sysid", sysid, "MAVLink system id of instance 0 (instance i: + i)")
      ->check(CLI::Range(1, 254))
      ->capture_default_str();
  app.add_option("--instances", instances, "autopilots to run")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_flag("--no-gcs-check", no_gcs, "arm without a ground-station heartbeat");
  app.add_option("--airspeed", options.controller.cruise_airspeed_m_s, "cruise airspeed, m/s")
      ->capture_default_str();
  app.add_option("--loiter-radius", options.loiter_radius_m, "Hold orbit radius, m")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  options.require_gcs = !no_gcs;
  if (command_url == "link") command_url.clear();
  if (sysid + instances - 1 > 254) {
    std::cerr << "aerie-autopilot: --sysid " << sysid << " with " << instances
              << " instances goes past system id 254\n";
    return 2;
  }

  std::vector<std::unique_ptr<Instance>> all;
  try {
    for (int i = 0; i < instances; ++i) {
      auto inst = std::make_unique<Instance>();
      inst->index = i;
      inst->link_url = shifted(link_url, i, "--link");
      if (!command_url.empty()) inst->command_url = shifted(command_url, i, "--command-link");
      all.push_back(std::move(inst));
    }
  } catch (const std::logic_error& e) {
    std::cerr << "aerie-autopilot: " << e.what() << '\n';
    return 2;
  }

  aerie::io::IoService io;
  for (auto& owned : all) {
    Instance* inst = owned.get();
    StandInOptions o = options;
    o.system_id = static_cast<std::uint8_t>(sysid + inst->index);
    const std::string name =
        "instance " + std::to_string(inst->index) + " (sysid " + std::to_string(o.system_id) + ")";
    const auto send_link = [inst](std::span<const std::uint8_t> bytes) { inst->link->send(bytes); };
    const auto send_command = [inst](std::span<const std::uint8_t> bytes) {
      (inst->command ? inst->command : inst->link)->send(bytes);
    };
    inst->standin = std::make_unique<StandIn>(
        o, send_link, send_command,
        [name](std::string_view text) { say(name + ": " + std::string(text)); });
    const auto on_state = [name](const std::string& url) {
      return [name, url](aerie::io::LinkState state, std::string_view error) {
        std::string line = name;
        line += ": ";
        line += url;
        line += ' ';
        line += aerie::io::link_state_name(state);
        if (!error.empty() && state != aerie::io::LinkState::Connected) {
          line += " (";
          line += error;
          line += ')';
        }
        say(line);
      };
    };
    aerie::io::TransportOptions link_options;
    link_options.on_receive = [inst](std::span<const std::uint8_t> bytes,
                                     const aerie::io::PeerAddress&) {
      inst->standin->on_bytes(Link::Sim, bytes, wall_s());
    };
    link_options.on_state = on_state(inst->link_url);
    inst->link = io.open(inst->link_url, link_options);
    if (!inst->command_url.empty()) {
      aerie::io::TransportOptions command_options;
      command_options.on_receive = [inst](std::span<const std::uint8_t> bytes,
                                          const aerie::io::PeerAddress&) {
        inst->standin->on_bytes(Link::Command, bytes, wall_s());
      };
      command_options.on_state = on_state(inst->command_url);
      inst->command = io.open(inst->command_url, command_options);
    }
    say(name + ": link " + inst->link_url + ", command link " +
        (inst->command_url.empty() ? "(the link)" : inst->command_url));
  }

  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  io.start();
  say("running " + std::to_string(instances) + " stand-in autopilot(s); SIGTERM stops");
  while (!g_stop.load()) {
    io.post([&all] {
      const double now = wall_s();
      for (auto& inst : all) inst->standin->tick(now);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  io.stop();
  for (const auto& inst : all) {
    const auto& c = inst->standin->counters();
    const auto& p = inst->standin->parser(Link::Sim).counters();
    say("instance " + std::to_string(inst->index) + ": " + std::to_string(c.sensors) +
        " HIL_SENSOR, " + std::to_string(c.gps) + " HIL_GPS, " + std::to_string(c.controls) +
        " HIL_ACTUATOR_CONTROLS, " + std::to_string(c.commands) + " commands (" +
        std::to_string(c.refused) + " refused), " + std::to_string(c.missions) +
        " missions, link bad CRC " + std::to_string(p.bad_crc) + ", lost " +
        std::to_string(p.lost));
  }
  say("stopped");
  return 0;
}
