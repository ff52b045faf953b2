// The curve of recorded motion (conventions.md 15): on the motion model's own ground truth it is
// the model's curve; by hand on a sensor that only yaws; its CSV and the `--curve` commands.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/io/curve_csv.hpp>
#include <gaittrust/io/phase_log_file.hpp>
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/io/timing_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/sim/motion_model.hpp>
#include <gaittrust/slam/recorded_curve.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <numbers>

#include "../support/run_program.hpp"

using namespace gaittrust;

namespace {

// What the simulator writes, through the files' own writers and readers: the camera's ground
// truth (TUM) and a phase log of every pose.
struct Recording {
  Trajectory poses;
  PhaseLog log;
  std::string tum, phase_csv;
};

Recording record(const MotionModel& m, double duration_s, double rate_hz) {
  Recording r;
  Trajectory t;
  r.phase_csv = "timestamp_s,phase\n";
  const long long n = std::llround(duration_s * rate_hz);
  for (long long k = 0; k <= n; ++k) {
    const double time = static_cast<double>(k) / rate_hz;
    t.poses.push_back(stamped_pose(time, m.world_from_camera(time)));
    r.phase_csv += io::format_number(time) + "," + io::format_number(m.phase_at(time)) + "\n";
  }
  r.tum = io::format_tum(t);
  r.poses = io::parse_trajectory(r.tum, "groundtruth.tum");
  r.log = io::parse_phase_log(r.phase_csv, "phase.csv");
  return r;
}

struct Worst {
  double deviation_deg = 0.0, speed_rel = 0.0, spread_deg = 0.0;
};

// The recorded curve against the model's at the same S samples; the model's per-cycle speed is
// taken at the recording's average rate.
Worst compare(const RecordedCurve& rec, const DeviationCurve& model) {
  Worst w;
  EXPECT_TRUE(rec.complete());
  EXPECT_EQ(static_cast<int>(rec.bins.size()), model.samples);
  for (int i = 0; i < model.samples; ++i) {
    const RecordedBin& b = rec.bins[static_cast<std::size_t>(i)];
    w.deviation_deg =
        std::max(w.deviation_deg, std::fabs(b.deviation_deg - model.deviation_deg[i]));
    const double expected =
        model.angular_speed_rad_cycle[i] * rec.cycles_per_s * 180.0 / std::numbers::pi;
    w.speed_rel = std::max(w.speed_rel,
                           std::fabs(b.angular_speed_deg_s - expected) / std::max(expected, 1.0));
    w.spread_deg = std::max(w.spread_deg, b.deviation_max_deg - b.deviation_min_deg);
  }
  return w;
}

std::string write(const std::string& name, const std::string& text) {
  const auto path = test_support::scratch() / name;
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

TEST(RecordedCurve, OfTheMotionModelsGroundTruthIsTheModelsCurve) {
  // Slither moving forward against its direction of travel, sidewind moving sideways against
  // the chassis axis +x (its travel is sideways, not along the body), at 0.37 cycles/s so the
  // poses fall at new phases every cycle; 120 poses a second for 30 s (11 cycles), 100 bins.
  // Tolerance: 0.005 deg and 0.5 % of the speed (or 0.005 deg/s), from interpolating between
  // poses 1/324 of a cycle apart (measured worst: see the failure message).
  struct Case {
    const char* preset;
    MotionDirection direction;
    std::optional<Eigen::Vector3d> reference;
  };
  for (const Case& c : {Case{"slither", MotionDirection::forward, std::nullopt},
                        Case{"sidewind", MotionDirection::sideways, Eigen::Vector3d::UnitX()}}) {
    Gait g = *find_preset(c.preset);
    g.temporal_freq_rad_s = 2.0 * std::numbers::pi * 0.37;
    const Recording r = record(MotionModel(g, c.direction, 0.05, 0.03), 30.0, 120.0);
    RecordedCurveOptions o;
    o.reference_axis = c.reference;
    const RecordedCurve rec = compute_recorded_curve(r.poses, r.log, o, "groundtruth.tum");
    EXPECT_NEAR(rec.cycles_per_s, 0.37, 1e-9);
    EXPECT_EQ(rec.poses_used, 3601);
    const Worst w = compare(rec, compute_curve(g, 100));
    EXPECT_LT(w.deviation_deg, 5e-3) << c.preset;
    EXPECT_LT(w.speed_rel, 5e-3) << c.preset;
    EXPECT_LT(w.spread_deg, 1e-2) << c.preset;  // every cycle the same
    EXPECT_GE(rec.bins[0].cycles, 10);
    std::printf("%s: worst %.3g deg, speed %.3g relative, spread %.3g deg\n", c.preset,
                w.deviation_deg, w.speed_rel, w.spread_deg);
  }
}

TEST(RecordedCurve, UnderADesignedTimingWithStrideMotionItIsStillTheModelsCurve) {
  // The phase follows a timing table (slowed where trusted) and the robot a stride per cycle:
  // the curve is a function of the phase, so it does not change; the speed is the per-cycle
  // rotation at the recording's average rate (one cycle per cycle_time_s).
  const Gait g = *find_preset("slither");
  const DeviationCurve model = compute_curve(g, 1000);
  TrustRule rule;
  rule.kind = TrustRuleKind::threshold;
  rule.threshold_deg = 12.0;
  const TimingTable table = TimingDesigner(model, make_trust_table(model, rule, g.name), 30.0)
                                .design(0.5, g.name, "head_camera");
  MotionSettings s;
  s.kind = MotionKind::stride;
  s.timing = table;
  const Recording r = record(MotionModel(g, s), 12 * table.cycle_time_s, 200.0);
  const RecordedCurve rec = compute_recorded_curve(r.poses, r.log, {}, "groundtruth.tum");
  // The last, partial cycle is not at the average rate of a whole one.
  EXPECT_NEAR(rec.cycles_per_s * table.cycle_time_s, 1.0, 1e-4);
  const Worst w = compare(rec, compute_curve(g, 100));
  EXPECT_LT(w.deviation_deg, 5e-3);
  EXPECT_LT(w.speed_rel, 5e-3);
}

namespace {

// Bin i of 40 of a sensor yawing 30 sin(2 pi phase) deg (relative to its reference): the
// deviation is the yaw, the speed the yaw step to the next bin times 40 (deg/s at 1 cycle/s).
void expect_yaw_bin(const RecordedBin& b, int i) {
  const double yaw0 = 30.0 * std::sin(2.0 * std::numbers::pi * i / 40.0);
  const double yaw1 = 30.0 * std::sin(2.0 * std::numbers::pi * (i + 1) / 40.0);
  EXPECT_NEAR(b.deviation_deg, std::fabs(yaw0), 1e-9) << i;
  EXPECT_NEAR(b.angular_speed_deg_s, std::fabs(yaw1 - yaw0) * 40.0, 1e-7) << i;
}

}  // namespace

TEST(RecordedCurve, ASensorThatOnlyYawsByHand) {
  // Travelling along +x at 0.2 m/s, the sensor's +x axis yawing 30 sin(2 pi phase) deg, phase =
  // t (1 cycle/s), poses exactly at the 40 bins' phases for 3 cycles: the deviation from travel
  // is |30 sin(2 pi i / 40)|, the speed the yaw step to the next bin times 40 (deg/s).
  Trajectory t;
  std::string log = "timestamp_s,phase\n";
  for (int k = 0; k <= 120; ++k) {
    const double time = k / 40.0;
    const double yaw = 30.0 * std::sin(2.0 * std::numbers::pi * time) * std::numbers::pi / 180;
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = Eigen::Vector3d(0.2 * time, 0.1 * std::sin(2 * std::numbers::pi * time), 0);
    p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    t.poses.push_back(stamped_pose(time, p));
    log += io::format_number(time) + "," + io::format_number(time - std::floor(time)) + "\n";
  }
  RecordedCurveOptions o;
  o.sensor_axis = Eigen::Vector3d::UnitX();
  o.bins = 40;
  const PhaseLog pl = io::parse_phase_log(log, "p.csv");
  const RecordedCurve rec = compute_recorded_curve(t, pl, o, "yaw.tum");
  ASSERT_EQ(rec.bins.size(), 40u);
  EXPECT_NEAR(rec.cycles_per_s, 1.0, 1e-12);
  for (int i = 0; i < 40; ++i) {
    const auto& b = rec.bins[static_cast<std::size_t>(i)];
    expect_yaw_bin(b, i);
    // Travel: a whole cycle centred on each phase fits in cycles 0.5 .. 2.5, so two cycles.
    EXPECT_EQ(b.cycles, i == 20 ? 3 : 2) << i;
    EXPECT_EQ(b.speed_cycles, 3) << i;
  }
  // A fixed world axis: against +y the sensor's x axis is 90 deg - yaw.
  o.reference_axis = Eigen::Vector3d::UnitY();
  const RecordedCurve fixed = compute_recorded_curve(t, pl, o, "yaw.tum");
  for (int i = 0; i < 40; ++i) {
    const double yaw0 = 30.0 * std::sin(2.0 * std::numbers::pi * i / 40.0);
    EXPECT_NEAR(fixed.bins[static_cast<std::size_t>(i)].deviation_deg, 90.0 - yaw0, 1e-9) << i;
    EXPECT_EQ(fixed.bins[static_cast<std::size_t>(i)].cycles, i == 0 ? 4 : 3) << i;
  }
}

// Against reference frames (a chassis that turns, e.g. locomote's chassis.tum): the deviation and
// the speed are the sensor's relative to them. The chassis yaws 50 deg/s, its poses half a bin off
// the sensor's (interpolated in time); the sensor yaws 30 sin(2 pi phase) deg within it.
TEST(RecordedCurve, AgainstReferenceFramesItIsRelativeToThem) {
  const double kDeg = std::numbers::pi / 180.0;
  auto yaw_pose = [](double t, double yaw_rad) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = Eigen::Vector3d(0.2 * t, 0.0, 0.0);
    p.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return p;
  };
  Trajectory sensor, chassis;
  std::string log = "timestamp_s,phase\n";
  for (int k = 0; k <= 120; ++k) {
    const double time = k / 40.0;
    const double relative = 30.0 * std::sin(2.0 * std::numbers::pi * time) * kDeg;
    sensor.poses.push_back(stamped_pose(time, yaw_pose(time, 50.0 * time * kDeg + relative)));
    log += io::format_number(time) + "," + io::format_number(time - std::floor(time)) + "\n";
  }
  for (int k = -1; k <= 120; ++k) {
    const double time = (k + 0.5) / 40.0;
    chassis.poses.push_back(stamped_pose(time, yaw_pose(time, 50.0 * time * kDeg)));
  }
  RecordedCurveOptions o;
  o.sensor_axis = Eigen::Vector3d::UnitX();
  o.reference_axis = Eigen::Vector3d::UnitX();
  o.bins = 40;
  o.reference_frames = &chassis;
  const PhaseLog pl = io::parse_phase_log(log, "p.csv");
  const RecordedCurve rec = compute_recorded_curve(sensor, pl, o, "head.tum", "chassis.tum");
  const RecordedCurve world = [&] {
    RecordedCurveOptions w = o;
    w.reference_frames = nullptr;
    return compute_recorded_curve(sensor, pl, w, "head.tum");
  }();
  double world_off = 0.0;
  for (int i = 0; i < 40; ++i) {
    const auto& b = rec.bins[static_cast<std::size_t>(i)];
    expect_yaw_bin(b, i);
    world_off = std::max(
        world_off,
        std::fabs(world.bins[static_cast<std::size_t>(i)].deviation_deg - b.deviation_deg));
  }
  EXPECT_GT(world_off, 10.0);  // against the world's +x the chassis' turn is in the deviation
  // Fewer than two reference poses: an error naming the reference's file.
  Trajectory one;
  one.poses.push_back(chassis.poses.front());
  o.reference_frames = &one;
  try {
    compute_recorded_curve(sensor, pl, o, "head.tum", "chassis.tum");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("chassis.tum"), std::string::npos) << e.what();
  }
}

TEST(RecordedCurve, BadRecordingsAreErrorsThatSayWhy) {
  const auto message = [](const Trajectory& t, const std::string& log,
                          const RecordedCurveOptions& o) {
    try {
      compute_recorded_curve(t, io::parse_phase_log(log, "p.csv"), o, "r.tum");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  Trajectory still;
  for (int k = 0; k < 50; ++k)
    still.poses.push_back(stamped_pose(k / 10.0, Eigen::Isometry3d::Identity()));
  const std::string log = "timestamp_s,phase\n0,0\n1,0.25\n2,0.5\n3,0.75\n4,0\n4.9,0.225\n";
  EXPECT_NE(message(still, log, {}).find("give a fixed --reference axis"), std::string::npos);
  EXPECT_NE(message(still, log, {}).find("it moved 0 m;"), std::string::npos);
  // Far-apart or huge positions: never a NaN or an infinity in the message (issue 20 §4, minor).
  for (const double far : {1e308, 1e300, 1.7e308}) {
    for (const bool alternate : {false, true}) {
      Trajectory huge;
      for (int k = 0; k < 50; ++k) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = Eigen::Vector3d((alternate && k % 2 ? -far : far), far, 0.0);
        huge.poses.push_back(stamped_pose(k / 10.0, pose));
      }
      const std::string msg = message(huge, log, {});
      EXPECT_NE(msg.find("give a fixed --reference axis"), std::string::npos) << msg;
      EXPECT_EQ(msg.find("nan"), std::string::npos) << msg;
      EXPECT_EQ(msg.find("inf"), std::string::npos) << msg;
    }
  }
  RecordedCurveOptions fixed;
  fixed.reference_axis = Eigen::Vector3d::UnitX();
  EXPECT_EQ(message(still, log, fixed), "(no error)");
  EXPECT_NE(message(still, "timestamp_s,phase\n10,0\n11,0.5\n", fixed)
                .find("at least two poses inside the phase log's time span, got 0"),
            std::string::npos);
  EXPECT_NE(message(still, "timestamp_s,phase\n0,0\n1,0.4\n2,0.1\n", fixed)
                .find("turns back at t = 1.1 s"),
            std::string::npos)
      << message(still, "timestamp_s,phase\n0,0\n1,0.4\n2,0.1\n", fixed);
  // Shorter than a cycle: bins it never reached are empty, and the CSV leaves them blank.
  const RecordedCurve part = compute_recorded_curve(
      still, io::parse_phase_log("timestamp_s,phase\n0,0\n4,0.4\n", "p"), fixed, "r.tum");
  EXPECT_FALSE(part.complete());
  EXPECT_EQ(part.bins[10].cycles, 1);
  EXPECT_EQ(part.bins[50].cycles, 0);
  const std::string csv = io::format_recorded_curve_csv(part, "+z", "+x");
  EXPECT_NE(csv.find("\n0.5,,,,,0\n"), std::string::npos) << csv;
}

TEST(CurveCsv, RecordedAndModelCurvesReadBackExactly) {
  Gait g = *find_preset("sidewind");
  g.temporal_freq_rad_s = 2.0 * std::numbers::pi * 0.4;
  const Recording r = record(MotionModel(g, MotionDirection::sideways, 0.05, 0.03), 15.0, 60.0);
  RecordedCurveOptions o;
  o.reference_axis = Eigen::Vector3d::UnitX();
  o.bins = 60;
  const RecordedCurve rec = compute_recorded_curve(r.poses, r.log, o, "g.tum");
  const std::string text = io::format_recorded_curve_csv(rec, "+z", "+x");
  EXPECT_EQ(text.rfind("# gaittrust.curve/1 source=recording cycles_per_s=", 0), 0u) << text;
  const io::CurveCsv back = io::parse_curve_csv(text, "rec.csv");
  ASSERT_TRUE(back.recorded);
  ASSERT_TRUE(back.cycles_per_s);
  EXPECT_EQ(*back.cycles_per_s, rec.cycles_per_s);
  ASSERT_EQ(back.curve.samples, 60);
  for (int i = 0; i < 60; ++i) {
    const auto& b = rec.bins[static_cast<std::size_t>(i)];
    EXPECT_EQ(back.curve.deviation_deg[i], b.deviation_deg);
    EXPECT_NEAR(back.curve.angular_speed_deg_s(i), b.angular_speed_deg_s,
                1e-12 * b.angular_speed_deg_s);
    EXPECT_EQ(back.deviation_min_deg[i], b.deviation_min_deg);
    EXPECT_EQ(back.deviation_max_deg[i], b.deviation_max_deg);
    EXPECT_EQ(back.cycles[i], b.cycles);
  }
  // The model's CSV: no rate, its numbers as written.
  const DeviationCurve model = compute_curve(g, 200);
  const io::CurveCsv m = io::parse_curve_csv(io::format_curve_csv(model), "m.csv");
  EXPECT_FALSE(m.recorded);
  EXPECT_FALSE(m.cycles_per_s);
  EXPECT_EQ(m.curve.deviation_deg, model.deviation_deg);
  for (int i = 0; i < model.samples; ++i) {
    // deg/s to rad per cycle and back: to rounding.
    EXPECT_NEAR(m.curve.angular_speed_deg_s(i), model.angular_speed_deg_s(i),
                1e-13 * model.angular_speed_deg_s(i));
  }
}

TEST(CurveCsv, BadFilesNameTheLine) {
  const std::string model =
      "phase,deviation_deg,angular_speed_deg_s\n0,1,2\n0.25,3,4\n0.5,5,6\n"
      "0.75,7,8\n";
  const std::string rec_head =
      "# gaittrust.curve/1 source=recording cycles_per_s=0.5\n"
      "phase,deviation_deg,angular_speed_deg_s,deviation_min_deg,deviation_max_deg,cycles\n";
  const std::string rows = "0,1,2,0.5,1.5,3\n0.25,3,4,3,3,3\n0.5,5,6,4,6,2\n0.75,1,1,1,1,1\n";
  EXPECT_NO_THROW(io::parse_curve_csv(model, "m.csv"));
  EXPECT_NO_THROW(io::parse_curve_csv(rec_head + rows, "r.csv"));
  EXPECT_NO_THROW(io::parse_curve_csv(
      "# gaittrust.curve/1 source=recording cycles_per_s=0.5 sensor_axis=-y reference=travel "
      "recorded_cycles=2.5 poses=30\n" +
          rec_head.substr(rec_head.find('\n') + 1) + rows,
      "r.csv"));
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"", "line 1: expected a curve CSV"},
      {"phase,deviation\n0,1\n", "line 1: expected the header"},
      {"phase,deviation_deg,angular_speed_deg_s\n0,1,2\n0.5,1,2\n",
       "line 4: expected at least 3 rows"},
      {"phase,deviation_deg,angular_speed_deg_s\n0,1,2\n0.3,1,2\n0.6,1,2\n",
       "line 3: expected phase 0.3333333333333333"},
      {"phase,deviation_deg,angular_speed_deg_s\n0,1,2\n0.25,181,2\n",
       "line 3: expected a deviation in [0, 180]"},
      {"phase,deviation_deg,angular_speed_deg_s\n0,1,-2\n",
       "line 2: expected an angular speed >= 0"},
      {"phase,deviation_deg,angular_speed_deg_s\n0,1\n", "line 2: expected 3 comma-separated"},
      {"phase,deviation_deg,angular_speed_deg_s\n0,x,1\n",
       "line 2: expected a finite number in column 2"},
      {rec_head + "0,1,2,0.5,1.5,3\n0.25,,,,,0\n0.5,5,6,4,6,2\n",
       "line 4: expected a number in every column, got an empty bin"},
      {rec_head + "0,1,2,1.5,2.5,3\n", "line 3: expected deviation_min_deg <= deviation_deg"},
      {rec_head + "0,1,2,0.5,1.5,0\n", "line 3: expected cycles a whole number >= 1"},
      {"# gaittrust.curve/1 cycles_per_s=0\n" + model,
       "line 1, key cycles_per_s: expected a finite number > 0"},
      {"# gaittrust.curve/1 colour=red\n" + model, "line 1, key colour: expected one of"},
      // Each key in the words `curve --recording` writes (issue 20 §4, minor).
      {"# gaittrust.curve/1 source=recording cycles_per_s=0.5 sensor_axis=+q\n" + model,
       "line 1, key sensor_axis: expected an axis +x, -x, +y, -y, +z or -z, got \"+q\""},
      {"# gaittrust.curve/1 source=recording cycles_per_s=0.5 sensor_axis=z\n" + model,
       "line 1, key sensor_axis: expected an axis"},
      {"# gaittrust.curve/1 source=gait cycles_per_s=0.5\n" + model,
       "line 1, key source: expected recording"},
      {"# gaittrust.curve/1 source=recording cycles_per_s=0.5 reference=up\n" + model,
       "line 1, key reference: expected travel, an axis"},
      {"# gaittrust.curve/1 source=recording cycles_per_s=0.5 reference=+w\n" + model,
       "line 1, key reference: expected travel, an axis"},
      {"# gaittrust.curve/1 source=recording cycles_per_s=0.5 reference=frames:up\n" + model,
       "line 1, key reference: expected travel, an axis"},
      {"# gaittrust.curve/1 source=recording cycles_per_s=0.5 poses=2.5\n" + model,
       "line 1, key poses: expected a whole number"},
      {"# gaittrust.trust/1 x=1\n" + model, "line 1: expected the comment line"},
  };
  for (const auto& [text, expected] : bad) {
    std::string msg = "(no error)";
    try {
      io::parse_curve_csv(text, "c.csv");
    } catch (const InputError& e) {
      msg = e.what();
    }
    EXPECT_NE(msg.find("c.csv: " + expected), std::string::npos) << text << " -> " << msg;
  }
}

TEST(CurveCommand, RecordingToCurveToTrustAndTiming) {
  // The simulator's files of a slither run at 0.5 cycles/s: `curve --recording` gives the
  // model's curve, and `trust --curve` and `timing --curve` take it in place of --gait.
  Gait g = *find_preset("slither");
  g.temporal_freq_rad_s = std::numbers::pi;
  const Recording r = record(MotionModel(g, MotionDirection::forward, 0.05, 0.03), 24.0, 90.0);
  const std::string tum = write("cc_groundtruth.tum", r.tum);
  const std::string log = write("cc_phase.csv", r.phase_csv);
  const std::string rec = (test_support::scratch() / "cc_rec.csv").string();
  auto res = test_support::run("curve --recording '" + tum + "' --phase-log '" + log +
                               "' --bins 100 --out '" + rec + "'");
  ASSERT_EQ(res.code, 0) << res.err;
  const io::CurveCsv csv = io::read_curve_csv(rec);
  ASSERT_EQ(csv.curve.samples, 100);
  const DeviationCurve model = compute_curve(g, 100);
  for (int i = 0; i < 100; ++i) {
    // 180 poses a cycle: twice the tolerance of the finer recordings above.
    EXPECT_NEAR(csv.curve.deviation_deg[i], model.deviation_deg[i], 1e-2) << i;
    EXPECT_NEAR(csv.curve.angular_speed_deg_s(i), model.angular_speed_deg_s(i),
                1e-2 * std::max(1.0, model.angular_speed_deg_s(i)))
        << i;
  }
  // Trust from the recorded curve: the model's table at 100 samples (no sample within the
  // tolerance of the threshold, checked here).
  const std::string gait = write("cc_slow_slither.gait.json", [&] {
    auto res2 = test_support::run("preset slither");
    std::string s = res2.out;
    const std::string key = "\"temporal_freq_rad_s\": 6.283185307179586";
    const auto at = s.find(key);
    EXPECT_NE(at, std::string::npos) << s;
    return at == std::string::npos
               ? s
               : s.replace(at, key.size(), "\"temporal_freq_rad_s\": 3.141592653589793");
  }());
  for (int i = 0; i < 100; ++i) ASSERT_GT(std::fabs(model.deviation_deg[i] - 10.0), 0.02) << i;
  const auto from_rec = test_support::run("trust --curve '" + rec + "' --threshold-deg 10");
  const auto from_gait =
      test_support::run("trust --gait '" + gait + "' --threshold-deg 10 --samples 100");
  ASSERT_EQ(from_rec.code, 0) << from_rec.err;
  ASSERT_EQ(from_gait.code, 0) << from_gait.err;
  EXPECT_EQ(io::parse_trust(from_rec.out, "a").intervals,
            io::parse_trust(from_gait.out, "b").intervals);
  // Timing from the recorded curve: its rate is in the file; close to the gait's design.
  const std::string timing_args = " --threshold-deg 10 --max-speed-deg-s 20 --cycles-per-s 0.5";
  const auto t_rec = test_support::run("timing --curve '" + rec + "'" + timing_args);
  const auto t_gait = test_support::run("timing --gait '" + gait + "' --samples 100" + timing_args);
  ASSERT_EQ(t_rec.code, 0) << t_rec.err;
  ASSERT_EQ(t_gait.code, 0) << t_gait.err;
  const TimingTable a = io::parse_timing(t_rec.out, "a"), b = io::parse_timing(t_gait.out, "b");
  EXPECT_NEAR(a.cycle_time_s, b.cycle_time_s, 5e-3 * b.cycle_time_s);
  // The model's own CSV through --curve: the same table as from the gait within a tolerance.
  // The CSV holds the curve's 100 steps only; from the gait the designer also evaluates it at
  // 4100 sub-steps (the fine rule, timing_design.hpp), so the two differ by how much the speed
  // varies within a step: measured 0.05 % of the cycle time here; stated: 2 %, and the time at
  // every phase within 2 % of the cycle.
  const std::string mcsv =
      write("cc_model.csv", test_support::run("curve --gait '" + gait + "' --samples 100").out);
  const auto t_model =
      test_support::run("timing --curve '" + mcsv + "' --curve-cycles-per-s 0.5" + timing_args);
  ASSERT_EQ(t_model.code, 0) << t_model.err;
  const TimingTable m = io::parse_timing(t_model.out, "m");
  EXPECT_NEAR(m.cycle_time_s, b.cycle_time_s, 0.02 * b.cycle_time_s);
  for (int i = 0; i <= 1000; ++i) {
    const double phase = i / 1000.0;
    EXPECT_NEAR(m.time_at(phase), b.time_at(phase), 0.02 * b.cycle_time_s) << phase;
  }
  std::printf("timing --curve model CSV against --gait: cycle %.6g s against %.6g s\n",
              m.cycle_time_s, b.cycle_time_s);
  // Errors: exit 2, one line naming the file or option.
  auto res3 = test_support::run("timing --curve '" + mcsv + "'" + timing_args);
  EXPECT_EQ(res3.code, 2);
  EXPECT_NE(res3.err.find("give --curve-cycles-per-s R"), std::string::npos) << res3.err;
  res3 = test_support::run("trust --curve '" + rec + "' --threshold-deg 10 --samples 10");
  EXPECT_EQ(res3.code, 2);
  EXPECT_NE(res3.err.find("--samples: expected no --samples with --curve"), std::string::npos);
  res3 = test_support::run("trust --curve '" + rec + "' --gait '" + gait + "' --threshold-deg 10");
  EXPECT_EQ(res3.code, 2);
  const std::string broken =
      write("cc_broken.csv", "phase,deviation_deg,angular_speed_deg_s\n0,1,2\n0.5,x,2\n");
  res3 = test_support::run("trust --curve '" + broken + "' --threshold-deg 10");
  EXPECT_EQ(res3.code, 2);
  EXPECT_NE(res3.err.find(broken + ": line 3: expected a finite number in column 2"),
            std::string::npos)
      << res3.err;
  res3 =
      test_support::run("curve --recording '" + tum + "' --phase-log '" + log + "' --reference up");
  EXPECT_EQ(res3.code, 2);
  EXPECT_NE(res3.err.find("--reference: expected travel or an axis"), std::string::npos);
  res3 = test_support::run("curve --recording '" + tum + "'");
  EXPECT_EQ(res3.code, 2);
  EXPECT_NE(res3.err.find("--phase-log: expected a phase log with --recording"), std::string::npos);
  res3 = test_support::run("curve --gait '" + gait + "' --bins 10");
  EXPECT_EQ(res3.code, 2);
  // KITTI needs a pose rate.
  std::string kitti;
  for (const auto& p : r.poses.poses) {
    const Eigen::Matrix<double, 3, 4> m34 = p.isometry().matrix().topRows(3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j)
        kitti += io::format_number(m34(i, j)) + (i == 2 && j == 3 ? "\n" : " ");
  }
  const std::string kf = write("cc_kitti.txt", kitti);
  res3 = test_support::run("curve --recording '" + kf + "' --phase-log '" + log + "'");
  EXPECT_EQ(res3.code, 2);
  EXPECT_NE(res3.err.find("expected --pose-rate-hz R for KITTI"), std::string::npos) << res3.err;
  res3 = test_support::run("curve --recording '" + kf + "' --phase-log '" + log +
                           "' --pose-rate-hz 90 --bins 100");
  ASSERT_EQ(res3.code, 0) << res3.err;
  const io::CurveCsv k = io::parse_curve_csv(res3.out, "k");
  for (int i = 0; i < 100; ++i)
    EXPECT_NEAR(k.curve.deviation_deg[i], csv.curve.deviation_deg[i], 1e-9);
}

// curve --reference-frames: the recording against itself is its own axes (+z against +x: 90 deg,
// no turn); the comment line says so and reads back; travel with it, or it without --recording,
// is exit 2 naming the option.
TEST(CurveCommand, ReferenceFramesAreReadAndChecked) {
  const Gait g = *find_preset("sidewind");
  const Recording r = record(MotionModel(g, MotionDirection::forward, 0.05, 0.03), 3.0, 100.0);
  const std::string tum = write("rf_groundtruth.tum", r.tum);
  const std::string log = write("rf_phase.csv", r.phase_csv);
  const std::string out = (test_support::scratch() / "rf_curve.csv").string();
  const std::string base = "curve --recording '" + tum + "' --phase-log '" + log + "'";
  auto res = test_support::run(base + " --reference-frames '" + tum + "' --out '" + out + "'");
  ASSERT_EQ(res.code, 0) << res.err;
  const io::CurveCsv csv = io::read_curve_csv(out);
  ASSERT_EQ(csv.curve.samples, 100);
  for (int i = 0; i < 100; ++i) {
    EXPECT_NEAR(csv.curve.deviation_deg[i], 90.0, 1e-6) << i;
    EXPECT_NEAR(csv.curve.angular_speed_deg_s(i), 0.0, 1e-6) << i;
  }
  std::ifstream in(out);
  std::string head;
  std::getline(in, head);
  EXPECT_NE(head.find("reference=frames:+x"), std::string::npos) << head;
  res = test_support::run(base + " --reference travel --reference-frames '" + tum + "'");
  EXPECT_EQ(res.code, 2);
  EXPECT_NE(res.err.find("--reference"), std::string::npos) << res.err;
  res = test_support::run("curve --preset sidewind --reference-frames '" + tum + "'");
  EXPECT_EQ(res.code, 2);
  EXPECT_NE(res.err.find("--reference-frames"), std::string::npos) << res.err;
}
