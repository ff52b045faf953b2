#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/urdf_robot.hpp>
#include <gaittrust/text/text_file.hpp>
#include <map>
#include <mutex>
#include <set>

namespace gaittrust::io {

namespace {

// urdfdom reports through console_bridge; its errors become our message, nothing reaches stderr.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      messages_ += (messages_.empty() ? "" : "; ") + text;
    }
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

urdf::ModelInterfaceSharedPtr run_urdfdom(const std::string& xml, const std::string& source) {
  static std::mutex mutex;  // console_bridge's handler is process-wide
  const std::lock_guard<std::mutex> lock(mutex);
  CapturedLog log;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&log);
  urdf::ModelInterfaceSharedPtr model;
  std::string thrown;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    thrown = e.what();
  }
  console_bridge::useOutputHandler(previous);
  if (!model) {
    std::string why = thrown.empty() ? log.messages() : thrown;
    throw InputError(source, "",
                     "expected a URDF robot description (urdfdom: " +
                         (why.empty() ? std::string("not a valid URDF") : why) + ")");
  }
  return model;
}

bool finite_coordinate(double v) {
  return std::isfinite(v) && std::fabs(v) < kMaxUrdfCoordinate;
}

// Every joint's origin, axis and limits: finite and within kMaxUrdfCoordinate.
void check_joint_numbers(const urdf::ModelInterface& model, const std::string& source) {
  for (const auto& [name, joint] : model.joints_) {
    const urdf::Pose& p = joint->parent_to_joint_origin_transform;
    const double origin[] = {p.position.x, p.position.y, p.position.z, p.rotation.x,
                             p.rotation.y, p.rotation.z, p.rotation.w};
    const double axis[] = {joint->axis.x, joint->axis.y, joint->axis.z};
    for (double v : origin) {
      if (!finite_coordinate(v)) {
        throw InputError(source, "joint " + name,
                         "expected a finite <origin> within +-1e6 (xyz in m, rpy in rad)");
      }
    }
    for (double v : axis) {
      if (!finite_coordinate(v)) {
        throw InputError(source, "joint " + name, "expected a finite <axis>");
      }
    }
    if (joint->limits) {
      const urdf::JointLimits& l = *joint->limits;
      for (double v : {l.lower, l.upper, l.effort, l.velocity}) {
        if (!std::isfinite(v) || std::fabs(v) >= kMaxUrdfCoordinate) {
          throw InputError(source, "joint " + name, "expected finite <limit> values within +-1e6");
        }
      }
    }
  }
}

// Every link has at most one parent joint and every link reaches the root going up: no loop
// (urdfdom takes a second parent joint of a link silently, and a cycle apart from the root).
void check_tree(const urdf::ModelInterface& model, const std::string& source) {
  std::map<std::string, std::string> parent_joint;
  for (const auto& [name, joint] : model.joints_) {
    const auto [it, first] = parent_joint.emplace(joint->child_link_name, name);
    if (!first) {
      throw InputError(source, "link " + joint->child_link_name,
                       "expected one parent joint, got " + it->second + " and " + name +
                           " (a loop: URDF describes trees)");
    }
  }
  // With one parent each, a link the root does not reach hangs in a cycle (urdfdom found one
  // root, the only link without a parent).
  std::set<const urdf::Link*> reached;
  std::vector<const urdf::Link*> todo{model.getRoot().get()};
  while (!todo.empty()) {
    const urdf::Link* l = todo.back();
    todo.pop_back();
    if (reached.insert(l).second) {
      for (const auto& child : l->child_links) {
        todo.push_back(child.get());
      }
    }
  }
  for (const auto& [name, link] : model.links_) {
    if (!reached.count(link.get())) {
      throw InputError(
          source, "link " + name,
          "expected a path up to the root link " + model.getRoot()->name + ", found a loop");
    }
  }
}

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

bool movable(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS;
}

bool has_geometry(const urdf::Link& l) {
  return l.visual || l.collision || l.inertial || !l.visual_array.empty() ||
         !l.collision_array.empty();
}

urdf::LinkConstSharedPtr named_link(const urdf::ModelInterface& model, const std::string& name,
                                    const std::string& source, const char* option) {
  urdf::LinkConstSharedPtr link = model.getLink(name);
  if (!link) {
    throw InputError(source, std::string(option) + " " + name,
                     "expected the name of a link of robot '" + model.getName() + "'");
  }
  return link;
}

// Links whose subtree holds a joint that is not fixed (those a chain can continue into).
std::set<const urdf::Link*> links_above_joints(const urdf::ModelInterface& model) {
  std::set<const urdf::Link*> marked;
  for (const auto& [name, joint] : model.joints_) {
    if (joint->type == urdf::Joint::FIXED) {
      continue;
    }
    for (urdf::LinkConstSharedPtr l = model.getLink(joint->parent_link_name);
         l && marked.insert(l.get()).second; l = l->getParent()) {
    }
  }
  return marked;
}

// The links from `start` to the tip: down to `tip` when given, else down through the one child
// that leads to a movable joint (a second one is a branch: an error naming the link).
std::vector<const urdf::Link*> chain_path(const urdf::ModelInterface& model,
                                          const urdf::Link* start, const urdf::Link* tip,
                                          const std::string& source) {
  std::vector<const urdf::Link*> path;
  if (tip) {
    for (const urdf::Link* l = tip; l; l = l->getParent().get()) {
      path.push_back(l);
      if (l == start) {
        std::reverse(path.begin(), path.end());
        return path;
      }
    }
    throw InputError(source, "tip link " + tip->name,
                     "expected a link below the head link " + start->name);
  }
  const std::set<const urdf::Link*> above = links_above_joints(model);
  for (const urdf::Link* l = start; l;) {
    path.push_back(l);
    std::vector<const urdf::Link*> next;
    for (const auto& child : l->child_links) {
      const bool joint_to_it =
          child->parent_joint && child->parent_joint->type != urdf::Joint::FIXED;
      if (joint_to_it || above.count(child.get())) {
        next.push_back(child.get());
      }
    }
    if (next.size() > 1) {
      std::string names;
      for (const urdf::Link* n : next) {
        names += (names.empty() ? "" : ", ") + n->name;
      }
      throw InputError(source, "link " + l->name,
                       "expected a serial chain: the robot branches here into " + names +
                           "; choose the chain's end with --tip-link (or robot.tip_link)");
    }
    l = next.empty() ? nullptr : next.front();
  }
  return path;
}

// Where a link sits: in chain frame `frame` (0 = head link, j + 1 = joint j's child), at
// `in_frame`.
struct LinkPlace {
  int frame = 0;
  Eigen::Isometry3d in_frame = Eigen::Isometry3d::Identity();
};

// The head's index on the path: the named one is the path's start; else the first link with a
// visual, collision or inertial element (the root when none has), with no movable joint before it.
std::size_t head_index(const std::vector<const urdf::Link*>& path, const RobotSource& choice,
                       const std::string& source) {
  if (!choice.head_link.empty()) {
    return 0;
  }
  std::size_t h = 0;
  while (h < path.size() && !has_geometry(*path[h])) {
    ++h;
  }
  if (h == path.size()) {
    return 0;
  }
  for (std::size_t k = 1; k <= h; ++k) {
    const urdf::Joint& j = *path[k]->parent_joint;
    if (j.type != urdf::Joint::FIXED) {
      throw InputError(source, "joint " + j.name,
                       "expected no movable joint between the root link and the head link " +
                           path[h]->name +
                           " (the first with geometry); name the head with "
                           "--head-link (or robot.head_link)");
    }
  }
  return h;
}

ChainJoint chain_joint(const urdf::Joint& j, const Eigen::Isometry3d& before,
                       const std::string& source) {
  if (!movable(j)) {
    static const std::map<int, std::string> kinds = {{urdf::Joint::PRISMATIC, "prismatic"},
                                                     {urdf::Joint::PLANAR, "planar"},
                                                     {urdf::Joint::FLOATING, "floating"}};
    const auto it = kinds.find(j.type);
    throw InputError(source, "joint " + j.name,
                     "expected revolute, continuous or fixed joints in the chain, got " +
                         (it != kinds.end() ? it->second : std::string("an unknown type")));
  }
  ChainJoint c;
  c.name = j.name;
  c.origin = before * to_isometry(j.parent_to_joint_origin_transform);
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  if (axis.norm() < 1e-9) {
    throw InputError(source, "joint " + j.name, "expected a non-zero <axis>");
  }
  c.axis = axis.normalized();
  if (j.limits) {
    // Zero velocity or effort (urdfdom's value when absent) is no limit.
    if (j.limits->velocity > 0.0) {
      c.velocity_rad_s = j.limits->velocity;
    }
    if (j.limits->effort > 0.0) {
      c.effort_nm = j.limits->effort;
    }
    if (j.type == urdf::Joint::REVOLUTE) {
      c.lower_rad = j.limits->lower;
      c.upper_rad = j.limits->upper;
    }
  }
  return c;
}

// The camera link's place: on the chain, or attached to a chain link by fixed joints only.
LinkPlace camera_place(const urdf::ModelInterface& model, const std::string& head,
                       const RobotSource& choice, const std::map<std::string, LinkPlace>& places,
                       const std::string& source) {
  const std::string name = choice.camera_link.empty() ? head : choice.camera_link;
  urdf::LinkConstSharedPtr link = named_link(model, name, source, "camera link");
  Eigen::Isometry3d below = Eigen::Isometry3d::Identity();
  for (const urdf::Link* l = link.get(); l; l = l->getParent().get()) {
    const auto it = places.find(l->name);
    if (it != places.end()) {
      LinkPlace p = it->second;
      p.in_frame = p.in_frame * below;
      return p;
    }
    if (!l->parent_joint || l->parent_joint->type != urdf::Joint::FIXED) {
      break;
    }
    below = to_isometry(l->parent_joint->parent_to_joint_origin_transform) * below;
  }
  throw InputError(source, "camera link " + name,
                   "expected a link of the chain or one fixed to it");
}

// Default camera axis: the link axis closest to the direction from the first movable joint to
// the head link's origin (out of the head), at the zero pose.
CameraAxis default_camera_axis(const RobotChain& chain, const LinkPlace& camera,
                               const std::string& source) {
  std::vector<Eigen::Isometry3d> frames;
  chain_frames(chain, std::vector<double>(chain.joints.size(), 0.0), frames);
  const Eigen::Vector3d out = -chain.joints[0].origin.translation();
  if (out.norm() < 1e-12) {
    throw InputError(source, "joint " + chain.joints[0].name,
                     "expected --camera-axis (or robot.camera_axis): the first joint lies at the "
                     "head link's origin, so 'out of the head' has no direction");
  }
  const Eigen::Matrix3d r =
      frames[static_cast<std::size_t>(camera.frame)].linear() * camera.in_frame.linear();
  const Eigen::Vector3d u = r.transpose() * out;
  Eigen::Index k = 0;
  u.cwiseAbs().maxCoeff(&k);
  static const CameraAxis plus[] = {CameraAxis::plus_x, CameraAxis::plus_y, CameraAxis::plus_z};
  static const CameraAxis minus[] = {CameraAxis::minus_x, CameraAxis::minus_y, CameraAxis::minus_z};
  return u(k) >= 0.0 ? plus[k] : minus[k];
}

// Each link's collision shapes and inertial, on the frame it is fixed to (links above the head
// or off the chain behind a movable joint have none).
void add_bodies(const urdf::ModelInterface& model, const std::map<std::string, LinkPlace>& places,
                RobotChain& chain) {
  chain.bodies.assign(chain.frame_names.size(), ChainBody{});
  for (const auto& [name, link] : model.links_) {
    Eigen::Isometry3d below = Eigen::Isometry3d::Identity();
    const LinkPlace* place = nullptr;
    for (const urdf::Link* l = link.get(); l && !place; l = l->getParent().get()) {
      const auto it = places.find(l->name);
      if (it != places.end()) {
        place = &it->second;
      } else if (!l->parent_joint || l->parent_joint->type != urdf::Joint::FIXED) {
        break;
      } else {
        below = to_isometry(l->parent_joint->parent_to_joint_origin_transform) * below;
      }
    }
    if (!place) {
      continue;
    }
    const Eigen::Isometry3d in_frame = place->in_frame * below;
    ChainBody& body = chain.bodies[static_cast<std::size_t>(place->frame)];
    std::vector<urdf::CollisionSharedPtr> collisions = link->collision_array;
    if (collisions.empty() && link->collision) {
      collisions.push_back(link->collision);
    }
    for (const auto& c : collisions) {
      if (!c || !c->geometry) {
        continue;
      }
      ChainShape shape{name, ShapeKind::mesh, in_frame * to_isometry(c->origin),
                       Eigen::Vector3d::Zero()};
      if (const auto* box = dynamic_cast<const urdf::Box*>(c->geometry.get())) {
        shape.kind = ShapeKind::box;
        shape.size = Eigen::Vector3d(box->dim.x, box->dim.y, box->dim.z);
      } else if (const auto* cyl = dynamic_cast<const urdf::Cylinder*>(c->geometry.get())) {
        shape.kind = ShapeKind::cylinder;
        shape.size = Eigen::Vector3d(cyl->radius, cyl->length, 0.0);
      } else if (const auto* sphere = dynamic_cast<const urdf::Sphere*>(c->geometry.get())) {
        shape.kind = ShapeKind::sphere;
        shape.size = Eigen::Vector3d(sphere->radius, 0.0, 0.0);
      }
      body.shapes.push_back(shape);
    }
    if (const urdf::Inertial* in = link->inertial.get()) {
      ChainInertial inertial{name, in->mass, in_frame * to_isometry(in->origin),
                             Eigen::Matrix3d::Zero()};
      inertial.inertia_kg_m2 << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz,
          in->iyz, in->izz;
      body.inertials.push_back(inertial);
    }
  }
}

// A point's link may name where its module's point lies: a child link `<link>_chassis_point`
// joined by a fixed joint (how `robot urdf` puts the points at the module centres, where the
// link frames must sit at the joints). Without one, the point is the link's origin.
Eigen::Vector3d chassis_point_offset(const urdf::Link& link, const std::string& source) {
  const std::string marker = link.name + kChassisPointSuffix;
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    if (child->name != marker) {
      continue;
    }
    if (child->parent_joint->type != urdf::Joint::FIXED) {
      throw InputError(source, "link " + marker,
                       "expected a fixed joint to a chassis point link (its name ends in " +
                           std::string(kChassisPointSuffix) + ")");
    }
    return to_isometry(child->parent_joint->parent_to_joint_origin_transform).translation();
  }
  return Eigen::Vector3d::Zero();
}

RobotChain build_chain(const urdf::ModelInterface& model, const RobotSource& choice,
                       const std::string& source) {
  const urdf::Link* start = choice.head_link.empty()
                                ? model.getRoot().get()
                                : named_link(model, choice.head_link, source, "head link").get();
  const urdf::Link* tip = choice.tip_link.empty()
                              ? nullptr
                              : named_link(model, choice.tip_link, source, "tip link").get();
  const std::vector<const urdf::Link*> path = chain_path(model, start, tip, source);
  const std::size_t h = head_index(path, choice, source);
  RobotChain chain;
  chain.name = "URDF robot '" + model.getName() + "'";
  std::map<std::string, LinkPlace> places{{path[h]->name, LinkPlace{}}};
  chain.frame_names.push_back(path[h]->name);
  chain.points.push_back(ChainPoint{0, chassis_point_offset(*path[h], source)});
  Eigen::Isometry3d before = Eigen::Isometry3d::Identity();  // link in the current frame
  for (std::size_t k = h + 1; k < path.size(); ++k) {
    const urdf::Joint& j = *path[k]->parent_joint;
    if (j.type == urdf::Joint::FIXED) {
      before = before * to_isometry(j.parent_to_joint_origin_transform);
      places[path[k]->name] = LinkPlace{chain.joint_count(), before};
      continue;
    }
    chain.joints.push_back(chain_joint(j, before, source));
    before.setIdentity();
    places[path[k]->name] = LinkPlace{chain.joint_count(), before};
    chain.frame_names.push_back(path[k]->name);
    chain.points.push_back(ChainPoint{chain.joint_count(), chassis_point_offset(*path[k], source)});
  }
  if (chain.joints.empty()) {
    throw InputError(source, "link " + path[h]->name,
                     "expected a revolute or continuous joint in the chain from this head link");
  }
  const LinkPlace camera = camera_place(model, path[h]->name, choice, places, source);
  CameraAxis axis = CameraAxis::plus_z;
  if (choice.camera_axis.empty()) {
    axis = default_camera_axis(chain, camera, source);
  } else if (!parse_camera_axis(choice.camera_axis, &axis)) {
    throw InputError(source, "camera axis",
                     "expected +x, -x, +y, -y, +z or -z, got '" + choice.camera_axis + "'");
  }
  chain.camera.frame = camera.frame;
  chain.camera.rotation = camera.in_frame.linear() * camera_axis_rotation(axis);
  add_bodies(model, places, chain);
  return chain;
}

}  // namespace

RobotChain parse_urdf_robot(std::string_view xml, const std::string& source,
                            const RobotSource& choice) {
  if (xml.size() > kUrdfMaxBytes) {
    throw InputError(source, "", "expected a URDF of at most 16 MiB");
  }
  std::size_t links = 0;
  for (std::size_t at = xml.find("<link"); at != std::string_view::npos;
       at = xml.find("<link", at + 1)) {
    if (++links > kMaxUrdfLinks) {
      throw InputError(source, "", "expected at most 10000 <link> elements");
    }
  }
  const urdf::ModelInterfaceSharedPtr model = run_urdfdom(std::string(xml), source);
  // A loop in the file is a cycle of urdfdom's shared child pointers: cut them when done, or
  // the model would never be freed.
  struct CutChildren {
    const urdf::ModelInterface& m;
    ~CutChildren() {
      for (const auto& [name, link] : m.links_) {
        link->child_links.clear();
        link->child_joints.clear();
      }
    }
  } cut{*model};
  if (model->links_.size() > kMaxUrdfLinks) {
    throw InputError(source, "", "expected at most 10000 links");
  }
  check_joint_numbers(*model, source);
  check_tree(*model, source);
  return build_chain(*model, choice, source);
}

RobotChain read_urdf_robot(const std::string& path, const RobotSource& choice) {
  return parse_urdf_robot(read_text_file(path, kUrdfMaxBytes), path, choice);
}

std::shared_ptr<const RobotChain> load_gait_robot(const Gait& gait, const std::string& gait_path,
                                                  const RobotSource& override_source) {
  const RobotSource& own = gait.robot.source;
  RobotSource s = own;
  std::string path;
  if (!override_source.urdf.empty()) {
    path = override_source.urdf;
  } else if (!own.urdf.empty()) {
    const std::filesystem::path p(own.urdf);
    path = p.is_absolute() || gait_path.empty()
               ? own.urdf
               : (std::filesystem::path(gait_path).parent_path() / p).string();
  }
  for (auto [mine, given] : {std::pair{&s.head_link, &override_source.head_link},
                             {&s.tip_link, &override_source.tip_link},
                             {&s.camera_link, &override_source.camera_link},
                             {&s.camera_axis, &override_source.camera_axis}}) {
    if (!given->empty()) {
      *mine = *given;
    }
  }
  if (path.empty()) {
    return nullptr;
  }
  RobotChain chain = read_urdf_robot(path, s);
  set_joint_mapping(chain, own.joint_signs, own.joint_offsets_rad,
                    gait_path.empty() ? gait.name : gait_path);
  check_joint_count(gait, chain, path);
  return std::make_shared<const RobotChain>(std::move(chain));
}

}  // namespace gaittrust::io
