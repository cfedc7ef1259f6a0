// `aerie replay FILE.mcap [--speed X] [--dis ADDR] [--view]`: play a recording back through
// the I/O handlers, paced at X times the recorded time (record/replay.hpp).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "aerie/core/clock.hpp"
#include "aerie/core/errors.hpp"
#include "aerie/core/io_handler.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/station.hpp"
#include "aerie/disnet/dis_net_io.hpp"
#include "aerie/record/recorder.hpp"
#include "aerie/record/replay.hpp"
#include "aerie/view/recording.hpp"
#include "aerie/view/replay_view.hpp"
#include "command.hpp"
#include "number_options.hpp"
#include "view_options.hpp"

namespace aerie::app {
namespace {

// Set by SIGINT/SIGTERM; the replay stops at the next frame (cmd_run.cpp has its own).
std::atomic<bool> g_replay_stop{
    false};  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)
extern "C" void on_replay_signal(int /*sig*/) {
  g_replay_stop.store(true);
}

struct ReplayArgs {
  std::string file;
  double speed = 1.0;
  bool fast = false;
  std::string dis;
  std::string record;  // re-record what is replayed (a check, or a cut of a recording)
  bool quiet = false;
  ViewFlags view;
};

// --view: the recording in the browser, whose controls (play, pause, seek, speed, step)
// drive the playback; it runs until Ctrl-C. The recording is held in memory to seek in it.
int replay_in_viewer(const ReplayArgs& a, bool speed_given) {
  view::ViewOptions options;
  if (!view_options_or_report(a.view, options)) return kExitBadInput;
  std::unique_ptr<view::Recording> recording;
  try {
    recording = std::make_unique<view::Recording>(a.file);
  } catch (const std::runtime_error& e) {  // FormatError, BadInput, ViewError
    std::cerr << "aerie: " << e.what() << '\n';
    return kExitBadInput;
  }
  view::ReplayView viewer(options, recording->hello(), recording->frame_period_s());
  if (speed_given) {
    view::Control c;
    c.kind = view::Control::Kind::Speed;
    c.speed = std::clamp(a.speed, view::kMinSpeed, view::kMaxSpeed);
    viewer.playback().apply(c, view::Playback::Clock::now());
  }
  try {
    viewer.start();
  } catch (const view::ViewError& e) {
    std::cerr << "aerie: --view: " << e.what() << '\n';
    return kExitBadInput;
  }
  const view::HelloInfo& hello = recording->hello();
  std::cout << "replaying " << a.file << " in the viewer: " << hello.players.players.size()
            << " players, " << recording->size() << " frames, t = " << hello.start_s << " to "
            << hello.end_s << " s" << (recording->truncated() ? " (cut short)" : "")
            << "; Ctrl-C ends\n";
  print_view_banner(viewer.server());
  g_replay_stop.store(false);
  std::signal(SIGINT, on_replay_signal);
  std::signal(SIGTERM, on_replay_signal);
  viewer.run([&recording](double t) { return recording->frame_at(t); }, g_replay_stop);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  viewer.server().stop();
  return kExitOk;
}

CommandRun add_replay(CLI::App& sub) {
  auto a = std::make_shared<ReplayArgs>();
  sub.add_option("file", a->file, "The recording (aerie run --record)")
      ->required()
      ->type_name("FILE.mcap");
  auto* speed =
      sub.add_option("--speed", a->speed, "Recorded seconds per wall-clock second (default 1)")
          ->check(finite_positive())
          ->type_name("X");
  sub.add_flag("--fast", a->fast, "As fast as possible, no waiting")->excludes(speed);
  sub.add_option("--dis", a->dis,
                 "Send the replayed players as DIS Entity State PDUs to ADDR (HOST:PORT), as "
                 "aerie run --dis does")
      ->type_name("ADDR");
  sub.add_option("--record", a->record, "Record what is replayed into FILE (MCAP)")
      ->type_name("FILE");
  sub.add_flag("--quiet", a->quiet, "Print nothing but errors");
  add_view_options(sub, a->view);
  sub.footer(
      "Rebuilds the recorded players (ids, sides, callsigns, types, roles) and publishes "
      "each recorded frame as a snapshot at its recorded time, so every I/O handler sees the "
      "run as it was recorded. A recording cut short (a killed run) plays to its last "
      "complete chunk. Ctrl-C stops at the next frame.");
  return [a, speed]() -> int {
    if (a->view.wanted()) {
      if (a->fast || !a->dis.empty() || !a->record.empty()) {
        std::cerr << "aerie: --view plays the recording under the browser's control; it does "
                     "not go with --fast, --dis or --record\n";
        return kExitBadInput;
      }
      return replay_in_viewer(*a, speed->count() > 0);
    }
    std::unique_ptr<record::Replay> replay;
    std::unique_ptr<core::LoadedScenario> s;
    try {
      replay = std::make_unique<record::Replay>(a->file);
      s = replay->build();
    } catch (const record::FormatError& e) {
      std::cerr << "aerie: " << e.what() << '\n';
      return kExitBadInput;
    } catch (const core::BadInput& e) {
      std::cerr << "aerie: " << e.what() << '\n';
      return kExitBadInput;
    }
    core::Station& station = *s->station;
    if (!a->dis.empty()) {
      const disnet::DisOutput dis = disnet::parse_dis_output(a->dis);
      if (!dis) {
        std::cerr << "aerie: --dis: " << dis.error << '\n';
        return kExitBadInput;
      }
      auto h = std::make_unique<disnet::DisNetIO>();
      h->set_output(a->dis);
      station.add_io_handler(std::move(h), "--dis");
    }
    if (!a->record.empty()) {
      auto h = std::make_unique<record::McapRecorder>();
      h->set_file(a->record);
      station.add_io_handler(std::move(h), "--record");
    }
    try {
      station.start_io({std::filesystem::path(a->file)});
    } catch (const core::BadInput& e) {
      std::cerr << "aerie: " << e.what() << '\n';
      return kExitBadInput;
    }
    core::Simulation& sim = s->sim();
    if (!a->quiet) {
      std::cout << "replaying " << a->file << ": " << replay->players().players.size()
                << " players at " << replay->recorded_rate_hz() << " Hz, "
                << (a->fast ? std::string("as fast as possible") : std::to_string(a->speed) + "x")
                << '\n';
    }
    g_replay_stop.store(false);
    std::signal(SIGINT, on_replay_signal);
    std::signal(SIGTERM, on_replay_signal);
    core::SteadyClock clock;
    core::FrameStats stats(sim.frame_period_s());
    const double first_s = replay->time_s();
    const core::Clock::Time t0 = clock.now();
    std::uint64_t frames = 1;  // the first is snapshot 0
    bool interrupted = false;
    try {
      while (replay->next()) {
        if (g_replay_stop.load()) {
          interrupted = true;
          break;
        }
        if (!a->fast) {
          const double wall_s = (replay->time_s() - first_s) / a->speed;
          clock.sleep_until(t0 + std::chrono::duration_cast<core::Clock::Time>(
                                     std::chrono::duration<double>(wall_s)));
        }
        stats.record(sim.step(clock));
        ++frames;
      }
    } catch (const record::FormatError& e) {
      std::cerr << "aerie: " << e.what() << '\n';
      interrupted = true;
    }
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    sim.finish_background();
    core::RunReport report;
    report.stats = stats.summarize();
    report.info.scenario = a->file;
    report.info.players = sim.players().size();
    report.info.sim_duration_s = sim.time_s();
    report.info.interrupted = interrupted;
    const std::vector<std::string> errors = station.finish_io(report);
    if (!a->quiet) {
      std::cout << "replayed " << frames << " frames, t = " << first_s << " to " << replay->time_s()
                << " s" << (interrupted ? " (interrupted)" : "") << '\n';
      if (replay->truncated()) {
        std::cout << "note: " << a->file << " is cut short: replayed every complete chunk\n";
      }
      std::cout << station.io_console_reports();
    }
    for (const std::string& e : errors) std::cerr << "aerie: " << e << '\n';
    return errors.empty() ? kExitOk : kExitInternal;
  };
}

const CommandRegistration kReplay{"replay", "Play a recording back (DIS, the viewer, a recording)",
                                  add_replay};

}  // namespace
}  // namespace aerie::app
