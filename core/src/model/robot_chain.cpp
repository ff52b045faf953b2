#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <numbers>

namespace gaittrust {

namespace {

struct AxisName {
  CameraAxis axis;
  const char* name;
};
constexpr AxisName kAxisNames[] = {{CameraAxis::plus_x, "+x"}, {CameraAxis::minus_x, "-x"},
                                   {CameraAxis::plus_y, "+y"}, {CameraAxis::minus_y, "-y"},
                                   {CameraAxis::plus_z, "+z"}, {CameraAxis::minus_z, "-z"}};

}  // namespace

Eigen::Matrix3d camera_axis_rotation(CameraAxis axis) {
  const double h = 0.5 * std::numbers::pi;
  switch (axis) {
    case CameraAxis::plus_x:
      return Eigen::AngleAxisd(h, Eigen::Vector3d::UnitY()).toRotationMatrix();
    case CameraAxis::minus_x:
      return Eigen::AngleAxisd(-h, Eigen::Vector3d::UnitY()).toRotationMatrix();
    case CameraAxis::plus_y:
      return Eigen::AngleAxisd(-h, Eigen::Vector3d::UnitX()).toRotationMatrix();
    case CameraAxis::minus_y:
      return Eigen::AngleAxisd(h, Eigen::Vector3d::UnitX()).toRotationMatrix();
    case CameraAxis::minus_z:
      return Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
    case CameraAxis::plus_z:
      break;
  }
  return Eigen::Matrix3d::Identity();
}

const char* camera_axis_name(CameraAxis axis) {
  for (const AxisName& a : kAxisNames) {
    if (a.axis == axis) {
      return a.name;
    }
  }
  return "+z";
}

bool parse_camera_axis(const std::string& text, CameraAxis* axis) {
  for (const AxisName& a : kAxisNames) {
    if (text == a.name) {
      *axis = a.axis;
      return true;
    }
  }
  return false;
}

double RobotChain::max_joint_speed_rad_s() const {
  double v = std::numeric_limits<double>::infinity();
  for (const ChainJoint& j : joints) {
    v = std::min(v, j.velocity_rad_s);
  }
  return v;
}

double RobotChain::max_joint_torque_nm() const {
  double v = std::numeric_limits<double>::infinity();
  for (const ChainJoint& j : joints) {
    v = std::min(v, j.effort_nm);
  }
  return v;
}

RobotChain builtin_chain(const Robot& robot) {
  RobotChain chain;
  chain.name = "built-in alternating chain";
  const Eigen::Vector3d half(0.0, 0.0, -0.5 * robot.module_length_m);
  chain.points.push_back(ChainPoint{0, Eigen::Vector3d::Zero()});
  chain.frame_names.push_back("module_0");
  for (int j = 0; j < robot.joints; ++j) {
    ChainJoint joint;
    joint.name = "joint_" + std::to_string(j);
    // Frame j + 1 sits at joint j: joint 0 half a module behind the head's centre, the next ones
    // a whole module apart.
    joint.origin.translation() = j == 0 ? half : Eigen::Vector3d(2.0 * half);
    // R_{j+1} = R_j Rot(axis_j, -alpha_j) = R_j Rot(-axis_j, alpha_j).
    joint.axis = (j % 2 == 0) ? -Eigen::Vector3d::UnitX() : -Eigen::Vector3d::UnitY();
    chain.joints.push_back(joint);
    chain.points.push_back(ChainPoint{j + 1, half});
    chain.frame_names.push_back("module_" + std::to_string(j + 1));
  }
  return chain;
}

void chain_frames(const RobotChain& chain, std::span<const double> alpha_rad,
                  std::vector<Eigen::Isometry3d>& frames) {
  const std::size_t n = chain.joints.size();
  frames.resize(n + 1);
  frames[0] = chain.root_pose;
  for (std::size_t j = 0; j < n; ++j) {
    const ChainJoint& joint = chain.joints[j];
    const double q = joint.sign * alpha_rad[j] + joint.offset_rad;
    frames[j + 1] = frames[j] * joint.origin * Eigen::AngleAxisd(q, joint.axis);
  }
}

void set_joint_mapping(RobotChain& chain, const std::vector<double>& signs,
                       const std::vector<double>& offsets_rad, const std::string& source) {
  const std::size_t n = chain.joints.size();
  auto check_length = [&](const std::vector<double>& v, const char* key) {
    if (!v.empty() && v.size() != n) {
      throw InputError(source, std::string("key ") + key,
                       "expected " + std::to_string(n) + " values (the robot's movable joints, " +
                           chain.name + "), got " + std::to_string(v.size()));
    }
  };
  check_length(signs, "robot.joint_signs");
  check_length(offsets_rad, "robot.joint_offsets_rad");
  for (std::size_t j = 0; j < n; ++j) {
    // Appended, not "[" + ...: GCC 12 warns falsely (-Wrestrict) on that form.
    std::string index(1, '[');
    index += std::to_string(j);
    index += ']';
    if (!signs.empty()) {
      if (signs[j] != 1.0 && signs[j] != -1.0) {
        throw InputError(source, "key robot.joint_signs" + index, "expected +1 or -1");
      }
      chain.joints[j].sign = signs[j];
    }
    if (!offsets_rad.empty()) {
      if (!std::isfinite(offsets_rad[j]) || std::fabs(offsets_rad[j]) > kMaxAbsAngleRad) {
        throw InputError(source, "key robot.joint_offsets_rad" + index,
                         "expected a finite angle within +-1000 rad");
      }
      chain.joints[j].offset_rad = offsets_rad[j];
    }
  }
}

void check_joint_count(const Gait& gait, const RobotChain& chain, const std::string& source) {
  if (gait.robot.joints != chain.joint_count()) {
    throw InputError(source, "",
                     "expected a gait with the robot's " + std::to_string(chain.joint_count()) +
                         " movable joints (" + chain.name + "), the gait has " +
                         std::to_string(gait.robot.joints) + " (robot.joints)");
  }
}

}  // namespace gaittrust
