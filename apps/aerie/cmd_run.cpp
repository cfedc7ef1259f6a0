// `aerie run FILE`: run a scenario and report its frame statistics (thesis eq. 1).
#include <atomic>
#include <csignal>
#include <fstream>
#include <iostream>
#include <memory>

#include "aerie/core/frame_stats.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/swarm_outputs.hpp"
#include "command.hpp"
#include "number_options.hpp"
#include "scenario_options.hpp"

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
  std::string stats;
  std::string frames_csv;
  bool quiet = false;
  flight::SwarmOutputOptions swarm;  // --summary, --trajectories (swarm layer)
};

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
  sub.add_option("--threads", a->threads,
                 "Time-critical worker threads (overrides the scenario's numTcThreads)")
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
  sub.add_option("--stats", a->stats, "Write the frame statistics as JSON to FILE")
      ->type_name("FILE");
  sub.add_option("--frames-csv", a->frames_csv,
                 "Write one row per frame (frame,sim_time_s,update_ms,lag_ms,late) to FILE")
      ->type_name("FILE");
  sub.add_flag("--quiet", a->quiet, "Do not print the end-of-run report");
  sub.add_option("--summary", a->swarm.summary_json,
                 "Write the swarm summary (separation, near misses, radius, groups, losses) as "
                 "JSON to FILE; the summary is printed whenever the scenario has UAVs")
      ->type_name("FILE");
  sub.add_option("--trajectories", a->swarm.trajectories_csv,
                 "Write every UAV's position and attitude to FILE (CSV)")
      ->type_name("FILE");
  sub.add_option("--trajectory-rate", a->swarm.trajectory_rate_hz,
                 "Rows per UAV per simulated second in --trajectories (default 1)")
      ->check(finite_positive())
      ->type_name("HZ");
  sub.footer(
      "Statistics (thesis eq. 1): the update duration of a frame is all its time-critical "
      "work (every player and its systems, and publishing the snapshot); P_rt is the share "
      "of frames whose update took at most the frame period. A late frame is never skipped: "
      "the next starts at once. Ctrl-C ends the run at the next frame boundary and still "
      "writes the statistics. Results are identical for any --threads/--bg-threads.");
  return [a]() -> int {
    const auto s = load_scenario_or_report(a->scenario);
    if (!s) return kExitBadInput;
    core::Simulation& sim = *s->station->simulation();
    const std::string refused = initialize_simulation(sim, a->threads, a->bg_threads, a->seed);
    if (!refused.empty()) {
      std::cerr << "aerie: " << refused << '\n';
      return kExitBadInput;
    }
    const unsigned tc = sim.tc_threads();
    const unsigned bg = sim.bg_threads();

    // Open outputs before running, so a bad path fails at once rather than after the run.
    std::ofstream stats_out;
    std::ofstream csv_out;
    if (!a->stats.empty()) {
      stats_out.open(a->stats);
      if (!stats_out) {
        std::cerr << "aerie: cannot write " << a->stats << '\n';
        return kExitBadInput;
      }
    }
    if (!a->frames_csv.empty()) {
      csv_out.open(a->frames_csv);
      if (!csv_out) {
        std::cerr << "aerie: cannot write " << a->frames_csv << '\n';
        return kExitBadInput;
      }
    }

    a->swarm.print_summary = !a->quiet;
    std::unique_ptr<flight::SwarmOutputs> swarm;
    try {
      swarm = std::make_unique<flight::SwarmOutputs>(sim, a->swarm);
    } catch (const std::exception& e) {
      std::cerr << "aerie: " << e.what() << '\n';
      return kExitBadInput;
    }

    g_stop_requested.store(false);
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    core::RunOptions opt;
    opt.duration_s = a->duration_s;
    opt.realtime = !a->fast;
    opt.stop = &g_stop_requested;
    core::SteadyClock clock;
    core::FrameStats stats(sim.frame_period_s());
    if (!a->quiet) {
      std::cout << "running " << a->scenario.file << ": " << sim.players().size() << " players at "
                << sim.frame_rate_hz() << " Hz, "
                << (opt.realtime ? "real time" : "as fast as possible") << ", " << tc << " TC + "
                << bg << " BG threads";
      if (opt.duration_s > 0) {
        std::cout << ", " << opt.duration_s << " s\n";
      } else {
        std::cout << ", until Ctrl-C\n";
      }
    }
    const core::RunResult res = sim.run(opt, clock, stats);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);

    const core::StatsSummary summary = stats.summarize();
    const core::RunInfo info = run_info(a->scenario.file, sim, opt, a->seed, res);
    if (stats_out.is_open()) stats_out << core::stats_json(summary, info);
    if (csv_out.is_open()) core::write_frames_csv(csv_out, stats.records());
    if (!a->quiet) {
      if (res.interrupted) std::cout << "interrupted at t = " << sim.time_s() << " s\n";
      std::cout << core::stats_report(summary);
    }
    std::cout << swarm->finish();
    return kExitOk;
  };
}

const CommandRegistration kRun{"run", "Run a scenario and report its frame statistics", add_run};

}  // namespace
}  // namespace aerie::app
