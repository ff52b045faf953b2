// Servos from logs (issue 23 section 2, docs/physics.md "Servos from logs"): a model fitted on one
// gait's logs, synthesised from a known servo, predicts another gait's measured amplitude and lag;
// the fit finds the lab snake's servo; `locomote --servo` moves the simulated joints by it.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <gaittrust/error.hpp>
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <gaittrust/physics/servo_model.hpp>
#include <random>

namespace gaittrust::physics {
namespace {

// A gait's commands at 100 Hz for `seconds`, at the phase phase_at(t).
JointLog commands_at(const Gait& g, double seconds, const std::function<double(double)>& phase_at) {
  JointLog log;
  log.source = "commands";
  log.joints = g.robot.joints;
  std::vector<double> a(static_cast<std::size_t>(log.joints));
  for (int i = 0; i <= static_cast<int>(seconds * 100); ++i) {
    const double t = 0.01 * i;
    g.joint_angles_rad(phase_at(t), a);
    log.time_s.push_back(t);
    log.angles_rad.insert(log.angles_rad.end(), a.begin(), a.end());
  }
  return log;
}

// ... at a constant rate.
JointLog gait_commands(const Gait& g, double cycles_per_s, double seconds) {
  return commands_at(g, seconds, [cycles_per_s](double t) { return cycles_per_s * t; });
}

// What a servo `truth` makes of the commands, measured with noise (sigma 3 mrad).
JointLog measured(const JointLog& commands, const ServoModel& truth, unsigned seed) {
  JointLog states = commands;
  states.source = "states";
  states.angles_rad = servo_response(truth, commands, commands.time_s, commands.row(0));
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 0.003);
  for (double& v : states.angles_rad) {
    v += noise(random);
  }
  return states;
}

// Measured over commanded standard deviation of joint 4, and the lag (s) that best aligns them.
std::pair<double, double> amplitude_and_lag(const JointLog& commands, std::span<const double> y) {
  const std::size_t n = static_cast<std::size_t>(commands.joints), j = 4, rows = commands.rows();
  auto sd = [&](auto at) {
    double mean = 0.0, sq = 0.0;
    for (std::size_t i = rows / 2; i < rows; ++i) mean += at(i) / (rows - rows / 2);
    for (std::size_t i = rows / 2; i < rows; ++i)
      sq += std::pow(at(i) - mean, 2) / (rows - rows / 2);
    return std::sqrt(sq);
  };
  const double ratio = sd([&](std::size_t i) { return y[i * n + j]; }) /
                       sd([&](std::size_t i) { return commands.angles_rad[i * n + j]; });
  int best = 0;
  double best_dot = -1e300;
  for (int shift = 0; shift <= 100; ++shift) {
    double dot = 0.0;
    for (std::size_t i = rows / 2; i < rows; ++i) {
      dot += y[i * n + j] * commands.angles_rad[(i - shift) * n + j];
    }
    if (dot > best_dot) {
      best_dot = dot;
      best = shift;
    }
  }
  return {ratio, 0.01 * best};
}

TEST(ServoFit, AFitOnOneGaitPredictsAnothersAmplitudeAndLag) {
  const ServoModel truth{0.08, 0.15, 2.0};
  const Gait fit_gait = *find_preset("sidewind");  // peak 3.8 rad/s at 1 cycle/s: the limit acts
  const JointLog commands = gait_commands(fit_gait, 1.0, 8.0);
  const ServoFit fit = fit_servo(commands, measured(commands, truth, 1));
  EXPECT_NEAR(fit.model.delay_s, truth.delay_s, 0.02);
  EXPECT_NEAR(fit.model.time_constant_s, truth.time_constant_s, 0.2 * truth.time_constant_s);
  EXPECT_NEAR(fit.model.max_speed_rad_s, truth.max_speed_rad_s, 0.15 * truth.max_speed_rad_s);
  EXPECT_LT(fit.rms_rad, 0.005);  // the noise is 0.003
  EXPECT_GT(fit.ideal_rms_rad, 10.0 * fit.rms_rad);
  // Another gait: the lateral undulation at 0.8 cycle/s (peak 3.5 rad/s).
  const JointLog other = gait_commands(*find_preset("lateral_undulation"), 0.8, 8.0);
  const std::vector<double> real = servo_response(truth, other, other.time_s, other.row(0));
  const std::vector<double> predicted =
      servo_response(fit.model, other, other.time_s, other.row(0));
  const auto [real_ratio, real_lag] = amplitude_and_lag(other, real);
  const auto [ratio, lag] = amplitude_and_lag(other, predicted);
  EXPECT_LT(real_ratio, 0.9);  // the servo does lose amplitude there
  EXPECT_NEAR(ratio, real_ratio, 0.03);
  EXPECT_NEAR(lag, real_lag, 0.02);
  // Without the fit (the commands as the prediction) both are far off.
  EXPECT_GT(real_lag, 0.1);
}

TEST(ServoFit, TheLabSnakesLogsGiveItsServo) {
  // shared/data/robots/README.md: a first-order servo of 0.25 s limited to 2.5 rad/s.
  const std::string dir = GAITTRUST_SOURCE_DIR "/tests/data/robots/";
  const JointLog commands =
      io::read_joint_log(dir + "lab_snake_commands_sidewinding.csv", io::JointLogColumns{});
  const JointLog states =
      io::read_joint_log(dir + "lab_snake_states_sidewinding.csv", io::JointLogColumns{});
  const ServoFit fit = fit_servo(commands, states);
  EXPECT_NEAR(fit.model.time_constant_s, 0.25, 0.025) << fit.model.time_constant_s;
  EXPECT_NEAR(fit.model.max_speed_rad_s, 2.5, 0.6) << fit.model.max_speed_rad_s;
  EXPECT_LT(fit.model.delay_s, 0.02);
  EXPECT_LT(fit.rms_rad, 0.01);
  EXPECT_GT(fit.ideal_rms_rad, 0.25);
}

TEST(ServoFit, LocomoteWithAServoModelTracksAsTheModelSays) {
  const Gait g = *find_preset("sidewind");
  const ServoModel servo{0.0, 0.25, 2.5};
  JointDrive drive;
  drive.command = [g](double t, std::span<double> a) { g.joint_angles_rad(t, a); };
  drive.cycles = [](double t) { return t; };
  LocomotionSettings s;
  s.duration_s = 3.0;
  s.max_joint_torque_nm = kDefaultMaxJointTorqueNm;
  s.max_joint_speed_rad_s = servo.max_speed_rad_s;
  s.servo_time_constant_s = servo.time_constant_s;
  const LocomotionRun run = run_locomotion(builtin_chain(g.robot), drive, s);
  const JointLog commands = gait_commands(g, 1.0, 3.0);
  const std::vector<double> y = servo_response(servo, commands, commands.time_s, commands.row(0));
  double measured_sd = 0.0, predicted_sd = 0.0, commanded_sd = 0.0;
  for (int j = 0; j < commands.joints; ++j) {
    double m1 = 0, m2 = 0, p1 = 0, p2 = 0, c1 = 0, c2 = 0;
    int count = 0;
    for (std::size_t i = 100; i < commands.rows(); ++i, ++count) {
      const double m = run.measured_rad[i * 16 + j], p = y[i * 16 + j], c = commands.row(i)[j];
      m1 += m;
      m2 += m * m;
      p1 += p;
      p2 += p * p;
      c1 += c;
      c2 += c * c;
    }
    measured_sd += std::sqrt(m2 / count - m1 * m1 / count / count);
    predicted_sd += std::sqrt(p2 / count - p1 * p1 / count / count);
    commanded_sd += std::sqrt(c2 / count - c1 * c1 / count / count);
  }
  EXPECT_NEAR(run.metrics.amplitude_ratio, predicted_sd / commanded_sd, 0.05);
  EXPECT_NEAR(measured_sd / commanded_sd, predicted_sd / commanded_sd, 0.05);
  EXPECT_LT(run.metrics.amplitude_ratio, 0.7);
}

// One column of a log, as a log of one joint.
JointLog servo_fit_column(const JointLog& log, int j) {
  JointLog one;
  one.source = log.source;
  one.time_s = log.time_s;
  one.joints = 1;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    one.angles_rad.push_back(log.row(r)[static_cast<std::size_t>(j)]);
  }
  return one;
}

// The gait on a rising rate (0.5 to 1.5 cycles/s over `seconds`): each joint's command holds many
// frequencies, so delay, lag and limit can be told apart on one joint (on a single sinusoid a
// shorter lag with a lower limit and more delay looks the same).
JointLog chirp_commands(const Gait& g, double seconds) {
  return commands_at(g, seconds, [seconds](double t) { return 0.5 * t + 0.5 * t * t / seconds; });
}

// Logs synthesised from a different known servo per joint (4 models in turn over the 16 joints)
// come back joint by joint: each joint's delay and lag, its limit where it acts, and each joint's
// response to another gait predicted; the one model for all fits them worse.
TEST(ServoFit, PerJointFitRecoversEachJointsOwnServo) {
  const ServoModel truths[4] = {
      {0.02, 0.10, 2.0}, {0.14, 0.25, kNoLimit}, {0.06, 0.05, 1.5}, {0.20, 0.15, kNoLimit}};
  const Gait g = *find_preset("sidewind");
  const JointLog commands = chirp_commands(g, 8.0);
  JointLog states = commands;
  states.source = "states";
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.003);
  for (int j = 0; j < commands.joints; ++j) {
    const JointLog one = servo_fit_column(commands, j);
    const std::vector<double> y = servo_response(truths[j % 4], one, one.time_s, one.row(0));
    for (std::size_t r = 0; r < commands.rows(); ++r) {
      states.angles_rad[r * 16 + static_cast<std::size_t>(j)] = y[r] + noise(random);
    }
  }
  const std::vector<ServoFit> fits = fit_servo_per_joint(commands, states);
  ASSERT_EQ(fits.size(), 16u);
  const JointLog other = gait_commands(*find_preset("lateral_undulation"), 0.8, 6.0);
  double worst_rms = 0.0;
  for (int j = 0; j < 16; ++j) {
    const ServoModel& truth = truths[j % 4];
    const ServoModel& m = fits[static_cast<std::size_t>(j)].model;
    EXPECT_NEAR(m.delay_s, truth.delay_s, 0.02) << "joint " << j;
    EXPECT_NEAR(m.time_constant_s, truth.time_constant_s, 0.2 * truth.time_constant_s) << j;
    if (std::isfinite(truth.max_speed_rad_s)) {
      EXPECT_NEAR(m.max_speed_rad_s, truth.max_speed_rad_s, 0.15 * truth.max_speed_rad_s) << j;
    }
    worst_rms = std::max(worst_rms, fits[static_cast<std::size_t>(j)].rms_rad);
    // Another gait's response of this joint, predicted (a limit the response never reaches is
    // as good as none).
    const JointLog one = servo_fit_column(other, j);
    const std::vector<double> real = servo_response(truth, one, one.time_s, one.row(0));
    const std::vector<double> predicted = servo_response(m, one, one.time_s, one.row(0));
    double sq = 0.0;
    for (std::size_t r = 0; r < real.size(); ++r) {
      sq += (real[r] - predicted[r]) * (real[r] - predicted[r]);
    }
    EXPECT_LT(std::sqrt(sq / static_cast<double>(real.size())), 0.01) << j;
  }
  EXPECT_LT(worst_rms, 0.005);  // the noise is 0.003
  const ServoFit all = fit_servo(commands, states);
  EXPECT_GT(all.rms_rad, 3.0 * worst_rms);
  // servo.json keeps them; its reader gives them back.
  const ServoModels back =
      parse_servo_models(format_servo(all, "c.csv", "s.csv", fits), "servo.json");
  ASSERT_EQ(back.joints.size(), 16u);
  EXPECT_EQ(back.joints[5].delay_s, fits[5].model.delay_s);
  EXPECT_EQ(back.all.time_constant_s, all.model.time_constant_s);
  EXPECT_TRUE(parse_servo_models(format_servo(all, "c.csv", "s.csv"), "x").joints.empty());
}

// locomote drives each joint by its own model: a joint given a long lag tracks worse than the
// same run with every joint at the short one, the other joints unchanged.
TEST(ServoFit, LocomoteWithAModelPerJointDrivesEachJointByItsOwn) {
  const Gait g = *find_preset("sidewind");
  JointDrive drive;
  drive.command = [g](double t, std::span<double> a) { g.joint_angles_rad(t, a); };
  drive.cycles = [](double t) { return t; };
  LocomotionSettings s;
  s.duration_s = 3.0;
  s.max_joint_torque_nm = kDefaultMaxJointTorqueNm;
  s.max_joint_speed_rad_s = 3.0;
  s.joint_servo_delay_s.assign(16, 0.0);
  s.joint_servo_time_constant_s.assign(16, 0.02);
  s.joint_max_speed_rad_s.assign(16, 3.0);
  const LocomotionRun even = run_locomotion(builtin_chain(g.robot), drive, s);
  s.joint_servo_time_constant_s[6] = 0.4;
  s.joint_servo_delay_s[6] = 0.1;
  const LocomotionRun slow = run_locomotion(builtin_chain(g.robot), drive, s);
  const auto& a = even.metrics.joints;
  const auto& b = slow.metrics.joints;
  ASSERT_EQ(a.size(), 16u);
  EXPECT_GT(b[6].rms_rad, 2.0 * a[6].rms_rad);
  EXPECT_LT(b[6].amplitude_ratio, 0.9 * a[6].amplitude_ratio);
  EXPECT_NEAR(b[0].rms_rad, a[0].rms_rad, 0.3 * a[0].rms_rad + 0.005);
  // Not one per joint: refused.
  s.joint_servo_delay_s.resize(3);
  EXPECT_THROW(validate(s), InputError);
}

}  // namespace
}  // namespace gaittrust::physics
