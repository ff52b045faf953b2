// Google Benchmark: locomotion on MuJoCo (docs/physics.md, docs/performance.md): a 16-joint
// sidewind for 2 simulated seconds per iteration at dt 0.002 (1000 steps, contacts, servos,
// sampling at 100 Hz, metrics). The counter realtime_factor is simulated seconds per wall second
// of one core (the target is 20 or more).
#include <benchmark/benchmark.h>

#include <gaittrust/model/presets.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <numbers>

using namespace gaittrust;

static void run_preset(benchmark::State& state, const char* name, double friction_ratio) {
  const Gait g = *find_preset(name);
  const RobotChain chain = builtin_chain(g.robot);
  physics::JointDrive drive;
  drive.command = [g](double t, std::span<double> a) { g.joint_angles_rad(t, a); };
  drive.cycles = [](double t) { return t; };
  physics::LocomotionSettings s;
  s.duration_s = 2.0;
  s.friction_ratio = friction_ratio;
  s.max_joint_speed_rad_s = physics::kDefaultMaxJointSpeedRadS;
  s.max_joint_torque_nm = physics::kDefaultMaxJointTorqueNm;
  double simulated = 0.0;
  for (auto _ : state) {
    const physics::LocomotionRun run = physics::run_locomotion(chain, drive, s);
    benchmark::DoNotOptimize(run.metrics.distance_m_per_cycle);
    simulated += s.duration_s;
  }
  state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

static void BM_Locomotion_Sidewind_16joints_2s(benchmark::State& state) {
  run_preset(state, "sidewind", 1.0);
}
BENCHMARK(BM_Locomotion_Sidewind_16joints_2s)->Unit(benchmark::kMillisecond);

// Every module on the floor (flat lateral wave) and the anisotropic force of our own.
static void BM_Locomotion_LateralUndulation_Ratio5_16joints_2s(benchmark::State& state) {
  run_preset(state, "lateral_undulation", 5.0);
}
BENCHMARK(BM_Locomotion_LateralUndulation_Ratio5_16joints_2s)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
