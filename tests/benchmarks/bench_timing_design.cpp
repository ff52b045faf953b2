// The Gait timing panel's cost per frame while a slider moves: the timing designer on the
// workbench's curve and trust table, the table, its summary and the plotted series
// (gui::TimingModel::compute, what one edit costs), beside the curve and trust table that the
// same edit recomputes. The panel computes it only when the document changed.
#include <benchmark/benchmark.h>

#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/trust/trust.hpp>

#include "gui/timing_model.hpp"

namespace {

using namespace gaittrust;

struct Inputs {
  Gait gait = *find_preset("sidewind");
  TrustRule rule;
  DeviationCurve curve;
  TrustTable table;
  explicit Inputs(int samples) {
    rule.kind = TrustRuleKind::threshold;
    rule.threshold_deg = 14.36;
    rule.samples = samples;
    curve = compute_curve(gait, samples);
    table = make_trust_table(curve, rule, gait.name);
  }
};

// range(0): samples per cycle; range(1): 0 designed at a base rate, 1 designed at an average
// rate (the base rate solved), 2 the dwell factor.
void BM_TimingModelCompute(benchmark::State& state) {
  const Inputs in(static_cast<int>(state.range(0)));
  TimingSettings s;
  s.mode = state.range(1) == 2 ? TimingMode::dwell : TimingMode::designed;
  s.rate = state.range(1) == 1 ? TimingRateKind::average : TimingRateKind::base;
  gui::TimingModel model;
  for (auto _ : state) {
    model.compute(in.gait.name, in.curve, in.table, s);
    benchmark::DoNotOptimize(model.table());
  }
  if (!model.table()) {
    state.SkipWithError(model.message().c_str());
  }
}
BENCHMARK(BM_TimingModelCompute)
    ->ArgsProduct({{1000, 10000}, {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond);

// For scale: the curve and the trust table, recomputed by the same edit.
void BM_CurveAndTrustTable(benchmark::State& state) {
  Inputs in(static_cast<int>(state.range(0)));
  CurveWorkspace ws;
  for (auto _ : state) {
    compute_curve(in.gait, in.rule.samples, ws, in.curve);
    in.table = make_trust_table(in.curve, in.rule, in.gait.name);
    benchmark::DoNotOptimize(in.table);
  }
}
BENCHMARK(BM_CurveAndTrustTable)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace
