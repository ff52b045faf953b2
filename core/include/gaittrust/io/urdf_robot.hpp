#pragma once
// URDF robot descriptions (conventions.md section 18), read with Debian's urdfdom: the serial
// chain of revolute and continuous joints from the head link to the tip, the chassis points and
// the camera, as a RobotChain. Mesh files are never opened.
#include <cstddef>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/model/robot_source.hpp>
#include <memory>
#include <string>
#include <string_view>

namespace gaittrust::io {

inline constexpr std::size_t kUrdfMaxBytes = std::size_t{16} << 20;
inline constexpr std::size_t kMaxUrdfLinks = 10000;
inline constexpr double kMaxUrdfCoordinate = 1e6;  // |x| of every origin, axis and limit number
// A fixed child link named `<point link>` + this suffix places that link's chassis point at its
// origin instead of the point link's own origin (conventions.md 18).
inline constexpr const char* kChassisPointSuffix = "_chassis_point";

// The chain `choice` selects (head_link, tip_link, camera_link, camera_axis; its urdf and joint
// mapping are not used here). InputError naming `source` and the link or joint for anything the
// rules refuse, and for what urdfdom refuses (its message, nothing on the console).
RobotChain parse_urdf_robot(std::string_view xml, const std::string& source,
                            const RobotSource& choice);
RobotChain read_urdf_robot(const std::string& path, const RobotSource& choice);

// The robot a gait is evaluated on: `override_source` (the command line's --robot and its
// options) over the gait's robot.source, the URDF path relative to the gait file's folder
// (gait_path; empty for a preset: relative to the working directory), the joint mapping applied
// and the joint count checked. Null when neither names a URDF.
std::shared_ptr<const RobotChain> load_gait_robot(const Gait& gait, const std::string& gait_path,
                                                  const RobotSource& override_source);

}  // namespace gaittrust::io
