#include "bag_messages.hpp"

#include <array>
#include <cstring>
#include <gaittrust/io/bag_topic_rows.hpp>
#include <sstream>

namespace gaittrust::bag::detail {

namespace {

constexpr std::string_view kPoseStampedMd5 = "d3812c3cbc69362b77dc0b19b345f8f5";
constexpr std::string_view kPoseWithCovarianceStampedMd5 = "953b798c0f514ff060a53a3498ce6246";
constexpr std::string_view kOdometryMd5 = "cd5e73d190d741a2f92e81eda573aca7";
constexpr std::string_view kTfMessageMd5 = "94810edda583a504dfda3829e70d7eec";
constexpr std::string_view kFloat64Md5 = "fdb28210bfa9d7c91146260178d9a584";
constexpr std::string_view kJointStateMd5 = "3066dcd76a6cfaef579bd0f34173e9fd";
constexpr std::string_view kStringMd5 = "992ce8a1687cec8c8bd883ec73ca41d1";

// Reads forward through the bytes of one message; never past its end.
class Cursor {
 public:
  Cursor(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint32_t u32() {
    std::uint32_t v = 0;
    take(&v, sizeof v);
    return v;  // ROS 1 serialises little-endian, as this machine is
  }
  double f64() {
    double v = 0.0;
    take(&v, sizeof v);
    return v;
  }
  std::string str() {
    const std::uint32_t n = u32();
    need(n);
    std::string s(reinterpret_cast<const char*>(data_ + off_), n);
    off_ += n;
    return s;
  }
  // A float64[]: its length is checked against the bytes left before anything is reserved.
  std::vector<double> f64_array() {
    const std::uint32_t n = u32();
    need(std::size_t{n} * sizeof(double));
    std::vector<double> v(n);
    take(v.data(), v.size() * sizeof(double));
    return v;
  }
  void skip(std::size_t n) {
    need(n);
    off_ += n;
  }
  // seq, stamp, frame_id: returns the stamp in seconds.
  double header(std::string& frame_id) {
    u32();  // seq
    const std::uint32_t sec = u32(), nsec = u32();
    frame_id = str();
    return static_cast<double>(sec) + static_cast<double>(nsec) * 1e-9;
  }
  StampedPose pose(double stamp_s) {
    std::array<double, 7> f{};
    for (double& v : f) {
      v = f64();
    }
    return io::pose_of_fields(stamp_s, f);
  }

  // The message is read whole: bytes after its last field are not a message of this type.
  void finish() const {
    if (off_ != size_) {
      std::ostringstream m;
      m << "expected the message to end after " << off_ << " bytes, it has " << size_ - off_
        << " more (" << size_ << " in all)";
      throw MessageTooShort(m.str());
    }
  }

 private:
  void need(std::size_t n) const {
    if (n > size_ - off_) {
      std::ostringstream m;
      m << "expected " << n << " more bytes at byte " << off_ << ", the message has " << size_;
      throw MessageTooShort(m.str());
    }
  }
  void take(void* out, std::size_t n) {
    need(n);
    std::memcpy(out, data_ + off_, n);
    off_ += n;
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t off_ = 0;
};

std::string_view trimmed(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) {
    return {};
  }
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

bool pose_type_of(std::string_view datatype, std::string_view md5sum, PoseType& type) {
  if (datatype == "geometry_msgs/PoseStamped" && md5sum == kPoseStampedMd5) {
    type = PoseType::pose_stamped;
  } else if (datatype == "geometry_msgs/PoseWithCovarianceStamped" &&
             md5sum == kPoseWithCovarianceStampedMd5) {
    type = PoseType::pose_with_covariance_stamped;
  } else if (datatype == "nav_msgs/Odometry" && md5sum == kOdometryMd5) {
    type = PoseType::odometry;
  } else if ((datatype == "tf2_msgs/TFMessage" || datatype == "tf/tfMessage") &&
             md5sum == kTfMessageMd5) {
    type = PoseType::tf;
  } else {
    return false;
  }
  return true;
}

std::string one_type_expected(std::string_view type_a, std::string_view md5_a,
                              std::string_view type_b, std::string_view md5_b) {
  std::string out = "expected one message type on the topic, got " + std::string(type_a);
  if (type_a == type_b) {
    out += " with two definitions (md5 " + std::string(md5_a) + " and " + std::string(md5_b) + ")";
  } else {
    out += " and " + std::string(type_b);
  }
  return out;
}

std::vector<FramedPose> decode_poses(PoseType type, const std::uint8_t* data, std::size_t size) {
  Cursor c(data, size);
  std::vector<FramedPose> out;
  if (type == PoseType::tf) {
    const std::uint32_t n = c.u32();
    for (std::uint32_t i = 0; i < n; ++i) {
      FramedPose f;
      const double stamp_s = c.header(f.parent_frame);
      f.child_frame = io::without_leading_slash(c.str());
      f.parent_frame = io::without_leading_slash(f.parent_frame);
      f.pose = c.pose(stamp_s);  // Transform: Vector3 then Quaternion, the layout of a Pose
      out.push_back(std::move(f));
    }
    c.finish();
    return out;
  }
  FramedPose f;
  const double stamp_s = c.header(f.parent_frame);
  f.parent_frame = io::without_leading_slash(f.parent_frame);
  if (type == PoseType::odometry) {
    f.child_frame = io::without_leading_slash(c.str());
  }
  f.pose = c.pose(stamp_s);
  if (type != PoseType::pose_stamped) {
    c.skip(36 * sizeof(double));  // the pose's covariance, read to check the message is whole
  }
  if (type == PoseType::odometry) {
    c.skip((6 + 36) * sizeof(double));  // the twist and its covariance
  }
  c.finish();
  out.push_back(std::move(f));
  return out;
}

bool is_joint_state(std::string_view datatype, std::string_view md5sum) {
  return datatype == "sensor_msgs/JointState" && md5sum == kJointStateMd5;
}

JointStateMessage decode_joint_state(const std::uint8_t* data, std::size_t size) {
  Cursor c(data, size);
  JointStateMessage m;
  std::string frame;
  m.stamp_s = c.header(frame);
  const std::uint32_t names = c.u32();
  for (std::uint32_t i = 0; i < names; ++i) {
    m.names.push_back(c.str());  // each string needs 4 bytes at least, so this loop is bounded
  }
  m.position_rad = c.f64_array();
  c.f64_array();  // velocity
  c.f64_array();  // effort
  c.finish();
  return m;
}

bool is_string(std::string_view datatype, std::string_view md5sum) {
  return datatype == "std_msgs/String" && md5sum == kStringMd5;
}

std::string decode_string(const std::uint8_t* data, std::size_t size) {
  Cursor c(data, size);
  std::string s = c.str();
  c.finish();
  return s;
}

bool is_float64(std::string_view datatype, std::string_view md5sum) {
  return datatype == "std_msgs/Float64" && md5sum == kFloat64Md5;
}

double decode_float64(const std::uint8_t* data, std::size_t size) {
  Cursor c(data, size);
  const double v = c.f64();
  c.finish();
  return v;
}

bool is_stamped_float64(std::string_view definition) {
  std::vector<std::string_view> fields;
  while (!definition.empty() && fields.size() < 2) {
    const auto nl = definition.find('\n');
    std::string_view line = definition.substr(0, nl);
    definition = nl == std::string_view::npos ? std::string_view{} : definition.substr(nl + 1);
    if (line.rfind("====", 0) == 0) {
      break;  // the definitions of the field types follow
    }
    line = trimmed(line.substr(0, line.find('#')));
    if (!line.empty() && line.find('=') == std::string_view::npos) {
      fields.push_back(line);
    }
  }
  auto type_and_name = [](std::string_view f, std::string_view& type, std::string_view& name) {
    const auto sp = f.find_first_of(" \t");
    if (sp == std::string_view::npos) {
      return false;
    }
    type = f.substr(0, sp);
    name = trimmed(f.substr(sp));
    return !name.empty() && name.find_first_of(" \t") == std::string_view::npos;
  };
  std::string_view t0, n0, t1, n1;
  return fields.size() == 2 && type_and_name(fields[0], t0, n0) &&
         type_and_name(fields[1], t1, n1) && (t0 == "Header" || t0 == "std_msgs/Header") &&
         t1 == "float64";
}

std::pair<double, double> decode_stamped_float64(const std::uint8_t* data, std::size_t size) {
  Cursor c(data, size);
  std::string frame;
  const double stamp_s = c.header(frame);
  const double v = c.f64();
  c.finish();
  return {stamp_s, v};
}

}  // namespace gaittrust::bag::detail
