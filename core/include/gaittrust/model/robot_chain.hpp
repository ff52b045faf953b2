#pragma once
// A robot as a serial chain of movable joints (conventions.md section 18): the built-in alternating
// chain and a URDF robot are both one of these, so the curve, trust, timing and sweep take a robot
// without knowing where it came from. Nothing here reads a file.
#include <Eigen/Geometry>
#include <gaittrust/model/gait.hpp>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace gaittrust {

struct ChainJoint {
  std::string name;
  // The fixed transform from the previous frame (frame 0, the head link, for joint 0; frame j for
  // joint j), composed through any fixed joints between them.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the joint frame
  // Limits; absent ones are infinite.
  double lower_rad = -std::numeric_limits<double>::infinity();
  double upper_rad = std::numeric_limits<double>::infinity();
  double velocity_rad_s = std::numeric_limits<double>::infinity();
  double effort_nm = std::numeric_limits<double>::infinity();
  // q_j = sign * alpha_j + offset: the gait's angle mapped onto the joint's convention.
  double sign = 1.0;
  double offset_rad = 0.0;
};

// A point of the virtual chassis: `offset_m` in frame `frame` (0 = head link, j + 1 = the child
// frame of joint j).
struct ChainPoint {
  int frame = 0;
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();
};

// The six camera axes of a link frame.
enum class CameraAxis { plus_x, minus_x, plus_y, minus_y, plus_z, minus_z };

// The shortest rotation taking +z onto the axis (about x by pi for -z).
Eigen::Matrix3d camera_axis_rotation(CameraAxis axis);
// "+x", "-x", ... ; parse returns false for anything else.
const char* camera_axis_name(CameraAxis axis);
bool parse_camera_axis(const std::string& text, CameraAxis* axis);

struct ChainCamera {
  int frame = 0;
  // A fixed rotation in that frame whose +z is the camera axis (a fixed link's rotation times
  // camera_axis_rotation); the gait's camera mount M acts on top: d = R_frame * rotation * M * e_z.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

// A link's collision shape and inertial element, placed in a chain frame (URDF robots; physics
// builds its bodies from them, the curve never reads them). size: a box's edge lengths, a
// cylinder's (radius, length, 0) along its z, a sphere's (radius, 0, 0); a mesh is not opened.
enum class ShapeKind { box, cylinder, sphere, mesh };
struct ChainShape {
  std::string link;
  ShapeKind kind = ShapeKind::box;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in the frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};
struct ChainInertial {
  std::string link;
  double mass_kg = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre of mass, inertia axes
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();
};
// What hangs rigidly on one frame: its link and the links fixed to it.
struct ChainBody {
  std::vector<ChainShape> shapes;
  std::vector<ChainInertial> inertials;
};

struct RobotChain {
  std::string name;
  // The head link's pose in the frame the chain is computed in (identity for a URDF and the
  // built-in chain; any rigid transform gives the same curve).
  Eigen::Isometry3d root_pose = Eigen::Isometry3d::Identity();
  std::vector<ChainJoint> joints;
  std::vector<ChainPoint> points;  // joints.size() + 1; points[0] is the head point p_0
  ChainCamera camera;
  // Link names of the frames (frame 0 = head link), for messages and drawings; may be empty.
  std::vector<std::string> frame_names;
  // Per frame (joints.size() + 1), from a URDF; empty for the built-in chain.
  std::vector<ChainBody> bodies;

  int joint_count() const { return static_cast<int>(joints.size()); }
  // The smallest joint limits (infinity when no joint has one).
  double max_joint_speed_rad_s() const;
  double max_joint_torque_nm() const;
};

// The built-in alternating chain of conventions.md sections 1 and 3 as a RobotChain: head frame
// identity, frame j + 1 at joint j (origins (0, 0, -L/2) for joint 0, (0, 0, -L) after), axis -x
// (even) or -y (odd joints), points at the module centres ((0, 0, -L/2) in each child frame),
// camera +z of the head.
RobotChain builtin_chain(const Robot& robot);

// Frames 0 .. N of the chain at joint angles alpha (gait convention; the sign and offset are
// applied here): frame_child = frame_parent * origin * Rot(axis, sign alpha + offset).
void chain_frames(const RobotChain& chain, std::span<const double> alpha_rad,
                  std::vector<Eigen::Isometry3d>& frames);

// Sets the joints' signs and offsets (empty: all +1 / 0); InputError naming `source` and the key
// robot.joint_signs / robot.joint_offsets_rad when a length differs from the joint count, a sign
// is not +1 or -1, or an offset is not finite or beyond kMaxAbsAngleRad.
void set_joint_mapping(RobotChain& chain, const std::vector<double>& signs,
                       const std::vector<double>& offsets_rad, const std::string& source);

// Throws InputError naming `source` unless the gait has as many joints as the chain.
void check_joint_count(const Gait& gait, const RobotChain& chain, const std::string& source);

}  // namespace gaittrust
