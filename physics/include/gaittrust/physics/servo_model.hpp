#pragma once
// A servo as a robot has it (issue 23 section 2, docs/physics.md "Servos from logs"): the joint
// follows its command late (a delay), slowly (a first-order lag) and no faster than a speed
// limit, one model for all joints, or one per joint (fit_servo_per_joint). fit_servo identifies it
// from a robot's commands and measured joint states; `locomote --servo` moves the simulated servos'
// setpoints by it.
#include <gaittrust/physics/locomotion_settings.hpp>
#include <gaittrust/slam/joint_log.hpp>
#include <span>
#include <string>
#include <vector>

namespace gaittrust::physics {

struct ServoModel {
  double delay_s = 0.0;               // the command acts this much later
  double time_constant_s = 0.0;       // y' = (u(t - delay) - y) / T, 0: at once
  double max_speed_rad_s = kNoLimit;  // |y'| at most this
};

// One step of dt of the model toward `target` (the delayed command) from `y`.
double servo_step(const ServoModel& model, double y, double target, double dt_s);

// The model's response at the times of `states` to the commands (linear between rows, held
// outside), from the states' first row, integrated in steps of at most 1 ms. Rows x joints.
std::vector<double> servo_response(const ServoModel& model, const JointLog& commands,
                                   std::span<const double> time_s, std::span<const double> start);

struct ServoFit {
  ServoModel model;
  double rms_rad = 0.0;        // the fitted model's response against the states
  double ideal_rms_rad = 0.0;  // the commands themselves against the states
  std::size_t rows = 0;
  int joints = 0;
};

// The model with the least RMS error over all joints and rows: a coarse grid of all three
// (delay 0 .. 0.5 s, lag 0 or 0.01 .. 2 s, limit 0.2 .. 30 rad/s or none), then a pattern search
// in all 26 directions with halving steps (docs/physics.md). InputError naming the logs when
// their joint counts differ or their times do not overlap.
ServoFit fit_servo(const JointLog& commands, const JointLog& states);

// A model per joint: each joint's column fitted alone, as fit_servo fits all of them together.
std::vector<ServoFit> fit_servo_per_joint(const JointLog& commands, const JointLog& states);

// servo.json (format gaittrust.servo/1, docs/schemas/servo.schema.json); with `per_joint`
// (one per joint, or empty) also its "joints" array.
std::string format_servo(const ServoFit& fit, const std::string& commands,
                         const std::string& states, const std::vector<ServoFit>& per_joint = {});

// A servo.json's models: the one for all joints, and one per joint when it has them.
struct ServoModels {
  ServoModel all;
  std::vector<ServoModel> joints;  // empty: one model for all
};
ServoModels parse_servo_models(const std::string& text, const std::string& source);
ServoModels read_servo_models(const std::string& path);
// InputError naming the file and key.
ServoModel parse_servo(const std::string& text, const std::string& source);
ServoModel read_servo_file(const std::string& path);

}  // namespace gaittrust::physics
