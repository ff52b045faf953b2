#pragma once
// The physical model's options and the gait's drive, as `locomote` and `simulate --motion physics`
// both take them (docs/physics.md, cli.md): one parser, so an option means the same in both.
#include <CLI/CLI.hpp>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/physics/gait_drive.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <gaittrust/physics/locomotion_settings.hpp>
#include <optional>
#include <string>
#include <vector>

namespace gaittrust::cli {

// --ground, --friction, --friction-ratio, --servo-kp, --servo-kd, --max-joint-speed, --servo,
// --max-joint-torque, --module-radius-m, --module-mass-kg, --inertia, --dt.
struct PhysicsOptions {
  std::string ground = "plane", inertia = "urdf", servo;
  double max_speed = 0.0, max_torque = 0.0;
  physics::LocomotionSettings settings;
  CLI::Option *max_speed_option = nullptr, *max_torque_option = nullptr;
  CLI::Option *servo_option = nullptr, *radius_option = nullptr, *mass_option = nullptr;
  std::vector<CLI::Option*> all;  // every one of them (a command refuses them without physics)
  bool any_given() const;
};
void add_physics_options(CLI::App* cmd, PhysicsOptions& o);

// The settings completed for the chain: physics::gait_defaults of the gait (null: none, a command
// log) are the body's and the servos' defaults, the options override them; `seed` places the
// bumps. InputError naming the option.
void apply_physics_options(PhysicsOptions& o, const RobotChain& chain, const Gait* gait,
                           long long seed);

// What drives the joints (physics::GaitDrive: the library's drives, as the workbench and optimize
// run them), from the options: the gait at its own temporal frequency, or at `cycles_per_s` (its
// sign kept); InputError naming `gait_source` for a gait that does not move.
physics::GaitDrive gait_drive_option(const Gait& gait, std::optional<double> cycles_per_s,
                                     const std::string& gait_source);
// The gait's phase following the timing table read from `timing_file` (as simulate --timing).
physics::GaitDrive timing_drive_option(const Gait& gait, const std::string& timing_file);

}  // namespace gaittrust::cli
