#include <gaittrust/vision/visual_odometry.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/features2d.hpp>
#include <random>
#include <vector>

namespace gaittrust::vision {

namespace {

// A keyframe: its features with a valid depth, lifted into its camera frame.
struct Keyframe {
  long long id = -1;
  Eigen::Isometry3d world_from_keyframe = Eigen::Isometry3d::Identity();
  std::vector<cv::Point3f> points;
  cv::Mat descriptors;
};

// The outcome of matching a frame's features against one keyframe.
struct Match {
  std::string failure;  // empty: passed every rule
  int matches = 0, inliers = 0;
  Eigen::Isometry3d keyframe_from_camera = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
};

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// The information of the PnP solution Z = keyframe_from_camera over the inliers, to first
// order, in g2o's error coordinates [dx dy dz qx qy qz] of Z^-1 Z_true (conventions.md 11): the
// Gauss-Newton normal matrix sum J^T W J of the reprojection residuals, J their Jacobian for a
// right perturbation Z exp(xi), W the inverse of each residual's covariance: the pixel noise of
// the current frame plus the keyframe point's noise (depth along its ray, pixel noise across it)
// carried into this image. Rotation ordinates are half the rotation vector's, hence D.
Eigen::Matrix<double, 6, 6> pnp_information(const std::vector<cv::Point3f>& keyframe_points,
                                            const Eigen::Isometry3d& camera_from_keyframe,
                                            const PinholeCamera& cam, const VoParams& p) {
  Eigen::Matrix<double, 6, 6> info = Eigen::Matrix<double, 6, 6>::Zero();
  const double px2 = p.pixel_sigma_px * p.pixel_sigma_px;
  const Eigen::Matrix3d rot = camera_from_keyframe.linear();
  for (const cv::Point3f& q : keyframe_points) {
    const Eigen::Vector3d xk(q.x, q.y, q.z);
    const Eigen::Vector3d xc = camera_from_keyframe * xk;
    if (xc.z() <= 1e-6) {
      continue;
    }
    const double iz = 1.0 / xc.z();
    Eigen::Matrix<double, 2, 3> proj;
    proj << cam.fx * iz, 0, -cam.fx * xc.x() * iz * iz, 0, cam.fy * iz, -cam.fy * xc.y() * iz * iz;
    // X_c = exp(-xi) Z^-1 X_k: dX_c = -rho + [X_c]x phi.
    Eigen::Matrix<double, 3, 6> dx;
    dx << -Eigen::Matrix3d::Identity(), skew(xc);
    const Eigen::Matrix<double, 2, 6> j = proj * dx;
    const double d = xk.z();
    const double sd = p.depth_sigma_m + p.depth_sigma_quad_m * (d - 0.4) * (d - 0.4);
    const Eigen::Vector3d ray = xk / d;
    const double lateral = d * p.pixel_sigma_px / cam.fx;
    Eigen::Matrix3d point_cov = sd * sd * ray * ray.transpose();
    point_cov(0, 0) += lateral * lateral;
    point_cov(1, 1) += lateral * lateral;
    const Eigen::Matrix2d cov = px2 * Eigen::Matrix2d::Identity() +
                                proj * rot * point_cov * rot.transpose() * proj.transpose();
    info += j.transpose() * cov.inverse() * j;
  }
  Eigen::Matrix<double, 6, 6> d = Eigen::Matrix<double, 6, 6>::Identity();
  d.diagonal().tail<3>().setConstant(2.0);
  info = d * info * d;
  return 0.5 * (info + info.transpose());
}

}  // namespace

struct VisualOdometry::Impl {
  PinholeCamera cam;
  VoParams p;
  cv::Ptr<cv::ORB> orb;
  cv::BFMatcher matcher{cv::NORM_HAMMING};
  // Every keyframe so far; the last is the odometry's.
  std::vector<Keyframe> keyframes;
  std::mt19937 sampler;

  Keyframe make_keyframe(long long id, const Eigen::Isometry3d& pose,
                         const std::vector<cv::KeyPoint>& kps, const cv::Mat& desc,
                         const float* depth) const {
    Keyframe kf;
    for (std::size_t i = 0; i < kps.size(); ++i) {
      const int u = cvRound(kps[i].pt.x), v = cvRound(kps[i].pt.y);
      if (u < 0 || v < 0 || u >= cam.width || v >= cam.height) {
        continue;
      }
      const double d = depth[static_cast<std::size_t>(v) * cam.width + u];
      if (!(d >= p.min_depth_m && d <= p.max_depth_m)) {
        continue;
      }
      kf.points.emplace_back(static_cast<float>((kps[i].pt.x - cam.cx) * d / cam.fx),
                             static_cast<float>((kps[i].pt.y - cam.cy) * d / cam.fy),
                             static_cast<float>(d));
      kf.descriptors.push_back(desc.row(static_cast<int>(i)));
    }
    kf.id = id;
    kf.world_from_keyframe = pose;
    return kf;
  }

  // Ratio-test matches, EPnP + RANSAC, LM on the inliers, and the rules: enough matches and
  // inliers, finite, a step of at most max_step_m.
  Match match(const Keyframe& kf, const std::vector<cv::KeyPoint>& kps, const cv::Mat& desc,
              double max_step_m) const {
    Match r;
    std::vector<std::vector<cv::DMatch>> knn;
    matcher.knnMatch(desc, kf.descriptors, knn, 2);
    std::vector<cv::Point3f> object;
    std::vector<cv::Point2f> pixels;
    for (const auto& k : knn) {
      if (k.size() < 2 || k[0].distance >= p.ratio * k[1].distance) {
        continue;
      }
      object.push_back(kf.points[static_cast<std::size_t>(k[0].trainIdx)]);
      pixels.push_back(kps[static_cast<std::size_t>(k[0].queryIdx)].pt);
    }
    r.matches = static_cast<int>(object.size());
    if (r.matches < p.min_inliers) {
      r.failure = "too few matches";
      return r;
    }
    const cv::Matx33d k(cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1);
    cv::Mat rvec, tvec;
    std::vector<int> inliers;
    // EPnP inside RANSAC, then Levenberg-Marquardt on the inliers: OpenCV 4.6's iterative
    // refinement inside solvePnPRansac diverged now and then (steps of 1e9 m with 600 inliers).
    const bool ok =
        cv::solvePnPRansac(object, pixels, k, cv::noArray(), rvec, tvec, false, p.ransac_iterations,
                           static_cast<float>(p.ransac_px), 0.99, inliers, cv::SOLVEPNP_EPNP);
    r.inliers = static_cast<int>(inliers.size());
    if (!ok || r.inliers < p.min_inliers) {
      r.failure = "too few inliers";
      return r;
    }
    std::vector<cv::Point3f> in_object;
    std::vector<cv::Point2f> in_pixels;
    for (int i : inliers) {
      in_object.push_back(object[static_cast<std::size_t>(i)]);
      in_pixels.push_back(pixels[static_cast<std::size_t>(i)]);
    }
    cv::solvePnPRefineLM(in_object, in_pixels, k, cv::noArray(), rvec, tvec);
    if (!cv::checkRange(rvec) || !cv::checkRange(tvec)) {
      r.failure = "implausible motion";
      return r;
    }
    // solvePnP maps keyframe points into this camera: X_cur = R X_kf + t.
    cv::Mat rmat;
    cv::Rodrigues(rvec, rmat);
    Eigen::Matrix3d rot;
    Eigen::Vector3d t;
    cv::cv2eigen(rmat, rot);
    cv::cv2eigen(tvec, t);
    Eigen::Isometry3d camera_from_keyframe = Eigen::Isometry3d::Identity();
    camera_from_keyframe.linear() = rot;
    camera_from_keyframe.translation() = t;
    r.keyframe_from_camera = camera_from_keyframe.inverse();
    r.information = pnp_information(in_object, camera_from_keyframe, cam, p);
    if (r.keyframe_from_camera.translation().norm() > max_step_m) {
      r.failure = "implausible motion";
    }
    return r;
  }

  // The further candidates of a frame whose odometry matched keyframes[current]: the
  // recent_keyframes before it, then sampled_keyframes drawn from all older ones.
  std::vector<std::pair<std::size_t, bool>> candidates(std::size_t current) {
    std::vector<std::pair<std::size_t, bool>> c;
    const std::size_t recent = std::min<std::size_t>(current, std::max(p.recent_keyframes, 0));
    for (std::size_t i = 1; i <= recent; ++i) {
      c.emplace_back(current - i, false);
    }
    // Partial Fisher-Yates over the older keyframes [0, current - recent).
    std::vector<std::size_t> pool(current - recent);
    for (std::size_t i = 0; i < pool.size(); ++i) {
      pool[i] = i;
    }
    const std::size_t draws = std::min<std::size_t>(pool.size(), std::max(p.sampled_keyframes, 0));
    for (std::size_t i = 0; i < draws; ++i) {
      const std::size_t j = i + static_cast<std::size_t>(sampler() % (pool.size() - i));
      std::swap(pool[i], pool[j]);
      c.emplace_back(pool[i], true);
    }
    return c;
  }
};

VisualOdometry::VisualOdometry(const PinholeCamera& camera, const VoParams& params)
    : impl_(std::make_unique<Impl>()) {
  impl_->cam = camera;
  impl_->p = params;
  impl_->orb = cv::ORB::create(params.max_features);
  impl_->sampler.seed(params.sample_seed);
}

VisualOdometry::~VisualOdometry() = default;

VoResult VisualOdometry::process(long long frame_id, const unsigned char* gray,
                                 const float* depth_m, const Eigen::Isometry3d& initial) {
  Impl& m = *impl_;
  VoResult r;
  const cv::Mat image(m.cam.height, m.cam.width, CV_8UC1, const_cast<unsigned char*>(gray));
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  m.orb->detectAndCompute(image, cv::noArray(), kps, desc);
  r.features = static_cast<int>(kps.size());
  if (r.features < m.p.min_features) {
    r.failure = "too few features";
    return r;
  }
  if (m.keyframes.empty()) {
    Keyframe kf = m.make_keyframe(frame_id, initial, kps, desc, depth_m);
    if (static_cast<int>(kf.points.size()) < m.p.min_features) {
      r.failure = "too few features with depth";
      return r;
    }
    m.keyframes.push_back(std::move(kf));
    r.tracked = r.became_keyframe = true;
    r.keyframe_id = frame_id;
    r.world_from_camera = initial;
    return r;
  }
  const std::size_t current = m.keyframes.size() - 1;
  const Keyframe& kf = m.keyframes[current];
  const Match odo = m.match(kf, kps, desc, m.p.max_step_m);
  r.matches = odo.matches;
  r.inliers = odo.inliers;
  r.keyframe_id = kf.id;
  if (!odo.failure.empty()) {
    r.failure = odo.failure;
    return r;
  }
  r.keyframe_from_camera = odo.keyframe_from_camera;
  r.information = odo.information;
  r.tracked = true;
  r.world_from_camera = kf.world_from_keyframe * r.keyframe_from_camera;
  // The further matches; OpenCV's global RNG is left as the odometry alone would leave it, so the
  // odometry's numbers do not depend on how many further matches were tried.
  const cv::RNG saved = cv::theRNG();
  for (const auto& [i, sampled] : m.candidates(current)) {
    ++r.candidates;
    const Match lm = m.match(m.keyframes[i], kps, desc, m.p.max_match_step_m);
    if (lm.failure.empty()) {
      r.further_matches.push_back({m.keyframes[i].id, sampled, lm.matches, lm.inliers,
                                   lm.keyframe_from_camera, lm.information});
    }
  }
  cv::theRNG() = saved;
  const double step_m = r.keyframe_from_camera.translation().norm();
  const double turn_deg =
      Eigen::AngleAxisd(r.keyframe_from_camera.linear()).angle() * 180.0 / 3.14159265358979323846;
  if (step_m > m.p.keyframe_step_m || turn_deg > m.p.keyframe_turn_deg ||
      r.inliers < m.p.keyframe_inlier_share * static_cast<double>(kf.points.size())) {
    m.keyframes.push_back(m.make_keyframe(frame_id, r.world_from_camera, kps, desc, depth_m));
    r.became_keyframe = true;
  }
  return r;
}

}  // namespace gaittrust::vision
