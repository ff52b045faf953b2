#pragma once
// A gait as the simulation's drive (docs/physics.md "The drive") and the settings its robot keys
// give (docs/physics.md "Parameters and their defaults"): one place for `gaittrust locomote` and
// the workbench's Locomotion readout, `simulate --motion physics` and `optimize`'s physics
// objectives, so all run the same simulation for the same gait.
#include <functional>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <gaittrust/physics/locomotion_settings.hpp>
#include <gaittrust/timing/timing_table.hpp>
#include <memory>
#include <string>

namespace gaittrust::physics {

struct GaitDrive {
  JointDrive joints;
  double cycle_s = 1.0;  // one cycle of the drive
  std::string name;      // report.json's "drive": "gait", "timing F", "commands F"
  // The gait phase the commands are at, in [0, 1) (the gait's own convention: a negative temporal
  // frequency runs it backwards, conventions.md 2); simulate's camera path follows it. The same
  // function as joints.phase, which the run records per sample.
  std::function<double(double t_s)> phase;
};

// The gait's angles at phase = omega t / 2 pi (omega != 0; its sign is the direction).
GaitDrive gait_drive(const Gait& gait, double omega_rad_s);
// The table's phase, its knots followed cycle after cycle from phase 0 at t = 0 (as
// `simulate --timing`); `name` is the drive's ("timing F").
GaitDrive timing_drive(const Gait& gait, std::shared_ptr<const TimingTable> table,
                       std::string name);

// The joint whose axis starts vertical: the gait's first lateral one (0 if none).
int first_lateral_joint(const Gait& gait);

// The settings a gait (null: none, a command log) and the chain give: the gait's module radius
// and mass, the speed and torque limits (the chain's URDF limits, else the gait's when > 0, else
// the defaults), the URDF's inertials when the chain has bodies, the first lateral joint
// vertical. The rest are LocomotionSettings' defaults; `locomote`'s options go over them.
LocomotionSettings gait_defaults(const RobotChain& chain, const Gait* gait);

}  // namespace gaittrust::physics
