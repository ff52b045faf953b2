#include <gaittrust/vision/visual_odometry.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/features2d.hpp>
#include <vector>

namespace gaittrust::vision {

struct VisualOdometry::Impl {
  PinholeCamera cam;
  VoParams p;
  cv::Ptr<cv::ORB> orb;
  cv::BFMatcher matcher{cv::NORM_HAMMING};
  // The keyframe: features with a valid depth, lifted into its camera frame.
  bool have_keyframe = false;
  long long keyframe_id = -1;
  Eigen::Isometry3d world_from_keyframe = Eigen::Isometry3d::Identity();
  std::vector<cv::Point3f> keyframe_points;
  cv::Mat keyframe_descriptors;

  void set_keyframe(long long id, const Eigen::Isometry3d& pose,
                    const std::vector<cv::KeyPoint>& kps, const cv::Mat& desc, const float* depth) {
    keyframe_points.clear();
    keyframe_descriptors = cv::Mat();
    for (std::size_t i = 0; i < kps.size(); ++i) {
      const int u = cvRound(kps[i].pt.x), v = cvRound(kps[i].pt.y);
      if (u < 0 || v < 0 || u >= cam.width || v >= cam.height) {
        continue;
      }
      const double d = depth[static_cast<std::size_t>(v) * cam.width + u];
      if (!(d >= p.min_depth_m && d <= p.max_depth_m)) {
        continue;
      }
      keyframe_points.emplace_back(static_cast<float>((kps[i].pt.x - cam.cx) * d / cam.fx),
                                   static_cast<float>((kps[i].pt.y - cam.cy) * d / cam.fy),
                                   static_cast<float>(d));
      keyframe_descriptors.push_back(desc.row(static_cast<int>(i)));
    }
    keyframe_id = id;
    world_from_keyframe = pose;
    have_keyframe = true;
  }
};

VisualOdometry::VisualOdometry(const PinholeCamera& camera, const VoParams& params)
    : impl_(std::make_unique<Impl>()) {
  impl_->cam = camera;
  impl_->p = params;
  impl_->orb = cv::ORB::create(params.max_features);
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
  if (!m.have_keyframe) {
    m.set_keyframe(frame_id, initial, kps, desc, depth_m);
    if (static_cast<int>(m.keyframe_points.size()) < m.p.min_features) {
      m.have_keyframe = false;
      r.failure = "too few features with depth";
      return r;
    }
    r.tracked = r.became_keyframe = true;
    r.keyframe_id = frame_id;
    r.world_from_camera = initial;
    return r;
  }
  std::vector<std::vector<cv::DMatch>> knn;
  m.matcher.knnMatch(desc, m.keyframe_descriptors, knn, 2);
  std::vector<cv::Point3f> object;
  std::vector<cv::Point2f> pixels;
  for (const auto& k : knn) {
    if (k.size() < 2 || k[0].distance >= m.p.ratio * k[1].distance) {
      continue;
    }
    object.push_back(m.keyframe_points[static_cast<std::size_t>(k[0].trainIdx)]);
    pixels.push_back(kps[static_cast<std::size_t>(k[0].queryIdx)].pt);
  }
  r.matches = static_cast<int>(object.size());
  r.keyframe_id = m.keyframe_id;
  if (r.matches < m.p.min_inliers) {
    r.failure = "too few matches";
    return r;
  }
  const cv::Matx33d k(m.cam.fx, 0, m.cam.cx, 0, m.cam.fy, m.cam.cy, 0, 0, 1);
  cv::Mat rvec, tvec;
  std::vector<int> inliers;
  // EPnP inside RANSAC, then Levenberg-Marquardt on the inliers: OpenCV 4.6's iterative
  // refinement inside solvePnPRansac diverged now and then (steps of 1e9 m with 600 inliers).
  const bool ok =
      cv::solvePnPRansac(object, pixels, k, cv::noArray(), rvec, tvec, false, m.p.ransac_iterations,
                         static_cast<float>(m.p.ransac_px), 0.99, inliers, cv::SOLVEPNP_EPNP);
  r.inliers = static_cast<int>(inliers.size());
  if (!ok || r.inliers < m.p.min_inliers) {
    r.failure = "too few inliers";
    return r;
  }
  {
    std::vector<cv::Point3f> in_object;
    std::vector<cv::Point2f> in_pixels;
    for (int i : inliers) {
      in_object.push_back(object[static_cast<std::size_t>(i)]);
      in_pixels.push_back(pixels[static_cast<std::size_t>(i)]);
    }
    cv::solvePnPRefineLM(in_object, in_pixels, k, cv::noArray(), rvec, tvec);
  }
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
  const double step_m = r.keyframe_from_camera.translation().norm();
  if (step_m > m.p.max_step_m) {
    r.failure = "implausible motion";
    return r;
  }
  r.tracked = true;
  r.world_from_camera = m.world_from_keyframe * r.keyframe_from_camera;
  const double turn_deg =
      Eigen::AngleAxisd(r.keyframe_from_camera.linear()).angle() * 180.0 / 3.14159265358979323846;
  if (step_m > m.p.keyframe_step_m || turn_deg > m.p.keyframe_turn_deg ||
      r.inliers < m.p.keyframe_inlier_share * static_cast<double>(m.keyframe_points.size())) {
    m.set_keyframe(frame_id, r.world_from_camera, kps, desc, depth_m);
    r.became_keyframe = true;
  }
  return r;
}

}  // namespace gaittrust::vision
