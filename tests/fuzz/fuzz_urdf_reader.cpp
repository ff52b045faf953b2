// Any bytes: the URDF reader (urdfdom under our size and count limits, conventions.md 18)
// returns a chain or throws InputError, never crashes or hangs; an accepted chain has one point
// per frame and a curve of finite numbers.
#include <cmath>
#include <cstdint>
#include <gaittrust/error.hpp>
#include <gaittrust/io/urdf_robot.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/presets.hpp>
#include <memory>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    auto chain = std::make_shared<const gaittrust::RobotChain>(
        gaittrust::io::parse_urdf_robot(text, "fuzz", {}));
    if (chain->points.size() != chain->joints.size() + 1) {
      __builtin_trap();
    }
    if (chain->joint_count() >= gaittrust::kMinJoints &&
        chain->joint_count() <= gaittrust::kMaxJoints) {
      gaittrust::Gait g = *gaittrust::find_preset("sidewind");
      g.robot.joints = chain->joint_count();
      const gaittrust::DeviationCurve c = gaittrust::compute_curve(g, chain, 16);
      for (double d : c.deviation_deg) {
        if (!(d >= 0.0 && d <= 180.0)) {
          __builtin_trap();
        }
      }
    }
  } catch (const gaittrust::InputError&) {
  }
  return 0;
}
