// Google Benchmark: the curve of a gait on a RobotChain (a URDF robot's path, conventions.md 18:
// the vectorised chain kernel, and the sample-by-sample path) against the built-in kernel's
// BM_Curve_16joints_1000samples (bench_curve.cpp), on the same 16-joint, 1000-sample sidewind.
#include <benchmark/benchmark.h>

#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <memory>

using namespace gaittrust;

static void BM_ChainCurve_16joints_1000samples(benchmark::State& state) {
  const Gait g = *find_preset("sidewind");
  const auto robot = std::make_shared<const RobotChain>(builtin_chain(g.robot));
  DeviationCurve c;
  for (auto _ : state) {
    compute_curve(g, robot, 1000, c);
    benchmark::DoNotOptimize(c.deviation_deg.data());
  }
}
BENCHMARK(BM_ChainCurve_16joints_1000samples)->Unit(benchmark::kMicrosecond);

static void BM_ChainCurve_DeviationOnly_16x1000(benchmark::State& state) {
  const Gait g = *find_preset("sidewind");
  const auto robot = std::make_shared<const RobotChain>(builtin_chain(g.robot));
  DeviationCurve c;
  for (auto _ : state) {
    compute_curve(g, robot, 1000, c, CurveParts::deviation_only);
    benchmark::DoNotOptimize(c.deviation_deg.data());
  }
}
BENCHMARK(BM_ChainCurve_DeviationOnly_16x1000)->Unit(benchmark::kMicrosecond);

// The sample-by-sample path (Eigen forward kinematics and solver per sample), which a chain takes
// when the kernel does not apply (a moved head frame, a camera on another link).
static void BM_ChainCurve_SampleBySample_16x1000(benchmark::State& state) {
  const Gait g = *find_preset("sidewind");
  RobotChain chain = builtin_chain(g.robot);
  chain.root_pose.translation().x() = 1.0;
  const auto robot = std::make_shared<const RobotChain>(chain);
  DeviationCurve c;
  for (auto _ : state) {
    compute_curve(g, robot, 1000, c);
    benchmark::DoNotOptimize(c.deviation_deg.data());
  }
}
BENCHMARK(BM_ChainCurve_SampleBySample_16x1000)->Unit(benchmark::kMicrosecond);
