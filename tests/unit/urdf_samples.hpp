#pragma once
// Small hand-written URDFs for the robot tests, and the built-in chain's geometry as URDF.
#include <cstdio>
#include <string>

namespace test_support {

// The built-in chain's geometry as URDF: the head link at the head module's centre, joint 0 half
// a module behind it, the next joints a module apart, axes -x / -y alternating. URDF points are
// link origins, here the joint locations (not the module centres).
inline std::string builtin_geometry_urdf(int joints, double module_length_m) {
  std::string x = "<?xml version=\"1.0\"?>\n<robot name=\"builtin\">\n";
  x += "<link name=\"m0\"><visual><geometry><box size=\"0.05 0.05 0.06\"/></geometry></visual>"
       "</link>\n";
  for (int j = 0; j < joints; ++j) {
    char line[512];
    const double z = j == 0 ? -0.5 * module_length_m : -module_length_m;
    std::snprintf(line, sizeof line,
                  "<link name=\"m%d\"/>\n<joint name=\"j%d\" type=\"%s\"><parent link=\"m%d\"/>"
                  "<child link=\"m%d\"/><origin xyz=\"0 0 %.17g\"/><axis xyz=\"%s\"/>"
                  "<limit lower=\"-1.5\" upper=\"1.5\" effort=\"%g\" velocity=\"%g\"/></joint>\n",
                  j + 1, j, j % 3 == 2 ? "continuous" : "revolute", j, j + 1, z,
                  j % 2 == 0 ? "-1 0 0" : "0 -1 0", 2.0 + j, 3.0 + j);
    x += line;
  }
  return x + "</robot>\n";
}

// A three-joint chain m0 - m1 - m2 - m3 with `extra` inserted before </robot>, joint j1's type
// `type` and joint j0's origin `origin`.
inline std::string small_urdf(const std::string& extra = "", const std::string& type = "revolute",
                              const std::string& origin = "0 0 -0.1") {
  return "<robot name=\"small\">\n"
         "<link name=\"m0\"><inertial><mass value=\"0.1\"/>"
         "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
         "izz=\"1\"/></inertial></link>\n"
         "<link name=\"m1\"/><link name=\"m2\"/><link name=\"m3\"/>\n"
         "<joint name=\"j0\" type=\"revolute\"><parent link=\"m0\"/><child link=\"m1\"/>"
         "<origin xyz=\"" +
         origin +
         "\"/><axis xyz=\"1 0 0\"/>"
         "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
         "<joint name=\"j1\" type=\"" +
         type +
         "\"><parent link=\"m1\"/><child link=\"m2\"/><origin xyz=\"0 0 -0.1\"/>"
         "<axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
         "</joint>\n"
         "<joint name=\"j2\" type=\"revolute\"><parent link=\"m2\"/><child link=\"m3\"/>"
         "<origin xyz=\"0 0 -0.1\"/><axis xyz=\"1 0 0\"/>"
         "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n" +
         extra + "</robot>\n";
}

}  // namespace test_support
