// Any bytes: the joint-log reader and the joint-log curve on the built-in chain return a value or
// throw InputError, never crash or hang.
#include <cstdint>
#include <gaittrust/error.hpp>
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/slam/joint_log_curve.hpp>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const gaittrust::JointLog log = gaittrust::io::parse_joint_log(text, "fuzz", {});
    if (log.joints >= gaittrust::kMinJoints && log.joints <= gaittrust::kMaxJoints) {
      gaittrust::Robot robot;
      robot.joints = log.joints;
      gaittrust::JointLogCurveOptions options;
      options.bins = 10;
      (void)gaittrust::compute_joint_log_curve(log, gaittrust::builtin_chain(robot), options);
    }
  } catch (const gaittrust::InputError&) {
  }
  return 0;
}
