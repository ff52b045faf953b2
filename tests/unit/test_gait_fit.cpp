// `gait fit` (slam/gait_fit.hpp, conventions.md 20): logs synthesised from the presets (noise,
// period jitter, ramps in and out, a first-order servo with a speed limit) fit back to the gait;
// the fitted gait reproduces the steady window to the noise; against the command, a known servo's
// gain and lag come back; bad input exits 2 naming the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/slam/gait_fit.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/text/text_file.hpp>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "../support/run_program.hpp"

using namespace gaittrust;
using test_support::run;
using test_support::scratch;

namespace {

constexpr double kPi = std::numbers::pi;

struct SynthRun {
  double noise_rad = 0.01;
  double jitter = 0.02;  // the rate's random walk stays within +-2 %
  double ramp_s = 1.0;
  double rest_s = 1.0;
  double steady_s = 12.0;
  double servo_tau_s = 0.0;  // first-order lag; 0: the joints follow the command
  double servo_max_rad_s = std::numeric_limits<double>::infinity();
  double delay_s = 0.0;  // a pure delay on top, with a gain
  double gain = 1.0;
  unsigned seed = 1;
};

struct Logs {
  JointLog command, state;
};

JointLog empty_log(int joints, const char* source) {
  JointLog l;
  l.source = source;
  l.joints = joints;
  return l;
}

// 100 Hz from Unix time 1765000000: rest, ramp in, steady, ramp out, rest. The servo integrates
// in 1 ms steps: x' = clamp((u - x) / tau, +-max).
Logs synthesise(const Gait& g, const SynthRun& r) {
  const int n = g.robot.joints;
  Logs out{empty_log(n, "command.csv"), empty_log(n, "state.csv")};
  std::mt19937 rng(r.seed);
  std::normal_distribution<double> noise(0.0, 1.0), walk(0.0, 1.0);
  const double total = 2.0 * (r.rest_s + r.ramp_s) + r.steady_s;
  std::vector<double> u(static_cast<std::size_t>(n)), x(static_cast<std::size_t>(n), 0.0);
  std::vector<std::pair<double, std::vector<double>>> history;  // for the pure delay
  double phase = 0.0, rate = 1.0;
  const int sub = 10;
  const double dt = 0.01 / sub;
  for (int step = 0; step * 0.01 < total; ++step) {
    const double t = step * 0.01;
    for (int s = 0; s < sub; ++s) {
      const double ts = t + s * dt;
      const double env =
          std::clamp(std::min(ts - r.rest_s, total - r.rest_s - ts) / r.ramp_s, 0.0, 1.0);
      g.joint_angles_rad(phase - std::floor(phase), u);
      for (int j = 0; j < n; ++j) {
        u[j] *= env;
        if (r.servo_tau_s > 0.0) {
          const double v =
              std::clamp((u[j] - x[j]) / r.servo_tau_s, -r.servo_max_rad_s, r.servo_max_rad_s);
          x[j] += v * dt;
        } else {
          x[j] = u[j];
        }
      }
      if (s == 0) {
        history.push_back({ts, x});
        for (int j = 0; j < n; ++j) {
          out.command.angles_rad.push_back(u[j]);
        }
      }
      if (ts > r.rest_s + r.ramp_s) {
        rate = std::clamp(rate + r.jitter * 0.05 * walk(rng) / std::sqrt(sub), 1.0 - r.jitter,
                          1.0 + r.jitter);
      }
      phase += dt * g.cycles_per_s() * rate;
    }
    // The state: the servo's output `delay_s` ago, times the gain, plus noise.
    const auto& [th, xh] = history[static_cast<std::size_t>(std::max<long>(
        0,
        static_cast<long>(history.size()) - 1 - static_cast<long>(std::lround(r.delay_s / 0.01))))];
    (void)th;
    for (int j = 0; j < n; ++j) {
      out.state.angles_rad.push_back(r.gain * xh[j] + r.noise_rad * noise(rng));
    }
    for (JointLog* l : {&out.command, &out.state}) {
      l->time_s.push_back(1765000000.0 + t);
      l->line_of_row.push_back(l->time_s.size());
    }
  }
  return out;
}

// The fitted gait against the true one, up to the phase shift that matches them best: the
// largest joint-angle difference over a cycle (rad).
double motion_difference(const Gait& fit, const Gait& truth, double gain = 1.0) {
  const int n = truth.robot.joints;
  std::vector<double> a(static_cast<std::size_t>(n)), b(static_cast<std::size_t>(n));
  double best = 1e9;
  for (int s = 0; s < 720; ++s) {
    double worst = 0.0;
    for (int i = 0; i < 100 && worst < best; ++i) {
      fit.joint_angles_rad(i / 100.0, a);
      truth.joint_angles_rad(wrap_phase(i / 100.0 + s / 720.0), b);
      for (int j = 0; j < n; ++j) {
        worst = std::max(worst, std::fabs(a[j] - gain * b[j]));
      }
    }
    best = std::min(best, worst);
  }
  return best;
}

// The rms of the log's steady window against a gait with phase 0 at t0 (computed here, not by
// the fit): what the fitted gait reproduces.
double window_rms(const JointLog& log, const GaitFit& f) {
  std::vector<double> a(static_cast<std::size_t>(log.joints));
  double s = 0.0;
  std::size_t count = 0;
  for (std::size_t i = f.first_row; i <= f.last_row; ++i) {
    f.gait.joint_angles_rad(
        wrap_phase((log.time_s[i] - f.t0_s) * f.gait.temporal_freq_rad_s / (2.0 * kPi)), a);
    for (int j = 0; j < log.joints; ++j) {
      s += std::pow(log.row(i)[j] - a[j], 2);
      ++count;
    }
  }
  return std::sqrt(s / static_cast<double>(count));
}

// What a linear first-order servo of time constant tau makes of a gait in steady state: each
// wave scaled by its gain 1 / sqrt(1 + (k omega tau)^2) and delayed by atan(k omega tau); seen
// from the lateral wave's delay, the dorsal wave's phase shift changes by the difference.
Gait servo_gait(const Gait& g, double tau) {
  Gait out = g;
  double lag[2];
  Wave* waves[2] = {&out.lateral, &out.dorsal};
  for (int w = 0; w < 2; ++w) {
    const double kw = waves[w]->temporal_multiplier * g.temporal_freq_rad_s * tau;
    waves[w]->amplitude_rad /= std::sqrt(1.0 + kw * kw);
    waves[w]->amplitude_slope_rad /= std::sqrt(1.0 + kw * kw);
    lag[w] = std::atan(kw);
  }
  out.dorsal_phase_shift_rad +=
      -lag[1] + lag[0] * g.dorsal.temporal_multiplier / g.lateral.temporal_multiplier;
  return out;
}

RobotChain chain_of(const Gait& g) {
  return builtin_chain(g.robot);
}

std::string csv_of(const JointLog& l) {
  std::string out;
  for (std::size_t i = 0; i < l.rows(); ++i) {
    for (double v : l.row(i)) {
      out += io::format_number(v) + ",";
    }
    out += io::format_number(l.time_s[i]) + "\n";
  }
  return out;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = (scratch() / name).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace

// Tolerances, from the synthetic run through a 0.05 s first-order servo limited to 8 rad/s (noise
// 0.01 rad on 16 joints x ~1100 rows moves a parameter by well under 1e-3; the +-2 % random walk
// of the rate is what is left): the motion within 0.05 rad of the servo's steady response to the
// preset over the whole cycle (the phase wanders around the fit's constant rate), the rate within
// 2 % (the walk's average over the window is within its +-2 %).
TEST(GaitFit, LogsOfEveryPresetFitBackToThePreset) {
  for (const Gait& g : presets()) {
    SynthRun r;
    r.seed = static_cast<unsigned>(g.name.size());
    r.servo_tau_s = 0.05;
    r.servo_max_rad_s = 8.0;  // the servo moves at most 5.6 rad/s (slither's tail)
    const Logs logs = synthesise(g, r);
    const GaitFit f = fit_gait(logs.state, chain_of(g), {});
    EXPECT_LE(motion_difference(f.gait, servo_gait(g, 0.05)), 0.05) << g.name;
    // The fit is of the servo's motion, not the command's: slither's fast wave (k = 2) loses 15 %.
    if (g.name == "slither") {
      EXPECT_GT(motion_difference(f.gait, g), 0.05);
    }
    EXPECT_NEAR(f.gait.temporal_freq_rad_s / g.temporal_freq_rad_s, 1.0, 0.02) << g.name;
    for (const auto& [fitted, truth] :
         {std::pair{&f.gait.lateral, &g.lateral}, {&f.gait.dorsal, &g.dorsal}}) {
      if (truth->amplitude_rad != 0.0) {
        EXPECT_EQ(fitted->temporal_multiplier, truth->temporal_multiplier) << g.name;
      }
    }
    EXPECT_LE(f.residual_rad, f.start_residual_rad + 1e-12) << g.name;
    EXPECT_LT(f.residual_rad, 0.05) << g.name;
  }
}

TEST(GaitFit, SidewindsParametersComeBack) {
  const Gait g = *find_preset("sidewind");
  const Logs logs = synthesise(g, SynthRun{});
  const GaitFit f = fit_gait(logs.state, chain_of(g), {});
  for (const Wave* w : {&f.gait.lateral, &f.gait.dorsal}) {
    EXPECT_NEAR(w->amplitude_rad, 0.6, 0.02);
    EXPECT_NEAR(w->amplitude_slope_rad, 0.0, 0.003);
    EXPECT_NEAR(w->spatial_freq_rad, g.lateral.spatial_freq_rad, 0.005);
    EXPECT_NEAR(w->offset_rad, 0.0, 0.003);
  }
  EXPECT_NEAR(f.gait.dorsal_phase_shift_rad, 3.0 * kPi / 4.0, 0.02);
  // The window is inside the steady part (rest 1 s + ramp 1 s from 1765000000).
  EXPECT_GE(f.window_begin_s, 1765000002.0);
  EXPECT_LE(f.window_end_s, 1765000014.0);
}

// Without jitter, what is left after the fit is the noise (0.01 rad): the fitted gait reproduces
// the window, through a first-order servo (0.1 s) whose 8 rad/s limit the gait does not reach
// (it asks at most 4.1 rad/s of it).
TEST(GaitFit, TheFittedGaitReproducesTheWindowToTheNoise) {
  const Gait g = *find_preset("slither");
  SynthRun r;
  r.jitter = 0.0;
  r.servo_tau_s = 0.1;
  r.servo_max_rad_s = 8.0;
  const Logs logs = synthesise(g, r);
  const GaitFit f = fit_gait(logs.state, chain_of(g), {});
  EXPECT_NEAR(window_rms(logs.state, f), 0.01, 0.0015);
  EXPECT_NEAR(f.residual_rad, window_rms(logs.state, f), 1e-9);
  // Each wave is scaled by the servo's gain at its own frequency k omega.
  for (const Wave* w : {&f.gait.lateral, &f.gait.dorsal}) {
    const Wave& t = w == &f.gait.lateral ? g.lateral : g.dorsal;
    const double kw = t.temporal_multiplier * g.temporal_freq_rad_s * 0.1;
    EXPECT_NEAR(w->amplitude_rad, t.amplitude_rad / std::sqrt(1.0 + kw * kw), 0.005);
  }
}

// A servo of gain 0.8 and a delay of 0.15 s, and a first-order lag (tau 0.2 s): against the
// command, each joint's ratio and lag are the servo's (exact for the delay; for the lag the
// frequency response 1 / sqrt(1 + (w tau)^2) and atan(w tau) / w).
TEST(GaitFit, AmplitudeRatioAndLagAreTheServos) {
  const Gait g = *find_preset("rolling_helix");
  SynthRun r;
  r.jitter = 0.0;
  r.gain = 0.8;
  r.delay_s = 0.15;
  Logs logs = synthesise(g, r);
  GaitFit f = fit_gait(logs.state, chain_of(g), {});
  compare_with_command(f, logs.command, chain_of(g));
  for (const JointFit& j : f.joints) {
    ASSERT_TRUE(j.amplitude_ratio && j.lag_s);
    EXPECT_NEAR(*j.amplitude_ratio, 0.8, 0.01) << j.index;
    EXPECT_NEAR(*j.lag_s, 0.15, 0.002) << j.index;
  }
  r.gain = 1.0;
  r.delay_s = 0.0;
  r.servo_tau_s = 0.2;
  logs = synthesise(g, r);
  f = fit_gait(logs.state, chain_of(g), {});
  compare_with_command(f, logs.command, chain_of(g));
  const double w = g.temporal_freq_rad_s;
  for (const JointFit& j : f.joints) {
    EXPECT_NEAR(*j.amplitude_ratio, 1.0 / std::sqrt(1.0 + std::pow(w * 0.2, 2)), 0.01) << j.index;
    EXPECT_NEAR(*j.lag_s, std::atan(w * 0.2) / w, 0.003) << j.index;
  }
}

// A servo limited below the speed the gait asks for reaches less than its linear response; its
// output is at most a triangle wave of that slope, whose fundamental is (4 / pi) limit / omega.
TEST(GaitFit, ASpeedLimitLowersTheAmplitude) {
  const Gait g = *find_preset("lateral_undulation");
  SynthRun r;
  r.jitter = 0.0;
  r.servo_tau_s = 0.05;
  r.servo_max_rad_s = 2.0;  // A omega = 0.7 * 2 pi = 4.4 rad/s asked
  const Logs logs = synthesise(g, r);
  GaitFit f = fit_gait(logs.state, chain_of(g), {});
  compare_with_command(f, logs.command, chain_of(g));
  const double w = g.temporal_freq_rad_s;
  for (const JointFit& j : f.joints) {
    if (g.wave_of_joint(j.index) == WaveKind::lateral) {
      EXPECT_LT(*j.amplitude_ratio, 1.0 / std::sqrt(1.0 + std::pow(w * 0.05, 2)) - 0.1);
      EXPECT_LE(j.amplitude_rad, 4.0 / kPi * 2.0 / w + 0.005);
    }
  }
}

TEST(GaitFit, CommandLogsJointCountMustMatch) {
  const Gait g = *find_preset("sidewind");
  const Logs logs = synthesise(g, SynthRun{});
  GaitFit f = fit_gait(logs.state, chain_of(g), {});
  Gait other = g;
  other.robot.joints = 12;
  const Logs fewer = synthesise(other, SynthRun{});
  try {
    compare_with_command(f, fewer.command, chain_of(g));
    FAIL() << "a 12-joint command log was taken against 16 joints";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("command.csv"), std::string::npos) << e.what();
  }
}

TEST(GaitFit, CliWritesTheGaitTheReportAndTheTable) {
  const Gait g = *find_preset("sidewind");
  SynthRun r;
  r.servo_tau_s = 0.1;
  const Logs logs = synthesise(g, r);
  const std::string state = write("fit_state.csv", csv_of(logs.state));
  const std::string command = write("fit_command.csv", csv_of(logs.command));
  const std::string out = (scratch() / "fit.gait.json").string();
  const std::string report = (scratch() / "fit.report.json").string();
  std::filesystem::remove(out);
  const auto res = run("gait fit --joint-log '" + state + "' --against '" + command + "' --out '" +
                       out + "' --report '" + report + "'");
  ASSERT_EQ(res.code, 0) << res.err;
  EXPECT_NE(res.out.find("amplitude_ratio"), std::string::npos) << res.out;
  const Gait fitted = io::read_gait_file(out);
  EXPECT_EQ(fitted.robot.joints, 16);
  const auto doc = nlohmann::json::parse(io::read_text_file(report));
  EXPECT_EQ(doc["joints"].size(), 16u);
  EXPECT_EQ(doc["window_s"].size(), 2u);
  const double w = g.temporal_freq_rad_s;
  EXPECT_NEAR(doc["joints"][3]["amplitude_ratio"].get<double>(),
              1.0 / std::sqrt(1.0 + std::pow(w * 0.1, 2)), 0.02);
  EXPECT_NEAR(doc["joints"][3]["lag_s"].get<double>(), std::atan(w * 0.1) / w, 0.005);
  // The fitted gait file, phase 0 at t0_s, reproduces the window (jitter left: 0.05 rad).
  GaitFit again;
  again.gait = fitted;
  again.t0_s = doc["t0_s"].get<double>();
  again.first_row = 300;
  again.last_row = 1200;
  EXPECT_LT(window_rms(logs.state, again), 0.05);
}

TEST(GaitFit, BadInputExitsTwoNamingTheFileAndWritesNothing) {
  const Gait g = *find_preset("sidewind");
  SynthRun r;
  r.steady_s = 1.0;  // under 2 cycles of 2 s
  const std::string shortlog = write("fit_short.csv", csv_of(synthesise(g, r).state));
  const std::string out = (scratch() / "fit_bad.gait.json").string();
  std::filesystem::remove(out);
  auto res = run("gait fit --joint-log '" + shortlog + "' --out '" + out + "'");
  EXPECT_EQ(res.code, 2);
  EXPECT_NE(res.err.find("fit_short.csv"), std::string::npos) << res.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  Gait other = g;
  other.robot.joints = 12;
  const std::string state = write("fit_state16.csv", csv_of(synthesise(g, SynthRun{}).state));
  const std::string cmd12 = write("fit_cmd12.csv", csv_of(synthesise(other, SynthRun{}).command));
  res = run("gait fit --joint-log '" + state + "' --against '" + cmd12 + "' --out '" + out + "'");
  EXPECT_EQ(res.code, 2);
  EXPECT_NE(res.err.find("fit_cmd12.csv"), std::string::npos) << res.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  const std::string like12 = (scratch() / "like12.gait.json").string();
  io::write_gait_file(like12, other);
  res = run("gait fit --joint-log '" + state + "' --like '" + like12 + "' --out '" + out + "'");
  EXPECT_EQ(res.code, 2);
  EXPECT_NE(res.err.find("fit_state16.csv"), std::string::npos) << res.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  res = run("gait fit --out '" + out + "'");
  EXPECT_EQ(res.code, 2);
}
