#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "aerie/experiment/experiment.hpp"

namespace aerie::experiment {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_metrics(const fs::path& dir, const PlannedRun& r, const std::string& body) {
  fs::create_directories(dir / r.folder);
  std::ofstream(metrics_path(dir, r)) << body;
}

Spec small_spec() {
  Spec s;
  s.scenario = "/abs/demo2.epp";
  s.defines = {"SWARM_SIZE=8"};
  s.factors = {parse_factor("W=1,2")};
  s.seeds = {1, 2, 3};
  s.duration_s = 30;
  return s;
}

TEST(Collect, WritesRunsAndAggregatesOfFinishedRunsOnly) {
  const fs::path dir = fs::path(testing::TempDir()) / "collect_test";
  fs::remove_all(dir);
  const Spec spec = small_spec();
  const std::vector<PlannedRun> runs = expand(spec.factors, spec.seeds);
  // W=1: seeds 1..3 with r = 10, 20, 60 (mean 30, sd 26.4575); W=2: seed 1 only, and its
  // converge time has no value.
  write_metrics(dir, runs[0], R"({"metrics": {"r": 10, "t": 5}})");
  write_metrics(dir, runs[1], R"({"metrics": {"r": 20, "t": null}})");
  write_metrics(dir, runs[2], R"({"metrics": {"r": 60, "t": 7}})");
  write_metrics(dir, runs[3], R"({"metrics": {"r": 1.5, "t": null}})");
  const Collected c = collect(spec, dir);
  EXPECT_EQ(c.done, 4U);
  EXPECT_EQ(c.missing, 2U);
  EXPECT_EQ(read(dir / "runs.csv"),
            "W,seed,r,t\n"
            "1,1,10,5\n"
            "1,2,20,\n"
            "1,3,60,7\n"
            "2,1,1.5,\n");
  // Hand calculation: W=1 r: mean 30, sd sqrt(700) = 26.45751311, half width
  // t(0.975, 2) * sd / sqrt(3) = 4.3027 * 26.45751311 / 1.732050808 = 65.72482814.
  // t (5, 7): mean 6, sd 1.414213562, half width 12.7062 * 1.414213562 / 1.414213562.
  EXPECT_EQ(read(dir / "summary.csv"),
            "W,metric,n,mean,sd,min,max,ci95_low,ci95_high\n"
            "1,r,3,30,26.45751311,10,60,-35.72482814,95.72482814\n"
            "1,t,2,6,1.414213562,5,7,-6.7062,18.7062\n"
            "2,r,1,1.5,0,1.5,1.5,1.5,1.5\n"
            "2,t,0,,,,,,\n");
}

TEST(Collect, NamesTheFileItCannotRead) {
  const fs::path dir = fs::path(testing::TempDir()) / "collect_bad";
  fs::remove_all(dir);
  const Spec spec = small_spec();
  const std::vector<PlannedRun> runs = expand(spec.factors, spec.seeds);
  write_metrics(dir, runs[4], R"({"metrics": {"r": "ten"}})");
  try {
    collect(spec, dir);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              metrics_path(dir, runs[4]).string() + ": metric 'r' is not a number");
  }
}

TEST(Spec, RoundTripsThroughJsonAndNamesAMissingField) {
  const Spec s = small_spec();
  const Spec back = Spec::from_json(s.to_json());
  EXPECT_EQ(back.to_json(), s.to_json());
  nlohmann::json j = s.to_json();
  j.erase("seeds");
  EXPECT_THROW(Spec::from_json(j), std::invalid_argument);
}

TEST(Spec, SummariesAreKeptOnlyWhenAskedForSoOlderExperimentsStillMatch) {
  Spec s = small_spec();
  EXPECT_FALSE(s.to_json().contains("summaries"));  // an experiment.json from before matches
  const PlannedRun r = expand(s.factors, s.seeds)[0];
  const auto plain = run_argv(s, r, "aerie", "/tmp/exp");
  EXPECT_EQ(std::count(plain.begin(), plain.end(), "--summary"), 0);
  s.summaries = true;  // the scenario has a DisNetIO
  EXPECT_TRUE(Spec::from_json(s.to_json()).summaries);
  const auto argv = run_argv(s, r, "aerie", "/tmp/exp");
  ASSERT_GE(argv.size(), 2U);
  EXPECT_EQ(argv[argv.size() - 2], "--summary");
  EXPECT_EQ(argv.back(), "/tmp/exp/runs/W=1/seed-1/summary.json");
}

TEST(Plan, LinesRunUnchangedInAShell) {
  const Spec s = small_spec();
  const PlannedRun r = expand(s.factors, s.seeds)[0];
  const auto argv = run_argv(s, r, "/opt/aerie's/aerie", "/tmp/exp");
  EXPECT_EQ(plan_line(argv, "/tmp/exp/" + r.folder),
            "mkdir -p '/tmp/exp/runs/W=1/seed-1' && '/opt/aerie'\\''s/aerie' 'run' "
            "'/abs/demo2.epp' '-D' 'SWARM_SIZE=8' '-D' 'W=1' '--seed' '1' '--duration' '30' "
            "'--fast' '--quiet' '--metrics' '/tmp/exp/runs/W=1/seed-1/metrics.json' > "
            "'/tmp/exp/runs/W=1/seed-1/log.txt' 2>&1");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
}

}  // namespace
}  // namespace aerie::experiment
