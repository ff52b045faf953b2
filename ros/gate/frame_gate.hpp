#pragma once
// What gaittrust_gate decides, without ROS (so that the node's translation unit needs no core
// header: Debian's generated ROS 1 message headers compile as C++17, not C++20). Reads the trust
// table and the gait with our readers.
#include <memory>
#include <string>

namespace gaittrust::ros_gate {

class FrameGate {
 public:
  // `gait_file` empty: the phase comes from elsewhere (a topic). Throws gaittrust::InputError (a
  // std::runtime_error) naming the file and what is wrong.
  FrameGate(const std::string& trust_file, const std::string& gait_file, double t0_s);
  ~FrameGate();

  bool phase_from_gait() const;
  // With a gait: frac((t - t0) omega / 2 pi) at a stamp in seconds.
  double phase_at_stamp(double stamp_s) const;
  double gait_rate_rad_s() const;
  // G at a phase in cycles (any real).
  double trust(double phase) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace gaittrust::ros_gate
