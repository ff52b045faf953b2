#pragma once
// The gate node's private parameters, each checked at start: a missing, mistyped or out-of-range
// value (or a private parameter the node does not know, such as a misspelt one) is a
// GateParameterError naming it, and the node exits 2 before it subscribes to anything.
#include <ros/node_handle.h>

#include <stdexcept>
#include <string>

namespace gaittrust::ros_gate {

struct GateParameters {
  std::string trust_file;
  std::string gait_file;         // empty: the phase comes from the `phase` topic
  double t0_s = 0.0;             // with gait_file: the time of phase 0
  double phase_timeout_s = 1.0;  // topic mode: how long a phase holds (0: for ever)
  int queue_size = 10;
};

// Ranges (docs/ros.md, docs/cli.md limits).
inline constexpr double kMaxAbsT0S = 1e12;  // as every time stamp the readers take
inline constexpr double kMaxPhaseTimeoutS = 1e6;
inline constexpr int kMaxQueueSize = 100000;

class GateParameterError : public std::runtime_error {
 public:
  GateParameterError(const std::string& name, const std::string& expected)
      : std::runtime_error("~" + name + ": " + expected) {}
};

// Reads and checks every private parameter of the node `pnh` is the private handle of.
GateParameters read_gate_parameters(const ros::NodeHandle& pnh);

}  // namespace gaittrust::ros_gate
