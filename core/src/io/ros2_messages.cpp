#include <array>
#include <cstring>
#include <gaittrust/io/ros2_messages.hpp>
#include <map>
#include <utility>

namespace gaittrust::io {

namespace {

// Reads forward through one CDR message; never past its end.
class Cdr {
 public:
  explicit Cdr(std::string_view data) : data_(data) {
    if (data.size() < 4) {
      throw CdrError("expected a 4-byte CDR encapsulation header, the message has " +
                     std::to_string(data.size()) + " bytes");
    }
    if (data[0] != 0 || (data[1] != 0 && data[1] != 1)) {
      throw CdrError(
          "expected CDR encapsulation 00 00 (big endian) or 00 01 (little endian), got " +
          std::to_string(static_cast<unsigned char>(data[0])) + " " +
          std::to_string(static_cast<unsigned char>(data[1])));
    }
    little_ = data[1] == 1;
    off_ = 4;
  }

  std::uint32_t u32() { return static_cast<std::uint32_t>(number(4)); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  double f64() {
    const std::uint64_t bits = number(8);
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::string str() {
    const std::uint32_t n = u32();  // with the NUL
    need(n);
    if (n == 0) {
      return {};
    }
    if (data_[off_ + n - 1] != '\0') {
      throw CdrError("expected a string ending in NUL at byte " + std::to_string(off_));
    }
    std::string s(data_.substr(off_, n - 1));
    off_ += n;
    return s;
  }
  // A sequence's count, checked against the bytes left (each element needs `min_bytes`).
  std::uint32_t count(std::size_t min_bytes) {
    const std::uint32_t n = u32();
    if (min_bytes != 0 && n > (data_.size() - off_) / min_bytes) {
      throw CdrError("expected " + std::to_string(n) + " elements of " + std::to_string(min_bytes) +
                     " bytes at least at byte " + std::to_string(off_) + ", the message has " +
                     std::to_string(data_.size()));
    }
    return n;
  }
  std::vector<double> f64_seq() {
    std::vector<double> v(count(8));
    for (double& x : v) {
      x = f64();
    }
    return v;
  }
  void skip_f64(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      f64();
    }
  }
  // Header: stamp (int32 sec, uint32 nanosec), frame_id.
  double header(std::string& frame_id) {
    const std::int32_t sec = i32();
    const std::uint32_t nsec = u32();
    frame_id = str();
    return static_cast<double>(sec) + static_cast<double>(nsec) * 1e-9;
  }
  StampedPose pose(double stamp_s) {
    std::array<double, 7> f{};
    for (double& v : f) {
      v = f64();
    }
    return pose_of_fields(stamp_s, f);
  }
  // Writers pad a message to 4 bytes; anything longer is not this type.
  void finish() const {
    if (data_.size() - off_ > 3) {
      throw CdrError("expected the message to end after " + std::to_string(off_) +
                     " bytes, it has " + std::to_string(data_.size() - off_) + " more");
    }
  }

 private:
  void need(std::size_t n) const {
    if (n > data_.size() - off_) {
      throw CdrError("expected " + std::to_string(n) + " more bytes at byte " +
                     std::to_string(off_) + ", the message has " + std::to_string(data_.size()));
    }
  }
  std::uint64_t number(std::size_t n) {
    const std::size_t pad = (n - (off_ - 4) % n) % n;  // aligned after the encapsulation header
    need(pad + n);
    off_ += pad;
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t b = static_cast<unsigned char>(data_[off_ + i]);
      v |= b << (8 * (little_ ? i : n - 1 - i));
    }
    off_ += n;
    return v;
  }

  std::string_view data_;
  std::size_t off_ = 0;
  bool little_ = true;
};

// The fields each type declares (type base name with its array suffix, and field name).
using FieldList = std::vector<std::pair<std::string, std::string>>;
const std::map<std::string, FieldList>& known_layouts() {
  static const std::map<std::string, FieldList> kLayouts{
      {"JointState",
       {{"Header", "header"},
        {"string[]", "name"},
        {"float64[]", "position"},
        {"float64[]", "velocity"},
        {"float64[]", "effort"}}},
      {"Header", {{"Time", "stamp"}, {"string", "frame_id"}}},
      {"Time", {{"int32", "sec"}, {"uint32", "nanosec"}}},
      {"PoseStamped", {{"Header", "header"}, {"Pose", "pose"}}},
      {"Pose", {{"Point", "position"}, {"Quaternion", "orientation"}}},
      {"Point", {{"float64", "x"}, {"float64", "y"}, {"float64", "z"}}},
      {"Vector3", {{"float64", "x"}, {"float64", "y"}, {"float64", "z"}}},
      {"Quaternion", {{"float64", "x"}, {"float64", "y"}, {"float64", "z"}, {"float64", "w"}}},
      {"Odometry",
       {{"Header", "header"},
        {"string", "child_frame_id"},
        {"PoseWithCovariance", "pose"},
        {"TwistWithCovariance", "twist"}}},
      {"PoseWithCovariance", {{"Pose", "pose"}, {"float64[36]", "covariance"}}},
      {"TwistWithCovariance", {{"Twist", "twist"}, {"float64[36]", "covariance"}}},
      {"Twist", {{"Vector3", "linear"}, {"Vector3", "angular"}}},
      {"TFMessage", {{"TransformStamped[]", "transforms"}}},
      {"TransformStamped",
       {{"Header", "header"}, {"string", "child_frame_id"}, {"Transform", "transform"}}},
      {"Transform", {{"Vector3", "translation"}, {"Quaternion", "rotation"}}},
      {"String", {{"string", "data"}}},
  };
  return kLayouts;
}

std::string base_name(std::string_view type) {
  const auto slash = type.rfind('/');
  return std::string(slash == std::string_view::npos ? type : type.substr(slash + 1));
}

std::string_view trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) {
    return {};
  }
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// The schema's sections by type base name: the first is the schema's own type ("").
std::map<std::string, FieldList> schema_sections(std::string_view text) {
  std::map<std::string, FieldList> out;
  std::string section;
  out[section];
  while (!text.empty()) {
    const auto nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
    if (line.rfind("====", 0) == 0) {
      continue;
    }
    if (line.rfind("MSG:", 0) == 0) {
      section = base_name(trimmed(line.substr(4)));
      out[section];
      continue;
    }
    line = trimmed(line.substr(0, line.find('#')));
    const auto sp = line.find_first_of(" \t");
    if (line.empty() || line.find('=') != std::string_view::npos || sp == std::string_view::npos) {
      continue;  // blank, a comment or a constant
    }
    std::string_view name = trimmed(line.substr(sp));
    name = name.substr(0, name.find_first_of(" \t"));  // a default value may follow
    out[section].emplace_back(base_name(line.substr(0, sp)), std::string(name));
  }
  return out;
}

std::string mismatch(const std::map<std::string, FieldList>& sections, const std::string& type,
                     const std::string& section) {
  const FieldList& want = known_layouts().at(type);
  const auto it = sections.find(section);
  if (it == sections.end()) {
    return "expected a definition of " + type + " (MSG: .../" + type + ") in the schema";
  }
  if (it->second != want) {
    std::string got, expected;
    for (const auto& [t, n] : it->second) {
      got += (got.empty() ? "" : ", ") + t + " " + n;
    }
    for (const auto& [t, n] : want) {
      expected += (expected.empty() ? "" : ", ") + t + " " + n;
    }
    return "expected " + type + " to be " + expected + "; the schema says " +
           (got.empty() ? std::string("nothing") : got);
  }
  for (const auto& [t, n] : want) {
    const std::string inner = t.substr(0, t.find('['));
    if (known_layouts().count(inner) != 0) {
      if (std::string m = mismatch(sections, inner, inner); !m.empty()) {
        return m;
      }
    }
  }
  return {};
}

}  // namespace

bool ros2_type_of(std::string_view schema_name, Ros2Type& type) {
  static const std::map<std::string, Ros2Type, std::less<>> kTypes{
      {"sensor_msgs/JointState", Ros2Type::joint_state},
      {"geometry_msgs/PoseStamped", Ros2Type::pose_stamped},
      {"nav_msgs/Odometry", Ros2Type::odometry},
      {"tf2_msgs/TFMessage", Ros2Type::tf_message},
      {"std_msgs/String", Ros2Type::string}};
  std::string name(schema_name);
  if (const auto at = name.find("/msg/"); at != std::string::npos) {
    name.erase(at, 4);
  }
  const auto it = kTypes.find(name);
  if (it == kTypes.end()) {
    return false;
  }
  type = it->second;
  return true;
}

std::string ros2_schema_mismatch(Ros2Type type, std::string_view schema_text) {
  static const std::map<Ros2Type, std::string> kNames{{Ros2Type::joint_state, "JointState"},
                                                      {Ros2Type::pose_stamped, "PoseStamped"},
                                                      {Ros2Type::odometry, "Odometry"},
                                                      {Ros2Type::tf_message, "TFMessage"},
                                                      {Ros2Type::string, "String"}};
  return mismatch(schema_sections(schema_text), kNames.at(type), "");
}

JointStateMessage decode_ros2_joint_state(std::string_view data) {
  Cdr c(data);
  JointStateMessage m;
  std::string frame;
  m.stamp_s = c.header(frame);
  const std::uint32_t names = c.count(4);  // a string is 4 bytes at least
  for (std::uint32_t i = 0; i < names; ++i) {
    m.names.push_back(c.str());
  }
  m.position_rad = c.f64_seq();
  c.f64_seq();  // velocity
  c.f64_seq();  // effort
  c.finish();
  return m;
}

std::vector<FramedPose> decode_ros2_poses(Ros2Type type, std::string_view data) {
  Cdr c(data);
  std::vector<FramedPose> out;
  if (type == Ros2Type::tf_message) {
    const std::uint32_t n = c.count(8 + 4 + 4 + 56);  // stamp, two strings, a transform
    for (std::uint32_t i = 0; i < n; ++i) {
      FramedPose f;
      const double stamp_s = c.header(f.parent_frame);
      f.parent_frame = without_leading_slash(f.parent_frame);
      f.child_frame = without_leading_slash(c.str());
      f.pose = c.pose(stamp_s);  // Transform: Vector3 then Quaternion, the layout of a Pose
      out.push_back(std::move(f));
    }
    c.finish();
    return out;
  }
  if (type != Ros2Type::pose_stamped && type != Ros2Type::odometry) {
    throw CdrError("expected a pose type");
  }
  FramedPose f;
  const double stamp_s = c.header(f.parent_frame);
  f.parent_frame = without_leading_slash(f.parent_frame);
  if (type == Ros2Type::odometry) {
    f.child_frame = without_leading_slash(c.str());
  }
  f.pose = c.pose(stamp_s);
  if (type == Ros2Type::odometry) {
    c.skip_f64(36 + 6 + 36);  // the pose's covariance, the twist and its covariance
  }
  c.finish();
  out.push_back(std::move(f));
  return out;
}

std::string decode_ros2_string(std::string_view data) {
  Cdr c(data);
  std::string s = c.str();
  c.finish();
  return s;
}

}  // namespace gaittrust::io
