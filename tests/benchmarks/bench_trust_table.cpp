// Looking up G in a step table with many intervals (gating n poses by m intervals).
#include <benchmark/benchmark.h>

#include <gaittrust/trust/trust.hpp>

namespace {

gaittrust::TrustTable many_intervals(std::size_t m) {
  gaittrust::TrustTable t;
  for (std::size_t i = 0; i < m; ++i) {
    const double begin = static_cast<double>(i) / static_cast<double>(m);
    t.intervals.push_back({begin, begin + 0.5 / static_cast<double>(m), 1.0});
  }
  return t;
}

// 200 000 lookups in a table of range(0) intervals.
void BM_TrustTableEvaluate(benchmark::State& state) {
  const auto table = many_intervals(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    double sum = 0.0;
    for (int i = 0; i < 200000; ++i) {
      sum += table.evaluate(static_cast<double>(i) * 0.618034);
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_TrustTableEvaluate)->Arg(1000)->Arg(50000)->Arg(200000)->Unit(benchmark::kMillisecond);

}  // namespace
