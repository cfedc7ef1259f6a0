// Time to load a 1,000-player scenario: read (preprocess, parse) and build the tree, and
// the two separately.
//
//   build/bin/bench_load
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/edl/reader.hpp"

namespace {

using namespace aerie;

// A generated scenario: the players live in an included file, as real scenarios do.
std::filesystem::path write_scenario(int players) {
  const auto dir = std::filesystem::temp_directory_path() / "aerie_bench_load";
  std::filesystem::create_directories(dir);
  {
    std::ofstream p(dir / "players.epp");
    for (int i = 1; i <= players; ++i) {
      p << "uav" << i << ": ( Player id: " << i << " type: \"Rascal110\" side: blue\n"
        << "  initXPos: ( Meters " << (i % 40) * 100 << " ) initYPos: ( Meters " << (i / 40) * 100
        << " )\n  initAlt: ( Feet " << 13700 + (i % 7) * 100 << " ) initHeading: ( Degrees "
        << (i * 37) % 360 << " ) initVelocity: ( Knots 50 ) )\n";
    }
  }
  std::ofstream m(dir / "main.edl");
  m << "( Station simulation: ( Simulation latitude: 39.0084648 longitude: -104.8887177\n"
    << "  players: {\n#include \"players.epp\"\n  } ) )\n";
  return dir / "main.edl";
}

// One read + build (and optionally initialize) of the scenario; false if it failed.
bool load_once(const std::filesystem::path& file, bool initialize) {
  edl::SourceManager sources;
  edl::Diagnostics diags;
  auto station = core::load_scenario(file, {}, sources, diags);
  if (!station || station->simulation()->players().size() != 1000) return false;
  if (initialize) station->simulation()->initialize(1);
  benchmark::DoNotOptimize(station.get());
  return true;
}

void BM_ReadAndBuild1000(benchmark::State& state) {
  const auto file = write_scenario(1000);
  for (auto _ : state) {
    if (!load_once(file, false)) {
      state.SkipWithError("load failed");
      return;
    }
  }
}

void BM_ReadOnly1000(benchmark::State& state) {
  const auto file = write_scenario(1000);
  for (auto _ : state) {
    edl::SourceManager sources;
    edl::Diagnostics diags;
    auto doc = edl::read_file(file, {}, sources, diags);
    benchmark::DoNotOptimize(doc);
  }
}

void BM_BuildOnly1000(benchmark::State& state) {
  const auto file = write_scenario(1000);
  edl::SourceManager sources;
  edl::Diagnostics diags;
  const auto doc = edl::read_file(file, {}, sources, diags);
  if (!doc) {
    state.SkipWithError("read failed");
    return;
  }
  for (auto _ : state) {
    edl::Diagnostics d;
    auto station = core::build_scenario(*doc, sources, d);
    benchmark::DoNotOptimize(station.get());
  }
}

void BM_LoadAndInitialize1000(benchmark::State& state) {
  const auto file = write_scenario(1000);
  for (auto _ : state) {
    if (!load_once(file, true)) {
      state.SkipWithError("load failed");
      return;
    }
  }
}

BENCHMARK(BM_ReadAndBuild1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadOnly1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildOnly1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadAndInitialize1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
