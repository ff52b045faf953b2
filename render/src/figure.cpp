#include <cstdio>
#include <filesystem>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/pose.hpp>
#include <gaittrust/render/deviation_plot.hpp>
#include <gaittrust/render/figure.hpp>
#include <gaittrust/render/snake_view.hpp>

#include "offscreen_figure.hpp"

namespace gaittrust::render {

std::string load_ui_font(ImGuiIO& io, float size_px) {
  for (const char* path : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"}) {
    if (std::filesystem::exists(path) && io.Fonts->AddFontFromFileTTF(path, size_px)) {
      return path;
    }
  }
  io.Fonts->AddFontDefault();
  return "";
}

RgbaImage render_figure(const Gait& gait, const TrustRule& rule, const FigureOptions& o) {
  const DeviationCurve curve = compute_curve(gait, o.robot, rule.samples);
  const TrustTable table = make_trust_table(curve, rule, gait.name);
  const auto minima = local_minima(curve);
  auto pose_at = [&](double phase) {
    return o.robot ? evaluate_pose(gait, *o.robot, phase) : evaluate_pose(gait, phase);
  };
  const GaitPose pose = pose_at(o.phase);
  // Ghosts: the most aligned and the most deviated phases (the paper's Fig. 3).
  int best = 0, worst = 0;
  for (int i = 0; i < curve.samples; ++i) {
    if (curve.deviation_deg[i] < curve.deviation_deg[best]) {
      best = i;
    }
    if (curve.deviation_deg[i] > curve.deviation_deg[worst]) {
      worst = i;
    }
  }
  const GaitPose aligned = pose_at(curve.phase(best));
  const GaitPose deviated = pose_at(curve.phase(worst));
  // A robot's links are drawn as segments, the view scaled by its mean point spacing.
  const double module_length_m = o.robot ? mean_point_spacing_m(pose) : gait.robot.module_length_m;

  OffscreenFigure figure(o.width, o.height, "figure", false, o.style);
  char title[256];
  std::snprintf(title, sizeof title, "%s: phase %.3f, head deviation %.2f deg (max %.2f, min %.2f)",
                gait.name.c_str(), o.phase, pose.deviation_deg, curve.max_deviation_deg(),
                curve.min_deviation_deg());
  ImGui::TextUnformatted(title);
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float snake_h =
      o.view == FigureView::both ? avail.y * 0.55f : (o.view == FigureView::snake ? avail.y : 0.0f);
  if (o.view != FigureView::curve) {
    OrbitCamera cam;
    std::vector<const GaitPose*> ghosts;
    if (o.ghosts) {
      ghosts = {&aligned, &deviated};
    }
    SnakeViewStyle style;
    style.links_as_segments = o.robot != nullptr;
    draw_snake_view("snake", ImVec2(avail.x, snake_h), pose, ghosts, module_length_m, cam, style,
                    false);
  }
  if (o.view != FigureView::snake) {
    DeviationPlotInput in;
    in.curve = &curve;
    in.trust = &table;
    in.minima = &minima;
    in.overlay = o.overlay;
    in.show_speed = o.show_speed;
    in.show_threshold = rule.kind == TrustRuleKind::threshold;
    in.colors = o.plot_colors;
    DeviationPlotState state{o.phase, rule.threshold_deg, o.plot_view, o.plot_hidden};
    draw_deviation_plot("curve", ImGui::GetContentRegionAvail(), in, state, false);
  }
  return figure.finish();
}

}  // namespace gaittrust::render
