#include "gate_parameters.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

namespace gaittrust::ros_gate {

namespace {

const std::vector<std::string> kKnown = {"trust_file", "gait_file", "t0_s", "phase_timeout_s",
                                         "queue_size"};

std::string shown(const XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeString:
      return "the text '" + static_cast<std::string>(XmlRpc::XmlRpcValue(v)) + "'";
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return "a boolean";
    case XmlRpc::XmlRpcValue::TypeInt:
      return std::to_string(static_cast<int>(XmlRpc::XmlRpcValue(v)));
    case XmlRpc::XmlRpcValue::TypeDouble: {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(XmlRpc::XmlRpcValue(v)));
      return buf;
    }
    case XmlRpc::XmlRpcValue::TypeArray:
      return "a list";
    case XmlRpc::XmlRpcValue::TypeStruct:
      return "a map";
    default:
      return "a value of another type";
  }
}

bool get(const ros::NodeHandle& pnh, const std::string& name, XmlRpc::XmlRpcValue& v) {
  return pnh.getParam(name, v);
}

std::string string_param(const ros::NodeHandle& pnh, const std::string& name, bool required,
                         const std::string& expected) {
  XmlRpc::XmlRpcValue v;
  if (!get(pnh, name, v)) {
    if (required) {
      throw GateParameterError(name, "expected " + expected + ", it is missing");
    }
    return "";
  }
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString || static_cast<std::string>(v).empty()) {
    throw GateParameterError(name, "expected " + expected + ", got " + shown(v));
  }
  return static_cast<std::string>(v);
}

// A number (an int or a double) in [lo, hi]; NaN and infinities are not.
double number_param(const XmlRpc::XmlRpcValue& v, const std::string& name, double lo, double hi,
                    const std::string& expected) {
  double d = NAN;
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    d = static_cast<int>(XmlRpc::XmlRpcValue(v));
  } else if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    d = static_cast<double>(XmlRpc::XmlRpcValue(v));
  }
  if (!(std::isfinite(d) && d >= lo && d <= hi)) {
    throw GateParameterError(name, "expected " + expected + ", got " + shown(v));
  }
  return d;
}

}  // namespace

GateParameters read_gate_parameters(const ros::NodeHandle& pnh) {
  // A private parameter the node does not read is most likely a misspelt one.
  std::vector<std::string> all;
  if (ros::NodeHandle().getParamNames(all)) {
    const std::string prefix = pnh.getNamespace() + "/";
    const std::set<std::string> known(kKnown.begin(), kKnown.end());
    for (const auto& full : all) {
      if (full.rfind(prefix, 0) != 0) {
        continue;
      }
      const std::string name = full.substr(prefix.size());
      const std::string top = name.substr(0, name.find('/'));
      if (!known.count(top)) {
        throw GateParameterError(name,
                                 "expected one of the node's parameters (trust_file, gait_file, "
                                 "t0_s, phase_timeout_s, queue_size), got an unknown one");
      }
    }
  }
  GateParameters p;
  p.trust_file = string_param(pnh, "trust_file", true, "a trust table file");
  p.gait_file = string_param(pnh, "gait_file", false, "a gait file");
  XmlRpc::XmlRpcValue v;
  const bool has_t0 = get(pnh, "t0_s", v);
  if (!p.gait_file.empty()) {
    if (!has_t0) {
      throw GateParameterError("t0_s",
                               "expected the time of phase 0 in seconds with ~gait_file, it is "
                               "missing");
    }
    p.t0_s = number_param(v, "t0_s", -kMaxAbsT0S, kMaxAbsT0S,
                          "a number of seconds within -1e12..1e12 (the time of phase 0)");
  } else if (has_t0) {
    throw GateParameterError("t0_s",
                             "expected only with ~gait_file (without it the phase comes from "
                             "the phase topic)");
  }
  if (get(pnh, "phase_timeout_s", v)) {
    if (!p.gait_file.empty()) {
      throw GateParameterError("phase_timeout_s",
                               "expected only without ~gait_file (the gait gives every phase)");
    }
    p.phase_timeout_s = number_param(v, "phase_timeout_s", 0.0, kMaxPhaseTimeoutS,
                                     "a number of seconds in 0..1e6 (0: a phase holds for ever)");
  }
  if (get(pnh, "queue_size", v)) {
    const double q = number_param(v, "queue_size", 1, kMaxQueueSize,
                                  "an integer in 1.." + std::to_string(kMaxQueueSize));
    if (v.getType() != XmlRpc::XmlRpcValue::TypeInt) {
      throw GateParameterError(
          "queue_size",
          "expected an integer in 1.." + std::to_string(kMaxQueueSize) + ", got " + shown(v));
    }
    p.queue_size = static_cast<int>(q);
  }
  return p;
}

}  // namespace gaittrust::ros_gate
