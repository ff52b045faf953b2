#include <gaittrust/error.hpp>
#include <gaittrust/io/builtin_urdf.hpp>
#include <gaittrust/io/urdf_robot.hpp>
#include <gaittrust/text/number_format.hpp>

namespace gaittrust::io {

namespace {

std::string num(double v) {
  return format_number(v);
}

// A robot name of letters, digits, '_' and '-' only (the gait's name may hold anything).
std::string robot_name(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    out += ok ? c : '_';
  }
  return out.empty() ? "gaittrust_snake" : out;
}

std::string xyz(double z) {
  return "0 0 " + num(z);
}

// A solid cylinder of the module's mass along its link's z axis, centred at `z`.
std::string module_body(const Robot& r, double z) {
  const double m = r.module_mass_kg, rad = r.module_radius_m, len = r.module_length_m;
  const double ixx = m * (3.0 * rad * rad + len * len) / 12.0;
  const double izz = 0.5 * m * rad * rad;
  return "    <inertial>\n      <origin xyz=\"" + xyz(z) + "\"/>\n      <mass value=\"" + num(m) +
         "\"/>\n      <inertia ixx=\"" + num(ixx) + "\" ixy=\"0\" ixz=\"0\" iyy=\"" + num(ixx) +
         "\" iyz=\"0\" izz=\"" + num(izz) + "\"/>\n    </inertial>\n    <collision>\n" +
         "      <origin xyz=\"" + xyz(z) + "\"/>\n      <geometry><cylinder radius=\"" + num(rad) +
         "\" length=\"" + num(len) + "\"/></geometry>\n    </collision>\n";
}

// The module's chassis point: its centre, `z` along the link frame (conventions.md 18).
std::string chassis_point(const std::string& link, double z) {
  const std::string point = link + kChassisPointSuffix;
  return "  <link name=\"" + point + "\"/>\n  <joint name=\"" + point +
         "_joint\" type=\"fixed\">\n    <parent link=\"" + link + "\"/>\n    <child link=\"" +
         point + "\"/>\n    <origin xyz=\"" + xyz(z) + "\"/>\n  </joint>\n";
}

// <limit> for a continuous joint: effort and velocity are both required by URDF; 0 is none.
std::string joint_limit(const Robot& r) {
  if (r.max_joint_speed_rad_s <= 0.0 && r.max_joint_torque_nm <= 0.0) {
    return "";
  }
  return "    <limit effort=\"" + num(r.max_joint_torque_nm) + "\" velocity=\"" +
         num(r.max_joint_speed_rad_s) + "\"/>\n";
}

}  // namespace

std::string format_builtin_urdf(const Gait& gait, const std::string& source) {
  if (!gait.robot.source.empty()) {
    throw InputError(source, "key robot.urdf",
                     "expected a gait on the built-in chain (this one names its URDF '" +
                         gait.robot.source.urdf + "')");
  }
  const Robot& r = gait.robot;
  const double half = -0.5 * r.module_length_m;
  std::string x = "<?xml version=\"1.0\"?>\n";
  x += "<!-- gaittrust's built-in alternating chain (docs/conventions.md 1, 3 and 18): " +
       std::to_string(r.joints) + " joints, modules " + num(r.module_length_m) +
       " m long. The camera looks along +z of module_0 (the head), the chain runs back along -z.\n"
       "     Each module's link frame sits at the joint in front of it (URDF turns a child about\n"
       "     its frame's origin), so its centre, the virtual chassis point, is marked by a fixed\n"
       "     child link module_N_chassis_point half a module behind; gaittrust reads that as\n"
       "     the point, other URDF readers ignore it. Axes: -x for even joints, -y for odd. -->\n";
  x += "<robot name=\"" + robot_name(gait.name) + "\">\n";
  x += "  <link name=\"module_0\">\n" + module_body(r, 0.0) + "  </link>\n";
  for (int j = 0; j < r.joints; ++j) {
    const std::string parent = "module_" + std::to_string(j);
    const std::string child = "module_" + std::to_string(j + 1);
    x += "  <link name=\"" + child + "\">\n" + module_body(r, half) + "  </link>\n";
    x += "  <joint name=\"joint_" + std::to_string(j) +
         "\" type=\"continuous\">\n    <parent link=\"" + parent + "\"/>\n    <child link=\"" +
         child + "\"/>\n    <origin xyz=\"" + xyz(j == 0 ? half : 2.0 * half) +
         "\"/>\n    <axis xyz=\"" + (j % 2 == 0 ? "-1 0 0" : "0 -1 0") + "\"/>\n" + joint_limit(r) +
         "  </joint>\n";
    x += chassis_point(child, half);
  }
  return x + "</robot>\n";
}

}  // namespace gaittrust::io
