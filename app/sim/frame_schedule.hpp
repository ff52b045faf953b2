#pragma once
// When the simulated camera takes its frames and the sub-frames each exposure averages: frames at
// t = f / fps from t = 0 for the run's duration; a frame's colour is the mean of `subframes`
// renders spread evenly across the exposure and centred on the frame's time, and its depth is the
// middle render's (a Kinect's depth is not blurred the way its colour is), taken at the frame's
// time exactly.
namespace gaittrust::sim {

class FrameSchedule {
 public:
  // subframes < 1 counts as 1 (no blur).
  FrameSchedule(double duration_s, double fps, double exposure_s, int subframes);

  long long frames() const { return frames_; }  // floor(duration * fps), the first at t = 0
  double frame_time_s(long long frame) const;
  int subframes() const { return subframes_; }
  int depth_subframe() const { return subframes_ / 2; }
  double subframe_time_s(long long frame, int subframe) const;

 private:
  double fps_, exposure_s_;
  int subframes_;
  long long frames_;
};

}  // namespace gaittrust::sim
