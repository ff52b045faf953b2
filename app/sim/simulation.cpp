#include "sim/simulation.hpp"

#include <filesystem>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/number_format.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/render/kinect_renderer.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/metrics.hpp>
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

// One visual-odometry run: what it was fed, what it tracked, the graph and map it built.
struct Run {
  explicit Run(const vision::PinholeCamera& camera, double voxel_m) : vo(camera), map(voxel_m) {}
  vision::VisualOdometry vo;
  Trajectory trajectory;
  PoseGraph graph;
  PointMap map;
  long long frames_used = 0, failures = 0;
  std::map<std::string, long long> failure_reasons;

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
      // Information from the inlier count: sigma 1 cm and 0.5 deg at 50 inliers, shrinking as
      // 1 / sqrt(inliers) (a heuristic; RGBDSLAM uses a fixed information matrix).
      const double scale = static_cast<double>(r.inliers) / 50.0;
      const double sigma_t = 0.01, sigma_q = 0.5 * 3.14159265358979 / 180.0 / 2.0;
      Eigen::MatrixXd info = Eigen::MatrixXd::Zero(6, 6);
      for (int i = 0; i < 3; ++i) {
        info(i, i) = scale / (sigma_t * sigma_t);
      }
      for (int i = 3; i < 6; ++i) {
        info(i, i) = scale / (sigma_q * sigma_q);
      }
      graph.order.emplace_back('e', graph.edges.size());
      graph.edges.push_back(
          {r.keyframe_id, frame, g2o_pose_of(r.keyframe_from_camera, 3), upper_triangle_of(info)});
    }
    // The map: every 6th pixel with a depth, lifted and moved by the estimated pose.
    for (int v = 0; v < img.height; v += 6) {
      for (int u = 0; u < img.width; u += 6) {
        const std::size_t i = static_cast<std::size_t>(v) * img.width + u;
        const double d = img.depth_m[i];
        if (d <= 0.0) {
          continue;
        }
        const Eigen::Vector3d c((u - k.cx) * d / k.fx, (v - k.cy) * d / k.fy, d);
        map.add(r.world_from_camera * c, {img.rgb[i * 3], img.rgb[i * 3 + 1], img.rgb[i * 3 + 2]});
      }
    }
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

}  // namespace

std::string run_simulation(const SimulationOptions& o,
                           const std::function<void(long long, long long)>& progress) {
  // Every file goes into a staged folder that replaces out_dir only once all are written.
  SimulationFolderWrite write(o.out_dir);
  const SimulationFolder& folder = write.staged();
  if (o.save_frames) {
    fs::create_directories(folder.frames());
  }
  const MotionModel motion(o.gait, o.direction, o.speed_m_s, o.clearance_m,
                           o.dwell_factor > 1.0 ? std::optional<TrustTable>(o.trust) : std::nullopt,
                           o.dwell_factor);
  const auto k = render::CameraIntrinsics::from_fov(o.width, o.height, o.vertical_fov_deg);
  render::KinectRenderer renderer(o.scene, k);
  const vision::PinholeCamera camera{k.width, k.height, k.fx, k.fy, k.cx, k.cy};
  Run unfiltered(camera, o.map_voxel_m), filtered(camera, o.map_voxel_m);
  std::mt19937 rng(o.seed);
  cv::setRNGSeed(static_cast<int>(o.seed));

  const FrameSchedule schedule(o.duration_s, o.fps, o.exposure_s, o.blur_subframes);
  const long long frames = schedule.frames();
  Trajectory truth;
  std::string phase_csv = "timestamp_s,phase\n";
  long long trusted_frames = 0;
  const int s = schedule.subframes();
  for (long long f = 0; f < frames; ++f) {
    const double t = schedule.frame_time_s(f);
    const double phase = motion.phase_at(t);
    const double g = o.trust.evaluate(phase);
    // Motion blur: the sub-frames' colours averaged; the depth is the middle sub-frame's.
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
    const auto gray = gray_of(img.rgb);
    const Eigen::Isometry3d pose = motion.world_from_camera(t);
    StampedPose p;
    p.timestamp_s = t;
    p.position = pose.translation();
    p.orientation = Eigen::Quaterniond(pose.linear()).normalized();
    truth.poses.push_back(p);
    phase_csv += io::format_number(t) + "," + io::format_number(phase) + "\n";

    unfiltered.feed(f, t, img, gray, pose, k);
    if (g > 0.0) {
      ++trusted_frames;
      filtered.feed(f, t, img, gray, pose, k);
    }
    if (o.save_frames) {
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
    if (progress) {
      progress(f + 1, frames);
    }
  }

  // The files first; the report's metrics are computed from what the files read back as, so
  // `gaittrust ate` and `rpe` on them print exactly the report's numbers.
  const std::string truth_text = io::format_tum(truth);
  io::write_file_atomically(folder.groundtruth().string(), truth_text);
  io::write_file_atomically(folder.phase_log().string(), phase_csv);
  const Trajectory truth_read = io::parse_trajectory(truth_text, "groundtruth.tum");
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
  report.blur_subframes = s;
  report.dwell_factor = o.dwell_factor;
  report.frames = frames;
  report.trusted_frames = trusted_frames;
  for (SimulationRun which : kSimulationRuns) {
    const Run* run = which == SimulationRun::unfiltered ? &unfiltered : &filtered;
    const char* name = simulation_run_name(which);
    const std::string tum = run->trajectory.poses.empty() ? "" : io::format_tum(run->trajectory);
    if (!tum.empty()) {
      io::write_file_atomically(folder.trajectory(which).string(), tum);
    }
    if (!run->graph.vertices.empty()) {
      io::write_file_atomically(folder.graph(which).string(), io::format_g2o(run->graph));
    }
    const auto points = run->map.points();
    double sum2 = 0.0;
    for (const auto& pt : points) {
      const double d = o.scene.distance_to_surface_m(pt.position);
      sum2 += d * d;
    }
    io::write_file_atomically(folder.map(which).string(), run->map.format_ply());
    SimulationRunReport& r = report.run(which);
    r.frames_used = run->frames_used;
    r.tracking_failures = run->failures;
    r.failure_reasons = run->failure_reasons;
    r.vertices = static_cast<long long>(run->graph.vertices.size());
    r.edges = static_cast<long long>(run->graph.edges.size());
    if (!tum.empty()) {
      const Trajectory est = io::parse_trajectory(tum, name);
      if (associate(est, truth_read).size() >= 3) {
        r.ate = absolute_trajectory_error(est, truth_read, Alignment::se3);
        r.rpe = relative_pose_error(est, truth_read, 1, Alignment::se3);
      }
    }
    r.map_points = static_cast<long long>(points.size());
    if (!points.empty()) {
      r.map_rms_m = std::sqrt(sum2 / static_cast<double>(points.size()));
    }
  }
  const std::string text = io::format_simulation_report(report);
  io::write_file_atomically(folder.report().string(), text);
  write.commit();
  return text;
}

}  // namespace gaittrust::sim
