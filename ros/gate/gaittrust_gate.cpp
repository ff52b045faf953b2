// gaittrust_gate: a ROS 1 node that passes camera frames only where the trust table says the
// camera can be trusted (G > 0), as RGBDSLAM was fed in the paper, and gives each passed frame the
// covariance scale 1/G of eq. 3 (docs/ros.md).
//
// Private parameters: ~trust_file (any trust table format, read by our readers; required),
// ~gait_file and ~t0_s (the phase from the gait's rate and the time of phase 0, at the image's
// header stamp), else the phase from the `phase` topic (std_msgs/Float64, in cycles, the latest
// value held for ~phase_timeout_s seconds of ROS time; 0 holds it for ever); ~queue_size (10) for
// every topic. Each is checked at start (gate_parameters.hpp): a bad one exits 2 naming it.
// Topics: image_in, camera_info_in -> image_out, camera_info_out (the latest camera_info with the
// passed image's stamp), trust (std_msgs/Float64, G of every image_in frame, in order),
// covariance_scale (geometry_msgs/Vector3Stamped with the passed image's header: x = 1/G, y = G,
// z = the phase).
#include <geometry_msgs/Vector3Stamped.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Float64.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "frame_gate.hpp"
#include "gate_parameters.hpp"

namespace {

class Gate {
 public:
  Gate(ros::NodeHandle& nh, const gaittrust::ros_gate::GateParameters& p)
      : gate_(p.trust_file, p.gait_file, p.t0_s), phase_timeout_s_(p.phase_timeout_s) {
    const auto q = static_cast<uint32_t>(p.queue_size);
    if (gate_.phase_from_gait()) {
      ROS_INFO("gaittrust_gate: phase from the gait (%g rad/s), phase 0 at %.9f s",
               gate_.gait_rate_rad_s(), p.t0_s);
    } else {
      phase_sub_ = nh.subscribe("phase", q, &Gate::on_phase, this);
      ROS_INFO("gaittrust_gate: phase from the topic %s", phase_sub_.getTopic().c_str());
    }
    image_out_ = nh.advertise<sensor_msgs::Image>("image_out", q);
    info_out_ = nh.advertise<sensor_msgs::CameraInfo>("camera_info_out", q);
    trust_out_ = nh.advertise<std_msgs::Float64>("trust", q);
    scale_out_ = nh.advertise<geometry_msgs::Vector3Stamped>("covariance_scale", q);
    image_sub_ = nh.subscribe("image_in", q, &Gate::on_image, this);
    info_sub_ = nh.subscribe("camera_info_in", q, &Gate::on_info, this);
  }

 private:
  void on_phase(const std_msgs::Float64::ConstPtr& m) {
    if (!std::isfinite(m->data)) {
      ROS_WARN_THROTTLE(5.0, "gaittrust_gate: ignoring a phase that is not finite");
      return;
    }
    phase_ = m->data - std::floor(m->data);
    phase_time_ = ros::Time::now();
  }

  void on_info(const sensor_msgs::CameraInfo::ConstPtr& m) { info_ = m; }

  // The phase of a frame, or none (the frame is dropped): no phase yet, or a stale one.
  std::optional<double> phase_for(const ros::Time& stamp) const {
    if (gate_.phase_from_gait()) {
      return gate_.phase_at_stamp(stamp.toSec());
    }
    if (!phase_) {
      return std::nullopt;
    }
    if (phase_timeout_s_ > 0.0 && (ros::Time::now() - phase_time_).toSec() > phase_timeout_s_) {
      return std::nullopt;
    }
    return phase_;
  }

  void on_image(const sensor_msgs::Image::ConstPtr& m) {
    const std::optional<double> phase = phase_for(m->header.stamp);
    const double g = phase ? gate_.trust(*phase) : 0.0;
    if (!phase) {
      ROS_WARN_THROTTLE(5.0, "gaittrust_gate: no current phase, dropping frames");
    }
    std_msgs::Float64 trust;
    trust.data = g;
    trust_out_.publish(trust);
    if (!(g > 0.0)) {
      return;
    }
    image_out_.publish(m);
    if (info_) {
      sensor_msgs::CameraInfo info = *info_;
      info.header.stamp = m->header.stamp;
      info_out_.publish(info);
    }
    geometry_msgs::Vector3Stamped scale;
    scale.header = m->header;
    scale.vector.x = 1.0 / g;
    scale.vector.y = g;
    scale.vector.z = *phase;
    scale_out_.publish(scale);
  }

  gaittrust::ros_gate::FrameGate gate_;
  std::optional<double> phase_;  // topic mode
  ros::Time phase_time_;
  double phase_timeout_s_;
  sensor_msgs::CameraInfo::ConstPtr info_;
  ros::Subscriber phase_sub_, image_sub_, info_sub_;
  ros::Publisher image_out_, info_out_, trust_out_, scale_out_;
};

}  // namespace

// What `--help` prints: the node's parameters and topics (docs/ros.md), before ROS starts
// (ros::init would wait for a master).
constexpr const char* kUsage =
    "usage: gaittrust_gate _trust_file:=T [_gait_file:=G _t0_s:=S] [_phase_timeout_s:=1]\n"
    "                      [_queue_size:=10] [image_in:=TOPIC ...]\n"
    "A ROS 1 node: passes camera frames where the trust table's G > 0, with the covariance\n"
    "scale 1/G (docs/ros.md).\n"
    "Private parameters:\n"
    "  ~trust_file       trust table (JSON, CSV or YAML; required)\n"
    "  ~gait_file, ~t0_s phase from the gait's rate and the time of phase 0 at each image's\n"
    "                    stamp; without ~gait_file the phase comes from the topic `phase`\n"
    "  ~phase_timeout_s  seconds a phase message is held (default 1, 0: for ever)\n"
    "  ~queue_size       queue of every topic (default 10)\n"
    "Topics: image_in, camera_info_in, phase -> image_out, camera_info_out, trust,\n"
    "covariance_scale (x = 1/G, y = G, z = phase). Exit 2 on a bad parameter or file.\n";

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  }
  ros::init(argc, argv, "gaittrust_gate");
  ros::NodeHandle nh, pnh("~");
  // Every private parameter checked before anything is read or subscribed.
  gaittrust::ros_gate::GateParameters params;
  try {
    params = gaittrust::ros_gate::read_gate_parameters(pnh);
  } catch (const gaittrust::ros_gate::GateParameterError& e) {
    ROS_FATAL("gaittrust_gate: %s", e.what());
    std::fprintf(stderr, "gaittrust_gate: %s\n", e.what());
    return 2;
  }
  try {
    Gate gate(nh, params);
    ros::spin();
  } catch (const std::runtime_error& e) {  // gaittrust::InputError from our readers
    // The same message as the CLI's, then exit 2 as it does.
    ROS_FATAL("gaittrust_gate: %s", e.what());
    std::fprintf(stderr, "gaittrust_gate: %s\n", e.what());
    return 2;
  }
  return 0;
}
