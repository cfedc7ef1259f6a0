// Neighbour queries at swarm scale: building the per-frame index, short-range queries (the
// separation distance) and whole-field means (the Reynolds neighbour range), at 1,000, 5,000
// and 10,000 UAVs placed as demo2 places them (within 2 nm, 13,700-14,300 ft).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "aerie/flight/neighbour_index.hpp"
#include "aerie/flight/reynolds.hpp"

namespace {

using aerie::Vec3;
using namespace aerie::flight;

struct Field {
  std::vector<Vec3> pos, vel;
  std::vector<std::uint8_t> uav, side;
  explicit Field(std::size_t n) {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      const double r = 3704.0 * std::sqrt(u(rng));
      const double a = 6.283185307179586 * u(rng);
      pos.push_back({r * std::cos(a), r * std::sin(a), -4176.0 - 183.0 * u(rng)});
      vel.push_back({23.0 * std::cos(a), 23.0 * std::sin(a), 0.0});
      uav.push_back(1);
      side.push_back(0);
    }
  }
  NeighbourInput input() const { return {pos, vel, uav, side}; }
};

void BM_Build(benchmark::State& state) {
  const Field f(static_cast<std::size_t>(state.range(0)));
  NeighbourIndex index;
  for (auto _ : state) {
    index.build(f.input(), 1000.0);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// One query per UAV, as every agent of a frame would ask.
template <class Query>
void run_queries(benchmark::State& state, Query&& query) {
  const Field f(static_cast<std::size_t>(state.range(0)));
  NeighbourIndex index;
  index.build(f.input(), 1000.0);
  std::uint32_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(query(index, f, i));
    i = (i + 1) % static_cast<std::uint32_t>(f.pos.size());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ShortRangeCount(benchmark::State& state) {
  run_queries(state, [](const NeighbourIndex& index, const Field& f, std::uint32_t i) {
    std::uint32_t n = 0;
    index.for_each_within({f.pos[i], 1000.0, {}, i}, [&](const Neighbour&) { ++n; });
    return n;
  });
}

void BM_WholeFieldMeans(benchmark::State& state) {
  run_queries(state, [](const NeighbourIndex& index, const Field& f, std::uint32_t i) {
    return index.sums_within({f.pos[i], 10000.0, {}, i}).count;
  });
}

void BM_MidRangeMeans(benchmark::State& state) {
  run_queries(state, [](const NeighbourIndex& index, const Field& f, std::uint32_t i) {
    return index.sums_within({f.pos[i], 3000.0, {}, i}).count;
  });
}

void BM_ReynoldsAgent(benchmark::State& state) {
  run_queries(state, [](const NeighbourIndex& index, const Field&, std::uint32_t i) {
    return reynolds(index, i, ReynoldsParams{}).waypoint_ned_m.x;
  });
}

void BM_BruteForceWholeField(benchmark::State& state) {
  run_queries(state, [](const NeighbourIndex& index, const Field&, std::uint32_t i) {
    return reynolds_brute_force(index, i, ReynoldsParams{}).waypoint_ned_m.x;
  });
}

}  // namespace

BENCHMARK(BM_Build)->Arg(1000)->Arg(5000)->Arg(10000);
BENCHMARK(BM_ShortRangeCount)->Arg(1000)->Arg(5000)->Arg(10000);
BENCHMARK(BM_WholeFieldMeans)->Arg(1000)->Arg(5000)->Arg(10000);
BENCHMARK(BM_MidRangeMeans)->Arg(1000)->Arg(5000)->Arg(10000);
BENCHMARK(BM_ReynoldsAgent)->Arg(1000)->Arg(5000)->Arg(10000);
BENCHMARK(BM_BruteForceWholeField)->Arg(1000)->Arg(5000)->Arg(10000);
BENCHMARK_MAIN();
