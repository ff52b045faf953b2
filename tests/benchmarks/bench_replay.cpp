// Google Benchmark: the replay path at the sizes the replay issue names: association of 300k
// ground-truth poses with 100k estimates, the ATE of a 3k estimate against a 21k ground truth,
// reading a cubicle-sized g2o graph, gating it, and a whole replay of 20k poses.
#include <benchmark/benchmark.h>

#include <functional>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/slam/gating.hpp>
#include <gaittrust/slam/graph_gating.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <gaittrust/slam/replay.hpp>
#include <optional>

#include "synthetic_data.hpp"

using namespace gaittrust;

static void BM_Associate_300k_gt_100k_est(benchmark::State& state) {
  const Trajectory gt = bench_data::lissajous(300000, 100.0, 0.0);
  const Trajectory est = bench_data::lissajous(100000, 100.0 / 3.0, 0.004);
  for (auto _ : state) benchmark::DoNotOptimize(associate(est, gt).size());
}
BENCHMARK(BM_Associate_300k_gt_100k_est)->Unit(benchmark::kMillisecond);

static void BM_Ate_21k_gt_3k_est(benchmark::State& state) {
  const Trajectory gt = bench_data::lissajous(21000, 100.0, 0.0);
  const Trajectory est = bench_data::lissajous(3000, 100.0 / 7.0, 0.005, 0.02);
  for (auto _ : state)
    benchmark::DoNotOptimize(absolute_trajectory_error(est, gt, Alignment::se3).rmse_m);
}
BENCHMARK(BM_Ate_21k_gt_3k_est)->Unit(benchmark::kMillisecond);

static void BM_ParseG2o_CubicleSized(benchmark::State& state) {
  const std::string text = io::format_g2o(bench_data::cubicle_like_graph());
  for (auto _ : state) benchmark::DoNotOptimize(io::parse_g2o(text, "cubicle").edges.size());
  state.SetBytesProcessed(static_cast<long long>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseG2o_CubicleSized)->Unit(benchmark::kMillisecond);

static void BM_GateGraph_CubicleSized(benchmark::State& state) {
  const PoseGraph g = bench_data::cubicle_like_graph();
  TrustTable t;
  t.intervals = {{0.1, 0.3, 1.0}, {0.6, 0.8, 0.5}};
  const auto phase = gait_phase_source(2.0 * 3.14159265358979, 0.0);
  for (auto _ : state) benchmark::DoNotOptimize(gate_graph(g, {}, phase, t).graph.edges.size());
}
BENCHMARK(BM_GateGraph_CubicleSized)->Unit(benchmark::kMillisecond);

// 20k estimated poses against their ground truth, trusted in two fifths of the cycle.
struct Replay20k {
  Trajectory gt = bench_data::lissajous(20000, 30.0, 0.0);
  ReplaySource src;
  TrustTable table;
  std::function<std::optional<double>(double)> phase = gait_phase_source(3.14159265358979, 0.0);
  Replay20k() {
    src.trajectory = bench_data::lissajous(20000, 30.0, 0.0, 0.01, 3);
    table.intervals = {{0.1, 0.3, 1.0}, {0.6, 0.8, 1.0}};
  }
};

static void BM_Replay_20k_WithGroundTruth(benchmark::State& state) {
  const Replay20k d;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        run_replay(d.src, d.phase, d.table, &d.gt).filtered.poses.poses.size());
}
BENCHMARK(BM_Replay_20k_WithGroundTruth)->Unit(benchmark::kMillisecond);

// What the workbench does on each edit of the rule: the unfiltered side is reused.
static void BM_Regate_20k_WithGroundTruth(benchmark::State& state) {
  const Replay20k d;
  const Replay first = run_replay(d.src, d.phase, d.table, &d.gt);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        run_replay(d.src, d.phase, d.table, &d.gt, 0.02, &first).filtered.poses.poses.size());
  }
}
BENCHMARK(BM_Regate_20k_WithGroundTruth)->Unit(benchmark::kMillisecond);
