// The 3D views' overlays: the ground grid's spacing and the lines it draws, the axis gizmo's
// projection under known camera angles, the colour legend's ticks, colours and range, and what
// the three cost in a frame (few primitives, the cheap line path). Headless ImGui.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <gaittrust/render/axis_gizmo.hpp>
#include <gaittrust/render/colormap.hpp>
#include <gaittrust/render/colour_legend.hpp>
#include <gaittrust/render/ground_grid.hpp>
#include <gaittrust/render/pose_graph_view.hpp>
#include <string>

#include "headless_imgui.hpp"

using namespace gaittrust;
using render::OrbitCamera;

namespace {

// Whether s is 1, 2 or 5 times a power of ten.
bool is_round(double s) {
  const double p = std::pow(10.0, std::floor(std::log10(s) + 1e-9));
  const double m = s / p;
  return std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9;
}

// A projection with a known scale and centre: region [0, 400] x [0, 300], 100 px a metre.
render::OrbitProjection projection(OrbitCamera cam) {
  // make_projection: scale = 0.85 min(size) / extent * zoom = 100 with extent 2.55 m.
  return render::make_projection(cam, ImVec2(0, 0), ImVec2(400, 300), 0.85 * 300 / 100.0);
}

OrbitCamera camera(double yaw_deg, double pitch_deg) {
  OrbitCamera c;
  c.yaw_deg = yaw_deg;
  c.pitch_deg = pitch_deg;
  return c;
}

}  // namespace

TEST(GroundGrid, SpacingIsTheRoundStepNearestThirtyPixels) {
  // Exact cases: the step whose on-screen size is nearest 30 px by ratio.
  EXPECT_DOUBLE_EQ(render::grid_step_m(300.0), 0.1);  // 30 px exactly
  EXPECT_DOUBLE_EQ(render::grid_step_m(226.0), 0.1);  // 22.6 px beats 45.2 px
  EXPECT_DOUBLE_EQ(render::grid_step_m(130.0), 0.2);  // 26 px beats 13 and 65
  EXPECT_DOUBLE_EQ(render::grid_step_m(45.0), 0.5);   // 22.5 px beats 45 px
  EXPECT_DOUBLE_EQ(render::grid_step_m(0.3), 100.0);  // a 1 km scene
  EXPECT_DOUBLE_EQ(render::grid_step_m(3e4), 0.001);  // a centimetre-sized scene
  EXPECT_DOUBLE_EQ(render::grid_step_m(60.0, 60.0), 1.0);
  // Every scale from 1 px per km to 1 px per micrometre: a round step, on the screen within
  // sqrt(2.5) of the target (the largest gap between round steps is 2 to 5), never growing as
  // the view zooms in.
  double last = 1e300;
  for (double ppm = 1e-3; ppm < 1e6; ppm *= 1.07) {
    const double s = render::grid_step_m(ppm);
    EXPECT_TRUE(is_round(s)) << ppm << " px/m: " << s;
    const double px = s * ppm;
    EXPECT_LE(std::max(px / 30.0, 30.0 / px), std::sqrt(2.5) + 1e-9) << ppm;
    EXPECT_LE(s, last) << ppm;
    last = s;
  }
}

TEST(GroundGrid, LabelNamesTheSpacingWithItsUnit) {
  char buf[32];
  const std::pair<double, const char*> cases[] = {
      {0.1, "grid 0.1 m"},   {1.0, "grid 1 m"},    {20.0, "grid 20 m"},  {0.05, "grid 0.05 m"},
      {0.01, "grid 0.01 m"}, {0.005, "grid 5 mm"}, {0.001, "grid 1 mm"}, {500.0, "grid 500 m"}};
  for (const auto& [step, text] : cases) {
    render::format_grid_label(step, buf, sizeof buf);
    EXPECT_STREQ(buf, text);
  }
}

TEST(GroundGrid, LinesCoverTheScreenFromAboveAndTilted) {
  const render::GroundPlane plane;  // z = 0 through the origin
  // From the top: the region is x in [-2, 2], y in [-1.5, 1.5].
  const auto top = projection(camera(-90, 90));
  auto g = render::visible_grid_lines(top, plane, ImVec2(0, 0), ImVec2(400, 300), 0.5, 80);
  EXPECT_EQ(g.i0, -4);
  EXPECT_EQ(g.i1, 4);
  EXPECT_EQ(g.j0, -3);
  EXPECT_EQ(g.j1, 3);
  EXPECT_NEAR(g.u_lo, -2.0, 1e-6);
  EXPECT_NEAR(g.v_hi, 1.5, 1e-6);
  // Lines through another origin: x = 0.25 + 0.5 i within [-2, 2].
  render::GroundPlane shifted;
  shifted.origin = Eigen::Vector3d(0.25, 0, -3.0);  // the height does not matter from the top
  g = render::visible_grid_lines(top, shifted, ImVec2(0, 0), ImVec2(400, 300), 0.5, 80);
  EXPECT_EQ(g.i0, -4);
  EXPECT_EQ(g.i1, 3);
  // 30 degrees above the plane, looking along +y: the screen's 3 m of height cover 6 m of it.
  const auto tilted = projection(camera(-90, 30));
  g = render::visible_grid_lines(tilted, plane, ImVec2(0, 0), ImVec2(400, 300), 0.5, 80);
  EXPECT_EQ(g.i0, -4);
  EXPECT_EQ(g.i1, 4);
  EXPECT_EQ(g.j0, -6);
  EXPECT_EQ(g.j1, 6);
  // Every line's ends land on the region's edges (within rounding).
  for (long i = g.i0; i <= g.i1; ++i) {
    for (double v : {g.v_lo, g.v_hi}) {
      const ImVec2 p = tilted.project(Eigen::Vector3d(0.5 * i, v, 0));
      EXPECT_GE(p.y, -0.01f);
      EXPECT_LE(p.y, 300.01f);
    }
  }
  // Edge-on (from the front), nothing; a fine step is capped at max_lines, around the middle.
  g = render::visible_grid_lines(projection(camera(0, 0)), plane, ImVec2(0, 0), ImVec2(400, 300),
                                 0.5, 80);
  EXPECT_GT(g.i0, g.i1);
  g = render::visible_grid_lines(top, plane, ImVec2(0, 0), ImVec2(400, 300), 0.001, 80);
  EXPECT_EQ(g.i1 - g.i0 + 1, 80);
  EXPECT_EQ(g.i0, -40);
  EXPECT_NEAR(g.u_lo, -0.0405, 1e-9);
}

TEST(AxisGizmo, AxesFollowTheCamera) {
  auto find = [](const std::array<render::GizmoAxis, 3>& axes, int k) {
    for (const auto& a : axes) {
      if (a.axis == k) {
        return a;
      }
    }
    return render::GizmoAxis{};
  };
  // From the top: x right, y up the screen, z at the viewer (drawn last).
  auto axes = render::gizmo_axes(projection(camera(-90, 90)));
  EXPECT_NEAR(find(axes, 0).dx, 1.0, 1e-6);
  EXPECT_NEAR(find(axes, 0).dy, 0.0, 1e-6);
  EXPECT_NEAR(find(axes, 1).dy, -1.0, 1e-6);
  EXPECT_NEAR(find(axes, 2).depth, 1.0, 1e-6);
  EXPECT_EQ(axes[2].axis, 2);
  // From the front (yaw 0): x at the viewer, y right, z up.
  axes = render::gizmo_axes(projection(camera(0, 0)));
  EXPECT_NEAR(find(axes, 0).depth, 1.0, 1e-6);
  EXPECT_NEAR(find(axes, 1).dx, 1.0, 1e-6);
  EXPECT_NEAR(find(axes, 2).dy, -1.0, 1e-6);
  // From the side (yaw -90, pitch 0): y points away and is drawn first.
  axes = render::gizmo_axes(projection(camera(-90, 0)));
  EXPECT_EQ(axes[0].axis, 1);
  EXPECT_NEAR(axes[0].depth, -1.0, 1e-6);
  // Any angle: each axis a unit vector, the screen's right a unit vector, back to front, and
  // the triad right-handed as seen on the screen (x cross y = z in (right, up, toward)).
  for (double yaw = -180; yaw < 180; yaw += 37) {
    for (double pitch = -90; pitch <= 90; pitch += 25) {
      axes = render::gizmo_axes(projection(camera(yaw, pitch)));
      double right2 = 0;
      for (const auto& a : axes) {
        EXPECT_NEAR(a.dx * a.dx + a.dy * a.dy + a.depth * a.depth, 1.0, 1e-6);
        right2 += a.dx * a.dx;
      }
      EXPECT_NEAR(right2, 1.0, 1e-6);
      EXPECT_LE(axes[0].depth, axes[1].depth);
      EXPECT_LE(axes[1].depth, axes[2].depth);
      const auto x = find(axes, 0), y = find(axes, 1), z = find(axes, 2);
      const Eigen::Vector3d ex(x.dx, -x.dy, x.depth), ey(y.dx, -y.dy, y.depth),
          ez(z.dx, -z.dy, z.depth);
      EXPECT_NEAR((ex.cross(ey) - ez).norm(), 0.0, 1e-6) << yaw << " " << pitch;
    }
  }
}

TEST(ColourLegend, TicksAreRoundAndWithinTheRange) {
  auto labels = [](const render::LegendTicks& t) {
    std::string s;
    for (std::size_t i = 0; i < t.count; ++i) {
      if (i) {
        s += ' ';
      }
      s += t.ticks[i].label;
    }
    return s;
  };
  EXPECT_EQ(labels(render::legend_ticks(0, 1)), "0.0 0.5 1.0");  // phase and trust G
  EXPECT_EQ(labels(render::legend_ticks(0, 1, 6)), "0.0 0.2 0.4 0.6 0.8 1.0");
  EXPECT_EQ(labels(render::legend_ticks(0, 0.0347)), "0.00 0.01 0.02 0.03");  // errors in m
  EXPECT_EQ(labels(render::legend_ticks(-3, 7)), "0 5");
  EXPECT_EQ(labels(render::legend_ticks(0.31, 0.39)), "0.32 0.34 0.36 0.38");
  EXPECT_EQ(labels(render::legend_ticks(-1, 1)), "-1.0 -0.5 0.0 0.5 1.0");
  EXPECT_EQ(labels(render::legend_ticks(2, 2)), "2");  // an empty range: its one value
  // Any range: 1 to max_ticks ticks inside it, in order, each label the tick's value.
  for (double lo = -5.3; lo < 5; lo += 0.77) {
    for (double w = 1e-4; w < 1e4; w *= 3.1) {
      const auto t = render::legend_ticks(lo, lo + w, 5);
      ASSERT_GE(t.count, 1u);
      ASSERT_LE(t.count, 5u);
      for (std::size_t i = 0; i < t.count; ++i) {
        EXPECT_GE(t.ticks[i].value, lo - 1e-9 * w);
        EXPECT_LE(t.ticks[i].value, lo + w + 1e-9 * w);
        EXPECT_NEAR(std::stod(t.ticks[i].label), t.ticks[i].value, 1e-9 * w);
        if (i) {
          EXPECT_GT(t.ticks[i].value, t.ticks[i - 1].value);
        }
      }
    }
  }
}

TEST(ColourLegend, ColoursAreTheMarkersColoursAndTheRangeIsWritten) {
  render::ColourLegend e;
  e.map = render::LegendMap::error;
  e.lo = 0.0;
  e.hi = 0.04;
  // The replay colours an error e by viridis(e / largest error): the legend's bar the same.
  for (double v : {0.0, 0.01, 0.02, 0.035, 0.04}) {
    EXPECT_EQ(render::legend_color(e, v), render::viridis(v / 0.04));
  }
  render::ColourLegend p;
  render::ColourLegend t;
  t.map = render::LegendMap::trust;
  for (double v : {0.0, 0.3, 0.99}) {
    EXPECT_EQ(render::legend_color(p, v), render::cyclic_color(v));
    EXPECT_EQ(render::legend_color(t, v), render::trust_color(v));
  }
  EXPECT_EQ(render::legend_color(p, 1.0), render::cyclic_color(0.0));  // cyclic: 1 meets 0
  char buf[48];
  render::format_data_range(0.000939, 0.0347, "m", buf, sizeof buf);
  EXPECT_STREQ(buf, "0.000939 .. 0.0347 m");
  render::format_data_range(0, 1, "", buf, sizeof buf);
  EXPECT_STREQ(buf, "0 .. 1");
}

TEST(ViewOverlays, CostFewPrimitivesOnTheTexturedLinePath) {
  headless::HeadlessImGui imgui;
  // An empty pose graph view from the top, 500 x 400 px: what it draws is its background, the
  // grid, its label, the gizmo and (second time) the legend.
  Trajectory t;
  for (int i = 0; i < 3; ++i) {
    StampedPose p;
    p.timestamp_s = i;
    p.position = Eigen::Vector3d(i, 0.5 * i, 0);
    t.poses.push_back(p);
  }
  const render::SceneBounds bounds = render::bounds_of({&t});
  render::ColourLegend legend;
  auto indices = [&](const render::ColourLegend* l) {
    OrbitCamera cam;
    cam.top();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(600, 500));  // the whole view inside the window's clip
    ImGui::Begin("view");
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const int before = dl->IdxBuffer.Size;
    render::draw_pose_graph_view("##v", ImVec2(500, 400), {}, bounds, 0.05, cam, {}, false, l);
    const int drawn = dl->IdxBuffer.Size - before;
    ImGui::End();
    ImGui::Render();
    return drawn;
  };
  // About 154 px a metre here: 0.2 m lines 31 px apart, 16 + 13 of them. Every line and every
  // glyph is one quad (6 indices): ImGui's textured path for integer widths (a fractional width
  // takes 18 indices a segment). Without the legend: the background, 29 grid lines, the label's
  // bar and 8 glyphs ("grid 0.2 m"), the gizmo's 3 lines, the 8 segments of the ring that marks
  // z pointing at the viewer, and 3 letters.
  const int plain = indices(nullptr);
  EXPECT_EQ(plain, 6 * (1 + 29 + 1 + 8 + 3 + 8 + 3));
  // The legend adds its backdrop, the title's 5 glyphs ("phase"), the cyclic bar's 16 pieces,
  // 3 ticks and their 9 glyphs ("0.0", "0.5", "1.0").
  EXPECT_EQ(indices(&legend) - plain, 6 * (1 + 5 + 16 + 3 + 9));
}
