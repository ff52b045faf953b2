#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCylinderSource.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <gaittrust/render/kinect_renderer.hpp>
#include <numbers>
#include <random>
#include <stdexcept>

namespace gaittrust::render {

CameraIntrinsics CameraIntrinsics::from_fov(int width, int height, double vertical_fov_deg) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fy = 0.5 * height / std::tan(0.5 * vertical_fov_deg * std::numbers::pi / 180.0);
  k.fx = k.fy;
  k.cx = 0.5 * width - 0.5;  // pixel centres at integer coordinates
  k.cy = 0.5 * height - 0.5;
  return k;
}

std::vector<unsigned char> scene_texture_rgb(const SceneTexture& t, double w_m, double h_m,
                                             int* width_px, int* height_px) {
  const int w = std::clamp(static_cast<int>(std::lround(w_m * t.pixels_per_m)), 16, 4096);
  const int h = std::clamp(static_cast<int>(std::lround(h_m * t.pixels_per_m)), 16, 4096);
  *width_px = w;
  *height_px = h;
  std::vector<unsigned char> img(static_cast<std::size_t>(w) * h * 3);
  std::mt19937 rng(t.seed);
  std::uniform_int_distribution<int> byte(0, 255);
  for (std::size_t i = 0; i < img.size(); i += 3) {
    img[i] = t.base[0];
    img[i + 1] = t.base[1];
    img[i + 2] = t.base[2];
  }
  // Shapes at three scales (in metres), so the texture has corners at every viewing distance.
  const double px_per_m = w / w_m;
  const double area_m2 = w_m * h_m;
  for (double size_m : {0.25, 0.08, 0.03}) {
    const int count = static_cast<int>(area_m2 / (size_m * size_m) * 0.35);
    std::uniform_real_distribution<double> ux(0, w), uy(0, h), us(0.4 * size_m, size_m);
    for (int n = 0; n < count; ++n) {
      const double cx = ux(rng), cy = uy(rng);
      const double rx = 0.5 * us(rng) * px_per_m, ry = 0.5 * us(rng) * px_per_m;
      const unsigned char col[3] = {static_cast<unsigned char>(byte(rng)),
                                    static_cast<unsigned char>(byte(rng)),
                                    static_cast<unsigned char>(byte(rng))};
      const bool disc = byte(rng) < 100;
      const int x0 = std::max(0, static_cast<int>(cx - rx)),
                x1 = std::min(w - 1, static_cast<int>(cx + rx));
      const int y0 = std::max(0, static_cast<int>(cy - ry)),
                y1 = std::min(h - 1, static_cast<int>(cy + ry));
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          if (disc) {
            const double dx = (x - cx) / rx, dy = (y - cy) / ry;
            if (dx * dx + dy * dy > 1.0) {
              continue;
            }
          }
          unsigned char* p = &img[(static_cast<std::size_t>(y) * w + x) * 3];
          p[0] = col[0];
          p[1] = col[1];
          p[2] = col[2];
        }
      }
    }
  }
  return img;
}

namespace {

vtkNew<vtkTexture> make_texture(const std::vector<unsigned char>& rgb, int w, int h) {
  vtkNew<vtkImageData> image;
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(image->GetScalarPointer());
  std::copy(rgb.begin(), rgb.end(), dst);
  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  texture->InterpolateOn();
  texture->MipmapOn();
  texture->RepeatOff();
  return texture;
}

}  // namespace

struct KinectRenderer::Impl {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  double near_m = 0.05, far_m = 12.0;
};

KinectRenderer::KinectRenderer(const Scene& scene, const CameraIntrinsics& k)
    : impl_(std::make_unique<Impl>()), intrinsics_(k) {
  // Debian's VTK renders through X only; without a display it would abort, so ask first.
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    throw std::runtime_error(
        "the Kinect simulation renders with VTK, which needs an X display: "
        "run it under xvfb-run -a");
  }
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();  // no pop-up or stray console text
  auto& w = impl_->window;
  w->SetOffScreenRendering(1);
  w->SetMultiSamples(0);
  w->SetSize(k.width, k.height);
  w->AddRenderer(impl_->renderer);
  auto& r = impl_->renderer;
  r->SetBackground(0.0, 0.0, 0.0);
  r->SetBackgroundAlpha(1.0);
  r->AutomaticLightCreationOff();
  // A fixed light above and behind the start, so surfaces keep their shade as the head turns.
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(-1.0, 0.5, 3.0);
  light->SetFocalPoint(2.0, 0.0, 0.0);
  light->SetIntensity(0.9);
  r->AddLight(light);

  auto add_plane = [&](const Eigen::Vector3d& origin, const Eigen::Vector3d& p1,
                       const Eigen::Vector3d& p2, const SceneTexture& tex, double w_m, double h_m) {
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(origin.x(), origin.y(), origin.z());
    plane->SetPoint1(p1.x(), p1.y(), p1.z());
    plane->SetPoint2(p2.x(), p2.y(), p2.z());
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    int tw = 0, th = 0;
    const auto rgb = scene_texture_rgb(tex, w_m, h_m, &tw, &th);
    auto texture = make_texture(rgb, tw, th);
    actor->SetTexture(texture);
    actor->GetProperty()->SetAmbient(0.55);
    actor->GetProperty()->SetDiffuse(0.45);
    actor->GetProperty()->SetSpecular(0.0);
    r->AddActor(actor);
  };
  const Scene& s = scene;
  add_plane({s.floor_x_min_m, s.floor_y_min_m, 0.0}, {s.floor_x_max_m, s.floor_y_min_m, 0.0},
            {s.floor_x_min_m, s.floor_y_max_m, 0.0}, s.floor_texture,
            s.floor_x_max_m - s.floor_x_min_m, s.floor_y_max_m - s.floor_y_min_m);
  add_plane({s.wall_x_m, s.wall_y_max_m, 0.0}, {s.wall_x_m, s.wall_y_min_m, 0.0},
            {s.wall_x_m, s.wall_y_max_m, s.wall_height_m}, s.wall_texture,
            s.wall_y_max_m - s.wall_y_min_m, s.wall_height_m);
  for (const auto& c : s.cylinders) {
    vtkNew<vtkCylinderSource> cyl;  // along its y axis, centred: turned upright and lifted
    cyl->SetRadius(c.radius_m);
    cyl->SetHeight(c.height_m);
    cyl->SetResolution(48);
    cyl->CappingOn();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(cyl->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->RotateX(90.0);
    actor->SetPosition(c.x_m, c.y_m, 0.5 * c.height_m);
    actor->GetProperty()->SetColor(c.color[0] / 255.0, c.color[1] / 255.0, c.color[2] / 255.0);
    actor->GetProperty()->SetAmbient(0.35);
    actor->GetProperty()->SetDiffuse(0.65);
    r->AddActor(actor);
  }
  // The camera's vertical view angle from the intrinsics; the clipping range stays fixed.
  vtkCamera* cam = r->GetActiveCamera();
  cam->SetViewAngle(2.0 * std::atan(0.5 * k.height / k.fy) * 180.0 / std::numbers::pi);
  cam->SetClippingRange(impl_->near_m, impl_->far_m);
  w->Render();  // the first render creates the context
}

KinectRenderer::~KinectRenderer() = default;

RgbdImage KinectRenderer::render(const Eigen::Isometry3d& world_from_camera) {
  const CameraIntrinsics& k = intrinsics_;
  vtkCamera* cam = impl_->renderer->GetActiveCamera();
  const Eigen::Vector3d p = world_from_camera.translation();
  const Eigen::Vector3d z = world_from_camera.linear().col(2);
  const Eigen::Vector3d up = -world_from_camera.linear().col(1);  // image y points down
  cam->SetPosition(p.x(), p.y(), p.z());
  cam->SetFocalPoint(p.x() + z.x(), p.y() + z.y(), p.z() + z.z());
  cam->SetViewUp(up.x(), up.y(), up.z());
  cam->SetClippingRange(impl_->near_m, impl_->far_m);
  impl_->window->Render();

  RgbdImage out;
  out.width = k.width;
  out.height = k.height;
  vtkNew<vtkUnsignedCharArray> rgb;
  impl_->window->GetPixelData(0, 0, k.width - 1, k.height - 1, 0, rgb, 0);
  std::vector<float> zbuf(static_cast<std::size_t>(k.width) * k.height);
  impl_->window->GetZbufferData(0, 0, k.width - 1, k.height - 1, zbuf.data());
  out.rgb.resize(static_cast<std::size_t>(k.width) * k.height * 3);
  out.depth_m.resize(static_cast<std::size_t>(k.width) * k.height);
  const double n = impl_->near_m, f = impl_->far_m;
  for (int y = 0; y < k.height; ++y) {
    const int src_row = k.height - 1 - y;  // OpenGL rows run bottom up
    for (int x = 0; x < k.width; ++x) {
      const std::size_t src = static_cast<std::size_t>(src_row) * k.width + x;
      const std::size_t dst = static_cast<std::size_t>(y) * k.width + x;
      for (int c = 0; c < 3; ++c) {
        out.rgb[dst * 3 + c] = rgb->GetValue(static_cast<vtkIdType>(src * 3 + c));
      }
      const double zb = zbuf[src];
      // Window depth to eye depth (a perspective projection with the fixed clipping range).
      out.depth_m[dst] =
          zb >= 1.0 ? 0.0f : static_cast<float>(2.0 * n * f / (f + n - (2.0 * zb - 1.0) * (f - n)));
    }
  }
  return out;
}

}  // namespace gaittrust::render
