// gaittrust.Robot: a URDF robot (conventions.md 18) for curve(gait, robot=...) and
// trust_table(gait, rule, robot=...). A Robot holds the core's RobotChain, shared, not copied.
#include <pybind11/stl.h>

#include <gaittrust/error.hpp>
#include <gaittrust/io/urdf_robot.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/text/text_file.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "robot_handle.hpp"

namespace py = pybind11;

namespace gaittrust::python {

namespace {

RobotHandle from_urdf(const std::string& path, const std::optional<std::string>& head_link,
                      const std::optional<std::string>& tip_link,
                      const std::optional<std::string>& camera_link,
                      const std::optional<std::string>& camera_axis) {
  RobotSource choice;
  choice.head_link = head_link.value_or("");
  choice.tip_link = tip_link.value_or("");
  choice.camera_link = camera_link.value_or("");
  choice.camera_axis = camera_axis.value_or("");
  RobotHandle h;
  h.urdf_xml = io::read_text_file(path, io::kUrdfMaxBytes);
  h.source = path;
  h.choice = choice;
  h.chain = std::make_shared<const RobotChain>(io::parse_urdf_robot(h.urdf_xml, path, choice));
  return h;
}

py::tuple robot_state(const RobotHandle& h) {
  return py::make_tuple(h.urdf_xml, h.source, h.choice.head_link, h.choice.tip_link,
                        h.choice.camera_link, h.choice.camera_axis);
}

RobotHandle robot_of_state(const py::tuple& t) {
  if (t.size() != 6) {
    throw InputError("Robot", "state", "expected the 6 values a Robot pickles");
  }
  RobotHandle h;
  h.urdf_xml = t[0].cast<std::string>();
  h.source = t[1].cast<std::string>();
  h.choice.head_link = t[2].cast<std::string>();
  h.choice.tip_link = t[3].cast<std::string>();
  h.choice.camera_link = t[4].cast<std::string>();
  h.choice.camera_axis = t[5].cast<std::string>();
  h.chain = std::make_shared<const RobotChain>(
      io::parse_urdf_robot(h.urdf_xml, "pickled Robot " + h.source, h.choice));
  return h;
}

}  // namespace

void bind_robot(py::module_& m) {
  py::class_<RobotHandle>(m, "Robot",
                          "A robot as a serial chain of revolute joints, read from URDF "
                          "(conventions.md 18)")
      .def_static("from_urdf", &from_urdf, py::arg("path"), py::arg("head_link") = py::none(),
                  py::arg("tip_link") = py::none(), py::arg("camera_link") = py::none(),
                  py::arg("camera_axis") = py::none(),
                  "Reads a URDF file (InputError naming the file and the link or joint)")
      .def_property_readonly("name", [](const RobotHandle& h) { return h.chain->name; })
      .def_property_readonly("joints", [](const RobotHandle& h) { return h.chain->joint_count(); })
      .def_property_readonly("joint_names",
                             [](const RobotHandle& h) {
                               std::vector<std::string> names;
                               for (const ChainJoint& j : h.chain->joints) {
                                 names.push_back(j.name);
                               }
                               return names;
                             })
      .def_property_readonly("link_names",
                             [](const RobotHandle& h) { return h.chain->frame_names; })
      .def_property_readonly("max_joint_speed_rad_s",
                             [](const RobotHandle& h) { return h.chain->max_joint_speed_rad_s(); })
      .def_property_readonly("max_joint_torque_nm",
                             [](const RobotHandle& h) { return h.chain->max_joint_torque_nm(); })
      // As its URDF text and link choice, parsed again where it is unpickled.
      .def(py::pickle(&robot_state, &robot_of_state))
      .def("__repr__", [](const RobotHandle& h) {
        return "<gaittrust.Robot " + h.chain->name + ", " + std::to_string(h.chain->joint_count()) +
               " joints>";
      });
}

}  // namespace gaittrust::python
