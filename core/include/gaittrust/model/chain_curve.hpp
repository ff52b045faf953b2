#pragma once
// The deviation curve of a gait on any serial chain (conventions.md section 18): the same chassis,
// deviation and angular speed as the built-in kernel (sections 4 and 5). Chains with the head
// frame at the identity and the camera on the head link (the built-in chain's and every URDF
// chain's layout) run in the vectorised kernel; any other sample by sample with Eigen. The
// built-in chain as a RobotChain gives the kernel's curve.
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/pose.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <memory>

namespace gaittrust {

// The gait must be valid and have the chain's joint count (check_joint_count); samples in
// [kMinSamples, kMaxSamples]. `robot` is kept in out.robot (shared, not copied).
void compute_curve(const Gait& gait, const std::shared_ptr<const RobotChain>& robot, int samples,
                   DeviationCurve& out, CurveParts parts = CurveParts::deviation_and_speed);
// With a null robot: the built-in kernel.
DeviationCurve compute_curve(const Gait& gait, const std::shared_ptr<const RobotChain>& robot,
                             int samples = kDefaultSamples);

// One pose on the chain: chain.positions are the chassis points, chain.rotations their frames'
// rotations; the camera is the chain's.
GaitPose evaluate_pose(const Gait& gait, const RobotChain& robot, double phase);

}  // namespace gaittrust
