// Google Benchmark: pose-graph optimisation of the shipped sphere2500 (3D) and intel (2D) graphs
// from their files' vertices to convergence, and the g2o reading and writing around it, so that
// the whole-process time splits into I/O, residuals and Jacobians, and the linear solver.
#include <benchmark/benchmark.h>

#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/slam/graph_optimizer.hpp>
#include <string>

using namespace gaittrust;

namespace {

std::string data_file(const char* name) {
  return std::string(GAITTRUST_SOURCE_DIR "/tests/data/") + name;
}

void optimize_file(benchmark::State& state, const char* name) {
  const PoseGraph start = io::read_g2o_file(data_file(name));
  GraphOptimizationResult r;
  for (auto _ : state) {
    PoseGraph g = start;
    r = optimize_graph(g, {});
    benchmark::ClobberMemory();
  }
  // The last run's split (seconds) and result.
  state.counters["iterations"] = r.iterations;
  state.counters["chi2_final"] = r.chi2_final;
  state.counters["linear_solver_s"] = r.linear_solver_s;
  state.counters["residual_s"] = r.residual_s;
  state.counters["jacobian_s"] = r.jacobian_s;
  state.counters["solver_total_s"] = r.solver_total_s;
}

void read_and_write_file(benchmark::State& state, const char* name) {
  const std::string path = data_file(name);
  for (auto _ : state) {
    const PoseGraph g = io::read_g2o_file(path);
    benchmark::DoNotOptimize(io::format_g2o(g).size());
  }
}

}  // namespace

static void BM_OptimizeGraph_Sphere2500(benchmark::State& state) {
  optimize_file(state, "sphere2500.g2o");
}
BENCHMARK(BM_OptimizeGraph_Sphere2500)->Unit(benchmark::kMillisecond)->Iterations(3);

static void BM_OptimizeGraph_Intel(benchmark::State& state) {
  optimize_file(state, "intel.g2o");
}
BENCHMARK(BM_OptimizeGraph_Intel)->Unit(benchmark::kMillisecond);

static void BM_ReadWriteG2o_Sphere2500(benchmark::State& state) {
  read_and_write_file(state, "sphere2500.g2o");
}
BENCHMARK(BM_ReadWriteG2o_Sphere2500)->Unit(benchmark::kMillisecond);

static void BM_ReadWriteG2o_Intel(benchmark::State& state) {
  read_and_write_file(state, "intel.g2o");
}
BENCHMARK(BM_ReadWriteG2o_Intel)->Unit(benchmark::kMillisecond);
