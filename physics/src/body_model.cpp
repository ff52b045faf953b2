#include <algorithm>
#include <cstdio>
#include <gaittrust/physics/body_model.hpp>
#include <gaittrust/physics/link_inertia.hpp>
#include <gaittrust/text/number_format.hpp>
#include <random>
#include <sstream>

namespace gaittrust::physics {

namespace {

std::string num(double v) {
  return io::format_number(v);
}

std::string vec(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

// MuJoCo's quaternion order is w x y z.
std::string quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

// The shortest link length, for links that have no length of their own.
double typical_length(const std::vector<LinkSegment>& segments) {
  double length = 0.0;
  for (const LinkSegment& s : segments) {
    length = std::max(length, (s.to - s.from).norm());
  }
  return length > 0.0 ? length : 0.05;
}

// The point of `chain` in frame k, when one lies there.
const ChainPoint* point_in_frame(const RobotChain& chain, int k) {
  for (const ChainPoint& p : chain.points) {
    if (p.frame == k) {
      return &p;
    }
  }
  return nullptr;
}

}  // namespace

std::vector<LinkSegment> link_segments(const RobotChain& chain) {
  const int n = chain.joint_count();
  std::vector<LinkSegment> segments(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k < n; ++k) {
    segments[k].to = chain.joints[k].origin.translation();
  }
  // The head: mirrored through its chassis point (the built-in head's centre), so it reaches
  // forward of its point as far as joint 0 is behind it.
  if (const ChainPoint* head = point_in_frame(chain, 0);
      head && (head->offset_m - segments[0].to).norm() > 1e-12) {
    segments[0].from = 2.0 * head->offset_m - segments[0].to;
  }
  const double fallback = typical_length(segments);
  LinkSegment& last = segments[n];
  if (const ChainPoint* tail = point_in_frame(chain, n); tail && tail->offset_m.norm() > 1e-12) {
    last.to = 2.0 * tail->offset_m;
  } else {
    // Along the previous link's direction, in this frame.
    const Eigen::Vector3d dir = chain.joints[n - 1].origin.translation();
    const Eigen::Matrix3d back = chain.joints[n - 1].origin.linear().transpose();
    last.to = dir.norm() > 1e-12 ? Eigen::Vector3d(back * dir.normalized() * fallback)
                                 : Eigen::Vector3d(0.0, 0.0, -fallback);
  }
  return segments;
}

Eigen::Matrix3d start_orientation(const RobotChain& chain, int vertical_joint) {
  std::vector<double> zeros(chain.joints.size(), 0.0);
  std::vector<Eigen::Isometry3d> frames;
  RobotChain unrooted = chain;
  unrooted.root_pose = Eigen::Isometry3d::Identity();
  chain_frames(unrooted, zeros, frames);
  // Long direction: head point to the last frame's origin; vertical: the chosen joint's axis.
  const Eigen::Vector3d back = (frames.back().translation() - frames.front().translation());
  const int j = std::clamp(vertical_joint, 0, chain.joint_count() - 1);
  const Eigen::Vector3d up =
      (frames[j].linear() * chain.joints[j].origin.linear() * chain.joints[j].axis);
  Eigen::Vector3d x = -back.normalized();
  Eigen::Vector3d z = (up - up.dot(x) * x);
  if (z.norm() < 1e-9) {
    z = x.unitOrthogonal();
  }
  z.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d head_in_world_basis;  // rows: the world axes in head coordinates
  head_in_world_basis.row(0) = x;
  head_in_world_basis.row(1) = y;
  head_in_world_basis.row(2) = z;
  return head_in_world_basis;
}

namespace {

void write_floor(std::ostringstream& xml, const LocomotionSettings& s, double mu_contact) {
  const std::string friction = num(mu_contact) + " 0.005 0.0001";
  xml << "    <geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"1\" conaffinity=\"2\" "
         "condim=\"3\" solref=\"0.005 1\" friction=\""
      << friction << "\"/>\n";
  if (s.ground.kind != GroundKind::bumps) {
    return;
  }
  // Spheres whose tops stand bump_height_m above the floor, on a jittered 0.2 m grid over
  // 4 m x 4 m around the start; the seed draws them (std::mt19937: the same seed, the same floor).
  std::mt19937 random(s.seed);
  std::uniform_real_distribution<double> jitter(-0.08, 0.08);
  const double radius = 0.05;
  for (int i = -10; i <= 10; ++i) {
    for (int k = -10; k <= 10; ++k) {
      const Eigen::Vector3d c(0.2 * i + jitter(random), 0.2 * k + jitter(random),
                              s.ground.bump_height_m - radius);
      xml << "    <geom type=\"sphere\" size=\"" << num(radius) << "\" pos=\"" << vec(c)
          << "\" contype=\"1\" conaffinity=\"2\" condim=\"3\" solref=\"0.005 1\" friction=\""
          << friction << "\"/>\n";
    }
  }
}

std::string contact_attributes(double mu_contact) {
  return " contype=\"2\" conaffinity=\"1\" condim=\"3\" solref=\"0.005 1\" friction=\"" +
         num(mu_contact) + " 0.005 0.0001\"";
}

std::string link_name(const RobotChain& chain, int k) {
  return k < static_cast<int>(chain.frame_names.size()) ? chain.frame_names[k]
                                                        : "link_" + std::to_string(k);
}

// The capsule between the link's joints (a sphere when they coincide), `mass` written when > 0.
void write_segment(std::ostringstream& xml, const std::string& indent, const LinkSegment& seg,
                   double radius, double mass, const std::string& contact) {
  if ((seg.to - seg.from).norm() < 1e-9) {
    xml << indent << "<geom type=\"sphere\" size=\"" << num(radius) << "\"";
  } else {
    xml << indent << "<geom type=\"capsule\" fromto=\"" << vec(seg.from) << " " << vec(seg.to)
        << "\" size=\"" << num(radius) << "\"";
  }
  if (mass > 0.0) {
    xml << " mass=\"" << num(mass) << "\"";
  }
  xml << contact << "/>\n";
}

void write_shape(std::ostringstream& xml, const std::string& indent, const ChainShape& shape,
                 const std::string& contact) {
  const Eigen::Vector3d& z = shape.size;
  const std::string size = shape.kind == ShapeKind::box        ? vec(0.5 * z)
                           : shape.kind == ShapeKind::cylinder ? num(z.x()) + " " + num(0.5 * z.y())
                                                               : num(z.x());
  const char* type = shape.kind == ShapeKind::box        ? "box"
                     : shape.kind == ShapeKind::cylinder ? "cylinder"
                                                         : "sphere";
  xml << indent << "<geom type=\"" << type << "\" size=\"" << size << "\" pos=\""
      << vec(shape.pose.translation()) << "\" quat=\"" << quat(shape.pose.linear()) << "\""
      << contact << "/>\n";
}

// The mass parts of a URDF body: its inertials (an implausible one replaced by the solid of its
// link's shape, with a warning), or with --inertia geometry (or no mass given) the solids of its
// shapes sharing the body's mass by volume.
std::vector<MassPart> urdf_mass_parts(const ChainBody& body, const std::vector<ChainShape>& usable,
                                      const LocomotionSettings& s, BodyModel& model) {
  double mass = 0.0;
  for (const ChainInertial& in : body.inertials) {
    mass += std::max(0.0, in.mass_kg);
  }
  std::vector<MassPart> parts;
  if (s.inertia == InertiaSource::urdf && mass > 0.0) {
    for (const ChainInertial& in : body.inertials) {
      const auto shape = std::find_if(usable.begin(), usable.end(),
                                      [&](const ChainShape& c) { return c.link == in.link; });
      const double ratio = shape == usable.end() ? 1.0 : inertia_ratio(in, *shape);
      if (in.mass_kg > 0.0 &&
          (ratio > kImplausibleInertiaRatio || ratio < 1.0 / kImplausibleInertiaRatio)) {
        char times[32];  // 3 digits: 8.17e+06, not 8169118.381691772
        std::snprintf(times, sizeof times, "%.3g", ratio);
        model.warnings.push_back(
            "link " + in.link + ": its URDF inertia is " + std::string(times) +
            " times a solid of its mass and collision shape; that solid's is used "
            "(--inertia geometry recomputes every link)");
        parts.push_back(solid_part(*shape, in.mass_kg));
      } else if (in.mass_kg > 0.0) {
        parts.push_back(inertial_part(in));
      }
    }
    return parts;
  }
  double volume = 0.0;
  for (const ChainShape& c : usable) {
    volume += shape_volume_m3(c);
  }
  const double body_mass = mass > 0.0 ? mass : s.module_mass_kg;
  for (const ChainShape& c : usable) {
    parts.push_back(solid_part(c, body_mass * shape_volume_m3(c) / volume));
  }
  return parts;
}

// One link's geoms (and, for a URDF body, its <inertial>).
void write_link(std::ostringstream& xml, const std::string& indent, const RobotChain& chain, int k,
                const LinkSegment& seg, const LocomotionSettings& s, BodyModel& model) {
  const std::string contact = contact_attributes(s.friction * std::min(1.0, s.friction_ratio));
  if (chain.bodies.empty()) {
    write_segment(xml, indent, seg, s.module_radius_m, s.module_mass_kg, contact);
    model.total_mass_kg += s.module_mass_kg;
    return;
  }
  const ChainBody& body = chain.bodies[k];
  std::vector<ChainShape> usable;
  for (const ChainShape& c : body.shapes) {
    if (c.kind != ShapeKind::mesh && shape_volume_m3(c) > 0.0 && c.size.allFinite()) {
      usable.push_back(c);
    }
  }
  if (usable.size() < body.shapes.size()) {
    model.warnings.push_back("link " + link_name(chain, k) +
                             ": a collision mesh (or empty shape) is not loaded");
  }
  if (usable.empty()) {
    // No shape of its own: the capsule between its joints stands in.
    ChainShape capsule_solid{link_name(chain, k), ShapeKind::cylinder,
                             Eigen::Isometry3d::Identity(),
                             Eigen::Vector3d(s.module_radius_m, (seg.to - seg.from).norm(), 0.0)};
    const Eigen::Vector3d dir = seg.to - seg.from;
    capsule_solid.pose.translation() = 0.5 * (seg.from + seg.to);
    if (dir.norm() > 1e-9) {
      capsule_solid.pose.linear() =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir).toRotationMatrix();
    } else {
      capsule_solid.kind = ShapeKind::sphere;
    }
    write_segment(xml, indent, seg, s.module_radius_m, 0.0, contact);
    usable.push_back(capsule_solid);
  }
  for (const ChainShape& c : body.shapes) {
    if (c.kind != ShapeKind::mesh && shape_volume_m3(c) > 0.0 && c.size.allFinite()) {
      write_shape(xml, indent, c, contact);
    }
  }
  const std::vector<MassPart> parts = urdf_mass_parts(body, usable, s, model);
  MassPart total = combine(parts);
  if (!(total.mass_kg > 0.0)) {
    total = solid_part(usable.front(), s.module_mass_kg);
  }
  const Eigen::Matrix3d& i = total.inertia_kg_m2;
  const double floor = 1e-12;
  xml << indent << "<inertial pos=\"" << vec(total.centre) << "\" mass=\"" << num(total.mass_kg)
      << "\" fullinertia=\"" << num(std::max(i(0, 0), floor)) << " "
      << num(std::max(i(1, 1), floor)) << " " << num(std::max(i(2, 2), floor)) << " "
      << num(i(0, 1)) << " " << num(i(0, 2)) << " " << num(i(1, 2)) << "\"/>\n";
  model.total_mass_kg += total.mass_kg;
}

}  // namespace

BodyModel body_model(const RobotChain& chain, const LocomotionSettings& s) {
  BodyModel model;
  const std::vector<LinkSegment> segments = link_segments(chain);
  const int n = chain.joint_count();
  const double g = 9.81;
  const double slope = s.ground.kind == GroundKind::slope ? s.ground.slope_deg * M_PI / 180.0 : 0.0;
  // The floor is z = 0 of the world; a slope tilts gravity instead (uphill is +x).
  const Eigen::Vector3d gravity(-g * std::sin(slope), 0.0, -g * std::cos(slope));
  // Anisotropy: MuJoCo's contact takes the smaller coefficient every way; the excess along the
  // other direction is a force of the simulation's own (anisotropic_friction.hpp).
  const double mu_contact = s.friction * std::min(1.0, s.friction_ratio);
  std::ostringstream xml;
  xml << "<mujoco model=\"gaittrust\">\n"
         "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"auto\" "
         "balanceinertia=\"true\"/>\n"
         "  <option timestep=\""
      << num(s.dt_s) << "\" gravity=\"" << vec(gravity)
      << "\" integrator=\"Euler\" cone=\"elliptic\"/>\n"
         "  <worldbody>\n";
  write_floor(xml, s, mu_contact);
  const Eigen::Matrix3d head = start_orientation(chain, s.vertical_joint);
  std::string indent = "    ";
  for (int k = 0; k <= n; ++k) {
    const std::string name = "link_" + std::to_string(k);
    model.body_names.push_back(name);
    if (k == 0) {
      xml << indent << "<body name=\"" << name << "\" pos=\"0 0 " << num(s.module_radius_m)
          << "\" quat=\"" << quat(head) << "\">\n"
          << indent << "  <freejoint name=\"root\"/>\n";
    } else {
      const ChainJoint& joint = chain.joints[k - 1];
      xml << indent << "<body name=\"" << name << "\" pos=\"" << vec(joint.origin.translation())
          << "\" quat=\"" << quat(joint.origin.linear()) << "\">\n"
          << indent << "  <joint name=\"joint_" << k - 1 << "\" type=\"hinge\" axis=\""
          << vec(joint.axis) << "\" damping=\"" << num(s.servo_kd_nm_s_rad) << "\"/>\n";
    }
    write_link(xml, indent + "  ", chain, k, segments[k], s, model);
    indent += "  ";
  }
  for (int k = n; k >= 0; --k) {
    indent.resize(indent.size() - 2);
    xml << indent << "</body>\n";
  }
  xml << "  </worldbody>\n  <actuator>\n";
  for (int j = 0; j < n; ++j) {
    xml << "    <position name=\"servo_" << j << "\" joint=\"joint_" << j << "\" kp=\""
        << num(s.servo_kp_nm_rad) << "\"";
    if (std::isfinite(s.max_joint_torque_nm)) {
      xml << " forcerange=\"" << num(-s.max_joint_torque_nm) << " " << num(s.max_joint_torque_nm)
          << "\"";
    }
    xml << "/>\n";
  }
  xml << "  </actuator>\n</mujoco>\n";
  model.mjcf = xml.str();
  return model;
}

}  // namespace gaittrust::physics
