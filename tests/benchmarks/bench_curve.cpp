// Google Benchmark: the deviation curve (the hot path of every slider drag and of the sweep),
// its growth with joints and samples, and the per-pose path used by the 3D view.
#include <benchmark/benchmark.h>

#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/pose.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/trust/trust.hpp>

using namespace gaittrust;

static void BM_Curve_16joints_1000samples(benchmark::State& state) {
  const Gait g = *find_preset("sidewind");
  CurveWorkspace ws;
  DeviationCurve c;
  for (auto _ : state) {
    compute_curve(g, 1000, ws, c);
    benchmark::DoNotOptimize(c.deviation_deg.data());
  }
}
BENCHMARK(BM_Curve_16joints_1000samples)->Unit(benchmark::kMicrosecond);

static void BM_Curve_DeviationOnly_16x1000(benchmark::State& state) {
  const Gait g = *find_preset("sidewind");
  CurveWorkspace ws;
  DeviationCurve c;
  for (auto _ : state) {
    compute_curve(g, 1000, ws, c, CurveParts::deviation_only);
    benchmark::DoNotOptimize(c.deviation_deg.data());
  }
}
BENCHMARK(BM_Curve_DeviationOnly_16x1000)->Unit(benchmark::kMicrosecond);

static void BM_Curve_Joints(benchmark::State& state) {
  Gait g = *find_preset("sidewind");
  g.robot.joints = static_cast<int>(state.range(0));
  CurveWorkspace ws;
  DeviationCurve c;
  for (auto _ : state) {
    compute_curve(g, 1000, ws, c);
    benchmark::DoNotOptimize(c.deviation_deg.data());
  }
  state.counters["us_per_joint"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * state.range(0),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Curve_Joints)
    ->Arg(4)
    ->Arg(8)
    ->Arg(16)
    ->Arg(32)
    ->Arg(64)
    ->Arg(128)
    ->Arg(256)
    ->Unit(benchmark::kMicrosecond);

static void BM_Curve_Samples(benchmark::State& state) {
  const Gait g = *find_preset("sidewind");
  CurveWorkspace ws;
  DeviationCurve c;
  for (auto _ : state) {
    compute_curve(g, static_cast<int>(state.range(0)), ws, c);
    benchmark::DoNotOptimize(c.deviation_deg.data());
  }
}
BENCHMARK(BM_Curve_Samples)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMicrosecond);

static void BM_Curve_FreshWorkspace(benchmark::State& state) {
  const Gait g = *find_preset("sidewind");
  for (auto _ : state) benchmark::DoNotOptimize(compute_curve(g, 1000).deviation_deg.data());
}
BENCHMARK(BM_Curve_FreshWorkspace)->Unit(benchmark::kMicrosecond);

static void BM_EvaluatePose_16joints(benchmark::State& state) {
  const Gait g = *find_preset("sidewind");
  double phase = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluate_pose(g, phase).deviation_deg);
    phase += 0.001;
  }
}
BENCHMARK(BM_EvaluatePose_16joints)->Unit(benchmark::kMicrosecond);

static void BM_TrustTable_Threshold(benchmark::State& state) {
  const auto curve = compute_curve(*find_preset("sidewind"), 1000);
  TrustRule rule;
  rule.threshold_deg = 14.36;
  for (auto _ : state)
    benchmark::DoNotOptimize(make_trust_table(curve, rule, "sidewind").intervals.size());
}
BENCHMARK(BM_TrustTable_Threshold)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
