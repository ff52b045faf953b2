#include "sim/simulation.hpp"

#include <filesystem>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/number_format.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/render/kinect_renderer.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <gaittrust/vision/visual_odometry.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "cli/metrics_json.hpp"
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
  const fs::path out = o.out_dir;
  fs::create_directories(out);
  if (o.save_frames) {
    fs::create_directories(out / "frames");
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

  const long long frames = static_cast<long long>(std::floor(o.duration_s * o.fps + 1e-9));
  Trajectory truth;
  std::string phase_csv = "timestamp_s,phase\n";
  long long trusted_frames = 0;
  const int s = std::max(1, o.blur_subframes);
  for (long long f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / o.fps;
    const double phase = motion.phase_at(t);
    const double g = o.trust.evaluate(phase);
    // Motion blur: sub-frames across the exposure, centred on the frame's time, averaged; the
    // depth is the middle sub-frame's (a Kinect's depth is not blurred the way its colour is).
    std::vector<double> sum(static_cast<std::size_t>(k.width) * k.height * 3, 0.0);
    render::RgbdImage img;
    for (int j = 0; j < s; ++j) {
      const double ts = t + (s == 1 ? 0.0 : (j - 0.5 * (s - 1)) / s * o.exposure_s);
      render::RgbdImage sub = renderer.render(motion.world_from_camera(ts));
      for (std::size_t i = 0; i < sum.size(); ++i) {
        sum[i] += sub.rgb[i];
      }
      if (j == s / 2) {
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
      write_png(out / "frames" / name, bgr);
      cv::Mat depth_mm(k.height, k.width, CV_16UC1);
      for (int i = 0; i < k.width * k.height; ++i) {
        depth_mm.at<unsigned short>(i) = static_cast<unsigned short>(
            std::clamp(std::lround(img.depth_m[static_cast<std::size_t>(i)] * 1000.0), 0L, 65535L));
      }
      std::snprintf(name, sizeof name, "depth_%06lld.png", f);
      write_png(out / "frames" / name, depth_mm);
    }
    if (progress) {
      progress(f + 1, frames);
    }
  }

  // The files first; the report's metrics are computed from what the files read back as, so
  // `gaittrust ate` and `rpe` on them print exactly the report's numbers.
  const std::string truth_text = io::format_tum(truth);
  io::write_file_atomically((out / "groundtruth.tum").string(), truth_text);
  io::write_file_atomically((out / "phase.csv").string(), phase_csv);
  const Trajectory truth_read = io::parse_trajectory(truth_text, "groundtruth.tum");
  nlohmann::ordered_json report;
  report["format"] = "gaittrust.simulation/1";
  report["gait"] = o.gait.name;
  report["direction"] = o.direction == MotionDirection::forward ? "forward" : "sideways";
  report["speed_m_s"] = o.speed_m_s;
  report["duration_s"] = o.duration_s;
  report["fps"] = o.fps;
  report["seed"] = o.seed;
  report["size"] = {k.width, k.height};
  report["exposure_s"] = o.exposure_s;
  report["blur_subframes"] = s;
  report["dwell_factor"] = o.dwell_factor;
  report["frames"] = frames;
  report["trusted_frames"] = trusted_frames;
  for (auto& [name, run] : {std::pair<const char*, Run*>{"unfiltered", &unfiltered},
                            std::pair<const char*, Run*>{"filtered", &filtered}}) {
    const std::string tum = run->trajectory.poses.empty() ? "" : io::format_tum(run->trajectory);
    if (!tum.empty()) {
      io::write_file_atomically((out / (std::string(name) + ".tum")).string(), tum);
    }
    if (!run->graph.vertices.empty()) {
      io::write_file_atomically((out / (std::string(name) + ".g2o")).string(),
                                io::format_g2o(run->graph));
    }
    const auto points = run->map.points();
    double sum2 = 0.0;
    for (const auto& pt : points) {
      const double d = o.scene.distance_to_surface_m(pt.position);
      sum2 += d * d;
    }
    io::write_file_atomically((out / (std::string(name) + ".ply")).string(), run->map.format_ply());
    nlohmann::ordered_json j;
    j["frames_used"] = run->frames_used;
    j["tracking_failures"] = run->failures;
    j["failure_reasons"] = nlohmann::ordered_json::object();
    for (const auto& [reason, n] : run->failure_reasons) {
      j["failure_reasons"][reason] = n;
    }
    j["vertices"] = run->graph.vertices.size();
    j["edges"] = run->graph.edges.size();
    j["ate"] = nullptr;
    j["rpe"] = nullptr;
    if (!tum.empty()) {
      const Trajectory est = io::parse_trajectory(tum, name);
      const std::size_t pairs = associate(est, truth_read).size();
      if (pairs >= 3) {
        j["ate"] = cli::ate_json(absolute_trajectory_error(est, truth_read, Alignment::se3));
      }
      if (pairs >= 3) {
        j["rpe"] = cli::rpe_json(relative_pose_error(est, truth_read, 1, Alignment::se3));
      }
    }
    j["map_points"] = points.size();
    j["map_rms_m"] = points.empty() ? nlohmann::ordered_json(nullptr)
                                    : nlohmann::ordered_json(std::sqrt(sum2 / points.size()));
    report[name] = j;
  }
  const std::string text = report.dump(2) + "\n";
  io::write_file_atomically((out / "report.json").string(), text);
  return text;
}

}  // namespace gaittrust::sim
