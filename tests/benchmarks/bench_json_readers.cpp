// Reading large JSON documents (issue 20 §4.2): arrays of objects at the sizes that took 20 s
// and more when parse() ran with a callback (quadratic in the array's length). Each size also
// runs at a tenth and a half, so the time per element shows whether the reader is linear.
#include <benchmark/benchmark.h>

#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/timing/timing_table.hpp>
#include <gaittrust/trust/trust.hpp>
#include <string>

namespace {

// A gait with `n` empty objects in an "x-" key.
std::string gait_with_objects(std::size_t n) {
  std::string text = gaittrust::io::format_gait(*gaittrust::find_preset("sidewind"));
  std::string objects = "\"x-objects\": [";
  for (std::size_t i = 0; i < n; ++i) {
    objects += i ? ",{}" : "{}";
  }
  objects += "],";
  text.insert(text.find('{') + 1, objects);
  return text;
}

gaittrust::TrustTable trust_with_intervals(std::size_t n) {
  gaittrust::TrustTable t;
  t.gait = "bench";
  for (std::size_t i = 0; i < n; ++i) {
    const double begin = static_cast<double>(i) / static_cast<double>(n);
    t.intervals.push_back({begin, begin + 0.5 / static_cast<double>(n), 1.0});
  }
  return t;
}

gaittrust::TimingTable timing_with_knots(std::size_t n) {
  gaittrust::TimingTable t;
  t.gait = "bench";
  t.base_cycles_per_s = 1.0;
  t.max_speed_deg_s = 100.0;
  t.knot_phase.clear();
  t.knot_time_s.clear();
  for (std::size_t i = 0; i <= n; ++i) {
    t.knot_phase.push_back(static_cast<double>(i) / static_cast<double>(n));
    t.knot_time_s.push_back(static_cast<double>(i) / static_cast<double>(n));
  }
  t.cycle_time_s = 1.0;
  return t;
}

void BM_ReadGaitWithObjectsInAUserKey(benchmark::State& state) {
  const std::string text = gait_with_objects(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(gaittrust::io::parse_gait(text, "bench.gait.json"));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ReadGaitWithObjectsInAUserKey)
    ->Arg(30000)
    ->Arg(150000)
    ->Arg(300000)
    ->Unit(benchmark::kMillisecond);

void BM_ReadTrustJson(benchmark::State& state) {
  const std::string text =
      gaittrust::io::format_trust(trust_with_intervals(static_cast<std::size_t>(state.range(0))),
                                  gaittrust::io::TrustFileFormat::json);
  for (auto _ : state) {
    benchmark::DoNotOptimize(gaittrust::io::parse_trust(text, "bench.trust.json"));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ReadTrustJson)->Arg(30000)->Arg(150000)->Arg(300000)->Unit(benchmark::kMillisecond);

void BM_ReadTimingJson(benchmark::State& state) {
  const std::string text =
      gaittrust::io::format_timing(timing_with_knots(static_cast<std::size_t>(state.range(0))),
                                   gaittrust::io::TimingFileFormat::json);
  for (auto _ : state) {
    benchmark::DoNotOptimize(gaittrust::io::parse_timing(text, "bench.timing.json"));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ReadTimingJson)->Arg(100000)->Arg(500000)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace
