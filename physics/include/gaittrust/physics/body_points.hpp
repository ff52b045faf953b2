#pragma once
// The simulated body's link points at a sample of a run (the points the virtual chassis is
// computed from): the head body's pose and the measured joint angles through the chain, as
// MuJoCo's bodies sit (body_model: body k + 1 at joint k's transform in body k).
#include <Eigen/Core>
#include <cstddef>
#include <gaittrust/model/pose.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <vector>

namespace gaittrust::physics {

// chain.points in the world at run sample `sample` (< run.time_s.size()).
std::vector<Eigen::Vector3d> body_points(const RobotChain& chain, const LocomotionRun& run,
                                         std::size_t sample);

// The simulated body at a sample as the 3D view draws a pose, in the world: chain.positions the
// points above, chain.rotations their frames', the chassis the run's, the camera's view
// direction and its deviation from the chassis' long axis (joint angles: the measured ones).
GaitPose simulated_pose(const RobotChain& chain, const LocomotionRun& run, std::size_t sample);

}  // namespace gaittrust::physics
