// `aerie sweep SCENARIO --sizes 1,10,... --duration S [--fast] [--out DIR]`: the thesis's
// scale measurement (Table 3, Figures 28 and 29). The scenario is run once per size with
// -D SWARM_SIZE=n, in real time at its frame rate unless --fast, and the table of P_rt and
// update durations is printed; each size's stats JSON, a sweep.csv and the plots go to DIR.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "aerie/core/frame_stats.hpp"
#include "aerie/core/phase_timer.hpp"
#include "aerie/core/scheduler.hpp"
#include "aerie/core/simulation.hpp"
#include "command.hpp"
#include "number_options.hpp"
#include "run_outputs.hpp"
#include "scenario_options.hpp"
#include "tool_path.hpp"

namespace aerie::app {
namespace {

namespace fs = std::filesystem;

// Set by SIGINT/SIGTERM; checked at every frame boundary and between sizes.
std::atomic<bool> g_sweep_stop{
    false};  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)
extern "C" void on_sweep_signal(int /*sig*/) {
  g_sweep_stop.store(true);
}

struct SweepArgs {
  ScenarioOptions scenario;
  std::string sizes = "1,10,20,30,40,50,60,64,70";
  double duration_s = 60.0;
  bool fast = false;
  std::string out = "sweep";
  unsigned threads = 0;
  int bg_threads = -1;
  std::uint64_t seed = 1;
  std::string macro = "SWARM_SIZE";
  bool summaries = false;
  bool plots = true;
};

std::vector<long long> parse_sizes(const std::string& text) {
  std::vector<long long> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    long long v = -1;
    try {
      v = std::stoll(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || v < 0) {
      throw std::invalid_argument("--sizes: '" + edl::clip(item) + "' is not a whole number >= 0");
    }
    out.push_back(v);
  }
  if (out.empty()) throw std::invalid_argument("--sizes: no sizes given");
  return out;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct SizeResult {
  long long size = 0;
  core::StatsSummary stats;
  std::size_t players = 0;
  double wall_s = 0.0;
  fs::path json;
  core::PhaseSummary phases;
};

// How many times real time a run went: simulated time over wall time (whole frames: update,
// background pass, handoff to the handlers).
double speed_of(const SizeResult& r) {
  const double simulated_s = static_cast<double>(r.stats.frames) * r.stats.frame_period_ms / 1e3;
  return r.wall_s > 0.0 ? simulated_s / r.wall_s : 0.0;
}

// As fast as possible: the largest size that still ran at least 1x real time, and the
// smallest that did not.
std::string real_time_report(const std::vector<SizeResult>& results) {
  const SizeResult* largest_on_time = nullptr;
  const SizeResult* smallest_late = nullptr;
  for (const SizeResult& r : results) {
    if (speed_of(r) >= 1.0) {
      if (largest_on_time == nullptr || r.size > largest_on_time->size) largest_on_time = &r;
    } else if (smallest_late == nullptr || r.size < smallest_late->size) {
      smallest_late = &r;
    }
  }
  char line[200];
  std::string out;
  if (largest_on_time != nullptr) {
    std::snprintf(line, sizeof line,
                  "largest size at least 1x real time (--fast): %lld (%.2fx real time)\n",
                  largest_on_time->size, speed_of(*largest_on_time));
  } else {
    std::snprintf(line, sizeof line, "no size ran at 1x real time (--fast)\n");
  }
  out += line;
  if (smallest_late != nullptr) {
    std::snprintf(line, sizeof line, "smallest size below 1x real time: %lld (%.2fx)\n",
                  smallest_late->size, speed_of(*smallest_late));
    out += line;
  }
  return out;
}

CommandRun add_sweep(CLI::App& sub) {
  auto a = std::make_shared<SweepArgs>();
  add_scenario_options(sub, a->scenario);
  sub.add_option("--sizes", a->sizes, "Comma-separated swarm sizes (default 1,10,...,70)")
      ->type_name("N,N,...");
  sub.add_option("--duration", a->duration_s, "Simulated seconds per size (default 60)")
      ->check(finite_positive())
      ->type_name("S");
  sub.add_flag("--fast", a->fast, "As fast as possible instead of real time");
  sub.add_option("--out", a->out, "Folder for the stats, sweep.csv and plots (default sweep)")
      ->type_name("DIR");
  sub.add_option("--threads", a->threads, "Time-critical threads (overrides the scenario)")
      ->check(CLI::Range(1U, 256U))
      ->type_name("N");
  sub.add_option("--bg-threads", a->bg_threads, "Background threads (overrides the scenario)")
      ->check(CLI::Range(0, 256))
      ->type_name("N");
  sub.add_option("--seed", a->seed, "Seed of every run (default 1)")
      ->check(whole_number_u64())
      ->type_name("N");
  sub.add_option("--size-macro", a->macro, "Macro that carries the size (default SWARM_SIZE)")
      ->type_name("NAME");
  sub.add_flag("--summaries", a->summaries,
               "Also write each size's swarm summary (summary_<n>.json); its per-frame work runs "
               "between frames, so leave it off when measuring real time");
  sub.add_flag("!--no-plots", a->plots, "Do not draw the plots");
  sub.footer(
      "Prints one row per size: size p_rt p50_ms p99_ms max_ms (thesis Table 3; P_rt per eq. 1, "
      "the share of frames whose update took at most the frame period). Writes "
      "DIR/stats_<n>.json, DIR/sweep.csv, and with python3-matplotlib DIR/sizes.png (Figure 28), "
      "DIR/prt.png (P_rt versus size) and DIR/growth.png (frame time versus size, log-log). "
      "Each row is followed by the mean of each phase of the timed frames (phases_ms); with "
      "--fast, the largest size that ran at least 1x real time is printed at the end.");
  return [a]() -> int {
    std::vector<long long> sizes;
    try {
      sizes = parse_sizes(a->sizes);
    } catch (const std::exception& e) {
      std::cerr << "aerie sweep: " << e.what() << '\n';
      return kExitBadInput;
    }
    std::error_code ec;
    fs::create_directories(a->out, ec);
    std::ofstream csv(fs::path(a->out) / "sweep.csv");
    if (ec || !csv) {
      std::cerr << "aerie sweep: cannot write to " << a->out << '\n';
      return kExitBadInput;
    }
    if (!load_plugins(a->scenario)) return kExitBadInput;
    ScenarioOptions no_plugins = a->scenario;  // loaded once above
    no_plugins.plugins.clear();

    g_sweep_stop.store(false);
    std::signal(SIGINT, on_sweep_signal);
    std::signal(SIGTERM, on_sweep_signal);
    std::vector<SizeResult> results;
    std::cout << "size p_rt p50_ms p99_ms max_ms\n" << std::flush;
    csv << "size,players,frames,p_rt_percent,p50_ms,p99_ms,max_ms,mean_ms,late_frames,"
           "max_lag_ms,wall_s,speed_x\n";
    for (long long n : sizes) {
      if (g_sweep_stop.load()) break;
      ScenarioOptions o = no_plugins;
      o.defines.push_back(a->macro + "=" + std::to_string(n));
      const auto s = load_scenario_or_report(o);
      if (!s) return kExitBadInput;
      if (!std::binary_search(s->macros_read.begin(), s->macros_read.end(), a->macro)) {
        // Its runs would all be one scenario, labelled with sizes it never had.
        std::cerr << "aerie sweep: " << a->scenario.file << " never uses the macro '"
                  << edl::clip(a->macro) << "' that --size-macro names"
                  << edl::did_you_mean(a->macro, s->macros_read) << '\n';
        return kExitBadInput;
      }
      if (!initialize_or_report(*s, a->scenario.file, a->threads, a->bg_threads, a->seed)) {
        std::cerr << "aerie sweep: size " << n << " refused\n";
        return kExitBadInput;
      }
      core::Simulation& sim = s->sim();
      OutputFlags flags;
      flags.stats = (fs::path(a->out) / ("stats_" + std::to_string(n) + ".json")).string();
      if (a->summaries) {
        flags.summary = (fs::path(a->out) / ("summary_" + std::to_string(n) + ".json")).string();
      }
      add_output_handlers(*s->station, flags, false);
      enrol_dis_in_summary(*s->station, sim);  // as `aerie run` does
      core::RunOptions opt;
      opt.duration_s = a->duration_s;
      opt.realtime = !a->fast;
      opt.stop = &g_sweep_stop;
      try {
        start_handlers(*s);
      } catch (const core::BadInput& e) {
        std::cerr << "aerie sweep: " << e.what() << '\n';
        return kExitBadInput;
      }
      const RunOutcome out = run_with_handlers(*s, a->scenario.file, opt, a->seed);
      for (const std::string& e : out.errors) std::cerr << "aerie sweep: " << e << '\n';
      if (!out.errors.empty()) return kExitInternal;

      SizeResult r;
      r.size = n;
      r.stats = out.stats;
      r.players = sim.players().size();
      r.wall_s = out.result.wall_s;
      r.json = flags.stats;
      r.phases = sim.scheduler().phase_summary();
      char row[160];
      std::snprintf(row, sizeof row, "%lld %.2f%% %.3g %.3g %.3g\n", n, r.stats.p_rt_percent,
                    r.stats.p50_ms, r.stats.p99_ms, r.stats.max_ms);
      std::cout << row;
      // Where the time went at this size (the mean of the timed frames' phases).
      const std::string phases = core::phases_report(r.phases);
      if (!phases.empty()) std::cout << "  " << phases;
      std::cout << std::flush;
      csv << n << ',' << r.players << ',' << r.stats.frames << ',' << r.stats.p_rt_percent << ','
          << r.stats.p50_ms << ',' << r.stats.p99_ms << ',' << r.stats.max_ms << ','
          << r.stats.mean_ms << ',' << r.stats.late_frames << ',' << r.stats.max_lag_ms << ','
          << r.wall_s << ',' << speed_of(r) << '\n';
      results.push_back(r);
    }
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    csv.close();
    if (a->fast && !results.empty()) std::cout << real_time_report(results) << std::flush;
    if (a->plots && !results.empty()) {
      const fs::path tool = find_tool("plot_frames.py", "AERIE_PLOT_TOOL");
      if (tool.empty()) {
        std::cerr
            << "aerie sweep: tools/plot_frames.py not found (set AERIE_PLOT_TOOL); no plots\n";
      } else {
        std::string files;
        for (const SizeResult& r : results) files += " " + shell_quote(r.json.string());
        const std::string base = tool_command(tool, shell_quote(tool.string()));
        const fs::path out(a->out);
        const int rc1 = std::system(
            (base + " sizes" + files + " -o " + shell_quote((out / "sizes.png").string())).c_str());
        const int rc2 = std::system(
            (base + " prt" + files + " -o " + shell_quote((out / "prt.png").string())).c_str());
        const int rc3 = std::system(
            (base + " growth" + files + " -o " + shell_quote((out / "growth.png").string()))
                .c_str());
        if (rc1 != 0 || rc2 != 0 || rc3 != 0)
          std::cerr << "aerie sweep: plotting failed (python3-matplotlib?)\n";
      }
    }
    std::cout << "wrote " << (fs::path(a->out) / "sweep.csv").string() << '\n';
    return kExitOk;
  };
}

const CommandRegistration kSweep{"sweep", "Run a swarm scenario at several sizes (thesis Table 3)",
                                 add_sweep};

}  // namespace
}  // namespace aerie::app
