// ns per uav_path evaluate / gradient / residuals for W = 30 on each bundled map, one thread.
// Run: build/tests/bin/uav_bench --benchmark_repetitions=5 --benchmark_min_time=0.2
// The points are 64 uniform draws from the bounds (what a swarm's first iterations evaluate),
// visited in turn so that no single path's branches are learnt by the predictor.
// BM_Evaluate/0, /1, /2 are the figure "UAV cost, W = 30, random points, ns/eval" for map1, map2,
// map3: one cost() per iteration, so the time column is ns per evaluation. BM_EvaluateManyWaypoints
// times W = 1000, 10 000 and 100 000 on map3, random and already sorted along the track (the
// merge sort's and the insertion sort's cases).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <vector>

#include "bundled_maps.hpp"
#include "cost.hpp"
#include "gradient.hpp"
#include "least_squares.hpp"
#include "model.hpp"
#include "scenario.hpp"
#include "workspace.hpp"

namespace {

using columba::uav::Model;

const Model& model(int map) {
  static const std::vector<Model> models = [] {
    std::vector<Model> all;
    for (const std::string& name : columba::uav::bundled_map_names()) {
      all.push_back(columba::uav::build_model(
          columba::uav::parse_scenario(columba::uav::bundled_map(name), name), 30));
    }
    return all;
  }();
  return models.at(static_cast<std::size_t>(map));
}

std::vector<std::vector<double>> points(const Model& m, int count = 64) {
  std::mt19937_64 engine(2024);
  std::uniform_real_distribution<double> u(0, m.track_length),
      v(-m.scenario.half_width, m.scenario.half_width);
  std::uniform_real_distribution<double> h(m.scenario.z_min, m.scenario.z_max);
  std::vector<std::vector<double>> all(
      static_cast<std::size_t>(count),
      std::vector<double>(static_cast<std::size_t>(m.dimension())));
  for (auto& x : all) {
    for (int i = 0; i < m.waypoints; ++i) {
      x[static_cast<std::size_t>(i)] = u(engine);
      x[static_cast<std::size_t>(m.waypoints + i)] = v(engine);
      x[static_cast<std::size_t>(2 * m.waypoints + i)] = h(engine);
    }
  }
  return all;
}

void label(benchmark::State& state, const Model& m) {
  state.SetLabel(m.scenario.name + ", W = 30, " + std::to_string(m.threat_count()) + " threats");
}

void BM_Evaluate(benchmark::State& state) {
  const Model& m = model(static_cast<int>(state.range(0)));
  const auto xs = points(m);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(columba::uav::cost(m, xs[i++ % xs.size()].data()));
  }
  label(state, m);
}

// W from the benchmark's first argument; the second, 1, lists the waypoints in increasing u.
void BM_EvaluateManyWaypoints(benchmark::State& state) {
  const Model m = columba::uav::build_model(
      columba::uav::parse_scenario(columba::uav::bundled_map("map3"), "map3"),
      static_cast<int>(state.range(0)));
  auto xs = points(m, 4);
  if (state.range(1) == 1) {
    for (auto& x : xs) std::sort(x.begin(), x.begin() + m.waypoints);
  }
  columba::uav::cost(m, xs[0].data());  // grows this thread's workspace before the clock runs
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(columba::uav::cost(m, xs[i++ % xs.size()].data()));
  }
  state.SetLabel("map3, W = " + std::to_string(m.waypoints) +
                 (state.range(1) == 1 ? ", sorted u" : ", random u"));
}

// evaluate() with a workspace allocated for every call, as a straightforward implementation would:
// what the thread_local workspace saves.
void BM_EvaluateFreshWorkspace(benchmark::State& state) {
  const Model& m = model(static_cast<int>(state.range(0)));
  const auto xs = points(m);
  std::size_t i = 0;
  for (auto _ : state) {
    columba::uav::Workspace ws;
    ws.fit(m);
    benchmark::DoNotOptimize(columba::uav::forward(m, xs[i++ % xs.size()].data(), ws, false).total);
  }
  label(state, m);
}

void BM_Gradient(benchmark::State& state) {
  const Model& m = model(static_cast<int>(state.range(0)));
  const auto xs = points(m);
  std::vector<double> gradient(static_cast<std::size_t>(m.dimension()));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        columba::uav::cost_and_gradient(m, xs[i++ % xs.size()].data(), gradient.data()));
    benchmark::ClobberMemory();
  }
  label(state, m);
}

void BM_ResidualsWithJacobian(benchmark::State& state) {
  const Model& m = model(static_cast<int>(state.range(0)));
  const auto xs = points(m);
  const auto rows = static_cast<std::size_t>(columba::uav::residual_count(m));
  std::vector<double> r(rows), jacobian(rows * static_cast<std::size_t>(m.dimension()));
  std::size_t i = 0;
  for (auto _ : state) {
    columba::uav::residuals(m, xs[i++ % xs.size()].data(), r.data(), jacobian.data());
    benchmark::ClobberMemory();
  }
  label(state, m);
}

// The terrain alone at the 6W + 7 check points of one path: the share of evaluate() spent in
// the trigonometric functions.
void BM_TerrainHeights(benchmark::State& state) {
  const Model& m = model(0);
  const auto xs = points(m);
  auto& ws = columba::uav::thread_workspace(m);
  columba::uav::forward(m, xs[0].data(), ws, false);
  const auto n = static_cast<std::size_t>(m.check_count());
  for (auto _ : state) {
    m.terrain->heights(n, ws.x.data(), ws.y.data(), ws.ground.data(), nullptr, nullptr);
    benchmark::ClobberMemory();
  }
}

// On a shared machine other processes inflate some repetitions: with --benchmark_repetitions,
// the median and the fastest repetition ("_min") are the figures that compare across runs.
void fastest_of_repetitions(benchmark::internal::Benchmark* b) {
  b->ComputeStatistics(
      "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

BENCHMARK(BM_TerrainHeights)->Apply(fastest_of_repetitions);
BENCHMARK(BM_Evaluate)->DenseRange(0, 2)->Apply(fastest_of_repetitions);
BENCHMARK(BM_EvaluateManyWaypoints)
    ->ArgsProduct({{1000, 10000, 100000}, {0, 1}})
    ->Unit(benchmark::kMicrosecond)
    ->Apply(fastest_of_repetitions);
BENCHMARK(BM_EvaluateFreshWorkspace)->DenseRange(0, 2)->Apply(fastest_of_repetitions);
BENCHMARK(BM_Gradient)->DenseRange(0, 2)->Apply(fastest_of_repetitions);
BENCHMARK(BM_ResidualsWithJacobian)
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMicrosecond)
    ->Apply(fastest_of_repetitions);

}  // namespace

BENCHMARK_MAIN();
