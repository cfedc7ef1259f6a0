// `aerie experiment`: a scenario over a grid of macro values and seeds, each run an `aerie run
// --fast --metrics` process of its own, N at a time; then runs.csv, summary.csv and plots
// (src/aerie/experiment, docs/experiments.md). `--plan FILE` writes the runs as shell lines for
// GNU parallel or a Slurm array instead; `--collect DIR` aggregates what has finished.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "aerie/disnet/dis_net_io.hpp"
#include "aerie/experiment/experiment.hpp"
#include "command.hpp"
#include "number_options.hpp"
#include "scenario_options.hpp"
#include "tool_path.hpp"

extern char** environ;

namespace aerie::app {
namespace {

namespace fs = std::filesystem;
namespace ex = aerie::experiment;

std::atomic<bool> g_experiment_stop{false};
void on_experiment_stop(int /*sig*/) {
  g_experiment_stop.store(true);
}

struct ExperimentArgs {
  ScenarioOptions scenario;
  std::vector<std::string> vary;
  std::string seeds = "1";
  double duration_s = 60.0;
  unsigned jobs = 0;
  std::string out = "experiment";
  std::string plan;
  std::string collect;
  std::vector<std::string> metric_types;
  bool plots = true;
};

fs::path absolute_path(const std::string& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  return ec ? fs::path(p) : a.lexically_normal();
}

std::string self_path() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("aerie") : exe.string();
}

std::string format_duration(double s) {
  const long long total = std::llround(s);
  char buf[32];
  if (total >= 3600) {
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", total / 3600, total / 60 % 60);
  } else if (total >= 60) {
    std::snprintf(buf, sizeof buf, "%lldm%02llds", total / 60, total % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%llds", total);
  }
  return buf;
}

// Writes DIR/experiment.json, or checks that the one there asks for the same experiment (a
// resume). Returns false, having said why, when DIR holds another experiment.
bool record_spec(const ex::Spec& spec, const fs::path& dir) {
  const fs::path file = dir / "experiment.json";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    std::cerr << "aerie experiment: cannot create " << dir.string() << ": " << ec.message() << '\n';
    return false;
  }
  if (fs::exists(file, ec)) {
    std::ifstream in(file);
    nlohmann::json old;
    try {
      old = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      std::cerr << "aerie experiment: " << file.string() << ": not JSON (" << e.what() << ")\n";
      return false;
    }
    if (old != spec.to_json()) {
      std::cerr << "aerie experiment: " << dir.string()
                << " holds another experiment (experiment.json differs): choose another --out, "
                   "or remove the folder\n";
      return false;
    }
    return true;
  }
  std::ofstream out(file);
  out << spec.to_json().dump(2) << '\n';
  out.flush();
  if (!out) {
    std::cerr << "aerie experiment: cannot write " << file.string() << '\n';
    return false;
  }
  return true;
}

// Starts one run with its output in the run folder's log.txt; returns its pid, or -1.
pid_t spawn_run(const std::vector<std::string>& argv, const fs::path& run_dir) {
  std::error_code ec;
  fs::create_directories(run_dir, ec);
  if (ec) return -1;
  const std::string log = (run_dir / "log.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, STDIN_FILENO);
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

struct RunnerResult {
  std::size_t finished = 0;
  std::size_t failed = 0;
  bool interrupted = false;
};

// Runs `todo` `jobs` at a time, printing a progress line as each ends.
RunnerResult run_all(const ex::Spec& spec, const std::vector<const ex::PlannedRun*>& todo,
                     const fs::path& dir, unsigned jobs, std::size_t already_done,
                     std::size_t total) {
  using Clock = std::chrono::steady_clock;
  const std::string aerie = self_path();
  RunnerResult r;
  std::map<pid_t, const ex::PlannedRun*> running;
  std::size_t next = 0;
  const auto start = Clock::now();
  auto progress = [&] {
    const std::size_t done = already_done + r.finished + r.failed;
    const std::size_t left = total - done - running.size();
    std::cerr << "experiment: " << done << "/" << total << " done, " << running.size()
              << " running, " << left << " left";
    const std::size_t ended = r.finished + r.failed;
    if (ended > 0 && done < total) {
      // Wall time per ended run so far (the jobs in parallel included), times what remains.
      const double per_run =
          std::chrono::duration<double>(Clock::now() - start).count() / static_cast<double>(ended);
      const double to_go = per_run * static_cast<double>(left + running.size());
      std::cerr << ", about " << format_duration(to_go) << " to go";
    }
    std::cerr << '\n';
  };
  while (next < todo.size() || !running.empty()) {
    while (!g_experiment_stop.load() && next < todo.size() && running.size() < jobs) {
      const ex::PlannedRun* run = todo[next++];
      const pid_t pid = spawn_run(ex::run_argv(spec, *run, aerie, dir), dir / run->folder);
      if (pid < 0) {
        std::cerr << "experiment: cannot start " << run->folder << '\n';
        ++r.failed;
        continue;
      }
      running.emplace(pid, run);
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) {
        if (g_experiment_stop.load()) {
          // Interrupted runs write no metrics: a resume runs them again.
          for (const auto& [p, run] : running) kill(p, SIGTERM);
        }
        continue;
      }
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const ex::PlannedRun* run = it->second;
    running.erase(it);
    // Finished means what a resume reads: the run's metrics file is there (a run stopped by
    // Ctrl-C after writing it still counts; one that exits 0 without it does not).
    if (ex::run_done(dir, *run)) {
      ++r.finished;
    } else if (!g_experiment_stop.load()) {
      ++r.failed;
      std::cerr << "experiment: run " << run->folder << " failed ("
                << (WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status))
                                      : "signal " + std::to_string(WTERMSIG(status)))
                << "); see " << (dir / run->folder / "log.txt").string() << '\n';
    }
    progress();
  }
  r.interrupted = g_experiment_stop.load();
  return r;
}

void draw_plots(const fs::path& dir) {
  const fs::path tool = find_tool("plot_experiment.py", "AERIE_EXPERIMENT_PLOT_TOOL");
  if (tool.empty()) {
    std::cerr << "aerie experiment: tools/plot_experiment.py not found (set "
                 "AERIE_EXPERIMENT_PLOT_TOOL); no plots\n";
    return;
  }
  const std::string cmd =
      tool_command(tool, ex::shell_quote(tool.string())) + " " + ex::shell_quote(dir.string());
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "aerie experiment: plotting failed (python3-matplotlib?)\n";
  }
}

// Aggregates and reports; 0, or 1 when a metrics file could not be read.
int collect_and_report(const ex::Spec& spec, const fs::path& dir, bool plots) {
  ex::Collected c;
  try {
    c = ex::collect(spec, dir);
  } catch (const std::exception& e) {
    std::cerr << "aerie experiment: " << e.what() << '\n';
    return kExitInternal;
  }
  std::cout << "experiment: " << c.done << " runs collected, " << c.missing
            << " not finished; wrote " << (dir / "runs.csv").string() << " and "
            << (dir / "summary.csv").string() << '\n';
  if (plots && c.done > 0 && !spec.factors.empty()) draw_plots(dir);
  return kExitOk;
}

CommandRun add_experiment(CLI::App& sub) {
  auto a = std::make_shared<ExperimentArgs>();
  sub.add_option("file", a->scenario.file, "Scenario file (.edl or .epp)")->type_name("FILE");
  sub.add_option("-D,--define", a->scenario.defines,
                 "A macro of every run, NAME or NAME=VALUE (repeatable)")
      ->allow_extra_args(false)
      ->type_name("NAME[=VALUE]");
  sub.add_option("-I,--include-dir", a->scenario.include_dirs,
                 "Search DIR for #include files (repeatable)")
      ->allow_extra_args(false)
      ->type_name("DIR");
  add_plugin_option(sub, a->scenario);
  sub.add_option("--vary", a->vary,
                 "A macro and its values, NAME=V1,V2,...: every combination of every --vary is "
                 "run (repeatable)")
      ->allow_extra_args(false)
      ->type_name("NAME=V1,V2");
  sub.add_option("--seeds", a->seeds, "Seeds of each grid point: 1-20, 7, or 1,4,9-12 (default 1)")
      ->type_name("LIST");
  sub.add_option("--duration", a->duration_s, "Simulated seconds of each run (default 60)")
      ->check(finite_positive())
      ->type_name("S");
  sub.add_option("--jobs", a->jobs, "Runs at once (default: the number of cores)")
      ->check(CLI::Range(1U, 1024U))
      ->type_name("N");
  sub.add_option("--out", a->out, "Folder of the experiment (default experiment)")
      ->type_name("DIR");
  sub.add_option("--metric", a->metric_types,
                 "A user metric (RunMetric type, e.g. from --plugin) in every run (repeatable)")
      ->allow_extra_args(false)
      ->type_name("TYPE");
  sub.add_option("--plan", a->plan,
                 "Write the runs not yet finished as shell lines to FILE (for GNU parallel or a "
                 "Slurm array) instead of running them")
      ->type_name("FILE");
  sub.add_option("--collect", a->collect,
                 "Aggregate the finished runs of the experiment in DIR; no run is started")
      ->type_name("DIR");
  sub.add_flag("!--no-plots", a->plots, "Do not draw the plots");
  sub.footer(
      "Each run is `aerie run FILE -D NAME=V... --seed S --duration D --fast --metrics` in "
      "DIR/runs/<NAME=V+...>/seed-<S>/ (metrics.json, log.txt). A run's metrics.json exists only "
      "once it finished, so the same command again resumes an interrupted experiment. Then "
      "DIR/runs.csv (one row per run), DIR/summary.csv (per grid point and metric: n, mean, sd, "
      "min, max, 95% confidence interval of the mean) and, with python3-matplotlib, "
      "DIR/plots/. See docs/experiments.md.");
  return [a]() -> int {
    if (!a->collect.empty()) {
      const fs::path dir = absolute_path(a->collect);
      std::ifstream in(dir / "experiment.json");
      if (!in) {
        std::cerr << "aerie experiment: " << (dir / "experiment.json").string()
                  << ": cannot read (not an experiment folder?)\n";
        return kExitBadInput;
      }
      ex::Spec spec;
      try {
        spec = ex::Spec::from_json(nlohmann::json::parse(in));
      } catch (const std::exception& e) {
        std::cerr << "aerie experiment: " << (dir / "experiment.json").string() << ": " << e.what()
                  << '\n';
        return kExitBadInput;
      }
      return collect_and_report(spec, dir, a->plots);
    }
    if (a->scenario.file.empty()) {
      std::cerr << "aerie experiment: a scenario FILE is needed (or --collect DIR)\n";
      return kExitBadInput;
    }
    ex::Spec spec;
    std::vector<ex::PlannedRun> runs;
    try {
      for (const std::string& v : a->vary) spec.factors.push_back(ex::parse_factor(v));
      spec.seeds = ex::parse_seeds(a->seeds);
      runs = ex::expand(spec.factors, spec.seeds);
    } catch (const std::invalid_argument& e) {
      std::cerr << "aerie experiment: " << e.what() << '\n';
      return kExitBadInput;
    }
    // Read the scenario at every grid point before any run, so that a typo or a value the
    // scenario refuses fails here, once, naming the point.
    for (std::size_t i = 0; i < runs.size(); i += spec.seeds.size()) {
      ScenarioOptions point = a->scenario;
      for (const auto& [name, value] : runs[i].point) {
        std::string define = name;
        define += '=';
        define += value;
        point.defines.push_back(std::move(define));
      }
      const auto loaded = load_scenario_or_report(point);
      if (!loaded) {
        std::cerr << "aerie experiment: the scenario refuses grid point "
                  << runs[i].folder.substr(0, runs[i].folder.rfind('/')) << '\n';
        return kExitBadInput;
      }
      // A DisNetIO's figures are in the run summary only (as with `aerie run --summary`):
      // each run then writes its summary.json beside its metrics.
      for (const core::IoHandler* h : loaded->station->all_io_handlers()) {
        if (dynamic_cast<const disnet::DisNetIO*>(h) != nullptr) spec.summaries = true;
      }
    }
    spec.scenario = absolute_path(a->scenario.file).string();
    spec.defines = a->scenario.defines;
    for (const std::string& i : a->scenario.include_dirs) {
      spec.includes.push_back(absolute_path(i).string());
    }
    for (const std::string& p : a->scenario.plugins)
      spec.plugins.push_back(absolute_path(p).string());
    spec.metric_types = a->metric_types;
    spec.duration_s = a->duration_s;
    const fs::path dir = absolute_path(a->out);
    if (!record_spec(spec, dir)) return kExitBadInput;

    std::vector<const ex::PlannedRun*> todo;
    for (const ex::PlannedRun& r : runs) {
      if (!ex::run_done(dir, r)) todo.push_back(&r);
    }
    const std::size_t done = runs.size() - todo.size();
    if (!a->plan.empty()) {
      std::ofstream plan(a->plan);
      const std::string aerie = self_path();
      for (const ex::PlannedRun* r : todo) {
        plan << ex::plan_line(ex::run_argv(spec, *r, aerie, dir), dir / r->folder) << '\n';
      }
      plan.flush();
      if (!plan) {
        std::cerr << "aerie experiment: cannot write " << a->plan << '\n';
        return kExitInternal;
      }
      std::cout << "experiment: wrote " << todo.size() << " runs to " << a->plan << " (" << done
                << " of " << runs.size() << " already finished); then: aerie experiment --collect "
                << dir.string() << '\n';
      return kExitOk;
    }
    const unsigned jobs = a->jobs > 0 ? a->jobs : std::max(1U, std::thread::hardware_concurrency());
    std::cerr << "experiment: " << runs.size() << " runs (" << runs.size() / spec.seeds.size()
              << " grid points x " << spec.seeds.size() << " seeds), " << done
              << " already finished, " << jobs << " at a time, into " << dir.string() << '\n';
    g_experiment_stop.store(false);
    struct sigaction act {};
    act.sa_handler = on_experiment_stop;
    sigemptyset(&act.sa_mask);
    act.sa_flags = 0;  // no SA_RESTART: waitpid returns EINTR so the runs can be stopped
    sigaction(SIGINT, &act, nullptr);
    sigaction(SIGTERM, &act, nullptr);
    const RunnerResult r = run_all(spec, todo, dir, jobs, done, runs.size());
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (r.interrupted) {
      std::cerr << "experiment: interrupted; " << done + r.finished << " of " << runs.size()
                << " runs finished. The same command resumes.\n";
    }
    const int rc = collect_and_report(spec, dir, a->plots && !r.interrupted);
    if (r.interrupted || r.failed > 0) return kExitInternal;
    return rc;
  };
}

const CommandRegistration kExperiment{
    "experiment", "Run a scenario over a grid of macro values and seeds, with behaviour metrics",
    add_experiment};

}  // namespace
}  // namespace aerie::app
