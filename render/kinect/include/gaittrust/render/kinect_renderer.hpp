#pragma once
// A Kinect-like RGB-D camera rendering a Scene offscreen with VTK: colour (8-bit RGB) and depth
// in metres along the optical axis (0 where there is nothing), the ideal values; noise and motion
// blur are the simulation's (app/sim). Pinhole intrinsics with square pixels: the vertical field
// of view is the given one, the horizontal follows from the aspect ratio (43 deg and 4:3 give
// 55.7 deg, the Kinect's nominal 57). VTK here needs an X display (Debian's VTK has no OSMesa or
// EGL): run under xvfb-run without one.
#include <Eigen/Geometry>
#include <gaittrust/sim/scene.hpp>
#include <memory>
#include <vector>

namespace gaittrust::render {

struct CameraIntrinsics {
  int width = 640, height = 480;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  static CameraIntrinsics from_fov(int width, int height, double vertical_fov_deg);
};

struct RgbdImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // row-major, top row first, 3 bytes a pixel
  std::vector<float> depth_m;      // row-major, top row first; 0 = no surface
};

class KinectRenderer {
 public:
  // Throws std::runtime_error when no OpenGL context can be made (no X display).
  KinectRenderer(const Scene& scene, const CameraIntrinsics& intrinsics);
  ~KinectRenderer();
  KinectRenderer(const KinectRenderer&) = delete;
  KinectRenderer& operator=(const KinectRenderer&) = delete;

  // world_from_camera: camera z is the optical axis, x right, y down (TUM / OpenCV convention).
  RgbdImage render(const Eigen::Isometry3d& world_from_camera);
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  CameraIntrinsics intrinsics_;
};

// The procedural texture of a surface of w_m x h_m metres (deterministic in the texture's seed):
// blobs and bars of many colours at several scales, for features at every distance.
std::vector<unsigned char> scene_texture_rgb(const SceneTexture& texture, double w_m, double h_m,
                                             int* width_px, int* height_px);

}  // namespace gaittrust::render
