#pragma once
// The simulated Kinect experiment (docs/experiment.md): the gait's pseudo motion model
// moves a Kinect-like RGB-D camera through a scene; frames are rendered (VTK), blurred over the
// exposure and made noisy; two visual-odometry runs see them: `unfiltered` every frame, `filtered`
// only the frames with G > 0. Each run's estimates chain into a trajectory, its matches (odometry
// and earlier keyframes) into a pose graph that is then optimised, its depth frames into a point
// map (fused once from the odometry's poses, once from the optimised ones); the report measures
// both against the ground truth.
#include <functional>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/sim/motion_model.hpp>
#include <gaittrust/sim/scene.hpp>
#include <gaittrust/trust/trust.hpp>
#include <memory>
#include <string>

#include "sim/sampled_camera_path.hpp"

namespace gaittrust::sim {

struct SimulationOptions {
  Gait gait;
  std::shared_ptr<const RobotChain> robot;  // a URDF robot (--robot); null: the built-in chain
  TrustTable trust;
  MotionDirection direction = MotionDirection::forward;
  double speed_m_s = 0.05;
  double duration_s = 20.0;
  double fps = 30.0;
  Scene scene;
  unsigned seed = 1;
  bool save_frames = false;
  std::string out_dir;
  int width = 640, height = 480;
  double vertical_fov_deg = 43.0;
  double exposure_s = 1.0 / 60.0;  // sub-frames are averaged across it
  int blur_subframes = 5;          // odd: the middle one is the frame's time (its depth is used)
  double clearance_m = 0.03;       // lowest module centre above the floor (a module's radius)
  double dwell_factor = 1.0;       // > 1: the phase slows inside trusted regions
  MotionKind motion = MotionKind::constant;  // stride: stride_m per cycle of phase progress
  // With MotionKind::physics: the camera's path and phase (speed, stride, dwell and direction are
  // then not used), and the physics run's report and chassis path, written beside the others.
  std::shared_ptr<const SampledCameraPath> physical_path;
  std::string locomotion_report_json, chassis_tum;
  MotionDirection physical_direction = MotionDirection::forward;  // the report's, from the run
  double stride_m = kDefaultStride_m;
  std::optional<TimingTable> timing;  // the phase follows this table (no dwell then)
  double map_voxel_m = 0.02;
};

// Runs the experiment and writes every output file into a new folder that then replaces out_dir
// as a whole (SimulationFolderWrite: out_dir missing, empty or a simulation folder; the file names
// are SimulationFolder's); returns the report's JSON text. progress(done, total) is called after
// each frame. On an error out_dir is left as it was.
std::string run_simulation(const SimulationOptions& options,
                           const std::function<void(long long, long long)>& progress);

}  // namespace gaittrust::sim
