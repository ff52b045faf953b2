// Joint logs (formats.md "Joint logs", conventions.md 19): the reader's rules, the period and the
// steady window on logs synthesised from gaits (noise, period jitter, ramps in and out), the
// folded curve against the model's, and `curve --joint-log` on the lab snake's logs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/slam/joint_log_curve.hpp>
#include <gaittrust/text/number_format.hpp>
#include <numbers>
#include <random>
#include <string>

#include "../support/run_program.hpp"

using namespace gaittrust;
using test_support::run;
using test_support::scratch;

namespace {

const std::string kRobotData = std::string(GAITTRUST_SOURCE_DIR) + "/tests/data/robots/";

struct Synth {
  double period_s = 1.5;
  double noise_rad = 0.0;
  double jitter = 0.0;  // relative period change, a slow random walk
  double ramp_s = 0.0;  // amplitude ramps in and out over this time
  double steady_s = 12.0;
  double rate_hz = 100.0;
  double start_s = 1765000000.0;  // Unix time, as real logs
  double phase0 = 0.0;            // the gait's phase at the start of the steady part
};

// A log of `gait`'s joint angles: at rest, ramped in, steady, ramped out; time last column.
std::string synth_log(const Gait& gait, const Synth& s, double* steady_begin_s = nullptr) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, s.noise_rad);
  std::normal_distribution<double> walk(0.0, 1.0);
  const double total = 0.5 + s.ramp_s + s.steady_s + s.ramp_s + 0.5;
  std::string out;
  std::vector<double> a(static_cast<std::size_t>(gait.robot.joints));
  double phase = s.phase0, rate_scale = 1.0;
  const double dt = 1.0 / s.rate_hz;
  for (double t = 0.0; t < total; t += dt) {
    double env = 1.0;
    if (t < 0.5 + s.ramp_s) {
      env = s.ramp_s > 0.0 ? std::clamp((t - 0.5) / s.ramp_s, 0.0, 1.0) : (t >= 0.5 ? 1.0 : 0.0);
    } else if (t > total - 0.5 - s.ramp_s) {
      env = s.ramp_s > 0.0 ? std::clamp((total - 0.5 - t) / s.ramp_s, 0.0, 1.0) : 0.0;
    }
    gait.joint_angles_rad(phase - std::floor(phase), a);
    for (double v : a) {
      out += io::format_number(env * v + (s.noise_rad > 0.0 ? noise(rng) : 0.0)) + ",";
    }
    out += io::format_number(s.start_s + t) + "\n";
    if (t >= 0.5 + s.ramp_s - 1e-9) {
      rate_scale =
          std::clamp(rate_scale + s.jitter * 0.05 * walk(rng), 1.0 - s.jitter, 1.0 + s.jitter);
      phase += dt / s.period_s * rate_scale;
    }
  }
  if (steady_begin_s) {
    *steady_begin_s = s.start_s + 0.5 + s.ramp_s;
  }
  return out;
}

JointLog parse(const std::string& text, const io::JointLogColumns& c = {}) {
  return io::parse_joint_log(text, "log.csv", c);
}

std::string log_error_of(const std::string& text, const io::JointLogColumns& c = {}) {
  try {
    parse(text, c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Gait sidewind() {
  return *find_preset("sidewind");
}

}  // namespace

TEST(JointLogFile, TheLabLogsTimeColumnIsFoundByContentAndTheJointsAreTheRest) {
  const JointLog log = io::read_joint_log(kRobotData + "lab_snake_states_sidewinding.csv", {});
  EXPECT_EQ(log.joints, 12);
  EXPECT_EQ(log.rows(), 1600u);
  EXPECT_NEAR(log.time_s.front(), 1765000000.12, 0.01);
  EXPECT_TRUE(log.joint_names.empty());
}

TEST(JointLogFile, AHeaderNamesTheTimeColumnAndJointsAreChosenByName) {
  const std::string text = "j0,time,j1\n0.1,0,0.2\n0.3,0.01,0.4\n0.5,0.02,0.6\n";
  const JointLog log = parse(text);
  EXPECT_EQ(log.joints, 2);
  EXPECT_EQ(log.joint_names, (std::vector<std::string>{"j0", "j1"}));
  io::JointLogColumns c;
  c.joint_names = {"j1", "j0"};
  const JointLog swapped = parse(text, c);
  EXPECT_DOUBLE_EQ(swapped.row(2)[0], 0.6);
  EXPECT_DOUBLE_EQ(swapped.row(2)[1], 0.5);
  c = {};
  c.time_column = "2";
  c.joint_columns = "3:3";
  EXPECT_EQ(parse(text, c).joints, 1);
}

TEST(JointLogFile, BadLogsAreErrorsNamingTheLine) {
  EXPECT_NE(log_error_of("0.1,0.2,0\n0.1,0.2\n0.1,0.2,0.02\n").find("line 2"), std::string::npos);
  EXPECT_NE(log_error_of("0.1,0.2,0\n0.1,abc,0.01\n").find("line 2, column 2"), std::string::npos);
  EXPECT_NE(log_error_of("0.1,0.2,0\n0.1,nan,0.01\n").find("expected a finite number"),
            std::string::npos);
  const std::string back = log_error_of("a,b,time\n0.1,0.2,0\n0.1,0.2,0.02\n0.1,0.2,0.01\n");
  EXPECT_NE(back.find("line 4"), std::string::npos) << back;
  EXPECT_NE(back.find("expected time to increase"), std::string::npos) << back;
  const std::string gap = log_error_of("a,b,time\n0.1,0.2,0\n0.1,0.2,1.5\n");
  EXPECT_NE(gap.find("gap of 1.5 s"), std::string::npos) << gap;
  EXPECT_NE(log_error_of("0.1,0.2,0\n").find("at least two rows"), std::string::npos);
  // Two increasing columns that could both be angles: the flag that decides is named.
  const std::string two = log_error_of("0.1,0.2,0.5\n0.2,0.3,0.4\n0.3,0.4,0.6\n");
  EXPECT_NE(two.find("--time-column"), std::string::npos) << two;
  // Degrees are not radians.
  EXPECT_NE(log_error_of("a,time\n45,0\n46,0.01\n").find("within +-4 pi"), std::string::npos);
  io::JointLogColumns c;
  c.joint_names = {"nope"};
  EXPECT_NE(log_error_of("a,time\n0.1,0\n0.2,0.01\n", c).find("'nope'"), std::string::npos);
}

TEST(JointLogCurve, AnExactLogOfAGaitFoldsToItsCurveAndPhaseZeroAlignsWithTheGait) {
  const Gait g = sidewind();
  Synth s;
  s.phase0 = 0.3;  // the log starts at the gait's phase 0.3
  double begin = 0.0;
  const JointLog log = parse(synth_log(g, s, &begin));
  const RobotChain chain = builtin_chain(g.robot);
  JointLogCurveOptions o;
  o.gait = &g;
  o.camera_mount = g.robot.camera_mount;
  o.bins = 100;
  const JointLogCurve c = compute_joint_log_curve(log, chain, o);
  EXPECT_NEAR(c.period_s, s.period_s, 0.005 * s.period_s);
  // Phase 0 of the log is the gait's: t0 lies 0.3 periods before the steady start (mod T).
  const double shift = std::fmod((begin - c.t0_s) / c.period_s + 10.0, 1.0);
  EXPECT_NEAR(std::min(std::fabs(shift - 0.3), 1.0 - std::fabs(shift - 0.3)), 0.0, 0.005);
  const DeviationCurve model = compute_curve(g, nullptr, 100);
  ASSERT_TRUE(c.curve.complete());
  for (int i = 0; i < 100; ++i) {
    EXPECT_NEAR(c.curve.bins[static_cast<std::size_t>(i)].deviation_deg, model.deviation_deg[i],
                0.6)
        << "bin " << i;
  }
}

TEST(JointLogCurve, RampsNoiseAndJitterAreLeftOutOfTheWindowAndThePeriodHolds) {
  const Gait g = sidewind();
  Synth s;
  s.noise_rad = 0.01;
  s.jitter = 0.02;
  s.ramp_s = 1.0;
  double begin = 0.0;
  const JointLog log = parse(synth_log(g, s, &begin));
  const JointLogCurve c = compute_joint_log_curve(log, builtin_chain(g.robot), {});
  EXPECT_NEAR(c.period_s, s.period_s, 0.03 * s.period_s);
  EXPECT_GE(c.window_begin_s, begin - 0.2);  // not inside the ramp in
  EXPECT_LE(c.window_end_s, begin + s.steady_s + 0.2);
  EXPECT_GT(c.window_end_s - c.window_begin_s, 0.7 * s.steady_s);  // most of the steady part
  EXPECT_EQ(c.series.size(), log.rows());
}

TEST(JointLogCurve, FewerThanTwoCyclesOrAWrongJointCountIsAnError) {
  const Gait g = sidewind();
  Synth s;
  s.steady_s = 2.0;
  const JointLog log = parse(synth_log(g, s));
  try {
    compute_joint_log_curve(log, builtin_chain(g.robot), {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 2 cycles"), std::string::npos) << e.what();
  }
  Robot twelve;
  twelve.joints = 12;
  EXPECT_THROW(compute_joint_log_curve(parse(synth_log(g, Synth{})), builtin_chain(twelve), {}),
               InputError);
}

TEST(JointLogCli, CommandsAndStatesOfTheLabSnakeGiveTwoCurvesThatTrustReads) {
  const auto dir = scratch() / "joint_log_cli";
  std::filesystem::create_directories(dir);
  const std::string urdf = "'" + kRobotData + "lab_snake.urdf'";
  for (const std::string which : {"commands", "states"}) {
    const std::string out = (dir / (which + ".curve.csv")).string();
    const std::string series = (dir / (which + ".series.csv")).string();
    const auto r =
        run("curve --joint-log '" + kRobotData + "lab_snake_" + which +
            "_sidewinding.csv' --robot " + urdf + " --out '" + out + "' --series '" + series + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("steady window"), std::string::npos) << r.err;
    const io::CurveCsv csv = io::read_curve_csv(out);
    EXPECT_TRUE(csv.recorded);
    const auto t = run("trust --curve '" + out + "' --threshold-deg 15");
    EXPECT_EQ(t.code, 0) << t.err;
    EXPECT_EQ(
        test_support::slurp(series).rfind("time_s,phase,deviation_deg,angular_speed_deg_s\n", 0),
        0u);
  }
  const auto bad = run("curve --joint-log '" + kRobotData + "lab_snake.urdf' --robot " + urdf);
  EXPECT_EQ(bad.code, 2) << bad.err;
  const auto count = run("curve --joint-log '" + kRobotData + "lab_snake_states_sidewinding.csv'" +
                         " --preset sidewind");
  EXPECT_EQ(count.code, 2);
  EXPECT_NE(count.err.find("expected 16 joint columns"), std::string::npos) << count.err;
}

TEST(JointLogCurve, AbsurdTimeStepsAreAnErrorNotAnOverflow) {
  // Steps of 1e-300 s: the resampling grid would have 1e300 rows (a float-to-integer overflow
  // before); a period of a microsecond is a unit mistake, said as such.
  const JointLog tiny =
      parse("0,0.1,0\n0,0.2,1e-300\n0.5,0.3,2e-300\n0.1,0.1,3e-300\n0.2,0.2,0.5\n0.1,0.3,1.0\n");
  Robot two;
  two.joints = 2;
  EXPECT_THROW(compute_joint_log_curve(tiny, builtin_chain(two), {}), InputError);
  // A period of 150 samples 10 ns apart: 1.5 us.
  JointLog fast;
  fast.source = "fast.csv";
  fast.joints = 2;
  for (int r = 0; r < 3000; ++r) {
    fast.time_s.push_back(r * 1e-8);
    fast.line_of_row.push_back(static_cast<std::size_t>(r + 1));
    fast.angles_rad.push_back(0.5 * std::sin(2.0 * std::numbers::pi * r / 150.0));
    fast.angles_rad.push_back(0.5 * std::cos(2.0 * std::numbers::pi * r / 150.0));
  }
  try {
    compute_joint_log_curve(fast, builtin_chain(two), {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a period between"), std::string::npos)
        << e.what();
  }
}

// Hostile cases found by a review of the first version (each failed on it).
TEST(JointLogCurve, ALongLogsPeriodIsItsWholeWindowsAverage) {
  // 15 minutes of an exact 1 s gait at 100 Hz: estimated on the middle minute only, the period
  // was 1.000078 s, 0.07 cycles of drift over the log, and the folded curve smeared.
  Gait g = sidewind();
  JointLog log;
  log.source = "long.csv";
  log.joints = g.robot.joints;
  std::vector<double> a(static_cast<std::size_t>(log.joints));
  for (int r = 0; r < 90000; ++r) {
    const double t = r * 0.01;
    log.time_s.push_back(t);
    log.line_of_row.push_back(static_cast<std::size_t>(r + 1));
    g.joint_angles_rad(t - std::floor(t), a);
    log.angles_rad.insert(log.angles_rad.end(), a.begin(), a.end());
  }
  const JointLogCurve c = compute_joint_log_curve(log, builtin_chain(g.robot), {});
  EXPECT_NEAR(c.period_s, 1.0, 1e-5);
  const DeviationCurve model = compute_curve(g, nullptr, 100);
  double worst = 0.0;
  for (const RecordedBin& b : c.curve.bins) {
    worst = std::max(worst, b.deviation_max_deg - b.deviation_min_deg);
  }
  EXPECT_LT(worst, 2.0);  // the cycles agree bin by bin
  EXPECT_NEAR(c.curve.as_curve().max_deviation_deg(), model.max_deviation_deg(), 1.0);
}

TEST(JointLogFile, HostileFirstRowsDuplicatesAndBackwardTimeNameTheLine) {
  // One bad cell in the first row is an error, not a header.
  EXPECT_NE(log_error_of("0.1,abc,0\n0.1,0.2,0.01\n0.1,0.2,0.02\n").find("line 1, column 2"),
            std::string::npos);
  // A headerless log whose Unix time goes back once: the time column is still found, and the
  // line named.
  const std::string back =
      log_error_of("0.1,0.2,1700000000\n0.1,0.2,1700000000.01\n0.1,0.2,1700000000.005\n");
  EXPECT_NE(back.find("line 3"), std::string::npos) << back;
  io::JointLogColumns c;
  c.joint_names = {"a", "a"};
  EXPECT_NE(log_error_of("a,b,time\n0.1,0.2,0\n0.1,0.2,0.01\n", c).find("twice"),
            std::string::npos);
  c.joint_names = {"a"};
  EXPECT_NE(log_error_of("a,a,time\n0.1,0.2,0\n0.1,0.2,0.01\n", c).find("got several"),
            std::string::npos);
}

TEST(JointLogCurve, StillJointsShortPeriodsAndAShortPhaseLogAreErrors) {
  Robot two;
  two.joints = 2;
  JointLog still;
  still.source = "still.csv";
  still.joints = 2;
  for (int r = 0; r < 2000; ++r) {
    still.time_s.push_back(r * 0.01);
    still.line_of_row.push_back(static_cast<std::size_t>(r + 1));
    still.angles_rad.insert(still.angles_rad.end(), {0.1, 0.2});
  }
  JointLogCurveOptions o;
  o.period_s = 1.5;
  EXPECT_THROW(compute_joint_log_curve(still, builtin_chain(two), o), InputError);
  const Gait g = sidewind();
  const JointLog log = parse(synth_log(g, Synth{}));
  o.period_s = 0.025;  // 2.5 samples at 100 Hz
  try {
    compute_joint_log_curve(log, builtin_chain(g.robot), o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 4 samples"), std::string::npos) << e.what();
  }
  PhaseLog short_log;  // covers half a cycle of the window
  short_log.append(log.time_s[700], 0.0);
  short_log.append(log.time_s[775], 0.5);
  JointLogCurveOptions p;
  p.phase_log = &short_log;
  EXPECT_THROW(compute_joint_log_curve(log, builtin_chain(g.robot), p), InputError);
}

TEST(JointLogCli, AnOutputThatIsAnInputIsRefusedAndTheLogKept) {
  const auto dir = scratch() / "joint_log_in_out";
  std::filesystem::create_directories(dir);
  const auto copy = dir / "log.csv";
  std::filesystem::copy_file(kRobotData + "lab_snake_states_sidewinding.csv", copy,
                             std::filesystem::copy_options::overwrite_existing);
  const std::string before = test_support::slurp(copy);
  const auto r = run("curve --joint-log '" + copy.string() + "' --robot '" + kRobotData +
                     "lab_snake.urdf' --out '" + copy.string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("it would be overwritten"), std::string::npos) << r.err;
  EXPECT_EQ(test_support::slurp(copy), before);
  const auto dash = run("curve --joint-log '" + copy.string() + "' --series -");
  EXPECT_EQ(dash.code, 2);
}
