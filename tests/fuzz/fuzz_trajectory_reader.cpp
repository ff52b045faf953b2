// Any bytes: the TUM/KITTI reader returns poses or throws InputError; accepted TUM trajectories
// round-trip through the TUM writer with the same pose count.
#include <cstdint>
#include <cstdlib>
#include <gaittrust/error.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const gaittrust::Trajectory t = gaittrust::io::parse_trajectory(text, "fuzz");
    if (t.stamped &&
        gaittrust::io::parse_trajectory(gaittrust::io::format_tum(t), "fuzz").poses.size() !=
            t.poses.size()) {
      std::abort();
    }
  } catch (const gaittrust::InputError&) {
  }
  return 0;
}
