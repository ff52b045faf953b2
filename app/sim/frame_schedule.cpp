#include "sim/frame_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace gaittrust::sim {

FrameSchedule::FrameSchedule(double duration_s, double fps, double exposure_s, int subframes)
    : fps_(fps),
      exposure_s_(exposure_s),
      subframes_(std::max(1, subframes)),
      // The small allowance keeps 20 s at 30 fps at 600 frames despite rounding.
      frames_(static_cast<long long>(std::floor(duration_s * fps + 1e-9))) {}

double FrameSchedule::frame_time_s(long long frame) const {
  return static_cast<double>(frame) / fps_;
}

double FrameSchedule::subframe_time_s(long long frame, int j) const {
  const int s = subframes_;
  return frame_time_s(frame) + (s == 1 ? 0.0 : (j - 0.5 * (s - 1)) / s * exposure_s_);
}

}  // namespace gaittrust::sim
