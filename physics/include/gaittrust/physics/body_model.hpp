#pragma once
// The robot as a MuJoCo model (docs/physics.md "The model"): MJCF text generated from the chain,
// a capsule per link between its joints, a free joint on the head, hinges on the chain's axes,
// position servos, the floor. MuJoCo 2.2.2 has no model-editing API, so the text is the model.
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/physics/locomotion_settings.hpp>
#include <string>
#include <vector>

namespace gaittrust::physics {

// A link's capsule, in its frame (frame k of the chain: 0 = head).
struct LinkSegment {
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
};

// The capsules of frames 0 .. N: link k from its own joint (the frame origin) to the next joint;
// the head from the point mirrored through its chassis point to joint 0; the last link from its
// joint to the point mirrored through its chassis point (or, when that point is the joint, as
// long as the link before it). For the built-in chain: each module, centre to centre L apart.
std::vector<LinkSegment> link_segments(const RobotChain& chain);

// The head's orientation in the world at the zero pose: the chain runs back along world -x and
// joint `vertical_joint`'s axis is world +z, so a lateral wave bends in the floor's plane.
Eigen::Matrix3d start_orientation(const RobotChain& chain, int vertical_joint);

struct BodyModel {
  std::string mjcf;
  double total_mass_kg = 0.0;
  std::vector<std::string> body_names;  // "link_0" .. "link_N", MuJoCo bodies 1 .. N + 1
  std::vector<std::string> warnings;    // e.g. a link whose capsule is degenerate
};

BodyModel body_model(const RobotChain& chain, const LocomotionSettings& settings);

}  // namespace gaittrust::physics
