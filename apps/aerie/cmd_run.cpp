// `aerie run FILE`: run a scenario and report its frame statistics (thesis eq. 1).
#include <atomic>
#include <cmath>
#include <csignal>
#include <iostream>
#include <memory>
#include <string>

#include "aerie/core/frame_stats.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/station.hpp"
#include "aerie/disnet/dis_net_io.hpp"
#include "aerie/record/recorder.hpp"
#include "aerie/view/view_handler.hpp"
#include "command.hpp"
#include "number_options.hpp"
#include "run_outputs.hpp"
#include "scenario_options.hpp"
#include "view_options.hpp"

namespace aerie::app {
namespace {

// Set by SIGINT/SIGTERM, read by the frame loop at each frame boundary. A signal handler can
// only reach state through a global; this is the one such flag.
std::atomic<bool> g_stop_requested{
    false};  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_stop_signal(int /*sig*/) {
  g_stop_requested.store(true);
}

struct RunArgs {
  ScenarioOptions scenario;
  double duration_s = 10.0;
  bool realtime = false;
  bool fast = false;
  unsigned threads = 0;
  int bg_threads = -1;
  std::uint64_t seed = 1;
  bool quiet = false;
  OutputFlags outputs;
  std::string dis;     // --dis ADDR: one DisNetIO with its defaults
  std::string record;  // --record FILE: an McapRecorder
  int record_every = 1;
  ViewFlags view;
  std::string node;            // --node K/N: this process is node K of a federation of N
  std::string dis_input;       // --dis-input ADDR: where --dis's remote entities come from
  std::string dis_timestamps;  // --dis-timestamps relative|absolute
};

// "K/N" with 1 <= K <= N, or an error message.
std::string parse_node(const std::string& text, int& k, int& n) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used_k = 0;
    std::size_t used_n = 0;
    k = std::stoi(text.substr(0, slash), &used_k);
    n = std::stoi(text.substr(slash + 1), &used_n);
    if (used_k != slash || used_n != text.size() - slash - 1) throw std::invalid_argument("junk");
  } catch (const std::exception&) {
    return "--node '" + text + "': give K/N, e.g. 1/2 (node 1 of 2)";
  }
  if (n < 1 || n > 65535 || k < 1 || k > n) {
    return "--node '" + text + "': K must be 1 to N";
  }
  return {};
}

// The closing lines say in words what P_rt and the late frames mean when they disagree.
std::string explain_timing(const core::StatsSummary& s, bool realtime) {
  const auto over = static_cast<std::uint64_t>(
      std::llround(static_cast<double>(s.frames) * (100.0 - s.p_rt_percent) / 100.0));
  if (!realtime || over == s.late_frames) return {};
  return "note: " + std::to_string(over) +
         " frame(s) took longer than the frame period (what P_rt counts) and " +
         std::to_string(s.late_frames) +
         " ended after their real-time deadline (late frames): a frame is late without being "
         "slow when it started late (an earlier frame overran, or the process was not "
         "scheduled in time), and a slow frame ends on time when it started early enough.\n";
}

CommandRun add_run(CLI::App& sub) {
  auto a = std::make_shared<RunArgs>();
  add_scenario_options(sub, a->scenario);
  sub.add_option("--duration", a->duration_s,
                 "Simulated seconds to run; 0 runs until Ctrl-C (default 10)")
      ->check(finite_at_least_zero())
      ->type_name("S");
  auto* rt = sub.add_flag("--realtime", a->realtime,
                          "Pace frames to the wall clock with absolute deadlines (default)");
  auto* fast = sub.add_flag("--fast", a->fast, "Run as fast as possible, no waiting");
  rt->excludes(fast);
  sub.add_option(
         "--threads", a->threads,
         "Time-critical worker threads (overrides the scenario's numTcThreads; without either, "
         "one below 500 players, one more per 500, up to the cores)")
      ->check(CLI::Range(1U, 256U))
      ->type_name("N");
  sub.add_option("--bg-threads", a->bg_threads,
                 "Background worker threads (overrides numBgThreads; 0 runs background work "
                 "on the time-critical workers)")
      ->check(CLI::Range(0, 256))
      ->type_name("N");
  sub.add_option("--seed", a->seed, "Seed of every random stream in the run (default 1)")
      ->check(whole_number_u64())
      ->type_name("N");
  add_output_options(sub, a->outputs);
  auto* dis_option =
      sub.add_option("--dis", a->dis,
                     "Send the players as DIS Entity State PDUs (version 7, exercise 1, site 1, "
                     "application 1) to ADDR: HOST:PORT or udp://HOST:PORT, e.g. 127.0.0.1:3000; "
                     "a broadcast or multicast address works too (a DisNetIO with its defaults)")
          ->type_name("ADDR");
  auto* record = sub.add_option("--record", a->record,
                                "Record the run into FILE (MCAP with zstd chunks: players, states, "
                                "autopilot modes, waypoints, Reynolds vectors, frame statistics; "
                                "an McapRecorder, docs/views.md)")
                     ->type_name("FILE");
  sub.add_option("--record-every", a->record_every, "Record every Nth frame (default 1: all)")
      ->check(CLI::Range(1, 1000000))
      ->needs(record)
      ->type_name("N");
  add_view_options(sub, a->view);
  sub.add_option("--node", a->node,
                 "Run node K of a federation of N over DIS: every node reads the same scenario "
                 "and seed, simulates the players whose index modulo N is K-1 and takes the "
                 "others from the network (needs --dis or a DisNetIO; real time only)")
      ->type_name("K/N");
  sub.add_option("--dis-input", a->dis_input,
                 "Take remote entities from ADDR (udp://GROUP:PORT or udp://0.0.0.0:PORT) into "
                 "--dis's DisNetIO; with --node the default is the --dis address")
      ->needs(dis_option)
      ->type_name("ADDR");
  sub.add_option("--dis-timestamps", a->dis_timestamps,
                 "DIS timestamps of every DisNetIO: relative (default; a received state is "
                 "taken at its receipt) or absolute (clocks synchronised: UTC)")
      ->check(CLI::IsMember({"relative", "absolute"}))
      ->type_name("KIND");
  sub.add_flag("--quiet", a->quiet, "Do not print the end-of-run report");
  sub.footer(
      "Statistics (thesis eq. 1): the update duration of a frame is all its time-critical "
      "work (every player and its systems, and publishing the snapshot); P_rt is the share "
      "of frames whose update took at most the frame period. A late frame is never skipped: "
      "the next starts at once. Every output file is checked before the first frame; a write "
      "that fails later is reported with its reason and the exit code is 1. Ctrl-C ends the "
      "run at the next frame boundary and still writes every output. Results are identical "
      "for any --threads/--bg-threads.");
  return [a]() -> int {
    const auto s = load_scenario_or_report(a->scenario);
    if (!s) return kExitBadInput;
    if (!initialize_or_report(*s, a->scenario.file, a->threads, a->bg_threads, a->seed)) {
      return kExitBadInput;
    }
    core::Simulation& sim = s->sim();
    view::ViewHandler* viewer = nullptr;
    try {
      add_output_handlers(*s->station, a->outputs, !a->quiet);
      if (!a->record.empty()) {
        auto h = std::make_unique<record::McapRecorder>();
        h->set_file(a->record);
        h->set_every(a->record_every);
        s->station->add_io_handler(std::move(h), "--record");
      }
      if (!a->dis.empty()) {
        const disnet::DisOutput dis = disnet::parse_dis_output(a->dis);
        if (!dis) {
          std::cerr << "aerie: --dis: " << dis.error << '\n';
          return kExitBadInput;
        }
        auto h = std::make_unique<disnet::DisNetIO>();
        h->set_output(a->dis);
        if (!a->dis_input.empty()) {
          const disnet::DisOutput in = disnet::parse_dis_input(a->dis_input);
          if (!in) {
            std::cerr << "aerie: --dis-input: " << in.error << '\n';
            return kExitBadInput;
          }
          h->set_input(a->dis_input);
        }
        s->station->add_io_handler(std::move(h), "--dis");
      }
      if (a->view.wanted()) {
        view::ViewOptions vo;
        if (!view_options_or_report(a->view, vo)) return kExitBadInput;
        auto h = std::make_unique<view::ViewHandler>(vo);
        viewer = h.get();
        s->station->add_io_handler(std::move(h), "--view");
      }
      if (!a->node.empty()) {
        int k = 1;
        int n = 1;
        if (const std::string why = parse_node(a->node, k, n); !why.empty()) {
          std::cerr << "aerie: " << why << '\n';
          return kExitBadInput;
        }
        if (a->fast) {
          // DIS carries no time management: a node running ahead would extrapolate the
          // others' states into a future they have not flown (docs/federation.md).
          std::cerr << "aerie: --node: a DIS federation runs in real time only (no --fast): DIS "
                       "has no time management to keep nodes in step\n";
          return kExitBadInput;
        }
        int found = 0;
        for (core::IoHandler* h : s->station->all_io_handlers()) {
          if (auto* d = dynamic_cast<disnet::DisNetIO*>(h)) {
            d->set_node(k, n);
            ++found;
          }
        }
        if (found == 0) {
          std::cerr << "aerie: --node: needs a DisNetIO (--dis ADDR, or the scenario's networks)\n";
          return kExitBadInput;
        }
      }
      enrol_dis_in_summary(*s->station, sim, a->dis_timestamps);  // --summary's "dis" section
      start_handlers(*s);
    } catch (const core::BadInput& e) {
      std::cerr << "aerie: " << e.what() << '\n';
      return kExitBadInput;
    }

    core::RunOptions opt;
    opt.duration_s = a->duration_s;
    opt.realtime = !a->fast;
    opt.stop = &g_stop_requested;
    if (!a->quiet) {
      std::cout << "running " << a->scenario.file << ": " << sim.players().size() << " players at "
                << sim.frame_rate_hz() << " Hz, "
                << (opt.realtime ? "real time" : "as fast as possible") << ", " << sim.tc_threads()
                << " TC" << (sim.tc_threads_auto() ? " (chosen from the players)" : "") << " + "
                << sim.bg_threads() << " BG threads";
      if (opt.duration_s > 0) {
        std::cout << ", " << opt.duration_s << " s\n";
      } else {
        std::cout << ", until Ctrl-C\n";
      }
      for (const core::IoHandler* h : s->station->all_io_handlers()) {
        if (const auto* d = dynamic_cast<const disnet::DisNetIO*>(h)) {
          std::cout << d->describe_output() << '\n';
        }
      }
    }
    // After the "running" line; flushed, since a script may wait for it.
    if (viewer != nullptr) print_view_banner(viewer->server());
    g_stop_requested.store(false);
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    const RunOutcome out = run_with_handlers(*s, a->scenario.file, opt, a->seed);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);

    if (!a->quiet) {
      if (out.result.interrupted) std::cout << "interrupted at t = " << sim.time_s() << " s\n";
      std::cout << core::stats_report(out.stats) << explain_timing(out.stats, opt.realtime);
    }
    std::cout << out.console << std::flush;
    int rc = out.errors.empty() ? kExitOk : kExitInternal;
    for (const std::string& e : out.errors) std::cerr << "aerie: " << e << '\n';
    if (!std::cout) {
      std::cerr << "aerie: cannot write the report to standard output\n";
      rc = kExitInternal;
    }
    return rc;
  };
}

const CommandRegistration kRun{"run", "Run a scenario and report its frame statistics", add_run};

}  // namespace
}  // namespace aerie::app
