// `gaittrust locomote` as a user runs it (docs/cli.md, docs/physics.md): the folder's files, the
// same bytes twice, a command log replayed, and bad input: exit 2, one line, nothing written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../support/help_options.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("gaittrust_locomote_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

Result run(const std::string& args, const std::string& program = GAITTRUST_CLI) {
  const fs::path out = scratch() / "stdout", err = scratch() / "stderr";
  const std::string cmd =
      "'" + program + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

const char* kFiles[] = {"chassis.tum",  "head.tum",  "joints.csv",
                        "commands.csv", "phase.csv", "report.json"};

TEST(LocomoteCli, WritesTheFolderAndTheSameBytesTwice) {
  const fs::path a = scratch() / "a", b = scratch() / "b";
  for (const fs::path& dir : {a, b}) {
    const Result r = run("locomote --preset sidewind --cycles 2 --out '" + dir.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  for (const char* name : kFiles) {
    ASSERT_TRUE(fs::exists(a / name)) << name;
    if (std::string(name) != "report.json") {
      EXPECT_EQ(slurp(a / name), slurp(b / name)) << name;
    }
  }
  auto report_a = nlohmann::json::parse(slurp(a / "report.json"));
  auto report_b = nlohmann::json::parse(slurp(b / "report.json"));
  EXPECT_GT(report_a.at("realtime_factor").get<double>(), 1.0);
  report_a.erase("realtime_factor");  // wall time: the one number that differs
  report_b.erase("realtime_factor");
  EXPECT_EQ(report_a, report_b);
  EXPECT_EQ(report_a.at("mujoco_version"), "2.2.2");
  EXPECT_EQ(report_a.at("joint_tracking").size(), 16u);
  // 2 s at 100 Hz, both ends: 201 rows after the header.
  const std::string joints = slurp(a / "joints.csv");
  EXPECT_EQ(joints.substr(0, joints.find('\n')),
            "time_s,joint_0,joint_1,joint_2,joint_3,joint_4,joint_5,joint_6,joint_7,joint_8,"
            "joint_9,joint_10,joint_11,joint_12,joint_13,joint_14,joint_15");
  EXPECT_EQ(std::count(joints.begin(), joints.end(), '\n'), 202);
  EXPECT_EQ(slurp(a / "phase.csv").substr(0, 18), "timestamp_s,phase\n");
}

TEST(LocomoteCli, ARecordedCommandLogReplaysTheGait) {
  const fs::path gait = scratch() / "gait", replay = scratch() / "replay";
  ASSERT_EQ(run("locomote --preset sidewind --cycles 3 --out '" + gait.string() + "'").code, 0);
  const Result r = run("locomote --commands '" + (gait / "commands.csv").string() + "' --out '" +
                       replay.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto g = nlohmann::json::parse(slurp(gait / "report.json"));
  const auto c = nlohmann::json::parse(slurp(replay / "report.json"));
  EXPECT_EQ(c.at("duration_s"), 3.0);  // the log's span
  const double dg = g.at("distance_m_per_cycle"), dc = c.at("distance_m_per_cycle");
  EXPECT_NEAR(dc, dg, 0.1 * dg);
  EXPECT_NEAR(c.at("direction_deg").get<double>(), g.at("direction_deg").get<double>(), 10.0);
}

TEST(LocomoteCli, BadInputIsExitTwoWithOneLineAndNothingWritten) {
  const std::string cases[] = {
      "--preset sidewind --friction -1",
      "--preset sidewind --ground slope:90",
      "--preset sidewind --ground hills",
      "--preset sidewind --dt 0.02 --servo-kp 1000",  // unstable: the time step named
      "--preset sidewind --cycles 0",
      "--preset sidewind --max-joint-speed 0",
      "--commands /nonexistent.csv",
      "--preset nosuchgait",
      "--preset sidewind --timing x.json --cycles-per-s 2",
  };
  for (const std::string& c : cases) {
    const fs::path out = scratch() / "never";
    const Result r = run("locomote " + c + " --out '" + out.string() + "'");
    EXPECT_EQ(r.code, 2) << c << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c;
  }
  const Result unstable = run("locomote --preset sidewind --dt 0.02 --servo-kp 1000 --out '" +
                              (scratch() / "never").string() + "'");
  EXPECT_NE(unstable.err.find("--dt"), std::string::npos) << unstable.err;
}

// With a timing table the phase is the table's, cycle after cycle (as simulate --timing), and a
// cycle lasts the table's cycle_time_s.
TEST(LocomoteCli, ATimingTableSetsThePhase) {
  const fs::path table = scratch() / "sw.timing.json", out = scratch() / "timed";
  ASSERT_EQ(run("timing --preset sidewind --threshold-deg 20 --max-speed-deg-s 60 --cycles-per-s "
                "1 --out '" +
                table.string() + "'")
                .code,
            0);
  const Result r = run("locomote --preset sidewind --timing '" + table.string() +
                       "' --cycles 2 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto timing = nlohmann::json::parse(slurp(table));
  const double cycle = timing.at("cycle_time_s");
  std::vector<double> knot_phase, knot_time;
  for (const auto& k : timing.at("knots")) {
    knot_phase.push_back(k.at("phase"));
    knot_time.push_back(k.at("time_s"));
  }
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_NEAR(report.at("duration_s").get<double>(), 2.0 * cycle, 1e-9);
  EXPECT_NEAR(report.at("cycles_per_s").get<double>(), 1.0 / cycle, 1e-9);
  std::istringstream phases(slurp(out / "phase.csv"));
  std::string line;
  std::getline(phases, line);
  int rows = 0;
  double worst = 0.0;
  while (std::getline(phases, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    const double phase = std::stod(line.substr(line.find(',') + 1));
    const double in_cycle = std::fmod(t, cycle);
    std::size_t k = 1;
    while (k + 1 < knot_time.size() && knot_time[k] < in_cycle) {
      ++k;
    }
    const double w = (in_cycle - knot_time[k - 1]) / (knot_time[k] - knot_time[k - 1]);
    double expected = knot_phase[k - 1] + w * (knot_phase[k] - knot_phase[k - 1]);
    expected -= std::floor(expected);
    worst = std::max(worst, std::abs(std::remainder(phase - expected, 1.0)));
    ++rows;
  }
  EXPECT_GT(rows, 300);
  EXPECT_LT(worst, 1e-6);
  // The phase dwells: a table that slows where trusted is no uniform rate.
  EXPECT_GT(cycle, 1.2);
}

// The gait file's robot keys are the body's and the servos' defaults (docs/physics.md "Parameters
// and their defaults"); the options override them; 0 in the gait is "none stated".
// A negative temporal frequency runs the gait's phase backwards (conventions.md 2): phase.csv is
// that phase, the one the commands are at and the trust is read at, not the forward cycle count.
TEST(LocomoteCli, ABackwardGaitsPhaseLogRunsBackwards) {
  const fs::path gait = scratch() / "backward.gait.json", out = scratch() / "backward";
  ASSERT_EQ(run("preset sidewind --out '" + gait.string() + "'").code, 0);
  nlohmann::json j = nlohmann::json::parse(slurp(gait));
  const double omega_rad_s = -j.at("temporal_freq_rad_s").get<double>();
  ASSERT_LT(omega_rad_s, 0.0);
  j["temporal_freq_rad_s"] = omega_rad_s;
  std::ofstream(gait) << j.dump(2);
  const Result r =
      run("locomote --gait '" + gait.string() + "' --cycles 1 --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream phases(slurp(out / "phase.csv"));
  std::string line;
  std::getline(phases, line);
  int rows = 0, backwards = 0;
  double worst = 0.0, previous = 0.0;
  while (std::getline(phases, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    const double phase = std::stod(line.substr(line.find(',') + 1));
    ASSERT_GE(phase, 0.0);
    ASSERT_LT(phase, 1.0);
    const double expected = omega_rad_s * t / (2.0 * std::acos(-1.0));
    worst = std::max(worst, std::abs(std::remainder(phase - expected, 1.0)));
    // Each step goes down by a small amount, wrapping from 0 to just under 1.
    backwards += rows > 0 && std::remainder(phase - previous, 1.0) < 0.0 ? 1 : 0;
    previous = phase;
    ++rows;
  }
  EXPECT_GT(rows, 50);
  EXPECT_EQ(backwards, rows - 1);
  EXPECT_LT(worst, 1e-12);
}

TEST(LocomoteCli, TheGaitsRobotKeysAreTheDefaults) {
  const fs::path gait = scratch() / "heavy.gait.json";
  ASSERT_EQ(run("preset sidewind --out '" + gait.string() + "'").code, 0);
  auto g = nlohmann::json::parse(slurp(gait));
  g["robot"]["module_mass_kg"] = 0.3;
  g["robot"]["module_radius_m"] = 0.03;
  g["robot"]["max_joint_speed_rad_s"] = 2.0;  // under the gait's 3.8 rad/s peak
  g["robot"]["max_joint_torque_nm"] = 3.0;
  std::ofstream(gait) << g.dump(2);
  const fs::path keys = scratch() / "keys", over = scratch() / "over", plain = scratch() / "plain";
  ASSERT_EQ(
      run("locomote --gait '" + gait.string() + "' --cycles 2 --out '" + keys.string() + "'").code,
      0);
  Result r = run("locomote --gait '" + gait.string() +
                 "' --cycles 2 --module-mass-kg 0.2 --module-radius-m 0.02 --max-joint-speed 8 "
                 "--max-joint-torque 4 --out '" +
                 over.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("locomote --preset sidewind --cycles 2 --out '" + plain.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto k = nlohmann::json::parse(slurp(keys / "report.json"));
  const auto o = nlohmann::json::parse(slurp(over / "report.json"));
  const auto p = nlohmann::json::parse(slurp(plain / "report.json"));
  EXPECT_EQ(k.at("settings").at("module_mass_kg"), 0.3);
  EXPECT_EQ(k.at("settings").at("module_radius_m"), 0.03);
  EXPECT_EQ(k.at("settings").at("max_joint_speed_rad_s"), 2.0);
  EXPECT_EQ(k.at("settings").at("max_joint_torque_nm"), 3.0);
  EXPECT_NEAR(k.at("total_mass_kg").get<double>(), 17 * 0.3, 1e-9);
  // The limit reached the servos: the joints lose amplitude (the preset's own run: about 1).
  EXPECT_LT(k.at("amplitude_ratio").get<double>(), 0.8);
  EXPECT_GT(p.at("amplitude_ratio").get<double>(), 0.95);
  EXPECT_EQ(o.at("settings").at("module_mass_kg"), 0.2);
  EXPECT_EQ(o.at("settings").at("module_radius_m"), 0.02);
  EXPECT_EQ(o.at("settings").at("max_joint_speed_rad_s"), 8.0);
  EXPECT_EQ(o.at("settings").at("max_joint_torque_nm"), 4.0);
  // The presets state no limits (0): the stated defaults.
  EXPECT_EQ(p.at("settings").at("max_joint_speed_rad_s"), 10.0);
  EXPECT_EQ(p.at("settings").at("max_joint_torque_nm"), 5.0);
  EXPECT_EQ(p.at("settings").at("module_mass_kg"), 0.15);
}

// --render writes a PNG of the figure with the folder; a name that is not .png is exit 2 and
// nothing is written.
TEST(LocomoteCli, RenderWritesAPngWithTheFolder) {
  const fs::path out = scratch() / "rendered", png = scratch() / "body.png";
  Result r = run("locomote --preset sidewind --cycles 2 --render '" + png.string() + "' --out '" +
                 out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) |
           (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) |
           static_cast<unsigned char>(bytes[at + 3]);
  };
  EXPECT_EQ(be32(16), 1200u);  // IHDR width, height
  EXPECT_EQ(be32(20), 900u);
  EXPECT_TRUE(fs::exists(out / "report.json"));
  // The other figures' rule: "-" is standard output, a name not ending in .png is exit 2.
  r = run("locomote --preset sidewind --cycles 0.5 --render - --out '" +
          (scratch() / "to_stdout").string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, 8), bytes.substr(0, 8));
  const fs::path never = scratch() / "never_rendered";
  for (const char* bad : {"body.jpg", "body", "body.png.txt"}) {
    r = run("locomote --preset sidewind --cycles 2 --render '" + (scratch() / bad).string() +
            "' --out '" + never.string() + "'");
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_NE(r.err.find("--render: expected a .png file or - for standard output"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(never)) << bad;
    EXPECT_FALSE(fs::exists(scratch() / bad)) << bad;
  }
}

// servo fit writes the model and locomote --servo reads it; logs that do not fit together are
// exit 2.
TEST(LocomoteCli, ServoFitWritesAModelThatLocomoteReads) {
  const std::string data = GAITTRUST_SOURCE_DIR "/tests/data/robots/";
  const fs::path servo = scratch() / "servo.json", out = scratch() / "served";
  Result r =
      run("servo fit --commands '" + data + "lab_snake_commands_sidewinding.csv' --states '" +
          data + "lab_snake_states_sidewinding.csv' --out '" + servo.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto model = nlohmann::json::parse(slurp(servo));
  EXPECT_EQ(model.at("format"), "gaittrust.servo/1");
  r = run("locomote --preset sidewind --cycles 2 --servo '" + servo.string() + "' --out '" +
          out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  EXPECT_EQ(report.at("settings").at("servo_time_constant_s"), model.at("time_constant_s"));
  EXPECT_EQ(report.at("max_joint_speed_rad_s"), model.at("max_speed_rad_s"));
  EXPECT_LT(report.at("amplitude_ratio").get<double>(), 0.7);
  // 16 joints against 12: exit 2, one line, nothing written.
  const fs::path never = scratch() / "never.servo.json";
  r = run("servo fit --commands '" + (out / "commands.csv").string() + "' --states '" + data +
          "lab_snake_states_sidewinding.csv' --out '" + never.string() + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(never));
}

// servo fit --per-joint on a simulated run's own logs: a model per joint, which locomote --servo
// then uses joint by joint; a file with another joint count is exit 2 and writes nothing.
TEST(LocomoteCli, ServoFitPerJointWritesAModelPerJointThatLocomoteUses) {
  const fs::path run_dir = scratch() / "per_joint_source", servo = scratch() / "per_joint.json";
  Result r = run("locomote --preset sidewind --cycles 1.5 --out '" + run_dir.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("servo fit --per-joint --commands '" + (run_dir / "commands.csv").string() +
          "' --states '" + (run_dir / "joints.csv").string() + "' --out '" + servo.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("joint 15:"), std::string::npos) << r.err;
  const auto model = nlohmann::json::parse(slurp(servo));
  ASSERT_EQ(model.at("joints").size(), 16u);
  const fs::path out = scratch() / "per_joint_run";
  r = run("locomote --preset sidewind --cycles 1 --servo '" + servo.string() + "' --out '" +
          out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto report = nlohmann::json::parse(slurp(out / "report.json"));
  const auto& joints = report.at("settings").at("joint_servos");
  ASSERT_EQ(joints.size(), 16u);
  EXPECT_EQ(joints[3].at("time_constant_s"), model.at("joints")[3].at("time_constant_s"));
  nlohmann::json two = model;
  two["joints"] = nlohmann::json::array({model["joints"][0], model["joints"][1]});
  const fs::path bad = scratch() / "two_joints.json", never = scratch() / "never_run";
  std::ofstream(bad) << two.dump();
  r = run("locomote --preset sidewind --cycles 1 --servo '" + bad.string() + "' --out '" +
          never.string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("expected one model per joint of the robot (16), got 2"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(never));
}

// Every option of `locomote --help` is in docs/cli.md's locomote section.
TEST(LocomoteCli, EveryOptionIsDocumented) {
  const Result help = run("locomote --help");
  ASSERT_EQ(help.code, 0);
  const std::string section =
      test_support::cli_doc_section(GAITTRUST_SOURCE_DIR, "## `gaittrust locomote`");
  ASSERT_FALSE(section.empty());
  const std::vector<std::string> options = test_support::help_options(help.out);
  for (const std::string& option : options) {
    EXPECT_NE(section.find(option), std::string::npos) << option;
  }
  EXPECT_GT(options.size(), 15u);
}

// locomote and servo fit are gaittrust-physics, which the front runs from its own folder (so the
// other commands map no MuJoCo): a gaittrust without it says so, exit 1, one line, nothing written,
// and its other commands still work.
TEST(LocomoteCli, AFrontWithoutItsPhysicsProgramSaysWhatIsMissing) {
  const fs::path alone = scratch() / "alone";
  fs::create_directories(alone);
  const fs::path front = alone / "gaittrust";
  fs::copy_file(GAITTRUST_CLI, front, fs::copy_options::overwrite_existing);
  const fs::path never = scratch() / "never_locomoted";
  for (const std::string& args :
       {"locomote --preset sidewind --cycles 1 --out '" + never.string() + "'",
        std::string("servo fit --help")}) {
    const Result r = run(args, front.string());
    EXPECT_EQ(r.code, 1) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("needs gaittrust-physics"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find((alone / "gaittrust-physics").string()), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(never));
  EXPECT_EQ(run("presets", front.string()).code, 0);
  // Beside it, the same command runs (the build tree's pair).
  EXPECT_EQ(run("servo fit --help").code, 0);
}

}  // namespace
