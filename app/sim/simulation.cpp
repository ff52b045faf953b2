#include "sim/simulation.hpp"

#include <filesystem>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/render/kinect_renderer.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/graph_optimizer.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/vision/visual_odometry.hpp>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "sim/frame_schedule.hpp"
#include "sim/kinect_noise.hpp"
#include "sim/point_map.hpp"

namespace gaittrust::sim {

namespace {

namespace fs = std::filesystem;

// The depth frame as the map samples it: every 6th pixel of every 6th row, its depth (0 = none)
// and colour, kept so that the map can be fused again from the optimised poses.
constexpr int kMapStep = 6;

struct MapSamples {
  std::vector<float> depth_m;
  std::vector<std::array<unsigned char, 3>> rgb;
};

MapSamples map_samples_of(const render::RgbdImage& img) {
  MapSamples s;
  for (int v = 0; v < img.height; v += kMapStep) {
    for (int u = 0; u < img.width; u += kMapStep) {
      const std::size_t i = static_cast<std::size_t>(v) * img.width + u;
      s.depth_m.push_back(img.depth_m[i]);
      s.rgb.push_back({img.rgb[i * 3], img.rgb[i * 3 + 1], img.rgb[i * 3 + 2]});
    }
  }
  return s;
}

// The samples with a depth, lifted and moved by world_from_camera into the map.
void fuse(PointMap& map, const MapSamples& s, const Eigen::Isometry3d& world_from_camera,
          const render::CameraIntrinsics& k) {
  std::size_t i = 0;
  for (int v = 0; v < k.height; v += kMapStep) {
    for (int u = 0; u < k.width; u += kMapStep, ++i) {
      const double d = s.depth_m[i];
      if (d <= 0.0) {
        continue;
      }
      const Eigen::Vector3d c((u - k.cx) * d / k.fx, (v - k.cy) * d / k.fy, d);
      map.add(world_from_camera * c, s.rgb[i]);
    }
  }
}

// One visual-odometry run: what it was fed, what it tracked, the graph and map it built.
struct Run {
  Run(const vision::PinholeCamera& camera, const vision::VoParams& params, double voxel_m)
      : vo(camera, params), map(voxel_m) {}
  vision::VisualOdometry vo;
  Trajectory trajectory;
  PoseGraph graph;
  PointMap map;
  long long frames_used = 0, failures = 0;
  std::map<std::string, long long> failure_reasons;
  SimulationEdgeKinds edge_kinds;
  std::map<long long, MapSamples> samples;  // by vertex id (frame)

  void add_edge(long long from, long long to, const Eigen::Isometry3d& measured,
                const Eigen::Matrix<double, 6, 6>& information) {
    graph.order.emplace_back('e', graph.edges.size());
    graph.edges.push_back({from, to, g2o_pose_of(measured, 3), upper_triangle_of(information)});
  }

  void feed(long long frame, double t_s, const render::RgbdImage& img,
            const std::vector<unsigned char>& gray, const Eigen::Isometry3d& truth,
            const render::CameraIntrinsics& k) {
    ++frames_used;
    const vision::VoResult r = vo.process(frame, gray.data(), img.depth_m.data(), truth);
    if (!r.tracked) {
      ++failures;
      ++failure_reasons[r.failure];
      return;
    }
    StampedPose p;
    p.timestamp_s = t_s;
    p.position = r.world_from_camera.translation();
    p.orientation = Eigen::Quaterniond(r.world_from_camera.linear()).normalized();
    trajectory.poses.push_back(p);
    graph.dimension = 3;
    graph.order.emplace_back('v', graph.vertices.size());
    graph.vertices.push_back({frame, g2o_pose_of(r.world_from_camera, 3)});
    if (graph.vertices.size() == 1) {
      graph.order.emplace_back('f', graph.fixed.size());
      graph.fixed.push_back(frame);
    }
    if (r.keyframe_id >= 0 && r.keyframe_id != frame) {
      add_edge(r.keyframe_id, frame, r.keyframe_from_camera, r.information);
      ++edge_kinds.odometry;
    }
    for (const vision::KeyframeMatch& m : r.further_matches) {
      add_edge(m.keyframe_id, frame, m.keyframe_from_camera, m.information);
      ++(m.sampled ? edge_kinds.loop_closure : edge_kinds.recent_keyframe);
    }
    MapSamples s = map_samples_of(img);
    fuse(map, s, r.world_from_camera, k);
    samples.emplace(frame, std::move(s));
  }
};

std::vector<unsigned char> gray_of(const std::vector<unsigned char>& rgb) {
  std::vector<unsigned char> g(rgb.size() / 3);
  for (std::size_t i = 0; i < g.size(); ++i) {
    g[i] = static_cast<unsigned char>(
        std::lround(0.299 * rgb[3 * i] + 0.587 * rgb[3 * i + 1] + 0.114 * rgb[3 * i + 2]));
  }
  return g;
}

void write_png(const fs::path& path, const cv::Mat& image) {
  std::vector<unsigned char> png;
  cv::imencode(".png", image, png);
  io::write_file_atomically(
      path.string(), std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

// ATE and RPE of a run's TUM text as written (none below 3 pairs), so that `gaittrust ate` and
// `rpe` on the file print exactly these numbers.
void measure_trajectory(const std::string& tum, const std::string& name, const Trajectory& truth,
                        std::optional<AteResult>& ate, std::optional<RpeResult>& rpe) {
  if (tum.empty()) {
    return;
  }
  const Trajectory est = io::parse_trajectory(tum, name);
  if (associate(est, truth).size() >= 3) {
    ate = absolute_trajectory_error(est, truth, Alignment::se3);
    rpe = relative_pose_error(est, truth, 1, Alignment::se3);
  }
}

constexpr double kRobustWidth = 3.55;

// Edges whose chi2 at the graph's vertices exceeds width^2.
long long edges_beyond(const PoseGraph& g, double width) {
  std::map<long long, const std::vector<double>*> at;
  for (const GraphVertex& v : g.vertices) {
    at.emplace(v.id, &v.estimate);
  }
  long long n = 0;
  for (const GraphEdge& e : g.edges) {
    const std::vector<double> err = g2o_edge_error(e, *at.at(e.from), *at.at(e.to), g.dimension);
    const Eigen::Map<const Eigen::VectorXd> v(err.data(), static_cast<Eigen::Index>(err.size()));
    n += v.dot(information_of(e, g.dimension) * v) > width * width;
  }
  return n;
}

// The map error: RMS distance of the map's points to the scene's surfaces, no alignment.
void measure_map(const PointMap& map, const Scene& scene, long long& points,
                 std::optional<double>& rms_m) {
  const auto pts = map.points();
  double sum2 = 0.0;
  for (const auto& pt : pts) {
    const double d = scene.distance_to_surface_m(pt.position);
    sum2 += d * d;
  }
  points = static_cast<long long>(pts.size());
  if (!pts.empty()) {
    rms_m = std::sqrt(sum2 / static_cast<double>(pts.size()));
  }
}

// What moves the camera: the pseudo motion model, or a physics run's sampled path.
class SimulatedCameraMotion {
 public:
  explicit SimulatedCameraMotion(const SimulationOptions& o);
  double phase_at(double t_s) const { return path_ ? path_->phase_at(t_s) : model_->phase_at(t_s); }
  Eigen::Isometry3d world_from_camera(double t_s) const {
    return path_ ? path_->world_from_camera(t_s) : model_->world_from_camera(t_s);
  }

 private:
  std::shared_ptr<const SampledCameraPath> path_;
  std::optional<MotionModel> model_;
};

MotionModel motion_model_of(const SimulationOptions& o) {
  MotionSettings ms;
  ms.direction = o.direction;
  ms.kind = o.motion;
  ms.speed_m_s = o.speed_m_s;
  ms.stride_m = o.stride_m;
  ms.clearance_m = o.clearance_m;
  if (o.dwell_factor > 1.0) {
    ms.dwell_table = o.trust;
  }
  ms.dwell_factor = o.dwell_factor;
  ms.timing = o.timing;
  ms.robot = o.robot;
  return MotionModel(o.gait, ms);
}

SimulatedCameraMotion::SimulatedCameraMotion(const SimulationOptions& o) {
  if (o.motion == MotionKind::physics) {
    if (!o.physical_path) {
      throw std::invalid_argument("run_simulation: physics motion without its path");
    }
    path_ = o.physical_path;
  } else {
    model_.emplace(motion_model_of(o));
  }
}

// Frame f as the Kinect gives it: motion blur (the sub-frames' colours averaged; the depth is
// the middle sub-frame's), then colour and depth noise.
render::RgbdImage camera_frame(render::KinectRenderer& renderer,
                               const SimulatedCameraMotion& motion, const FrameSchedule& schedule,
                               long long f, const render::CameraIntrinsics& k, std::mt19937& rng) {
  const int s = schedule.subframes();
  std::vector<double> sum(static_cast<std::size_t>(k.width) * k.height * 3, 0.0);
  render::RgbdImage img;
  for (int j = 0; j < s; ++j) {
    render::RgbdImage sub =
        renderer.render(motion.world_from_camera(schedule.subframe_time_s(f, j)));
    for (std::size_t i = 0; i < sum.size(); ++i) {
      sum[i] += sub.rgb[i];
    }
    if (j == schedule.depth_subframe()) {
      img = std::move(sub);
    }
  }
  for (std::size_t i = 0; i < sum.size(); ++i) {
    img.rgb[i] = static_cast<unsigned char>(std::lround(sum[i] / s));
  }
  add_color_noise(img.rgb, 2.0, rng);
  add_depth_noise(img.depth_m, rng);
  return img;
}

// --save-frames: the frame's colour image and its depth in millimetres.
void save_frame_images(const SimulationFolder& folder, long long f, render::RgbdImage& img,
                       const render::CameraIntrinsics& k) {
  char name[64];
  cv::Mat rgb(k.height, k.width, CV_8UC3, img.rgb.data()), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::snprintf(name, sizeof name, "rgb_%06lld.png", f);
  write_png(folder.frames() / name, bgr);
  cv::Mat depth_mm(k.height, k.width, CV_16UC1);
  for (int i = 0; i < k.width * k.height; ++i) {
    depth_mm.at<unsigned short>(i) = static_cast<unsigned short>(
        std::clamp(std::lround(img.depth_m[static_cast<std::size_t>(i)] * 1000.0), 0L, 65535L));
  }
  std::snprintf(name, sizeof name, "depth_%06lld.png", f);
  write_png(folder.frames() / name, depth_mm);
}

// The report's settings part.
SimulationReport report_of_settings(const SimulationOptions& o, const render::CameraIntrinsics& k,
                                    int subframes) {
  SimulationReport report;
  report.gait = o.gait.name;
  report.direction = o.direction;
  report.speed_m_s = o.speed_m_s;
  report.duration_s = o.duration_s;
  report.fps = o.fps;
  report.seed = o.seed;
  report.width = k.width;
  report.height = k.height;
  report.exposure_s = o.exposure_s;
  report.blur_subframes = subframes;
  report.dwell_factor = o.dwell_factor;
  report.motion = o.motion;
  report.stride_m = o.stride_m;
  if (o.timing) {
    report.timing_cycle_time_s = o.timing->cycle_time_s;
  }
  if (o.motion == MotionKind::physics) {
    report.direction = o.physical_direction;
    report.speed_m_s = 0.0;  // no set speed: locomotion.json has the speed the body reached
  }
  return report;
}

// What one run is measured against.
struct RunContext {
  const SimulationOptions& options;
  const SimulationFolder& folder;
  const FrameSchedule& schedule;
  const render::CameraIntrinsics& k;
  const Trajectory& truth_read;
};

// The back end: the graph as written, optimised (its FIX vertex, the first tracked frame, holds
// the gauge) with a Cauchy kernel of width^2 = 12.6, chi2's 95 % point for 6 degrees of freedom
// (experiment.md: a few matches are wrong by decimetres, far beyond their covariance); one
// thread, so that the same seed gives the same numbers. Its graph, trajectory and map written.
SimulationOptimizedRun optimize_run(const RunContext& c, SimulationRun which, const Run& run,
                                    const std::string& g2o) {
  const std::string graph_name = c.folder.graph(which).filename().string();
  PoseGraph graph = io::parse_g2o(g2o, graph_name);
  GraphOptimizerOptions oo;
  oo.threads = 1;
  oo.source = graph_name;
  oo.robust = RobustKernel::cauchy;
  oo.robust_width = kRobustWidth;
  const GraphOptimizationResult res = optimize_graph(graph, oo);
  io::write_file_atomically(c.folder.optimized_graph(which).string(), io::format_g2o(graph));
  Trajectory optimized;
  PointMap optimized_map(c.options.map_voxel_m);
  std::map<long long, Eigen::Isometry3d> pose_by_id;
  for (const GraphVertex& v : graph.vertices) {
    pose_by_id.emplace(v.id, pose_of(v.estimate, 3));
  }
  for (const auto& [id, pose] : pose_by_id) {  // ids are frames: time order
    optimized.poses.push_back(stamped_pose(c.schedule.frame_time_s(id), pose));
    fuse(optimized_map, run.samples.at(id), pose, c.k);
  }
  const std::string optimized_tum = io::format_tum(optimized);
  io::write_file_atomically(c.folder.optimized_trajectory(which).string(), optimized_tum);
  io::write_file_atomically(c.folder.optimized_map(which).string(), optimized_map.format_ply());
  SimulationOptimizedRun opt;
  opt.chi2_initial = res.chi2_initial;
  opt.chi2_final = res.chi2_final;
  opt.iterations = res.iterations;
  opt.converged = res.converged;
  opt.robust = oo.robust;
  opt.robust_width = oo.robust_width;
  opt.outlier_edges = edges_beyond(graph, oo.robust_width);
  measure_trajectory(optimized_tum, simulation_run_name(which), c.truth_read, opt.ate, opt.rpe);
  measure_map(optimized_map, c.options.scene, opt.map_points, opt.map_rms_m);
  return opt;
}

// A run's files written and measured, then its graph optimised.
void record_run(const RunContext& c, SimulationRun which, const Run& run, SimulationRunReport& r) {
  const char* name = simulation_run_name(which);
  const std::string tum = run.trajectory.poses.empty() ? "" : io::format_tum(run.trajectory);
  if (!tum.empty()) {
    io::write_file_atomically(c.folder.trajectory(which).string(), tum);
  }
  const std::string g2o = run.graph.vertices.empty() ? "" : io::format_g2o(run.graph);
  if (!g2o.empty()) {
    io::write_file_atomically(c.folder.graph(which).string(), g2o);
  }
  io::write_file_atomically(c.folder.map(which).string(), run.map.format_ply());
  r.frames_used = run.frames_used;
  r.tracking_failures = run.failures;
  r.failure_reasons = run.failure_reasons;
  r.vertices = static_cast<long long>(run.graph.vertices.size());
  r.edges = static_cast<long long>(run.graph.edges.size());
  r.edges_by_kind = run.edge_kinds;
  measure_trajectory(tum, name, c.truth_read, r.ate, r.rpe);
  measure_map(run.map, c.options.scene, r.map_points, r.map_rms_m);
  if (!g2o.empty()) {
    r.optimized = optimize_run(c, which, run, g2o);
  }
}

}  // namespace

std::string run_simulation(const SimulationOptions& o,
                           const std::function<void(long long, long long)>& progress) {
  // Every file goes into a staged folder that replaces out_dir only once all are written.
  SimulationFolderWrite write(o.out_dir);
  const SimulationFolder& folder = write.staged();
  if (o.save_frames) {
    fs::create_directories(folder.frames());
  }
  const SimulatedCameraMotion motion(o);
  const auto k = render::CameraIntrinsics::from_fov(o.width, o.height, o.vertical_fov_deg);
  render::KinectRenderer renderer(o.scene, k);
  const vision::PinholeCamera camera{k.width, k.height, k.fx, k.fy, k.cx, k.cy};
  vision::VoParams vo_params;
  vo_params.sample_seed = o.seed;
  Run unfiltered(camera, vo_params, o.map_voxel_m), filtered(camera, vo_params, o.map_voxel_m);
  std::mt19937 rng(o.seed);
  cv::setRNGSeed(static_cast<int>(o.seed));

  const FrameSchedule schedule(o.duration_s, o.fps, o.exposure_s, o.blur_subframes);
  const long long frames = schedule.frames();
  Trajectory truth;
  std::string phase_csv = "timestamp_s,phase\n";
  long long trusted_frames = 0;
  for (long long f = 0; f < frames; ++f) {
    const double t = schedule.frame_time_s(f);
    const double phase = motion.phase_at(t);
    const double g = o.trust.evaluate(phase);
    render::RgbdImage img = camera_frame(renderer, motion, schedule, f, k, rng);
    const auto gray = gray_of(img.rgb);
    const Eigen::Isometry3d pose = motion.world_from_camera(t);
    truth.poses.push_back(stamped_pose(t, pose));
    phase_csv += io::format_number(t) + "," + io::format_number(phase) + "\n";

    unfiltered.feed(f, t, img, gray, pose, k);
    if (g > 0.0) {
      ++trusted_frames;
      filtered.feed(f, t, img, gray, pose, k);
    }
    if (o.save_frames) {
      save_frame_images(folder, f, img, k);
    }
    if (progress) {
      progress(f + 1, frames);
    }
  }

  // The files first; the report's metrics are computed from what the files read back as, so
  // `gaittrust ate` and `rpe` on them print exactly the report's numbers.
  const std::string truth_text = io::format_tum(truth);
  io::write_file_atomically(folder.groundtruth().string(), truth_text);
  io::write_file_atomically(folder.phase_log().string(), phase_csv);
  if (o.motion == MotionKind::physics) {
    io::write_file_atomically(folder.locomotion_report().string(), o.locomotion_report_json);
    io::write_file_atomically(folder.chassis().string(), o.chassis_tum);
  }
  const Trajectory truth_read = io::parse_trajectory(truth_text, "groundtruth.tum");
  SimulationReport report = report_of_settings(o, k, schedule.subframes());
  report.frames = frames;
  report.trusted_frames = trusted_frames;
  const RunContext context{o, folder, schedule, k, truth_read};
  for (SimulationRun which : kSimulationRuns) {
    record_run(context, which, which == SimulationRun::unfiltered ? unfiltered : filtered,
               report.run(which));
  }
  const std::string text = io::format_simulation_report(report);
  io::write_file_atomically(folder.report().string(), text);
  write.commit();
  return text;
}

}  // namespace gaittrust::sim
